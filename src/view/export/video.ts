// Video export: frames rendered offscreen (frame-loop.ts), encoded with
// WebCodecs' VideoEncoder, muxed into MP4 or WebM by mediabunny, all in
// memory: the caller gets one finished Blob, or null when cancelled, so
// nothing half-written ever reaches the user's downloads.
//
// Rendering and encoding overlap: the encoder works off the main thread and
// the loop only waits when more than MAX_QUEUED_FRAMES are queued, so the
// page never holds more than a few raw frames. Frame i is stamped at exactly
// i / fps seconds (rounded to the microsecond, durations adjusted so they add
// up to exactly n / fps).

import {
  BufferTarget,
  EncodedPacket,
  EncodedVideoPacketSource,
  Mp4OutputFormat,
  Output,
  WebMOutputFormat,
} from 'mediabunny';
import type { FrameRenderer } from '../render-out.ts';
import type { SupportedFormat } from './formats.ts';
import {
  ExportCancelled,
  type ExportHooks,
  type ExportTiming,
  emptyTiming,
  renderFrames,
  throwIfCancelled,
} from './frame-loop.ts';

/** Raw frames the encoder may hold before rendering waits. */
const MAX_QUEUED_FRAMES = 4;
/** A key frame every this many seconds, so players can seek. */
const KEY_FRAME_INTERVAL_SEC = 2;

export interface VideoJob {
  readonly startFrame: number;
  readonly endFrame: number;
  readonly fps: number;
  /** From supportedConfig / supportedFormats: the format and an encoder config the browser accepted. */
  readonly encoding: SupportedFormat;
}

export interface ExportResult {
  readonly blob: Blob;
  readonly timing: ExportTiming;
}

/** Microseconds at which frame `index` starts. */
function timestampUs(index: number, fps: number): number {
  return Math.round((index * 1e6) / fps);
}

/**
 * Resolves when the encoder takes a frame off its queue, or the export is
 * cancelled, or the encoder fails (it then closes and never dequeues again).
 */
function queueMoved(encoder: VideoEncoder, signal: AbortSignal | undefined): Promise<void> {
  return new Promise((resolve) => {
    const done = () => {
      encoder.removeEventListener('dequeue', done);
      signal?.removeEventListener('abort', done);
      clearInterval(poll);
      resolve();
    };
    encoder.addEventListener('dequeue', done);
    signal?.addEventListener('abort', done);
    // A failed encoder closes without a dequeue event: look at its state now and then.
    const poll = setInterval(() => {
      if (encoder.state === 'closed') done();
    }, 100);
  });
}

/** Renders and encodes `job` with `renderer` (sized to the config); null when cancelled. */
export async function encodeVideo(
  renderer: FrameRenderer,
  job: VideoJob,
  hooks: ExportHooks = {},
): Promise<ExportResult | null> {
  const began = performance.now();
  const timing = emptyTiming();
  const { format, config } = job.encoding;
  const output = new Output({
    format:
      format.container === 'mp4'
        ? new Mp4OutputFormat({ fastStart: 'in-memory' })
        : new WebMOutputFormat(),
    target: new BufferTarget(),
  });
  const source = new EncodedVideoPacketSource(format.codec);
  output.addVideoTrack(source, { frameRate: job.fps });
  await output.start();

  // The muxer takes packets one after another, in the order the encoder emits them.
  let muxing: Promise<void> = Promise.resolve();
  let failure: unknown = null;
  const encoder = new VideoEncoder({
    output: (chunk, meta) => {
      const packet = EncodedPacket.fromEncodedChunk(chunk);
      muxing = muxing.then(() => source.add(packet, meta));
      muxing.catch((error: unknown) => {
        failure ??= error;
      });
    },
    error: (error) => {
      failure ??= error;
    },
  });
  encoder.configure(config);

  const keyEvery = Math.max(1, Math.round(job.fps * KEY_FRAME_INTERVAL_SEC));
  const { width, height } = renderer;
  try {
    await renderFrames(
      renderer,
      job.startFrame,
      job.endFrame,
      async (pixels, index) => {
        if (failure !== null) throw failure;
        const timestamp = timestampUs(index, job.fps);
        const frame = new VideoFrame(pixels, {
          format: 'RGBA',
          codedWidth: width,
          codedHeight: height,
          timestamp,
          duration: timestampUs(index + 1, job.fps) - timestamp,
        });
        try {
          encoder.encode(frame, { keyFrame: index % keyEvery === 0 });
        } finally {
          frame.close(); // the encoder keeps its own reference
        }
        while (encoder.encodeQueueSize > MAX_QUEUED_FRAMES && failure === null) {
          await queueMoved(encoder, hooks.signal);
          throwIfCancelled(hooks.signal);
        }
      },
      hooks,
      timing,
    );
    const finishing = performance.now();
    await encoder.flush();
    await muxing;
    if (failure !== null) throw failure;
    throwIfCancelled(hooks.signal);
    await output.finalize();
    const buffer = output.target.buffer;
    if (buffer === null) throw new Error('The muxer produced no file');
    const blob = new Blob([buffer], { type: await output.getMimeType() });
    timing.finishMs = performance.now() - finishing;
    timing.totalMs = performance.now() - began;
    return { blob, timing };
  } catch (error) {
    if (encoder.state !== 'closed') encoder.close();
    if (output.state !== 'canceled' && output.state !== 'finalized') await output.cancel();
    if (error instanceof ExportCancelled) return null;
    throw error;
  } finally {
    if (encoder.state !== 'closed') encoder.close();
  }
}
