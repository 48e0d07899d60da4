// Four views (Blender's quad view, the CS 4621 modeler's "4 Views"): Top,
// Front and Right orthographic views and a Perspective view, each a labelled
// region over its quarter of the viewport's one canvas, with its own camera
// and OrbitControls. The regions take the pointer (orbit, pan, zoom, click to
// pick), the one used last is active (outlined; the gizmo and F / Home act in
// it). The viewport draws the scene once per region (scissored), see render().
//
// Default cameras, as the original's (all looking at the origin):
//   Top   from (0, 10, 0), screen up −Z     Front from (0, 0, 10)
//   Right from (10, 0, 0)                  Perspective from (5, 5, 5), up +Y,
//   30° vertical field of view, near 0.1, far 100.
// The orthographic views show ORTHO_HALF_HEIGHT units above and below the
// centre: what the 30° perspective sees at their distance of 10.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { viewDirection } from './camera.ts';
import './quad-view.css';

export type QuadViewName = 'top' | 'front' | 'right' | 'perspective';

const CAMERA_DISTANCE = 10;
const PERSPECTIVE_FOV_DEG = 30;
const NEAR = 0.1;
const FAR = 100;
const ORTHO_HALF_HEIGHT =
  CAMERA_DISTANCE * Math.tan(THREE.MathUtils.degToRad(PERSPECTIVE_FOV_DEG / 2));
/** A press that moves less than this (CSS px) before release is a click, not an orbit (as Viewport's). */
const CLICK_SLOP_PX = 4;
/** Margin around a framed object (as camera.ts's frameBox). */
const FRAME_MARGIN = 1.1;

/** Reading order of the regions: top-left, top-right, bottom-left, bottom-right. */
const LAYOUT: readonly { name: QuadViewName; label: string; position: THREE.Vector3 }[] = [
  {
    name: 'top',
    label: 'Top',
    position: viewDirection('top').clone().multiplyScalar(CAMERA_DISTANCE),
  },
  { name: 'front', label: 'Front', position: new THREE.Vector3(0, 0, CAMERA_DISTANCE) },
  { name: 'right', label: 'Right', position: new THREE.Vector3(CAMERA_DISTANCE, 0, 0) },
  { name: 'perspective', label: 'Perspective', position: new THREE.Vector3(5, 5, 5) },
];

export interface QuadPane {
  readonly name: QuadViewName;
  /** The region element (role region, named "<Label> view"). */
  readonly dom: HTMLElement;
  readonly camera: THREE.PerspectiveCamera | THREE.OrthographicCamera;
  readonly orbit: OrbitControls;
  /** The pane's rectangle in the canvas, CSS px, origin bottom-left (as WebGLRenderer.setViewport). */
  readonly rect: THREE.Vector4;
}

export interface QuadViewHost {
  /** A camera moved: draw again. */
  onChange(): void;
  /** `pane` became the active one. */
  onActivate(pane: QuadPane): void;
  /** A click (no drag) in `pane`. */
  onClick(pane: QuadPane, event: PointerEvent): void;
  /** A key pressed while a region has focus. */
  onKeyDown(event: KeyboardEvent): void;
}

export class QuadView {
  /** Covers the canvas; holds the four regions. */
  readonly dom: HTMLElement;
  readonly panes: readonly QuadPane[];
  #active: QuadPane;
  readonly #host: QuadViewHost;
  #down: { x: number; y: number; id: number } | null = null;

  constructor(host: QuadViewHost) {
    this.#host = host;
    this.dom = document.createElement('div');
    this.dom.className = 'kf-quad';
    this.panes = LAYOUT.map(({ name, label, position }) => {
      const dom = document.createElement('div');
      dom.className = 'kf-quad-view';
      dom.setAttribute('role', 'region');
      dom.setAttribute('aria-label', `${label} view`);
      dom.tabIndex = 0;
      const tag = document.createElement('div');
      tag.className = 'kf-quad-label';
      tag.setAttribute('aria-hidden', 'true');
      tag.textContent = name === 'perspective' ? 'Perspective' : `${label} (ortho)`;
      dom.append(tag);
      this.dom.append(dom);
      const camera =
        name === 'perspective'
          ? new THREE.PerspectiveCamera(PERSPECTIVE_FOV_DEG, 1, NEAR, FAR)
          : new THREE.OrthographicCamera(-1, 1, 1, -1, NEAR, FAR);
      camera.position.copy(position);
      camera.lookAt(0, 0, 0);
      const orbit = new OrbitControls(camera, dom);
      orbit.zoomToCursor = true;
      orbit.screenSpacePanning = true;
      orbit.addEventListener('change', () => host.onChange());
      orbit.update();
      const pane: QuadPane = { name, dom, camera, orbit, rect: new THREE.Vector4() };
      dom.addEventListener('pointerdown', (event) => this.#onPointerDown(pane, event));
      dom.addEventListener('pointerup', (event) => this.#onPointerUp(pane, event));
      dom.addEventListener('pointercancel', () => {
        this.#down = null;
      });
      dom.addEventListener('keydown', (event) => host.onKeyDown(event));
      dom.addEventListener('contextmenu', (event) => event.preventDefault());
      return pane;
    });
    this.#active = this.panes[3];
    this.#mark(this.#active, true);
  }

  get active(): QuadPane {
    return this.#active;
  }

  activate(pane: QuadPane): void {
    if (pane === this.#active) return;
    this.#mark(this.#active, false);
    this.#active = pane;
    this.#mark(pane, true);
    this.#host.onActivate(pane);
  }

  /** Lays the panes out over a canvas of `width` × `height` CSS px and fits their projections. */
  resize(width: number, height: number): void {
    const w0 = Math.floor(width / 2);
    const h0 = Math.floor(height / 2);
    this.panes.forEach((pane, i) => {
      const col = i % 2;
      const row = Math.floor(i / 2);
      const w = col === 0 ? w0 : width - w0;
      const h = row === 0 ? h0 : height - h0;
      // Rows count from the top on screen, from the bottom in GL.
      pane.rect.set(
        col === 0 ? 0 : w0,
        row === 0 ? height - h0 : 0,
        Math.max(1, w),
        Math.max(1, h),
      );
      const aspect = pane.rect.z / pane.rect.w;
      const camera = pane.camera;
      if (camera instanceof THREE.PerspectiveCamera) camera.aspect = aspect;
      else {
        camera.top = ORTHO_HALF_HEIGHT;
        camera.bottom = -ORTHO_HALF_HEIGHT;
        camera.left = -ORTHO_HALF_HEIGHT * aspect;
        camera.right = ORTHO_HALF_HEIGHT * aspect;
      }
      camera.updateProjectionMatrix();
    });
  }

  /** Calls `draw` once per pane with the renderer's viewport and scissor set to it. */
  render(renderer: THREE.WebGLRenderer, draw: (pane: QuadPane, active: boolean) => void): void {
    renderer.setScissorTest(true);
    for (const pane of this.panes) {
      const r = pane.rect;
      renderer.setViewport(r.x, r.y, r.z, r.w);
      renderer.setScissor(r.x, r.y, r.z, r.w);
      draw(pane, pane === this.#active);
    }
    renderer.setScissorTest(false);
    const size = renderer.getSize(scratchSize);
    renderer.setViewport(0, 0, size.x, size.y);
  }

  /** Disables every pane's orbiting while the gizmo drags. */
  setDragging(dragging: boolean): void {
    for (const pane of this.panes) pane.orbit.enabled = !dragging;
  }

  /** Frames `box` in the active pane, keeping its view direction. */
  frameBox(box: THREE.Box3): void {
    const pane = this.#active;
    if (box.isEmpty()) scratchSphere.set(scratchCentre.set(0, 0.5, 0), 2);
    else box.getBoundingSphere(scratchSphere);
    const radius = Math.max(scratchSphere.radius, 0.25) * FRAME_MARGIN;
    const camera = pane.camera;
    const offset = scratchOffset.subVectors(camera.position, pane.orbit.target);
    if (camera instanceof THREE.PerspectiveCamera) {
      const halfY = THREE.MathUtils.degToRad(camera.fov / 2);
      const halfX = Math.atan(Math.tan(halfY) * camera.aspect);
      offset.setLength(radius / Math.sin(Math.min(halfX, halfY)));
    } else {
      const halfWidth = Math.min(camera.top - camera.bottom, camera.right - camera.left) / 2;
      camera.zoom = halfWidth / radius;
      camera.updateProjectionMatrix();
      offset.setLength(CAMERA_DISTANCE + radius);
    }
    pane.orbit.target.copy(scratchSphere.center);
    camera.position.copy(scratchSphere.center).add(offset);
    pane.orbit.update();
  }

  dispose(): void {
    for (const pane of this.panes) pane.orbit.dispose();
    this.dom.remove();
  }

  /** The active pane is outlined, and says so to assistive technology (aria-current). */
  #mark(pane: QuadPane, active: boolean): void {
    pane.dom.classList.toggle('kf-quad-active', active);
    if (active) pane.dom.setAttribute('aria-current', 'true');
    else pane.dom.removeAttribute('aria-current');
  }

  #onPointerDown(pane: QuadPane, event: PointerEvent): void {
    pane.dom.focus({ preventScroll: true });
    this.activate(pane);
    this.#down =
      event.button === 0 ? { x: event.clientX, y: event.clientY, id: event.pointerId } : null;
  }

  #onPointerUp(pane: QuadPane, event: PointerEvent): void {
    const down = this.#down;
    this.#down = null;
    if (down === null || event.button !== 0 || down.id !== event.pointerId) return;
    if (Math.hypot(event.clientX - down.x, event.clientY - down.y) > CLICK_SLOP_PX) return;
    this.#host.onClick(pane, event);
  }
}

const scratchSize = new THREE.Vector2();
const scratchSphere = new THREE.Sphere();
const scratchCentre = new THREE.Vector3();
const scratchOffset = new THREE.Vector3();
