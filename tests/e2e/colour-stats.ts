// Colour statistics of a rendered image that a different camera does not
// spoil: how much of the image is foreground (not the black background), the
// mean colour of the foreground in CIELAB, and the share of the foreground
// that is dark (unlit faces: nearly black in the 2013 modeler's look).
// PNGs are decoded by the page (no image library in the repo).

import type { Page } from '@playwright/test';

export type Lab = [number, number, number];

export interface ColourStats {
  /** Foreground pixels counted. */
  foreground: number;
  /** Foreground pixels ÷ all pixels of the (cropped) image. */
  coverage: number;
  /** Mean CIELAB (D65) colour of the foreground pixels, each read as an sRGB display value. */
  meanLab: Lab;
  /** Share of the foreground pixels with L* below DARK_L. */
  darkShare: number;
}

/** A pixel within this distance (of 255, per channel) of the background colour is background. */
export const BACKGROUND_TOLERANCE = 10;
/** L* below which a foreground pixel counts as dark: an unlit face, ka·A ≈ 0.05–0.1 (L* 4–10), nearly black. */
export const DARK_L = 15;

export interface Crop {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** ΔE*ab (CIE 1976): the Euclidean distance in CIELAB. */
export function deltaE76(a: Lab, b: Lab): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

export interface StatsOptions {
  /** The part of the image to read, in image pixels; all of it when absent. */
  crop?: Crop;
  /** The background colour (sRGB 0–255); black when absent. */
  background?: readonly [number, number, number];
}

/** Statistics of `png` (or a crop of it). */
export async function colourStats(
  page: Page,
  png: Buffer,
  options: StatsOptions = {},
): Promise<ColourStats> {
  return page.evaluate(
    async ({ b64, crop, background, tolerance, darkL }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const region = crop ?? { x: 0, y: 0, width: img.width, height: img.height };
      const canvas = document.createElement('canvas');
      canvas.width = region.width;
      canvas.height = region.height;
      const ctx = canvas.getContext('2d')!;
      ctx.drawImage(img, -region.x, -region.y);
      const { data } = ctx.getImageData(0, 0, region.width, region.height);
      // sRGB → linear → XYZ (D65) → CIELAB.
      const linear = (c: number) => {
        const v = c / 255;
        return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
      };
      const f = (t: number) => (t > 216 / 24389 ? Math.cbrt(t) : (t * 24389) / 27 / 116 + 16 / 116);
      let count = 0;
      let dark = 0;
      const sum = [0, 0, 0];
      for (let i = 0; i < data.length; i += 4) {
        const r8 = data[i];
        const g8 = data[i + 1];
        const b8 = data[i + 2];
        const off = Math.max(
          Math.abs(r8 - background[0]),
          Math.abs(g8 - background[1]),
          Math.abs(b8 - background[2]),
        );
        if (off <= tolerance) continue;
        const r = linear(r8);
        const g = linear(g8);
        const b = linear(b8);
        const x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
        const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        const z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
        const fy = f(y);
        const l = 116 * fy - 16;
        sum[0] += l;
        sum[1] += 500 * (f(x) - fy);
        sum[2] += 200 * (fy - f(z));
        count++;
        if (l < darkL) dark++;
      }
      const n = Math.max(1, count);
      return {
        foreground: count,
        coverage: count / (region.width * region.height),
        meanLab: [sum[0] / n, sum[1] / n, sum[2] / n] as [number, number, number],
        darkShare: dark / n,
      };
    },
    {
      b64: png.toString('base64'),
      crop: options.crop,
      background: options.background ?? [0, 0, 0],
      tolerance: BACKGROUND_TOLERANCE,
      darkL: DARK_L,
    },
  );
}
