// Icons of the animation panel (transport and keying), drawn like the
// shell's icons.ts: 16×16 viewBox in currentColor, always aria-hidden (the
// button carrying one has its own accessible name).

import { svgIcon } from '../kit/index.ts';

const PATHS = {
  toStart: '<path d="M3.5 3v10"/><path d="M12.5 3.5 6 8l6.5 4.5z" fill="currentColor"/>',
  toEnd: '<path d="M12.5 3v10"/><path d="M3.5 3.5 10 8l-6.5 4.5z" fill="currentColor"/>',
  prevKey:
    '<path d="M10 8l2.5-2.5L15 8l-2.5 2.5z" fill="currentColor"/><path d="M8 4 2 8l6 4z" fill="currentColor"/>',
  nextKey:
    '<path d="M1 8l2.5-2.5L6 8l-2.5 2.5z" fill="currentColor"/><path d="M8 4l6 4-6 4z" fill="currentColor"/>',
  play: '<path d="M4.5 2.8 13 8l-8.5 5.2z" fill="currentColor"/>',
  stop: '<rect x="4" y="4" width="8" height="8" rx="1" fill="currentColor"/>',
  key: '<path d="M8 2.2 13.8 8 8 13.8 2.2 8z" fill="currentColor" stroke="none"/>',
} as const;

export type TransportIconName = keyof typeof PATHS;

/** A new aria-hidden SVG icon. */
export function transportIcon(name: TransportIconName, size = 14): SVGSVGElement {
  return svgIcon(PATHS[name], size, 1.4);
}
