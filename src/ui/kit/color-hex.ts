// Scene colours are linear RGB in [0, 1]; `<input type="color">` speaks sRGB
// hex. Converting with the sRGB transfer function (IEC 61966-2-1) makes the
// swatch look like the rendered colour, as three.js's editor does.

import type { Color } from '../../scene/index.ts';

function linearToSrgb(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055;
}

function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** "#rrggbb" for a linear colour; components above 1 (bright lights) are clamped for display. */
export function linearToHex(color: readonly number[]): string {
  let hex = '#';
  for (let i = 0; i < 3; i++) {
    const c = Math.min(1, Math.max(0, color[i] ?? 0));
    const byte = Math.round(linearToSrgb(c) * 255);
    hex += byte.toString(16).padStart(2, '0');
  }
  return hex;
}

/** The linear colour of "#rrggbb" (4 decimals, so a round trip through the picker stays stable). */
export function hexToLinear(hex: string): Color {
  const m = /^#?([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex.trim());
  if (m === null) throw new RangeError(`Not a #rrggbb colour: ${hex}`);
  const out: Color = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const linear = srgbToLinear(Number.parseInt(m[i + 1], 16) / 255);
    out[i] = Math.round(linear * 1e4) / 1e4;
  }
  return out;
}
