// The 3D viewport: renders the editor's document with three.js, lets the user
// orbit / pan / zoom, pick nodes and drag them with a gizmo.
//
// Rendering is ON DEMAND: editor events and camera moves mark what is stale
// and schedule one animation frame, which brings the three.js graph up to
// date (structure, then poses, then selection) and renders once. An idle
// editor draws nothing (the test machine renders on the CPU); during
// playback the editor's per-tick `frame` events give one render per frame.
//
// The document is only ever read here; every change goes through the editor
// (select, beginDrag / previewDrag / commitDrag / cancelDrag).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Editor, Unsubscribe } from '../editor/index.ts';
import { LIGHT_STRIDE, POSE_STRIDE, type ReadonlyScene } from '../scene/index.ts';
import {
  type CameraView,
  fitClipPlanes,
  frameBox,
  setView,
  VIEW_LABELS,
  viewDirection,
} from './camera.ts';
import { Gizmo } from './gizmo.ts';
import { SceneGraph } from './graph.ts';
import { buildGrid, disposeGrid } from './grid.ts';
import { NODE_ID } from './lights.ts';
import { MotionPath } from './motion-path.ts';
import { AxisNavigator } from './navigator.ts';
import { OnionSkin } from './onion-skin.ts';
import { APPLY_MEASURE, MATRICES_MEASURE, MeasureTiming, RENDER_MEASURE } from './perf.ts';
import { type QuadPane, QuadView } from './quad-view.ts';
import type { RenderCamera } from './render-out.ts';
import { SceneImage } from './scene-image.ts';
import { SelectionOutline } from './selection-outline.ts';
import './viewport.css';

/** The viewport's clear colour (and exports' background): a shade below the shell's --panel. */
export const CLEAR_COLOR = 0x1b1e25;
/** Classic lighting draws on black, as the 2013 modeler did. */
const CLASSIC_CLEAR_COLOR = 0x000000;
/** A press that moves less than this (CSS px) before release is a click, not an orbit. */
const CLICK_SLOP_PX = 4;

/** A scene whose world-matrix updates leave a MATRICES_MEASURE each (perf.ts). */
class MeasuredScene extends THREE.Scene {
  readonly #timing = new MeasureTiming(MATRICES_MEASURE);

  override updateMatrixWorld(force?: boolean): void {
    this.#timing.start();
    super.updateMatrixWorld(force);
    this.#timing.end();
  }
}

export class Viewport {
  /** The root element (fills the container it is put in). */
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #renderer: THREE.WebGLRenderer;
  readonly #scene = new MeasuredScene();
  readonly #camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  readonly #orbit: OrbitControls;
  readonly #gizmo: Gizmo;
  readonly #graph: SceneGraph;
  readonly #outline: SelectionOutline;
  /** View ▸ Motion path and View ▸ Onion skin (off by default). */
  readonly #motionPath: MotionPath;
  readonly #onionSkin: OnionSkin;
  /** Drawn after the outline, so handles stay on top of it. */
  readonly #overlay = new THREE.Scene();
  /** The scene as last drawn, before the overlays: selection-only frames start from it. */
  readonly #sceneImage = new SceneImage();
  readonly #grid: THREE.Group;
  readonly #navigator: AxisNavigator;
  readonly #hud: HTMLElement;
  readonly #hudView: HTMLElement;
  readonly #hudInfo: HTMLElement;
  readonly #applyTiming = new MeasureTiming(APPLY_MEASURE);
  readonly #renderTiming = new MeasureTiming(RENDER_MEASURE);
  readonly #raycaster = new THREE.Raycaster();
  readonly #pointer = new THREE.Vector2();
  readonly #resizeObserver: ResizeObserver;
  readonly #unsubscribe: Unsubscribe[] = [];

  /** Reused by every apply (grown when the document grows): no allocation per frame. */
  #poseBuffer: Float64Array = new Float64Array(0);
  #lightBuffer: Float64Array = new Float64Array(0);
  #view: CameraView = 'perspective';
  #frameHandle = 0;
  /** True while #renderFrame brings the three.js scene up to date (before it draws). */
  #syncing = false;
  #structureDirty = true;
  #poseDirty = true;
  #selectionDirty = true;
  /**
   * Whether the scene's world matrices are still those of the last render:
   * only a selection changed since (layers and the gizmo's attachment, no
   * transform). Everything else that schedules a render (poses, structure,
   * the camera, which the graph's camera-bound lights follow, resizes,
   * views) clears it. Then the render skips Scene.updateMatrixWorld, a walk
   * of every object (~3 ms at 1000 nodes).
   */
  #matricesCurrent = false;
  /**
   * Whether #sceneImage shows the scene as the next frame would draw it: a
   * frame captured it and, as with #matricesCurrent, only the selection
   * changed since. Playback frames capture nothing, so they clear it.
   */
  #imageCurrent = false;
  #frameAllPending = true;
  #lastScene: ReadonlyScene | null = null;
  #down: { x: number; y: number; onGizmo: boolean; id: number } | null = null;
  #disposed = false;
  /** Four views (setLayout('quad')), or null for the single view. */
  #quad: QuadView | null = null;

  constructor(editor: Editor, container: HTMLElement) {
    this.#editor = editor;

    this.dom = document.createElement('div');
    this.dom.className = 'kf-viewport';

    // The stencil buffer is for the selection outline (selection-outline.ts).
    this.#renderer = new THREE.WebGLRenderer({
      antialias: true,
      stencil: true,
      powerPreference: 'high-performance',
    });
    this.#renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.#renderer.setClearColor(CLEAR_COLOR, 1);
    const canvas = this.#renderer.domElement;
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', 'Viewport');
    canvas.setAttribute(
      'aria-description',
      'Click to select, drag to orbit, right-drag to pan, wheel to zoom. F frames the selection, Home frames all.',
    );
    canvas.tabIndex = 0;
    this.dom.append(canvas);

    this.#hud = document.createElement('div');
    this.#hud.className = 'kf-viewport-hud';
    this.#hud.setAttribute('aria-hidden', 'true');
    this.#hudView = document.createElement('div');
    this.#hudView.className = 'kf-hud-view';
    this.#hudInfo = document.createElement('div');
    this.#hud.append(this.#hudView, this.#hudInfo);
    this.dom.append(this.#hud);

    this.#navigator = new AxisNavigator((view) => this.setCameraView(view));
    this.dom.append(this.#navigator.dom);

    this.#scene.add(this.#camera); // the fallback headlight rides on the camera
    this.#grid = buildGrid();
    this.#scene.add(this.#grid);
    this.#graph = new SceneGraph(this.#camera, () => this.#invalidate('structure'));
    this.#scene.add(this.#graph.root);
    this.#outline = new SelectionOutline(this.#graph);
    this.#onionSkin = new OnionSkin(editor, this.#graph);
    this.#scene.add(this.#onionSkin.root);
    // The path is drawn over the scene: showing it or changing its range
    // leaves the scene's picture as it is (#matricesCurrent, #imageCurrent).
    this.#motionPath = new MotionPath(editor, this.dom, canvas, () => this.#scheduleRender());

    // The gizmo listens first, so a press on a handle disables orbiting before OrbitControls sees it.
    this.#gizmo = new Gizmo(editor, this.#camera, canvas, (dragging) => {
      this.#orbit.enabled = !dragging;
      this.#quad?.setDragging(dragging);
    });
    // Attaching the gizmo in #sync changes its object, which it reports as a
    // change: that frame is drawn right after, so it must not ask for another.
    // Its other changes (a handle highlighted under the pointer) are its own
    // drawing; while it drags, the frame draws everything (see #renderFrame).
    this.#gizmo.controls.addEventListener('change', () => {
      if (!this.#syncing) this.#scheduleRender();
    });
    this.#overlay.add(this.#gizmo.helper);

    this.#orbit = new OrbitControls(this.#camera, canvas);
    this.#orbit.zoomToCursor = true;
    this.#orbit.screenSpacePanning = true;
    this.#orbit.addEventListener('change', () => this.#onCameraMoved(true));
    this.#camera.position.copy(viewDirection('perspective')).multiplyScalar(8);
    this.#orbit.update();

    canvas.addEventListener('pointerdown', this.#onPointerDown);
    canvas.addEventListener('pointerup', this.#onPointerUp);
    canvas.addEventListener('pointercancel', this.#onPointerCancel);
    canvas.addEventListener('keydown', this.#onKeyDown);
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());

    const on = this.#unsubscribe;
    // Key edits change poses only: the three.js graph (meshes, materials, lights) stays.
    on.push(editor.on('document', (e) => this.#invalidate(e.keysOnly ? 'pose' : 'structure')));
    on.push(editor.on('selection', () => this.#invalidate('selection')));
    on.push(editor.on('frame', () => this.#invalidate('pose')));
    on.push(editor.on('pose', () => this.#invalidate('pose')));
    on.push(editor.on('pending', () => this.#invalidate('pose')));
    on.push(editor.on('playback', () => this.requestRender()));
    on.push(
      editor.on('prefs', () => {
        this.#gizmo.followPrefs();
        this.requestRender();
      }),
    );

    container.append(this.dom);
    this.#resizeObserver = new ResizeObserver(() => this.resize());
    this.#resizeObserver.observe(this.dom);
    this.resize();
  }

  // --- public API ---

  /**
   * Frames the document's meshes, keeping the view direction. Ground planes
   * (plane primitives) are left out when there is anything else, and lights
   * count only when there is no mesh at all.
   */
  frameAll(): void {
    this.#sync();
    const box = this.#graph.bounds(undefined, scratchBox, true);
    if (this.#quad !== null) this.#quad.frameBox(box);
    else frameBox(this.#camera, this.#orbit.target, box);
    this.#orbit.update();
  }

  /** Frames the selected nodes (everything when nothing is selected). */
  frameSelection(): void {
    this.#sync();
    const ids = this.#editor.selection;
    if (ids.length === 0) {
      this.frameAll();
      return;
    }
    const box = scratchBox.makeEmpty();
    for (const id of ids) box.union(this.#graph.bounds(id, scratchBox2));
    if (this.#quad !== null) this.#quad.frameBox(box);
    else frameBox(this.#camera, this.#orbit.target, box);
    this.#orbit.update();
  }

  /** Looks at the orbit target from a standard direction ('perspective' = the default three-quarter view). */
  setCameraView(view: CameraView): void {
    setView(this.#camera, this.#orbit.target, view);
    this.#orbit.update();
    this.#view = view;
    this.#onCameraMoved(false);
  }

  /** The current standard view, or 'perspective' once the user has orbited away from one. */
  get cameraView(): CameraView {
    return this.#view;
  }

  /** The current view as plain numbers, for rendering it offscreen at another size (render-out.ts). */
  get renderCamera(): RenderCamera {
    const p = this.#camera.position;
    const t = this.#orbit.target;
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z], fovDeg: this.#camera.fov };
  }

  /** Shows or hides the floor grid; returns whether it is now shown. */
  toggleGrid(visible = !this.#grid.visible): boolean {
    this.#grid.visible = visible;
    this.requestRender();
    return visible;
  }

  get gridVisible(): boolean {
    return this.#grid.visible;
  }

  /** View ▸ Motion path: the selected node's path with draggable key handles (motion-path.ts). */
  get motionPath(): MotionPath {
    return this.#motionPath;
  }

  /** View ▸ Onion skin: translucent copies of the selection at its previous and next keys (onion-skin.ts). */
  get onionSkin(): boolean {
    return this.#onionSkin.on;
  }

  setOnionSkin(on: boolean): void {
    this.#onionSkin.set(on);
    this.requestRender();
  }

  /** 'quad': Four views (quad-view.ts) with their own cameras; 'single': the one free camera. */
  setLayout(layout: 'single' | 'quad'): void {
    if (layout === this.layout) return;
    const canvas = this.#renderer.domElement;
    if (layout === 'quad') {
      this.#quad = new QuadView({
        onChange: () => this.requestRender(),
        onActivate: (pane) => this.#bindGizmo(pane),
        onClick: (pane, event) => this.#click(event, pane),
        onKeyDown: this.#onKeyDown,
      });
      this.dom.insertBefore(this.#quad.dom, this.#hud);
      this.#bindGizmo(this.#quad.active);
    } else {
      this.#quad?.dispose();
      this.#quad = null;
      this.#bindGizmo(null);
      canvas.focus({ preventScroll: true });
    }
    this.dom.classList.toggle('kf-viewport-quad', layout === 'quad');
    this.#renderer.getSize(scratchSize);
    this.#quad?.resize(scratchSize.x, scratchSize.y);
    this.requestRender();
  }

  get layout(): 'single' | 'quad' {
    return this.#quad === null ? 'single' : 'quad';
  }

  /** The gizmo works in the active pane of Four views (its camera, its region's pointer), else on the canvas. */
  #bindGizmo(pane: QuadPane | null): void {
    const controls = this.#gizmo.controls;
    controls.disconnect();
    controls.camera = pane?.camera ?? this.#camera;
    controls.connect(pane?.dom ?? this.#renderer.domElement);
    this.requestRender();
  }

  /** Matches the drawing buffer to the element's size (called by a ResizeObserver; harmless to call). */
  resize(): void {
    const width = Math.max(1, this.dom.clientWidth);
    const height = Math.max(1, this.dom.clientHeight);
    const size = this.#renderer.getSize(scratchSize);
    if (size.x === width && size.y === height) return;
    this.#renderer.setSize(width, height, false);
    this.#camera.aspect = width / height;
    this.#camera.updateProjectionMatrix();
    this.#quad?.resize(width, height);
    this.requestRender();
  }

  /** Schedules one render on the next animation frame (repeated calls coalesce). */
  requestRender(): void {
    this.#matricesCurrent = false;
    this.#scheduleRender();
  }

  #scheduleRender(): void {
    if (this.#frameHandle !== 0 || this.#disposed) return;
    this.#frameHandle = requestAnimationFrame(this.#renderFrame);
  }

  dispose(): void {
    if (this.#disposed) return;
    this.#disposed = true;
    if (this.#frameHandle !== 0) cancelAnimationFrame(this.#frameHandle);
    for (const off of this.#unsubscribe) off();
    this.#resizeObserver.disconnect();
    const canvas = this.#renderer.domElement;
    canvas.removeEventListener('pointerdown', this.#onPointerDown);
    canvas.removeEventListener('pointerup', this.#onPointerUp);
    canvas.removeEventListener('pointercancel', this.#onPointerCancel);
    canvas.removeEventListener('keydown', this.#onKeyDown);
    this.#quad?.dispose();
    this.#gizmo.dispose();
    this.#orbit.dispose();
    this.#outline.dispose();
    this.#sceneImage.dispose();
    this.#motionPath.dispose();
    this.#onionSkin.dispose();
    this.#graph.dispose();
    disposeGrid(this.#grid);
    this.#renderer.dispose();
    this.dom.remove();
  }

  // --- update and render ---

  #invalidate(what: 'structure' | 'pose' | 'selection'): void {
    if (what === 'structure') this.#structureDirty = true;
    else if (what === 'pose') this.#poseDirty = true;
    else this.#selectionDirty = true;
    if (what !== 'selection') this.#matricesCurrent = false;
    this.#scheduleRender();
  }

  #onCameraMoved(byUser: boolean): void {
    // Orbiting away from a standard view makes it a free ("user") view again, as in Blender.
    if (byUser && this.#view !== 'perspective' && this.#orbit.enabled) {
      const expected = viewDirection(this.#view);
      const actual = scratchVector
        .subVectors(this.#camera.position, this.#orbit.target)
        .normalize();
      if (actual.dot(expected) < 0.9999) this.#view = 'perspective';
    }
    fitClipPlanes(this.#camera, this.#camera.position.distanceTo(this.#orbit.target));
    this.requestRender();
  }

  /** Brings the three.js graph up to date with the editor (structure, poses, selection). */
  #sync(): void {
    const editor = this.#editor;
    if (this.#structureDirty) {
      this.#structureDirty = false;
      this.#graph.sync(editor.scene);
      const classic = editor.scene.lighting === 'classic';
      this.#renderer.setClearColor(classic ? CLASSIC_CLEAR_COLOR : CLEAR_COLOR, 1);
      this.#poseDirty = true;
      this.#selectionDirty = true;
      // A new or opened document gets a fresh view of itself.
      if (editor.scene !== this.#lastScene) {
        this.#lastScene = editor.scene;
        this.#frameAllPending = true;
      }
    }
    const compiled = editor.compiled;
    if (!this.#graph.isBound(compiled)) {
      this.#graph.bind(compiled);
      this.#poseDirty = true;
    }
    if (this.#poseDirty) {
      this.#poseDirty = false;
      this.#applyPoses();
    }
    if (this.#selectionDirty) {
      this.#selectionDirty = false;
      const ids = editor.selection;
      this.#outline.set(ids);
      const primary = ids.length > 0 ? ids[ids.length - 1] : null;
      this.#gizmo.attach(primary, primary === null ? undefined : this.#graph.object(primary));
    }
    this.#onionSkin.update();
    if (this.#frameAllPending) {
      this.#frameAllPending = false;
      this.#graph.root.updateMatrixWorld(true);
      frameBox(
        this.#camera,
        this.#orbit.target,
        this.#graph.bounds(undefined, scratchBox, true),
        viewDirection(this.#view),
      );
      this.#orbit.update();
    }
  }

  /** Samples the displayed poses into the existing objects (the per-frame hot path). */
  #applyPoses(): void {
    const editor = this.#editor;
    this.#applyTiming.start();
    const compiled = editor.compiled;
    const poses = compiled.nodeIds.length * POSE_STRIDE;
    if (this.#poseBuffer.length < poses) this.#poseBuffer = new Float64Array(poses);
    this.#graph.applyPoses(editor.sampleDisplay(this.#poseBuffer));
    const lightCount = compiled.lightIds.length;
    if (lightCount > 0) {
      if (this.#lightBuffer.length < lightCount * LIGHT_STRIDE) {
        this.#lightBuffer = new Float64Array(lightCount * LIGHT_STRIDE);
      }
      const lights = editor.sampleDisplayLights(this.#lightBuffer);
      for (let j = 0, o = 0; j < lightCount; j++, o += LIGHT_STRIDE) {
        this.#graph.applyLight(j, lights[o], lights[o + 1], lights[o + 2], lights[o + 3]);
      }
    }
    this.#applyTiming.end();
  }

  readonly #renderFrame = (): void => {
    this.#frameHandle = 0;
    if (this.#disposed) return;
    this.#syncing = true;
    try {
      this.#sync();
    } finally {
      this.#syncing = false;
    }
    const renderer = this.#renderer;
    // A selection-only change moves nothing: draw with the matrices as they are
    // (ghosts and a gizmo drag may move objects outside the editor's events).
    const reuse = this.#matricesCurrent && !this.#onionSkin.on && !this.#gizmo.engaged;
    // Nor does it change the scene's picture: put the last one back and draw
    // only what goes over it (scene-image.ts).
    const fromImage = reuse && this.#imageCurrent;
    this.#scene.matrixWorldAutoUpdate = !reuse;
    this.#renderTiming.start();
    const quad = this.#quad;
    if (!fromImage) {
      if (quad === null) renderer.render(this.#scene, this.#camera);
      else quad.render(renderer, (pane) => renderer.render(this.#scene, pane.camera));
      // A frame of playback is followed by another: no copy.
      this.#imageCurrent = !this.#editor.playing;
      if (this.#imageCurrent) this.#sceneImage.capture(renderer);
    }
    // The overlays (the selection's) go over the copy, in every frame that
    // has one, so that a state looks the same however the frame was reached.
    if (this.#imageCurrent && this.#editor.selection.length > 0) this.#sceneImage.draw(renderer);
    if (quad === null) this.#drawOverlays(this.#camera, true);
    else quad.render(renderer, (pane, active) => this.#drawOverlays(pane.camera, active));
    this.#renderTiming.end();
    this.#scene.matrixWorldAutoUpdate = true;
    this.#matricesCurrent = true;
    this.#navigator.update(this.#camera);
    this.#updateHud();
  };

  /** What one view draws over the scene: the selection outline, the motion path, and the gizmo when `withGizmo`. */
  #drawOverlays(camera: THREE.Camera, withGizmo: boolean): void {
    const renderer = this.#renderer;
    this.#outline.render(renderer, this.#scene, camera);
    this.#motionPath.render(renderer, camera, this.#quad === null);
    if (withGizmo && this.#gizmo.controls.object !== undefined) {
      renderer.autoClear = false;
      renderer.render(this.#overlay, camera);
      renderer.autoClear = true;
    }
  }

  #updateHud(): void {
    const editor = this.#editor;
    const view = VIEW_LABELS[this.#view];
    if (this.#hudView.textContent !== view) this.#hudView.textContent = view;
    const ids = editor.selection;
    const primary = ids.length > 0 ? editor.node(ids[ids.length - 1]) : undefined;
    const more = ids.length > 1 ? ` +${ids.length - 1}` : '';
    const info = `(${editor.displayFrame}) ${primary?.name ?? editor.scene.name}${more}`;
    if (this.#hudInfo.textContent !== info) this.#hudInfo.textContent = info;
  }

  // --- input ---

  readonly #onPointerDown = (event: PointerEvent): void => {
    this.#renderer.domElement.focus({ preventScroll: true });
    if (event.button !== 0) {
      this.#down = null;
      return;
    }
    // The gizmo's own pointerdown ran first and knows whether a handle was hit.
    this.#down = {
      x: event.clientX,
      y: event.clientY,
      onGizmo: this.#gizmo.engaged,
      id: event.pointerId,
    };
  };

  readonly #onPointerUp = (event: PointerEvent): void => {
    const down = this.#down;
    this.#down = null;
    if (down === null || event.button !== 0 || down.id !== event.pointerId || down.onGizmo) return;
    if (Math.hypot(event.clientX - down.x, event.clientY - down.y) > CLICK_SLOP_PX) return;
    this.#click(event, null);
  };

  /** A click (not a drag) at the event's position, in `pane` of Four views or on the single view. */
  #click(event: PointerEvent, pane: QuadPane | null): void {
    if (pane !== null && this.#gizmo.engaged) return;
    const id = this.#pick(event.clientX, event.clientY, pane);
    const additive = event.shiftKey || event.ctrlKey || event.metaKey;
    if (id !== null) this.#editor.select(id, additive ? 'toggle' : 'replace');
    else if (!additive && this.#editor.selection.length > 0) this.#editor.select(null);
  }

  readonly #onPointerCancel = (): void => {
    this.#down = null;
  };

  /** The id of the node drawn at a client position, or null. */
  #pick(clientX: number, clientY: number, pane: QuadPane | null = null): string | null {
    this.#sync();
    const rect = (pane?.dom ?? this.#renderer.domElement).getBoundingClientRect();
    this.#pointer.set(
      ((clientX - rect.left) / rect.width) * 2 - 1,
      -((clientY - rect.top) / rect.height) * 2 + 1,
    );
    this.#scene.updateMatrixWorld();
    this.#raycaster.setFromCamera(this.#pointer, pane?.camera ?? this.#camera);
    const hits = this.#raycaster.intersectObjects(this.#graph.pickables, false);
    for (const hit of hits) {
      const id = hit.object.userData[NODE_ID];
      if (typeof id === 'string') return id;
    }
    return null;
  }

  readonly #onKeyDown = (event: KeyboardEvent): void => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    let handled = true;
    switch (event.code) {
      case 'KeyF':
        this.frameSelection();
        break;
      case 'Home':
        this.frameAll();
        break;
      case 'Numpad1':
        this.setCameraView('front');
        break;
      case 'Numpad3':
        this.setCameraView('right');
        break;
      case 'Numpad7':
        this.setCameraView('top');
        break;
      case 'Numpad0':
        this.setCameraView('perspective');
        break;
      default:
        handled = false;
    }
    if (handled) {
      // Tells the shell's global shortcuts that the viewport has taken this key.
      event.preventDefault();
    }
  };
}

const scratchBox = new THREE.Box3();
const scratchBox2 = new THREE.Box3();
const scratchSize = new THREE.Vector2();
const scratchVector = new THREE.Vector3();
