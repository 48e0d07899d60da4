// The selection highlight: an outline around the silhouette of everything a
// selected node draws (its subtree's meshes), Blender-style, and its line
// drawings (light icons, placeholder boxes) recoloured. The primary
// selection (last id) is drawn in the shell's --accent, the others in a
// darker tone of it. Outlines show through other objects, so a selected part
// inside an assembly stays findable.
//
// A stencil outline, drawn after the main render and only while something is
// selected: the selected meshes mark the stencil buffer, then are drawn again
// as a shell pushed WIDTH_PX outwards in screen space, coloured only where
// the stencil is unmarked — i.e. just outside the silhouette. No render
// target and no texture taps: a screen-space OutlinePass (or a mask + edge
// filter) costs SwiftShader hundreds of milliseconds per frame for a large
// selection; this costs two flat draws of the selected meshes.
//
// The shell moves each vertex along its averaged ("smooth") normal, so the
// split normals of a box's corners do not tear it open; flat geometry (a
// plane) has no useful normal and is pushed away from its origin instead.

import * as THREE from 'three';
import type { SceneGraph } from './graph.ts';
import { PICK_ONLY } from './lights.ts';

/** three.js layers that mark objects for the outline passes (0 is what the camera normally sees). */
const MESHES = 1;
const PRIMARY_MESHES = 2;
const LINES = 3;
const PRIMARY_LINES = 4;

/** --accent, and a darker tone of it for the other selected nodes (sRGB). */
const ACCENT = 0xf2a93b;
const ACCENT_DIM = 0xb37424;

/** Outline width in CSS pixels. */
const WIDTH_PX = 2;

/** The per-vertex push direction (object space); zero = away from the object's origin. */
const OUTLINE_NORMAL = 'outlineNormal';

const shellVertex = /* glsl */ `
  attribute vec3 outlineNormal;
  uniform vec2 resolution;
  uniform float width;
  void main() {
    vec4 clip = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    vec2 dir;
    if (dot(outlineNormal, outlineNormal) > 1e-8) {
      vec3 n = normalize(normalMatrix * outlineNormal);
      dir = (projectionMatrix * vec4(n, 0.0)).xy;
    } else {
      vec4 origin = projectionMatrix * modelViewMatrix * vec4(0.0, 0.0, 0.0, 1.0);
      dir = clip.xy / clip.w - origin.xy / origin.w;
    }
    // To pixels, normalise, push by width pixels, back to clip space.
    vec2 px = dir * resolution;
    float len = length(px);
    if (len > 1e-6) clip.xy += (px / len) * (2.0 * width / resolution) * clip.w;
    gl_Position = clip;
  }
`;

const shellFragment = /* glsl */ `
  uniform vec3 color;
  void main() {
    gl_FragColor = vec4(color, 1.0);
    #include <colorspace_fragment>
  }
`;

/** Adds OUTLINE_NORMAL to `geometry` once: vertex normals summed over vertices at the same position. */
function ensureOutlineNormals(geometry: THREE.BufferGeometry): void {
  if (geometry.getAttribute(OUTLINE_NORMAL) !== undefined) return;
  const position = geometry.getAttribute('position');
  let normal = geometry.getAttribute('normal');
  if (normal === undefined) {
    geometry.computeVertexNormals();
    normal = geometry.getAttribute('normal');
  }
  const count = position.count;
  const out = new Float32Array(count * 3);
  const sums = new Map<string, [number, number, number]>();
  const keys: string[] = new Array(count);
  // Flat geometry: every normal the same (within rounding).
  let flat = true;
  const n0 = [normal.getX(0), normal.getY(0), normal.getZ(0)];
  for (let i = 0; i < count; i++) {
    const key = `${position.getX(i).toFixed(5)},${position.getY(i).toFixed(5)},${position.getZ(i).toFixed(5)}`;
    keys[i] = key;
    const nx = normal.getX(i);
    const ny = normal.getY(i);
    const nz = normal.getZ(i);
    if (Math.abs(nx - n0[0]) + Math.abs(ny - n0[1]) + Math.abs(nz - n0[2]) > 1e-3) flat = false;
    const sum = sums.get(key);
    if (sum === undefined) sums.set(key, [nx, ny, nz]);
    else {
      sum[0] += nx;
      sum[1] += ny;
      sum[2] += nz;
    }
  }
  if (!flat) {
    for (let i = 0; i < count; i++) {
      const [x, y, z] = sums.get(keys[i])!;
      const length = Math.hypot(x, y, z) || 1;
      out[i * 3] = x / length;
      out[i * 3 + 1] = y / length;
      out[i * 3 + 2] = z / length;
    }
  }
  geometry.setAttribute(OUTLINE_NORMAL, new THREE.BufferAttribute(out, 3));
}

function shellMaterial(color: number): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    uniforms: {
      color: { value: new THREE.Color(color) },
      resolution: { value: new THREE.Vector2(1, 1) },
      width: { value: WIDTH_PX },
    },
    vertexShader: shellVertex,
    fragmentShader: shellFragment,
    depthTest: false,
    depthWrite: false,
    // Colour only where the silhouettes did not mark the stencil.
    stencilWrite: true,
    stencilRef: 1,
    stencilFunc: THREE.NotEqualStencilFunc,
    stencilFail: THREE.KeepStencilOp,
    stencilZFail: THREE.KeepStencilOp,
    stencilZPass: THREE.KeepStencilOp,
    side: THREE.DoubleSide,
    toneMapped: false,
  });
}

export class SelectionOutline {
  readonly #graph: SceneGraph;
  readonly #silhouette = new THREE.MeshBasicMaterial({
    colorWrite: false,
    depthTest: false,
    depthWrite: false,
    stencilWrite: true,
    stencilRef: 1,
    stencilFunc: THREE.AlwaysStencilFunc,
    stencilZPass: THREE.ReplaceStencilOp,
    side: THREE.DoubleSide,
  });
  readonly #shell = shellMaterial(ACCENT_DIM);
  readonly #primaryShell = shellMaterial(ACCENT);
  readonly #lines = new THREE.LineBasicMaterial({
    color: ACCENT_DIM,
    depthTest: false,
    toneMapped: false,
  });
  readonly #primaryLines = new THREE.LineBasicMaterial({
    color: ACCENT,
    depthTest: false,
    toneMapped: false,
  });
  /** Objects whose layers we changed, to undo on the next set(). */
  #marked: THREE.Object3D[] = [];
  #meshes = 0;
  #lineCount = 0;

  constructor(graph: SceneGraph) {
    this.#graph = graph;
  }

  /** Whether anything is outlined (render() does nothing otherwise). */
  get active(): boolean {
    return this.#meshes + this.#lineCount > 0;
  }

  /** Outlines the nodes `ids` (primary last). Call again after every graph sync. */
  set(ids: readonly string[]): void {
    for (const object of this.#marked) {
      for (const layer of [MESHES, PRIMARY_MESHES, LINES, PRIMARY_LINES])
        object.layers.disable(layer);
    }
    this.#marked = [];
    this.#meshes = 0;
    this.#lineCount = 0;
    ids.forEach((id, i) => {
      const group = this.#graph.object(id);
      if (group === undefined) return;
      const primary = i === ids.length - 1;
      group.traverse((object) => {
        if (object.userData[PICK_ONLY] === true) return;
        if (object instanceof THREE.Mesh) {
          ensureOutlineNormals(object.geometry);
          object.layers.enable(MESHES);
          if (primary) object.layers.enable(PRIMARY_MESHES);
          this.#meshes++;
        } else if (object instanceof THREE.Line) {
          object.layers.enable(LINES);
          if (primary) object.layers.enable(PRIMARY_LINES);
          this.#lineCount++;
        } else return;
        this.#marked.push(object);
      });
    });
  }

  /**
   * Draws the outline over what `renderer` just rendered to the screen (which
   * needs a stencil buffer), reusing that render's world matrices.
   */
  render(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): void {
    if (!this.active) return;
    // The viewport being drawn (one quarter in Four views), in drawing-buffer pixels.
    const viewport = renderer.getCurrentViewport(scratchViewport);
    const size = scratchSize.set(viewport.z, viewport.w);
    const width = WIDTH_PX * renderer.getPixelRatio();
    for (const shell of [this.#shell, this.#primaryShell]) {
      shell.uniforms.resolution.value.copy(size);
      shell.uniforms.width.value = width;
    }
    const savedLayers = camera.layers.mask;
    const savedOverride = scene.overrideMaterial;
    const savedBackground = scene.background;
    const savedAutoClear = renderer.autoClear;
    // The main render has just updated every world matrix and nothing moves
    // between it and these passes: each renderer.render would otherwise walk
    // the whole graph again (Scene.updateMatrixWorld), once per pass.
    const savedSceneAutoUpdate = scene.matrixWorldAutoUpdate;
    const savedCameraAutoUpdate = camera.matrixWorldAutoUpdate;
    scene.matrixWorldAutoUpdate = false;
    camera.matrixWorldAutoUpdate = false;
    scene.background = null;
    renderer.autoClear = false;
    const pass = (layer: number, material: THREE.Material): void => {
      camera.layers.set(layer);
      scene.overrideMaterial = material;
      renderer.render(scene, camera);
    };
    if (this.#meshes > 0) {
      renderer.clearStencil();
      pass(MESHES, this.#silhouette);
      pass(MESHES, this.#shell);
      pass(PRIMARY_MESHES, this.#primaryShell);
    }
    if (this.#lineCount > 0) {
      pass(LINES, this.#lines);
      pass(PRIMARY_LINES, this.#primaryLines);
    }
    camera.layers.mask = savedLayers;
    scene.overrideMaterial = savedOverride;
    scene.background = savedBackground;
    renderer.autoClear = savedAutoClear;
    scene.matrixWorldAutoUpdate = savedSceneAutoUpdate;
    camera.matrixWorldAutoUpdate = savedCameraAutoUpdate;
  }

  dispose(): void {
    this.#silhouette.dispose();
    this.#shell.dispose();
    this.#primaryShell.dispose();
    this.#lines.dispose();
    this.#primaryLines.dispose();
  }
}

const scratchSize = new THREE.Vector2();
const scratchViewport = new THREE.Vector4();
