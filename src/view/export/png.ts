// PNG output: stills and numbered sequences zipped with fflate.
//
// Pixels come from FrameRenderer.readPixels (RGBA, top row first, straight
// alpha); the browser's own PNG encoder writes them (OffscreenCanvas
// convertToBlob), so a still and a sequence frame of the same frame are the
// same bytes. PNGs are already deflated: the zip only stores them.

import { Zip, ZipPassThrough } from 'fflate';
import type { FrameRenderer } from '../render-out.ts';
import { ExportCancelled, type ExportHooks, emptyTiming, renderFrames } from './frame-loop.ts';
import type { ExportResult } from './video.ts';

/** Encodes RGBA pixels as PNG with a reusable 2D canvas of the same size. */
export class PngWriter {
  readonly #canvas: OffscreenCanvas;
  readonly #context: OffscreenCanvasRenderingContext2D;
  readonly #image: ImageData;

  constructor(width: number, height: number) {
    this.#canvas = new OffscreenCanvas(width, height);
    const context = this.#canvas.getContext('2d');
    if (context === null) throw new Error('This browser cannot draw PNGs (no 2D canvas)');
    this.#context = context;
    this.#image = context.createImageData(width, height);
  }

  encode(pixels: Uint8Array): Promise<Blob> {
    this.#image.data.set(pixels);
    this.#context.putImageData(this.#image, 0, 0);
    return this.#canvas.convertToBlob({ type: 'image/png' });
  }
}

/** `name_0042.png`: the frame number, zero-padded to four digits (more when the frames need them). */
export function sequenceFileName(baseName: string, frame: number): string {
  return `${baseName}_${String(frame).padStart(4, '0')}.png`;
}

/** The current frame of `renderer`'s document as one PNG. */
export async function renderStill(renderer: FrameRenderer, frame: number): Promise<Blob> {
  renderer.render(frame);
  const pixels = renderer.readPixels();
  return new PngWriter(renderer.width, renderer.height).encode(pixels);
}

/** Frames start…end as `baseName_NNNN.png` in one zip; null when cancelled. */
export async function encodePngSequence(
  renderer: FrameRenderer,
  startFrame: number,
  endFrame: number,
  baseName: string,
  hooks: ExportHooks = {},
): Promise<ExportResult | null> {
  const began = performance.now();
  const timing = emptyTiming();
  const writer = new PngWriter(renderer.width, renderer.height);
  const parts: Uint8Array[] = [];
  let zipError: Error | null = null;
  let zipDone = false;
  const zip = new Zip((error, chunk, final) => {
    if (error !== null) zipError = error;
    else parts.push(chunk);
    if (final) zipDone = true;
  });
  try {
    await renderFrames(
      renderer,
      startFrame,
      endFrame,
      async (pixels, _index, frame) => {
        const png = new Uint8Array(await (await writer.encode(pixels)).arrayBuffer());
        const entry = new ZipPassThrough(sequenceFileName(baseName, frame));
        zip.add(entry);
        entry.push(png, true);
        if (zipError !== null) throw zipError;
      },
      hooks,
      timing,
    );
  } catch (error) {
    zip.terminate();
    if (error instanceof ExportCancelled) return null;
    throw error;
  }
  const finishing = performance.now();
  zip.end();
  if (zipError !== null) throw zipError;
  if (!zipDone) throw new Error('The zip was not completed');
  const blob = new Blob(parts as BlobPart[], { type: 'application/zip' });
  timing.finishMs = performance.now() - finishing;
  timing.totalMs = performance.now() - began;
  return { blob, timing };
}
