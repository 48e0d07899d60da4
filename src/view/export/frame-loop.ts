// The loop every multi-frame export shares: frames start…end rendered one at
// a time by a FrameRenderer, handed to a per-frame consumer (an encoder, a
// PNG writer), with progress, cancellation within one frame, and a yield to
// the event loop after each frame so the page stays responsive (the dialog's
// progress bar moves, Cancel can be clicked) even when nothing else waits.
//
// For the browser benchmark every frame also leaves User Timing measures
// (EXPORT_MEASURES: render incl. waiting for the GPU, read-back, handing on
// to the encoder), cleared when the next export starts, and each export one
// for the whole of it.

import type { FrameRenderer } from '../render-out.ts';

/** User Timing measure names, one entry per frame each (performance.getEntriesByName). */
export const EXPORT_MEASURES = {
  render: 'render-out-render',
  readback: 'render-out-readback',
  consume: 'render-out-consume',
  /** The whole export: set-up, every frame, flushing, muxing / zipping (one entry per export). */
  total: 'render-out-export',
} as const;

export interface ExportProgress {
  /** Frames rendered and handed on so far, and how many there are. */
  readonly done: number;
  readonly total: number;
  readonly elapsedMs: number;
  /** Estimated time left from the average so far; null before the first frame. */
  readonly remainingMs: number | null;
}

export interface ExportHooks {
  onProgress?(progress: ExportProgress): void;
  /** Aborting stops the export after the frame being rendered; the result is then null. */
  signal?: AbortSignal;
}

/** Where an export's time went, in milliseconds summed over all frames (for the benchmark). */
export interface ExportTiming {
  renderMs: number;
  readbackMs: number;
  /** Handing frames to the consumer, including waiting for a full encoder queue. */
  consumeMs: number;
  /** After the last frame: flushing the encoder, muxing, zipping. */
  finishMs: number;
  totalMs: number;
}

/** Thrown inside an export to unwind it when the signal aborts; never escapes the export functions. */
export class ExportCancelled extends Error {
  constructor() {
    super('Export cancelled');
    this.name = 'ExportCancelled';
  }
}

export function throwIfCancelled(signal: AbortSignal | undefined): void {
  if (signal?.aborted === true) throw new ExportCancelled();
}

/** Lets the event loop run (input, painting) between frames; scheduler.yield where there is one. */
export function yieldToPage(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (typeof scheduler?.yield === 'function') return scheduler.yield();
  // A message-channel hop, not setTimeout: nested timeouts are clamped to 4 ms.
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => resolve();
    channel.port2.postMessage(null);
  });
}

/**
 * Renders frames `startFrame … endFrame` (inclusive) and hands each one's
 * pixels (top row first, RGBA, a buffer reused between frames) to `consume`
 * with its index in the sequence. Throws ExportCancelled when aborted.
 */
export async function renderFrames(
  renderer: FrameRenderer,
  startFrame: number,
  endFrame: number,
  consume: (pixels: Uint8Array, index: number, frame: number) => void | Promise<void>,
  hooks: ExportHooks,
  timing: ExportTiming,
): Promise<void> {
  const now = () => performance.now();
  const total = endFrame - startFrame + 1;
  const pixels = new Uint8Array(renderer.width * renderer.height * 4);
  const began = now();
  for (const name of Object.values(EXPORT_MEASURES)) performance.clearMeasures(name);
  hooks.onProgress?.({ done: 0, total, elapsedMs: 0, remainingMs: null });
  for (let index = 0; index < total; index++) {
    throwIfCancelled(hooks.signal);
    const frame = startFrame + index;
    const t0 = now();
    renderer.render(frame);
    renderer.finish();
    const t1 = now();
    renderer.readPixels(pixels);
    const t2 = now();
    await consume(pixels, index, frame);
    const t3 = now();
    timing.renderMs += t1 - t0;
    timing.readbackMs += t2 - t1;
    timing.consumeMs += t3 - t2;
    performance.measure(EXPORT_MEASURES.render, { start: t0, end: t1 });
    performance.measure(EXPORT_MEASURES.readback, { start: t1, end: t2 });
    performance.measure(EXPORT_MEASURES.consume, { start: t2, end: t3 });
    const done = index + 1;
    const elapsedMs = t3 - began;
    hooks.onProgress?.({
      done,
      total,
      elapsedMs,
      remainingMs: (elapsedMs / done) * (total - done),
    });
    await yieldToPage();
  }
}

export function emptyTiming(): ExportTiming {
  return { renderMs: 0, readbackMs: 0, consumeMs: 0, finishMs: 0, totalMs: 0 };
}
