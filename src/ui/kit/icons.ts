// Inline SVG icons for the shell: 16×16 viewBox, stroked in currentColor so
// they follow the text colour (dim, hover, selected). Always aria-hidden —
// the element carrying the icon has its own accessible name.

import type { ReadonlySceneNode } from '../../scene/index.ts';

const PATHS = {
  // node types
  group:
    '<path d="M2.5 4.5a1 1 0 0 1 1-1h3l1.5 1.5h4.5a1 1 0 0 1 1 1v6a1 1 0 0 1-1 1h-9a1 1 0 0 1-1-1z"/>',
  box: '<path d="M8 2 13.5 5v6L8 14 2.5 11V5z"/><path d="M2.5 5 8 8l5.5-3M8 8v6"/>',
  sphere:
    '<circle cx="8" cy="8" r="5.5"/><ellipse cx="8" cy="8" rx="5.5" ry="2.2"/><path d="M8 2.5v11" opacity=".5"/>',
  cylinder:
    '<ellipse cx="8" cy="4" rx="4.5" ry="1.7"/><path d="M3.5 4v8c0 .9 2 1.7 4.5 1.7s4.5-.8 4.5-1.7V4"/>',
  cone: '<path d="M8 2 3.5 12M8 2l4.5 10"/><ellipse cx="8" cy="12" rx="4.5" ry="1.7"/>',
  torus: '<ellipse cx="8" cy="8" rx="6" ry="4"/><ellipse cx="8" cy="7.6" rx="2.4" ry="1.3"/>',
  plane: '<path d="M1.5 10 6 5.5h8.5L10 10z"/>',
  teapot:
    '<path d="M4 7h7v3.5a2.5 2.5 0 0 1-2.5 2.5h-2A2.5 2.5 0 0 1 4 10.5z"/><path d="M11 8h1.2a1.6 1.6 0 0 1 0 3.2H10.6M4 8.5 1.8 6.6M6.5 7a1 1 0 0 1 2 0M7.5 5V4.6"/>',
  placeholder: '<path d="M3 3h10v10H3z" stroke-dasharray="2 1.6"/>',
  model:
    '<path d="M8 1.8 13.5 5v6L8 14.2 2.5 11V5z"/><path d="M2.5 5 8 8.2 13.5 5M8 8.2v6M5.2 3.4l5.5 3.2"/>',
  pointLight:
    '<circle cx="8" cy="8" r="2.5"/><path d="M8 1.5v2M8 12.5v2M1.5 8h2M12.5 8h2M3.4 3.4l1.4 1.4M11.2 11.2l1.4 1.4M3.4 12.6l1.4-1.4M11.2 4.8l1.4-1.4"/>',
  directionalLight:
    '<circle cx="5" cy="5" r="2.5"/><path d="M8 8l5.5 5.5M10.5 6.5l3 3M6.5 10.5l3 3"/>',
  spotLight: '<path d="M6 2h4l-1 4H7z"/><path d="M7 6 3 14h10L9 6" opacity=".8"/>',
  ambientLight:
    '<circle cx="8" cy="8" r="5.5" stroke-dasharray="1.6 1.6"/><circle cx="8" cy="8" r="2"/>',
  // tools
  translate:
    '<path d="M8 1.5v13M1.5 8h13M8 1.5 6.2 3.3M8 1.5l1.8 1.8M8 14.5l-1.8-1.8M8 14.5l1.8-1.8M1.5 8l1.8-1.8M1.5 8l1.8 1.8M14.5 8l-1.8-1.8M14.5 8l-1.8 1.8"/>',
  rotate:
    '<path d="M13 8a5 5 0 1 1-1.5-3.6"/><path d="M11.8 1.8v2.8H9"/><circle cx="8" cy="8" r="1" fill="currentColor"/>',
  scale:
    '<path d="M2.5 6.5v-4h4M13.5 9.5v4h-4M2.5 2.5l11 11"/><rect x="6" y="6" width="4" height="4"/>',
  local: '<path d="M3 13V4M3 13h9"/><path d="M3 13l6-6" opacity=".6"/>',
  world:
    '<circle cx="8" cy="8" r="5.5"/><path d="M2.5 8h11M8 2.5c-2 2-2 9 0 11M8 2.5c2 2 2 9 0 11"/>',
  // chrome
  chevronRight: '<path d="M6 3.5 10.5 8 6 12.5"/>',
  caret: '<path d="M5.5 4 10 8l-4.5 4z" fill="currentColor" stroke="none"/>',
  check: '<path d="M3 8.5 6.5 12 13 4.5"/>',
  close: '<path d="M4 4l8 8M12 4l-8 8"/>',
  warning:
    '<path d="M8 2 14.5 13.5h-13z"/><path d="M8 6.5v3.2"/><circle cx="8" cy="11.6" r=".4" fill="currentColor"/>',
  error:
    '<circle cx="8" cy="8" r="6"/><path d="M8 4.8v3.8"/><circle cx="8" cy="11" r=".4" fill="currentColor"/>',
  info: '<circle cx="8" cy="8" r="6"/><path d="M8 7.2v4"/><circle cx="8" cy="5" r=".4" fill="currentColor"/>',
  file: '<path d="M4 1.5h5.5L12.5 4.5v10h-8.5z"/><path d="M9.5 1.5v3h3"/>',
  plus: '<path d="M8 3v10M3 8h10"/>',
  logo: '<path d="M8 1.5 14.5 8 8 14.5 1.5 8z" fill="currentColor" stroke="none"/>',
} as const;

export type IconName = keyof typeof PATHS;

/** The icon of a scene node in the outliner and the inspector: its kind (group, primitive, light). */
export function nodeIcon(node: ReadonlySceneNode): IconName {
  switch (node.type) {
    case 'group':
      return 'group';
    case 'mesh':
      return node.primitive.kind;
    case 'light':
      return `${node.light.kind}Light` as IconName;
    default:
      return node satisfies never;
  }
}

/** A new 16×16 (or `size`) aria-hidden SVG icon element. */
export function icon(name: IconName, size = 16): SVGSVGElement {
  const svg = svgIcon(PATHS[name], size, 1.3);
  svg.classList.add('ke-icon');
  return svg;
}

/** One parsed SVG per markup, size and stroke: icons are cloned from it (parsing markup costs ~0.3 ms). */
const prototypes = new Map<string, SVGSVGElement>();

/**
 * An aria-hidden SVG on a 16×16 viewBox, stroked and filled in currentColor;
 * `markup` must be static, trusted path markup (parsed once as innerHTML,
 * then cloned).
 */
export function svgIcon(markup: string, size: number, strokeWidth: number): SVGSVGElement {
  const key = `${size} ${strokeWidth} ${markup}`;
  let proto = prototypes.get(key);
  if (proto === undefined) {
    proto = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    proto.setAttribute('viewBox', '0 0 16 16');
    proto.setAttribute('width', String(size));
    proto.setAttribute('height', String(size));
    proto.setAttribute('fill', 'none');
    proto.setAttribute('stroke', 'currentColor');
    proto.setAttribute('stroke-width', String(strokeWidth));
    proto.setAttribute('stroke-linecap', 'round');
    proto.setAttribute('stroke-linejoin', 'round');
    proto.setAttribute('aria-hidden', 'true');
    proto.setAttribute('focusable', 'false');
    proto.innerHTML = markup;
    prototypes.set(key, proto);
  }
  return proto.cloneNode(true) as SVGSVGElement;
}
