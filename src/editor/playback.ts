// The playback clock: frame = startFrame + (now − t0) · fps / 1000, so the
// animation follows real time (fractional frames) whatever the display rate.
// The timeline is endFrame + 1 frames long (0..endFrame, each shown for
// 1/fps s), so endFrame is held for the last frame's time. Then with loop on
// the frame wraps (it runs modulo endFrame + 1); without loop playback stops
// and returns to frame 0, as the CS 4621 modeler's Play did ("stop and reset
// to 0"), ready to play again.

import type { Clock } from './types.ts';

export interface PlaybackHost {
  fps(): number;
  endFrame(): number;
  loop(): boolean;
  /** A new (fractional) frame reached by the clock. */
  advance(frame: number): void;
  /** Playback ran past endFrame without loop, went back to frame 0 and stopped itself. */
  finished(): void;
}

export class Playback {
  readonly #clock: Clock;
  readonly #host: PlaybackHost;
  #handle: number | null = null;
  #t0 = 0;
  #startFrame = 0;

  constructor(clock: Clock, host: PlaybackHost) {
    this.#clock = clock;
    this.#host = host;
  }

  get playing(): boolean {
    return this.#handle !== null;
  }

  /** Starts following the clock from `frame` (already-playing: re-anchors there). */
  start(frame: number): void {
    this.rebase(frame);
    if (this.#handle === null) this.#handle = this.#clock.requestFrame(this.#tick);
  }

  /** Re-anchors the clock at `frame` now (after a change of fps, or a jump). */
  rebase(frame: number): void {
    this.#t0 = this.#clock.now();
    this.#startFrame = frame;
  }

  stop(): void {
    if (this.#handle !== null) this.#clock.cancelFrame(this.#handle);
    this.#handle = null;
  }

  #tick = (): void => {
    this.#handle = null;
    const end = this.#host.endFrame();
    let frame = this.#startFrame + ((this.#clock.now() - this.#t0) * this.#host.fps()) / 1000;
    if (frame >= end + 1 || (end <= 0 && frame >= end)) {
      if (!this.#host.loop() || end <= 0) {
        this.#host.advance(0);
        this.#host.finished();
        return;
      }
      frame %= end + 1;
    }
    frame = Math.min(frame, end);
    // Ask first: `advance` may stop playback (which cancels this request).
    this.#handle = this.#clock.requestFrame(this.#tick);
    this.#host.advance(frame);
  };
}
