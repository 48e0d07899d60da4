// Steps of the render-out spec: drive the export dialogs by accessible name,
// catch the download, read videos back with mediabunny's demuxer (in Node),
// decode frames and compare images in the page (WebCodecs, canvas).

import { readFile } from 'node:fs/promises';
import { expect, type Locator, type Page } from '@playwright/test';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import { menu } from './app.ts';

export const MENU_ITEMS = {
  video: 'Export video…',
  'png-sequence': 'Export PNG sequence…',
  still: 'Export frame as PNG',
} as const;

export const TITLES = {
  video: 'Export video',
  'png-sequence': 'Export PNG sequence',
  still: 'Export frame as PNG',
} as const;

export type Kind = keyof typeof MENU_ITEMS;

export async function openExport(page: Page, kind: Kind): Promise<Locator> {
  await menu(page, 'File', MENU_ITEMS[kind]);
  const dialog = page.getByRole('dialog', { name: TITLES[kind] });
  await expect(dialog).toBeVisible();
  return dialog;
}

export function numberField(dialog: Locator, name: string): Locator {
  return dialog.getByRole('spinbutton', { name, exact: true });
}

/** Types values into the dialog's number fields, e.g. { Width: 320, Height: 180 }. */
export async function setFields(dialog: Locator, values: Record<string, number>): Promise<void> {
  for (const [name, value] of Object.entries(values)) {
    await numberField(dialog, name).fill(String(value));
    await numberField(dialog, name).press('Tab');
  }
}

/** The labels of the Format select's options, once the browser has been asked. */
export async function offeredFormats(dialog: Locator): Promise<string[]> {
  const select = dialog.getByRole('combobox', { name: 'Format' });
  await expect(select).toHaveAttribute('data-ready', 'true');
  return select.locator('option').allTextContents();
}

/** Clicks Export and returns the downloaded file's name and bytes. */
export async function exportAndDownload(
  page: Page,
  dialog: Locator,
): Promise<{ name: string; bytes: Buffer }> {
  const downloading = page.waitForEvent('download', { timeout: 240_000 });
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const download = await downloading;
  const path = await download.path();
  await expect(dialog).toBeHidden();
  return { name: download.suggestedFilename(), bytes: await readFile(path) };
}

/** Exports the current frame at a size through File ▸ Export frame as PNG. */
export async function exportStill(page: Page, width: number, height: number): Promise<Buffer> {
  const dialog = await openExport(page, 'still');
  await setFields(dialog, { Width: width, Height: height });
  return (await exportAndDownload(page, dialog)).bytes;
}

export interface DemuxedVideo {
  codec: string | null;
  width: number;
  height: number;
  durationSec: number;
  packets: { data: number[]; timestampUs: number; durationUs: number; key: boolean }[];
  config: { codec: string; codedWidth?: number; codedHeight?: number; description?: number[] };
}

/** Reads a video file back with mediabunny's demuxer. */
export async function demux(bytes: Buffer): Promise<DemuxedVideo> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  if (track === null) throw new Error('no video track');
  const config = await track.getDecoderConfig();
  if (config === null) throw new Error('no decoder config');
  const packets: DemuxedVideo['packets'] = [];
  for await (const packet of new EncodedPacketSink(track).packets()) {
    packets.push({
      data: [...packet.data],
      timestampUs: Math.round(packet.timestamp * 1e6),
      durationUs: Math.round(packet.duration * 1e6),
      key: packet.type === 'key',
    });
  }
  const description = config.description;
  const descriptionBytes =
    description === undefined
      ? undefined
      : [
          ...(ArrayBuffer.isView(description)
            ? new Uint8Array(description.buffer, description.byteOffset, description.byteLength)
            : new Uint8Array(description)),
        ];
  return {
    codec: track.codec,
    width: track.displayWidth,
    height: track.displayHeight,
    durationSec: await input.computeDuration(),
    packets,
    config: {
      codec: config.codec,
      codedWidth: config.codedWidth,
      codedHeight: config.codedHeight,
      description: descriptionBytes,
    },
  };
}

/**
 * Decodes the video in the page (WebCodecs) and returns, for each wanted
 * frame index, the PSNR in dB of that decoded frame against a PNG
 * (decoded by the browser) of the same size.
 */
export async function psnrAgainstPngs(
  page: Page,
  video: DemuxedVideo,
  fps: number,
  references: Record<number, Buffer>,
): Promise<Record<number, number>> {
  const pngs = Object.fromEntries(Object.entries(references).map(([k, v]) => [k, [...v]]));
  return page.evaluate(
    async ({ video, fps, pngs }) => {
      const width = video.width;
      const height = video.height;
      const canvas = new OffscreenCanvas(width, height);
      const context = canvas.getContext('2d', { willReadFrequently: true })!;
      const pixelsOf = (source: CanvasImageSource): Uint8ClampedArray => {
        context.clearRect(0, 0, width, height);
        context.drawImage(source, 0, 0, width, height);
        return context.getImageData(0, 0, width, height).data;
      };
      const wanted = new Set(Object.keys(pngs).map(Number));
      const decoded = new Map<number, Uint8ClampedArray>();
      let failure: unknown = null;
      const decoder = new VideoDecoder({
        output: (frame) => {
          const index = Math.round((frame.timestamp * fps) / 1e6);
          if (wanted.has(index)) decoded.set(index, pixelsOf(frame));
          frame.close();
        },
        error: (e) => {
          failure = e;
        },
      });
      decoder.configure({
        codec: video.config.codec,
        codedWidth: video.config.codedWidth,
        codedHeight: video.config.codedHeight,
        description: video.config.description
          ? new Uint8Array(video.config.description)
          : undefined,
      });
      for (const p of video.packets) {
        decoder.decode(
          new EncodedVideoChunk({
            type: p.key ? 'key' : 'delta',
            timestamp: p.timestampUs,
            duration: p.durationUs,
            data: new Uint8Array(p.data),
          }),
        );
      }
      await decoder.flush();
      decoder.close();
      if (failure !== null) throw failure;
      const result: Record<number, number> = {};
      for (const [key, bytes] of Object.entries(pngs)) {
        const bitmap = await createImageBitmap(
          new Blob([new Uint8Array(bytes)], { type: 'image/png' }),
        );
        const reference = pixelsOf(bitmap);
        const frame = decoded.get(Number(key));
        if (frame === undefined) throw new Error(`frame ${key} was not decoded`);
        let sum = 0;
        let count = 0;
        for (let i = 0; i < reference.length; i += 4) {
          for (let c = 0; c < 3; c++) {
            const d = reference[i + c] - frame[i + c];
            sum += d * d;
            count++;
          }
        }
        const mse = sum / count;
        result[Number(key)] =
          mse === 0 ? Number.POSITIVE_INFINITY : 10 * Math.log10((255 * 255) / mse);
      }
      return result;
    },
    { video, fps, pngs },
  );
}

/** Width and height from a PNG's IHDR, after checking its signature; throws for anything else. */
export function pngSize(bytes: Uint8Array): { width: number; height: number } {
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  signature.forEach((b, i) => {
    if (bytes[i] !== b) throw new Error('not a PNG signature');
  });
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (String.fromCharCode(...bytes.subarray(12, 16)) !== 'IHDR') throw new Error('no IHDR chunk');
  return { width: view.getUint32(16), height: view.getUint32(20) };
}

/** Whether two PNGs decode (in the page) to exactly the same RGBA pixels. */
export async function samePixels(
  page: Page,
  a: Uint8Array,
  b: Uint8Array,
): Promise<{ equal: boolean; differing: number }> {
  return page.evaluate(
    async ({ a, b }) => {
      const decode = async (bytes: number[]) => {
        const bitmap = await createImageBitmap(
          new Blob([new Uint8Array(bytes)], { type: 'image/png' }),
          {
            premultiplyAlpha: 'none',
            colorSpaceConversion: 'none',
          },
        );
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const context = canvas.getContext('2d')!;
        context.drawImage(bitmap, 0, 0);
        return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
      };
      const [pa, pb] = [await decode(a), await decode(b)];
      if (pa.length !== pb.length) return { equal: false, differing: -1 };
      let differing = 0;
      for (let i = 0; i < pa.length; i++) if (pa[i] !== pb[i]) differing++;
      return { equal: differing === 0, differing };
    },
    { a: [...a], b: [...b] },
  );
}
