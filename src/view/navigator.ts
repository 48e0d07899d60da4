// The orientation widget in the viewport's corner (Blender's navigation
// gizmo): the world axes as seen by the camera, a labelled disc at each
// positive end and a faint one at each negative end. Clicking a disc looks
// along that axis. Plain DOM (buttons over an SVG), so it stays crisp, costs
// nothing to draw and is reachable by keyboard and by accessible name.

import type * as THREE from 'three';
import type { CameraView } from './camera.ts';

const SIZE = 88;
const RADIUS = 30;
const SVG_NS = 'http://www.w3.org/2000/svg';

interface Axis {
  readonly label: string;
  /** The axis's world direction. */
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly view: CameraView;
  readonly name: string;
  readonly colorVar: string;
  readonly positive: boolean;
}

const AXES: readonly Axis[] = [
  {
    label: 'X',
    x: 1,
    y: 0,
    z: 0,
    view: 'right',
    name: 'Right view',
    colorVar: 'x',
    positive: true,
  },
  { label: 'Y', x: 0, y: 1, z: 0, view: 'top', name: 'Top view', colorVar: 'y', positive: true },
  {
    label: 'Z',
    x: 0,
    y: 0,
    z: 1,
    view: 'front',
    name: 'Front view',
    colorVar: 'z',
    positive: true,
  },
  { label: '', x: -1, y: 0, z: 0, view: 'left', name: 'Left view', colorVar: 'x', positive: false },
  {
    label: '',
    x: 0,
    y: -1,
    z: 0,
    view: 'bottom',
    name: 'Bottom view',
    colorVar: 'y',
    positive: false,
  },
  { label: '', x: 0, y: 0, z: -1, view: 'back', name: 'Back view', colorVar: 'z', positive: false },
];

export class AxisNavigator {
  readonly dom: HTMLElement;
  readonly #buttons: HTMLButtonElement[] = [];
  readonly #lines: SVGLineElement[] = [];
  /** Last camera orientation drawn (x, y, z, w), to skip redundant DOM writes. */
  readonly #last = [Number.NaN, 0, 0, 0];

  constructor(onView: (view: CameraView) => void) {
    this.dom = document.createElement('div');
    this.dom.className = 'kf-viewport-nav';
    this.dom.setAttribute('role', 'group');
    this.dom.setAttribute('aria-label', 'View orientation');
    this.dom.style.width = `${SIZE}px`;
    this.dom.style.height = `${SIZE}px`;
    const svg = document.createElementNS(SVG_NS, 'svg');
    svg.setAttribute('width', String(SIZE));
    svg.setAttribute('height', String(SIZE));
    svg.setAttribute('aria-hidden', 'true');
    this.dom.append(svg);
    for (const axis of AXES) {
      if (axis.positive) {
        const line = document.createElementNS(SVG_NS, 'line');
        line.setAttribute('class', `kf-nav-line kf-nav-${axis.colorVar}`);
        svg.append(line);
        this.#lines.push(line);
      }
      const button = document.createElement('button');
      button.type = 'button';
      button.className = `kf-nav-axis kf-nav-${axis.colorVar}${axis.positive ? '' : ' kf-nav-negative'}`;
      button.textContent = axis.label;
      button.title = axis.name;
      button.setAttribute('aria-label', axis.name);
      button.addEventListener('click', () => onView(axis.view));
      // Clicking the widget must not start an orbit or a pick on the canvas below.
      button.addEventListener('pointerdown', (e) => e.stopPropagation());
      this.dom.append(button);
      this.#buttons.push(button);
    }
  }

  /** Redraws for the camera's orientation (call after each render). */
  update(camera: THREE.Camera): void {
    const q = camera.quaternion;
    const last = this.#last;
    if (last[0] === q.x && last[1] === q.y && last[2] === q.z && last[3] === q.w) return;
    last[0] = q.x;
    last[1] = q.y;
    last[2] = q.z;
    last[3] = q.w;
    // World axis -> camera space: rotate by the inverse (conjugate) camera quaternion.
    const ix = -q.x;
    const iy = -q.y;
    const iz = -q.z;
    const iw = q.w;
    const c = SIZE / 2;
    let line = 0;
    AXES.forEach((axis, i) => {
      // v' = q⁻¹ v q, expanded (t = 2 q×v; v' = v + w t + q×t).
      const tx = 2 * (iy * axis.z - iz * axis.y);
      const ty = 2 * (iz * axis.x - ix * axis.z);
      const tz = 2 * (ix * axis.y - iy * axis.x);
      const vx = axis.x + iw * tx + (iy * tz - iz * ty);
      const vy = axis.y + iw * ty + (iz * tx - ix * tz);
      const vz = axis.z + iw * tz + (ix * ty - iy * tx);
      const sx = c + vx * RADIUS;
      const sy = c - vy * RADIUS;
      const button = this.#buttons[i];
      button.style.transform = `translate(${sx.toFixed(1)}px, ${sy.toFixed(1)}px) translate(-50%, -50%)`;
      // Nearer the viewer on top.
      button.style.zIndex = String(Math.round(10 + vz * 5));
      if (axis.positive) {
        const l = this.#lines[line++];
        l.setAttribute('x1', String(c));
        l.setAttribute('y1', String(c));
        l.setAttribute('x2', sx.toFixed(1));
        l.setAttribute('y2', sy.toFixed(1));
      }
    });
  }
}
