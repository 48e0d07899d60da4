// Offscreen frame renderer for exports (video, PNG sequence, stills): its own
// WebGLRenderer on an OffscreenCanvas of exactly the output size, the same
// SceneGraph (materials, lights, primitives) as the viewport, and none of the
// editor's overlays: no gizmo, selection outline, motion paths or light icons;
// the floor grid only on request.
//
// Frame-exact: render(frame) poses the document at exactly `frame` with the
// document's interpolation mode, the same compiled sampler the editor uses
// (compileScene), never the editor's clock. The renderer works on the Scene
// it is given and never edits it; callers hand it a snapshot (cloneScene), so
// an edit made during a long export cannot change frames half-way.

import * as THREE from 'three';
import {
  type CompiledScene,
  compileScene,
  LIGHT_STRIDE,
  POSE_STRIDE,
  type Scene,
} from '../scene/index.ts';
import { fitClipPlanes, frameBox, viewDirection } from './camera.ts';
import { SceneGraph } from './graph.ts';
import { buildGrid, disposeGrid } from './grid.ts';
import { CLEAR_COLOR } from './Viewport.ts';

/** A camera for rendering: where it is, what it looks at, vertical field of view in degrees. */
export interface RenderCamera {
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
  readonly fovDeg: number;
}

export interface FrameRendererOptions {
  /** Output size in pixels (the drawing buffer's, device pixel ratio 1). */
  readonly width: number;
  readonly height: number;
  /** The view to render; 'frame-all' frames the document's meshes from the default three-quarter view. */
  readonly camera: RenderCamera | 'frame-all';
  /** Draw the floor grid as the viewport does. Default false. */
  readonly includeGrid?: boolean;
  /** Clear to alpha 0 instead of the viewport's background colour (for PNG). Default false. */
  readonly transparent?: boolean;
}

/** The vertical field of view used by 'frame-all' (the viewport's). */
const DEFAULT_FOV_DEG = 40;

export class FrameRenderer {
  readonly width: number;
  readonly height: number;
  readonly #canvas: OffscreenCanvas;
  readonly #renderer: THREE.WebGLRenderer;
  readonly #gl: WebGL2RenderingContext | WebGLRenderingContext;
  readonly #scene = new THREE.Scene();
  readonly #camera: THREE.PerspectiveCamera;
  readonly #graph: SceneGraph;
  readonly #grid: THREE.Group | null;
  readonly #compiled: CompiledScene;
  readonly #interpolation: Scene['interpolation'];
  /** Reused every frame: no allocation while rendering. */
  readonly #poses: Float64Array;
  readonly #lights: Float64Array;
  /** Rows as WebGL reads them (bottom-up), flipped into the caller's buffer. */
  readonly #rows: Uint8Array;
  readonly #probe = new Uint8Array(4);
  #disposed = false;

  /**
   * Builds the three.js objects for `scene` (read, never written). Throws
   * when WebGL is unavailable or the size exceeds what it can draw
   * (see maxRenderSize).
   */
  constructor(scene: Scene, options: FrameRendererOptions) {
    const { width, height } = options;
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) {
      throw new RangeError(`Render size ${width}×${height} is not a positive whole size`);
    }
    this.width = width;
    this.height = height;
    this.#canvas = new OffscreenCanvas(width, height);
    // Straight (not premultiplied) alpha, so a transparent PNG's edges keep their colour.
    this.#renderer = new THREE.WebGLRenderer({
      canvas: this.#canvas,
      antialias: true,
      alpha: options.transparent === true,
      premultipliedAlpha: false,
      powerPreference: 'high-performance',
    });
    this.#renderer.setPixelRatio(1);
    this.#renderer.setSize(width, height, false);
    this.#renderer.setClearColor(CLEAR_COLOR, options.transparent === true ? 0 : 1);
    this.#gl = this.#renderer.getContext();
    const limit = maxSizeOf(this.#gl);
    if (width > limit || height > limit) {
      this.#renderer.dispose();
      throw new RangeError(
        `Render size ${width}×${height} is over this browser's limit of ${limit}`,
      );
    }

    this.#camera = new THREE.PerspectiveCamera(DEFAULT_FOV_DEG, width / height, 0.01, 1000);
    this.#scene.add(this.#camera); // the fallback headlight rides on the camera, as in the viewport
    // A model still decoding (the viewport usually has it already) is drawn from the next frame on.
    this.#graph = new SceneGraph(this.#camera, () => {
      if (this.#disposed) return;
      this.#graph.sync(scene);
      hideLightIcons(this.#graph.root);
      this.#graph.bind(this.#compiled);
    });
    this.#graph.sync(scene);
    hideLightIcons(this.#graph.root);
    this.#scene.add(this.#graph.root);
    this.#grid = options.includeGrid === true ? buildGrid() : null;
    if (this.#grid !== null) this.#scene.add(this.#grid);

    this.#compiled = compileScene(scene);
    this.#graph.bind(this.#compiled);
    this.#interpolation = scene.interpolation;
    this.#poses = new Float64Array(this.#compiled.nodeIds.length * POSE_STRIDE);
    this.#lights = new Float64Array(this.#compiled.lightIds.length * LIGHT_STRIDE);
    this.#rows = new Uint8Array(width * height * 4);
    this.#placeCamera(options.camera);
  }

  /** Poses the document at exactly `frame` and draws it (the GPU may still be busy afterwards). */
  render(frame: number): void {
    this.#pose(frame);
    this.#renderer.render(this.#scene, this.#camera);
  }

  /** Waits until the GPU has finished the last render (reads one pixel): for timing renders apart from read-back. */
  finish(): void {
    const gl = this.#gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.#probe);
  }

  /**
   * The last rendered frame as RGBA bytes, top row first (straight alpha),
   * into `out` (width·height·4 bytes) when given. Call in the same task as
   * render(): the drawing buffer is not preserved across tasks.
   */
  readPixels(out: Uint8Array = new Uint8Array(this.width * this.height * 4)): Uint8Array {
    const gl = this.#gl;
    const { width, height } = this;
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, this.#rows);
    const stride = width * 4;
    for (let y = 0; y < height; y++) {
      const from = (height - 1 - y) * stride;
      out.set(this.#rows.subarray(from, from + stride), y * stride);
    }
    return out;
  }

  dispose(): void {
    this.#disposed = true;
    this.#graph.dispose();
    if (this.#grid !== null) disposeGrid(this.#grid);
    this.#renderer.dispose();
    // Frees the context now rather than when the garbage collector gets to it (browsers cap live contexts).
    this.#renderer.forceContextLoss();
  }

  #pose(frame: number): void {
    const compiled = this.#compiled;
    this.#graph.applyPoses(compiled.sample(frame, this.#interpolation, this.#poses));
    const lightCount = compiled.lightIds.length;
    if (lightCount === 0) return;
    const lights = compiled.sampleLights(frame, this.#interpolation, this.#lights);
    for (let j = 0, o = 0; j < lightCount; j++, o += LIGHT_STRIDE) {
      this.#graph.applyLight(j, lights[o], lights[o + 1], lights[o + 2], lights[o + 3]);
    }
  }

  #placeCamera(camera: RenderCamera | 'frame-all'): void {
    const c = this.#camera;
    if (camera === 'frame-all') {
      this.#pose(0);
      this.#graph.root.updateMatrixWorld(true);
      const box = this.#graph.bounds(undefined, new THREE.Box3(), true);
      frameBox(c, new THREE.Vector3(), box, viewDirection('perspective'));
      return;
    }
    const target = new THREE.Vector3(...camera.target);
    c.fov = camera.fovDeg;
    c.updateProjectionMatrix();
    c.position.set(...camera.position);
    c.lookAt(target);
    // The viewport's clip planes for this distance, so depth precision matches what the user saw.
    fitClipPlanes(c, c.position.distanceTo(target));
  }
}

let probedMaxSize: number | null = null;

/** The largest width or height this browser's WebGL can render (asked once, on a throwaway context); 0 without WebGL. */
export function maxRenderSize(): number {
  if (probedMaxSize !== null) return probedMaxSize;
  const gl =
    new OffscreenCanvas(1, 1).getContext('webgl2') ?? new OffscreenCanvas(1, 1).getContext('webgl');
  probedMaxSize = gl === null ? 0 : maxSizeOf(gl);
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return probedMaxSize;
}

/** The largest width or height WebGL can draw here (renderbuffer and viewport limits). */
function maxSizeOf(gl: WebGL2RenderingContext | WebGLRenderingContext): number {
  const dims = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
  const renderbuffer = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number;
  return Math.min(dims[0], dims[1], renderbuffer);
}

/**
 * Light icons are editor furniture: each light rig ('light-content', see
 * lights.ts) holds the light, its target, and unlit meshes / lines drawn as
 * its icon or pick proxy. Hides the latter; the lights keep shining.
 */
export function hideLightIcons(root: THREE.Object3D): void {
  root.traverse((object) => {
    if (object.name !== 'light-content') return;
    for (const child of object.children) {
      if (child instanceof THREE.Mesh || child instanceof THREE.Line) child.visible = false;
    }
  });
}
