// View ▸ Motion path: the selected node's world-space origin over the
// timeline (or ±N frames around the current one) as a thin polyline with a
// small dot per frame and a larger handle at each translation key, drawn over
// the scene like Blender's motion paths. Dragging a key handle moves that
// key's translation in the view plane: the dragged world point is taken into
// the PARENT's space at the key's frame, previewed live through
// editor.setKeyTranslation(…, { preview: true }) and committed as ONE undo
// step on release (Escape cancels).
//
// The path is sampled from the editor's compiled scene (src/scene: the one
// evaluation engine) and rebuilt only when the document or the selection
// changes (with ±N frames, also when the stopped playhead moves) — never per
// frame of playback.
//
// For tests and tools: while the path is shown in the single view, the
// viewport element carries `data-motion-path-keys`, a JSON list of
// { frame, x, y } — each key handle's position in CSS px from the element's
// top-left corner (the canvas fills it).

import * as THREE from 'three';
import type { Editor, Unsubscribe } from '../editor/index.ts';
import {
  type CompiledScene,
  type Interpolation,
  POSE_STRIDE,
  type ReadonlySceneNode,
  type Vec3,
} from '../scene/index.ts';
import { watchOverlayInputs, worldMatrix } from './world-pose.ts';

/** The frames the path covers: the whole timeline, or this many frames either side of the current one. */
export type MotionPathRange = 'scene' | number;

/** The shell's --accent-2 (the path) and --accent (key handles); frame dots in --text. */
const LINE_COLOR = 0x4d9de0;
const DOT_COLOR = 0xdfe6f2;
const KEY_COLOR = 0xf2a93b;
const KEY_RIM_COLOR = 0x1b1e25;
/** Diameters in CSS px (Blender: small frame dots, bigger key points). */
const DOT_SIZE_PX = 4;
const KEY_SIZE_PX = 11;
/** A press within this distance (CSS px) of a key handle's centre grabs it. */
const HANDLE_HIT_PX = 8;

/**
 * The world-space origin of node `nodeIndex` (compiled.nodeIds order) at each
 * whole frame from `fromFrame` to `toFrame`, x y z per frame, into `out`.
 */
export function motionPathOrigins(
  compiled: CompiledScene,
  interpolation: Interpolation,
  nodeIndex: number,
  fromFrame: number,
  toFrame: number,
  out = new Float64Array(Math.max(0, toFrame - fromFrame + 1) * 3),
): Float64Array {
  const poses = new Float64Array(compiled.nodeIds.length * POSE_STRIDE);
  for (let frame = fromFrame, o = 0; frame <= toFrame; frame++, o += 3) {
    compiled.sample(frame, interpolation, poses);
    const m = worldMatrix(compiled, poses, nodeIndex, scratchMatrix).elements;
    out[o] = m[12];
    out[o + 1] = m[13];
    out[o + 2] = m[14];
  }
  return out;
}

/** The frames of `node`'s translation keys within [from, to]. */
function translationKeyFrames(node: ReadonlySceneNode, from: number, to: number): number[] {
  return node.keys
    .filter((k) => k.translation !== undefined && k.frame >= from && k.frame <= to)
    .map((k) => k.frame);
}

/** Round screen-space points of a fixed pixel size; `rim` > 0 draws a darker ring. */
function pointsMaterial(color: number, sizePx: number, rimColor: number, rim: number) {
  return new THREE.ShaderMaterial({
    uniforms: {
      color: { value: new THREE.Color(color) },
      rimColor: { value: new THREE.Color(rimColor) },
      size: { value: sizePx },
      rim: { value: rim },
    },
    vertexShader: /* glsl */ `
      uniform float size;
      void main() {
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
        gl_PointSize = size;
      }`,
    fragmentShader: /* glsl */ `
      uniform vec3 color;
      uniform vec3 rimColor;
      uniform float rim;
      void main() {
        float r = length(gl_PointCoord - 0.5) * 2.0;
        if (r > 1.0) discard;
        gl_FragColor = vec4(r > 1.0 - rim ? rimColor : color, 1.0);
      }`,
    depthTest: false,
    depthWrite: false,
  });
}

interface Drag {
  readonly nodeId: string;
  readonly frame: number;
  readonly plane: THREE.Plane;
  /** World → parent space at the key's frame. */
  readonly toParent: THREE.Matrix4;
  readonly pointerId: number;
  translation: Vec3 | null;
}

export class MotionPath {
  /** Drawn by render() over the scene. */
  readonly scene = new THREE.Scene();
  readonly #editor: Editor;
  readonly #element: HTMLElement;
  readonly #canvas: HTMLCanvasElement;
  readonly #requestRender: () => void;
  readonly #line = new THREE.Line(
    new THREE.BufferGeometry(),
    new THREE.LineBasicMaterial({ color: LINE_COLOR, depthTest: false, depthWrite: false }),
  );
  readonly #dots: THREE.Points;
  readonly #keys: THREE.Points;
  readonly #unsubscribe: Unsubscribe[];
  #on = false;
  #range: MotionPathRange = 'scene';
  #dirty = true;
  /** Rebuilds so far (the tests check that playback does not cause any). */
  rebuilds = 0;
  /** The shown node's key handles: frame and world position. */
  #handles: { frame: number; world: THREE.Vector3 }[] = [];
  #nodeId: string | null = null;
  /** The camera of the last interactive render (the single view), for picking handles. */
  #camera: THREE.Camera | null = null;
  #drag: Drag | null = null;
  #lastKeysAttribute = '';

  constructor(
    editor: Editor,
    element: HTMLElement,
    canvas: HTMLCanvasElement,
    requestRender: () => void,
  ) {
    this.#editor = editor;
    this.#element = element;
    this.#canvas = canvas;
    this.#requestRender = requestRender;
    const ratio = typeof window === 'undefined' ? 1 : Math.min(window.devicePixelRatio, 2);
    this.#dots = new THREE.Points(
      new THREE.BufferGeometry(),
      pointsMaterial(DOT_COLOR, DOT_SIZE_PX * ratio, DOT_COLOR, 0),
    );
    this.#keys = new THREE.Points(
      new THREE.BufferGeometry(),
      pointsMaterial(KEY_COLOR, KEY_SIZE_PX * ratio, KEY_RIM_COLOR, 0.3),
    );
    this.#line.renderOrder = 1;
    this.#dots.renderOrder = 2;
    this.#keys.renderOrder = 3;
    for (const object of [this.#line, this.#dots, this.#keys]) object.frustumCulled = false;
    this.scene.add(this.#line, this.#dots, this.#keys);
    this.#unsubscribe = watchOverlayInputs(
      editor,
      () => {
        this.#dirty = true;
      },
      () => this.#range !== 'scene',
    );
    // Capture: a press on a handle must reach neither the gizmo nor the orbit controls.
    element.addEventListener('pointerdown', this.#onPointerDown, true);
  }

  get on(): boolean {
    return this.#on;
  }

  set(on: boolean): void {
    if (on === this.#on) return;
    this.#on = on;
    this.#dirty = true;
    if (!on) this.#cancelDrag();
    this.#requestRender();
  }

  get range(): MotionPathRange {
    return this.#range;
  }

  setRange(range: MotionPathRange): void {
    if (range !== 'scene' && !(Number.isInteger(range) && range > 0)) return;
    this.#range = range;
    this.#dirty = true;
    this.#requestRender();
  }

  /** Rebuilds the path if the document, the selection or the range changed; returns whether it did. */
  update(): boolean {
    if (!this.#dirty) return false;
    this.#dirty = false;
    this.rebuilds++;
    const editor = this.#editor;
    const id = this.#on ? (editor.selection.at(-1) ?? null) : null;
    const node = id === null ? undefined : editor.node(id);
    const compiled = editor.compiled;
    const index = id === null ? -1 : compiled.nodeIds.indexOf(id);
    this.#handles = [];
    this.#nodeId = node === undefined || index < 0 ? null : id;
    if (node === undefined || index < 0) {
      this.scene.visible = false;
      return true;
    }
    const end = editor.scene.endFrame;
    const [from, to] =
      this.#range === 'scene'
        ? [0, end]
        : [
            Math.max(0, editor.displayFrame - this.#range),
            Math.min(end, editor.displayFrame + this.#range),
          ];
    const origins = motionPathOrigins(compiled, editor.scene.interpolation, index, from, to);
    const positions = new THREE.Float32BufferAttribute(origins, 3);
    setPositions(this.#line.geometry, positions);
    setPositions(this.#dots.geometry, positions);
    const keyFrames = translationKeyFrames(node, from, to);
    const keyPositions = new Float32Array(keyFrames.length * 3);
    keyFrames.forEach((frame, i) => {
      const o = (frame - from) * 3;
      keyPositions.set(origins.subarray(o, o + 3), i * 3);
      this.#handles.push({
        frame,
        world: new THREE.Vector3(origins[o], origins[o + 1], origins[o + 2]),
      });
    });
    setPositions(this.#keys.geometry, new THREE.Float32BufferAttribute(keyPositions, 3));
    this.scene.visible = true;
    return true;
  }

  /** Draws the path over what `renderer` holds; `interactive`: the single view, whose handles can be dragged. */
  render(renderer: THREE.WebGLRenderer, camera: THREE.Camera, interactive: boolean): void {
    this.update();
    // Handles are dragged in the single view only (Four views: none).
    this.#camera = interactive ? camera : null;
    if (this.scene.visible) {
      const autoClear = renderer.autoClear;
      renderer.autoClear = false;
      renderer.render(this.scene, camera);
      renderer.autoClear = autoClear;
    }
    this.#publishHandles(interactive ? camera : null);
  }

  dispose(): void {
    this.#cancelDrag();
    for (const off of this.#unsubscribe) off();
    this.#element.removeEventListener('pointerdown', this.#onPointerDown, true);
    for (const object of [this.#line, this.#dots, this.#keys]) {
      object.geometry.dispose();
      (object.material as THREE.Material).dispose();
    }
    delete this.#element.dataset.motionPathKeys;
  }

  // --- handles on screen and dragging them ---

  /** Key handles in CSS px from the canvas's top-left corner. */
  #screenHandles(camera: THREE.Camera): { frame: number; x: number; y: number }[] {
    const width = this.#canvas.clientWidth;
    const height = this.#canvas.clientHeight;
    return this.#handles.map(({ frame, world }) => {
      const ndc = scratchVector.copy(world).project(camera);
      return { frame, x: ((ndc.x + 1) / 2) * width, y: ((1 - ndc.y) / 2) * height };
    });
  }

  #publishHandles(camera: THREE.Camera | null): void {
    const value =
      camera !== null && this.scene.visible && this.#handles.length > 0
        ? JSON.stringify(
            this.#screenHandles(camera).map((h) => ({
              frame: h.frame,
              x: Math.round(h.x * 10) / 10,
              y: Math.round(h.y * 10) / 10,
            })),
          )
        : '';
    if (value === this.#lastKeysAttribute) return;
    this.#lastKeysAttribute = value;
    if (value === '') delete this.#element.dataset.motionPathKeys;
    else this.#element.dataset.motionPathKeys = value;
  }

  readonly #onPointerDown = (event: PointerEvent): void => {
    const camera = this.#camera;
    const nodeId = this.#nodeId;
    if (event.button !== 0 || event.target !== this.#canvas || camera === null || nodeId === null)
      return;
    if (!this.#on || !this.scene.visible || this.#drag !== null) return;
    const rect = this.#canvas.getBoundingClientRect();
    const x = event.clientX - rect.left;
    const y = event.clientY - rect.top;
    let best: { frame: number; distance: number } | null = null;
    for (const handle of this.#screenHandles(camera)) {
      const distance = Math.hypot(handle.x - x, handle.y - y);
      if (distance <= HANDLE_HIT_PX && (best === null || distance < best.distance)) {
        best = { frame: handle.frame, distance };
      }
    }
    if (best === null) return;
    const world = this.#handles.find((h) => h.frame === best.frame)!.world;
    event.stopPropagation();
    event.preventDefault();
    this.#canvas.focus({ preventScroll: true });
    const compiled = this.#editor.compiled;
    const poses = compiled.sample(best.frame, this.#editor.scene.interpolation);
    const index = compiled.nodeIds.indexOf(nodeId);
    const toParent = worldMatrix(compiled, poses, index, new THREE.Matrix4(), true).invert();
    const normal = camera.getWorldDirection(new THREE.Vector3());
    this.#drag = {
      nodeId,
      frame: best.frame,
      plane: new THREE.Plane().setFromNormalAndCoplanarPoint(normal, world),
      toParent,
      pointerId: event.pointerId,
      translation: null,
    };
    this.#canvas.setPointerCapture(event.pointerId);
    this.#canvas.addEventListener('pointermove', this.#onPointerMove);
    this.#canvas.addEventListener('pointerup', this.#onPointerUp);
    this.#canvas.addEventListener('pointercancel', this.#onPointerCancel);
    this.#canvas.addEventListener('keydown', this.#onKeyDown);
  };

  readonly #onPointerMove = (event: PointerEvent): void => {
    const drag = this.#drag;
    const camera = this.#camera;
    if (drag === null || camera === null || event.pointerId !== drag.pointerId) return;
    const rect = this.#canvas.getBoundingClientRect();
    scratchPointer.set(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
    scratchRaycaster.setFromCamera(scratchPointer, camera);
    const hit = scratchRaycaster.ray.intersectPlane(drag.plane, scratchVector);
    if (hit === null) return;
    const local = hit.applyMatrix4(drag.toParent);
    drag.translation = [local.x, local.y, local.z];
    this.#editor.setKeyTranslation(drag.nodeId, drag.frame, drag.translation, { preview: true });
  };

  readonly #onPointerUp = (event: PointerEvent): void => {
    const drag = this.#drag;
    if (drag === null || event.pointerId !== drag.pointerId) return;
    this.#endDrag();
    if (drag.translation !== null) {
      this.#editor.setKeyTranslation(drag.nodeId, drag.frame, drag.translation);
    }
  };

  readonly #onPointerCancel = (): void => this.#cancelDrag();

  readonly #onKeyDown = (event: KeyboardEvent): void => {
    if (event.key !== 'Escape' || this.#drag === null) return;
    event.preventDefault();
    event.stopPropagation();
    this.#cancelDrag();
  };

  #cancelDrag(): void {
    const drag = this.#drag;
    if (drag === null) return;
    this.#endDrag();
    if (drag.translation !== null) this.#editor.cancelDrag();
  }

  #endDrag(): void {
    const drag = this.#drag;
    if (drag === null) return;
    this.#drag = null;
    if (this.#canvas.hasPointerCapture(drag.pointerId)) {
      this.#canvas.releasePointerCapture(drag.pointerId);
    }
    this.#canvas.removeEventListener('pointermove', this.#onPointerMove);
    this.#canvas.removeEventListener('pointerup', this.#onPointerUp);
    this.#canvas.removeEventListener('pointercancel', this.#onPointerCancel);
    this.#canvas.removeEventListener('keydown', this.#onKeyDown);
  }
}

function setPositions(geometry: THREE.BufferGeometry, positions: THREE.BufferAttribute): void {
  geometry.setAttribute('position', positions);
  geometry.setDrawRange(0, positions.count);
  geometry.computeBoundingSphere();
}

const scratchMatrix = new THREE.Matrix4();
const scratchVector = new THREE.Vector3();
const scratchPointer = new THREE.Vector2();
const scratchRaycaster = new THREE.Raycaster();
