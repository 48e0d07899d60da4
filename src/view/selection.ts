// The selection highlight: an outline around the silhouette of everything a
// selected node draws (its subtree's meshes, light icons, placeholder boxes),
// Blender-style: the primary selection (last id) in the shell's --accent, the
// others in a darker tone of it. Outlines show through other objects, so a
// selected part inside an assembly stays findable.
//
// Two cheap steps after the main render, and only while something is
// selected: (1) the selected objects, flagged by three.js layers, are drawn
// flat into a mask render target (red = selected, yellow = primary);
// (2) one full-screen triangle reads the mask and paints the pixels just
// outside it. This costs one extra draw per selected object plus one
// full-screen pass — affordable on SwiftShader, unlike a blur-based
// OutlinePass, and it needs no post-processing chain.

import * as THREE from 'three';
import type { SceneGraph } from './graph.ts';
import { PICK_ONLY } from './lights.ts';

/** three.js layers that mark objects for the mask (0 is what the camera normally sees). */
const SELECTED_LAYER = 1;
const PRIMARY_LAYER = 2;

/** --accent, and a darker tone of it for the other selected nodes (sRGB). */
const ACCENT = new THREE.Color(0xf2a93b);
const ACCENT_DIM = new THREE.Color(0xb37424);

/** Outline width in CSS pixels. */
const WIDTH_PX = 2;

const vertexShader = /* glsl */ `
  varying vec2 vUv;
  void main() {
    vUv = position.xy * 0.5 + 0.5;
    gl_Position = vec4(position.xy, 0.0, 1.0);
  }
`;

// Max of the mask over a ring of 12 taps at the outline width: red says
// "selected nearby", green "primary nearby". Inside the mask nothing is drawn.
const fragmentShader = /* glsl */ `
  uniform sampler2D mask;
  uniform vec2 texel;
  uniform float width;
  uniform vec3 primaryColor;
  uniform vec3 otherColor;
  varying vec2 vUv;
  void main() {
    vec4 here = texture2D(mask, vUv);
    if (here.r > 0.5) discard;
    vec2 nearby = vec2(0.0);
    for (int i = 0; i < 12; i++) {
      float a = float(i) * 0.5235988;
      vec2 offset = vec2(cos(a), sin(a)) * width * texel;
      vec4 m = texture2D(mask, vUv + offset);
      vec4 m2 = texture2D(mask, vUv + offset * 0.5);
      nearby = max(nearby, max(m.rg, m2.rg));
    }
    if (nearby.x < 0.5) discard;
    gl_FragColor = vec4(nearby.y > 0.5 ? primaryColor : otherColor, 1.0);
    #include <colorspace_fragment>
  }
`;

export class SelectionOutline {
  readonly #graph: SceneGraph;
  readonly #mask = new THREE.WebGLRenderTarget(1, 1, { depthBuffer: false });
  readonly #flat = new THREE.MeshBasicMaterial({ color: 0xff0000 });
  readonly #quad: THREE.Mesh;
  readonly #quadScene = new THREE.Scene();
  readonly #quadCamera = new THREE.Camera();
  readonly #material: THREE.ShaderMaterial;
  /** Objects whose layers we changed, to undo on the next set(). */
  #marked: THREE.Object3D[] = [];
  #active = false;

  constructor(graph: SceneGraph) {
    this.#graph = graph;
    this.#material = new THREE.ShaderMaterial({
      uniforms: {
        mask: { value: this.#mask.texture },
        texel: { value: new THREE.Vector2(1, 1) },
        width: { value: WIDTH_PX },
        primaryColor: { value: ACCENT.clone() },
        otherColor: { value: ACCENT_DIM.clone() },
      },
      vertexShader,
      fragmentShader,
      depthTest: false,
      depthWrite: false,
      transparent: true,
      toneMapped: false,
    });
    // One triangle covering the screen.
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute(
      'position',
      new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3),
    );
    this.#quad = new THREE.Mesh(geometry, this.#material);
    this.#quad.frustumCulled = false;
    this.#quadScene.add(this.#quad);
  }

  /** Outlines the nodes `ids` (primary last). Call again after every graph sync. */
  set(ids: readonly string[]): void {
    for (const object of this.#marked) {
      object.layers.disable(SELECTED_LAYER);
      object.layers.disable(PRIMARY_LAYER);
    }
    this.#marked = [];
    ids.forEach((id, i) => {
      const group = this.#graph.object(id);
      if (group === undefined) return;
      const layer = i === ids.length - 1 ? PRIMARY_LAYER : SELECTED_LAYER;
      group.traverse((object) => {
        const drawn =
          object instanceof THREE.Mesh ||
          object instanceof THREE.LineSegments ||
          object instanceof THREE.Line;
        if (!drawn || object.userData[PICK_ONLY] === true) return;
        object.layers.enable(SELECTED_LAYER);
        if (layer === PRIMARY_LAYER) object.layers.enable(PRIMARY_LAYER);
        this.#marked.push(object);
      });
    });
    this.#active = this.#marked.length > 0;
  }

  /** Draws the outline over what `renderer` just rendered to the screen. */
  render(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): void {
    if (!this.#active) return;
    const size = renderer.getDrawingBufferSize(scratchSize);
    if (this.#mask.width !== size.x || this.#mask.height !== size.y) {
      this.#mask.setSize(size.x, size.y);
    }
    const pixelRatio = renderer.getPixelRatio();
    this.#material.uniforms.texel.value.set(1 / size.x, 1 / size.y);
    this.#material.uniforms.width.value = WIDTH_PX * pixelRatio;

    const savedLayers = camera.layers.mask;
    const savedOverride = scene.overrideMaterial;
    const savedBackground = scene.background;
    const savedAutoClear = renderer.autoClear;
    renderer.getClearColor(scratchColor);
    const savedAlpha = renderer.getClearAlpha();

    scene.overrideMaterial = this.#flat;
    scene.background = null;
    renderer.setRenderTarget(this.#mask);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, false, false);
    renderer.autoClear = false;
    this.#flat.color.setRGB(1, 0, 0, THREE.SRGBColorSpace);
    camera.layers.set(SELECTED_LAYER);
    renderer.render(scene, camera);
    this.#flat.color.setRGB(1, 1, 0, THREE.SRGBColorSpace);
    camera.layers.set(PRIMARY_LAYER);
    renderer.render(scene, camera);

    camera.layers.mask = savedLayers;
    scene.overrideMaterial = savedOverride;
    scene.background = savedBackground;
    renderer.setRenderTarget(null);
    renderer.render(this.#quadScene, this.#quadCamera);
    renderer.autoClear = savedAutoClear;
    renderer.setClearColor(scratchColor, savedAlpha);
  }

  dispose(): void {
    this.#mask.dispose();
    this.#flat.dispose();
    this.#material.dispose();
    this.#quad.geometry.dispose();
  }
}

const scratchSize = new THREE.Vector2();
const scratchColor = new THREE.Color();
