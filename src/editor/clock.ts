// Clocks for playback: the real one (performance.now + requestAnimationFrame,
// falling back to timers outside a browser) and a manual one for headless
// tests and scripts, whose time and frames advance only when told to.

import type { Clock } from './types.ts';

/** The system clock: performance.now() and requestAnimationFrame (or a ~60 Hz timer without a DOM). */
export function systemClock(): Clock {
  const raf = globalThis.requestAnimationFrame?.bind(globalThis);
  const caf = globalThis.cancelAnimationFrame?.bind(globalThis);
  if (raf !== undefined && caf !== undefined) {
    return {
      now: () => performance.now(),
      requestFrame: (cb) => raf(() => cb()),
      cancelFrame: (handle) => caf(handle),
    };
  }
  const timers = new Map<number, ReturnType<typeof setTimeout>>();
  let next = 1;
  return {
    now: () => performance.now(),
    requestFrame: (cb) => {
      const handle = next++;
      timers.set(
        handle,
        setTimeout(() => {
          timers.delete(handle);
          cb();
        }, 16),
      );
      return handle;
    },
    cancelFrame: (handle) => {
      clearTimeout(timers.get(handle));
      timers.delete(handle);
    },
  };
}

/**
 * A clock that moves only when told: `advance(ms)` moves time, `runFrames()`
 * calls the frame callbacks requested so far (callbacks requested while they
 * run wait for the next call), `tick(ms)` does both.
 */
export class ManualClock implements Clock {
  #time: number;
  #next = 1;
  #callbacks = new Map<number, () => void>();

  constructor(startMs = 0) {
    this.#time = startMs;
  }

  now(): number {
    return this.#time;
  }

  requestFrame(cb: () => void): number {
    const handle = this.#next++;
    this.#callbacks.set(handle, cb);
    return handle;
  }

  cancelFrame(handle: number): void {
    this.#callbacks.delete(handle);
  }

  /** How many frame callbacks are waiting. */
  get pendingFrames(): number {
    return this.#callbacks.size;
  }

  advance(ms: number): void {
    this.#time += ms;
  }

  runFrames(): void {
    const due = [...this.#callbacks];
    this.#callbacks.clear();
    for (const [, cb] of due) cb();
  }

  tick(ms: number): void {
    this.advance(ms);
    this.runFrames();
  }
}
