// A copy of the drawn scene, for frames where only the selection changed.
//
// Selecting a node changes nothing in the scene itself: only what is drawn
// over it (the selection outline, the motion path, the gizmo). Drawing the
// scene again costs a CPU renderer (SwiftShader) about as much as any frame:
// ~350 ms at 1000 nodes, so a highlight would trail the click or key press
// that asked for it by that much. Instead the viewport copies the scene
// into a texture after drawing it, before the overlays, and a selection-only
// frame puts that copy back (one full-screen draw) and draws the overlays
// over it.
//
// The copy is the resolved (antialiased) image: an outline drawn over it
// blends with resolved pixels, where drawn straight after the scene it blends
// with the multisample buffer's samples, along the selected object's own
// antialiased edge (~100 pixels of a small object, by up to ~50 levels). So
// that a selection looks the same however its frame was reached, the
// viewport draws the overlays over the copy in full frames too, except during
// playback, which makes no copy (each frame is followed by another).

import * as THREE from 'three';

const vertexShader = /* glsl */ `
  void main() {
    gl_Position = vec4(position.xy, 0.0, 1.0);
  }
`;

// Texel for pixel: the copy has the drawing buffer's size and origin.
const fragmentShader = /* glsl */ `
  uniform sampler2D image;
  void main() {
    gl_FragColor = texelFetch(image, ivec2(gl_FragCoord.xy), 0);
  }
`;

export class SceneImage {
  #texture: THREE.FramebufferTexture | null = null;
  readonly #material = new THREE.ShaderMaterial({
    uniforms: { image: { value: null } },
    vertexShader,
    fragmentShader,
    depthTest: false,
    depthWrite: false,
    blending: THREE.NoBlending,
    toneMapped: false,
  });
  /** One triangle that covers the clip square. */
  readonly #geometry = new THREE.BufferGeometry();
  readonly #scene = new THREE.Scene();
  readonly #camera = new THREE.OrthographicCamera();
  readonly #size = new THREE.Vector2();

  constructor() {
    this.#geometry.setAttribute(
      'position',
      new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3),
    );
    const quad = new THREE.Mesh(this.#geometry, this.#material);
    quad.frustumCulled = false;
    this.#scene.add(quad);
    this.#scene.matrixWorldAutoUpdate = false;
    this.#camera.matrixWorldAutoUpdate = false;
  }

  /** Copies the whole drawing buffer of `renderer`'s canvas (the screen must be its target). */
  capture(renderer: THREE.WebGLRenderer): void {
    const size = renderer.getDrawingBufferSize(this.#size);
    let texture = this.#texture;
    if (texture === null || texture.image.width !== size.x || texture.image.height !== size.y) {
      texture?.dispose();
      texture = new THREE.FramebufferTexture(size.x, size.y);
      this.#texture = texture;
      this.#material.uniforms.image.value = texture;
    }
    renderer.copyFramebufferToTexture(texture);
  }

  /**
   * Puts the last capture back, pixel for pixel, over the whole canvas, and
   * clears its depth and stencil (the colour needs no clear: every pixel is
   * drawn). The renderer's viewport must be the whole canvas, without a
   * scissor.
   */
  draw(renderer: THREE.WebGLRenderer): void {
    if (this.#texture === null) return;
    const autoClearColor = renderer.autoClearColor;
    renderer.autoClearColor = false;
    renderer.render(this.#scene, this.#camera);
    renderer.autoClearColor = autoClearColor;
  }

  dispose(): void {
    this.#texture?.dispose();
    this.#texture = null;
    this.#material.dispose();
    this.#geometry.dispose();
  }
}
