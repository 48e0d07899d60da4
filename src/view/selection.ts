// The selection highlight: for every selected node a box around everything it
// draws (world-axis aligned, like the three.js editor's) and, on meshes, a
// faint wireframe over the surface so the selected shape itself stands out
// (Blender's outline without a post-processing pass, which SwiftShader could
// not afford every frame). The primary selection (last id) is drawn in the
// shell's --accent, the others in a dimmer tone of it.

import * as THREE from 'three';
import type { SceneGraph } from './graph.ts';

const ACCENT = 0xf2a93b;
const ACCENT_DIM = 0xa8742a;

interface Highlight {
  readonly id: string;
  readonly box: THREE.Box3Helper;
  readonly bounds: THREE.Box3;
  wire: THREE.Mesh | null;
}

export class SelectionHighlight {
  /** Holds the boxes (world space); add it to the rendered scene. */
  readonly root = new THREE.Group();
  #items: Highlight[] = [];
  readonly #wireMaterial = new THREE.MeshBasicMaterial({
    color: ACCENT,
    wireframe: true,
    transparent: true,
    opacity: 0.22,
    depthWrite: false,
    toneMapped: false,
  });
  readonly #boxMaterials = [ACCENT, ACCENT_DIM].map(
    (color) =>
      new THREE.LineBasicMaterial({
        color,
        toneMapped: false,
        // Seen through other objects: a selected part inside an assembly stays findable.
        depthTest: false,
        transparent: true,
      }),
  );

  constructor(private readonly graph: SceneGraph) {
    this.root.name = 'selection';
    this.root.renderOrder = 10;
  }

  /** Rebuilds the highlight for `ids` (primary last). Call after every graph sync too. */
  set(ids: readonly string[]): void {
    this.#clear();
    ids.forEach((id, i) => {
      if (this.graph.object(id) === undefined) return;
      const bounds = new THREE.Box3();
      const box = new THREE.Box3Helper(bounds);
      box.material = this.#boxMaterials[i === ids.length - 1 ? 0 : 1];
      box.renderOrder = 10;
      this.root.add(box);
      const mesh = this.graph.mesh(id);
      let wire: THREE.Mesh | null = null;
      if (mesh !== undefined && mesh.material instanceof THREE.MeshPhongMaterial) {
        wire = new THREE.Mesh(mesh.geometry, this.#wireMaterial);
        wire.matrixAutoUpdate = false;
        wire.renderOrder = 5;
        mesh.add(wire);
      }
      this.#items.push({ id, box, bounds, wire });
    });
    this.update();
  }

  /** Follows the current poses (call after applying them). */
  update(): void {
    for (const item of this.#items) {
      this.graph.bounds(item.id, item.bounds);
      item.box.visible = !item.bounds.isEmpty();
      if (item.box.visible) {
        // A flat plane or a zero-size part still gets a visible box.
        item.bounds.expandByScalar(0.01);
      }
    }
  }

  #clear(): void {
    for (const item of this.#items) {
      item.box.removeFromParent();
      item.box.geometry.dispose();
      item.wire?.removeFromParent();
    }
    this.#items = [];
  }

  dispose(): void {
    this.#clear();
    this.#wireMaterial.dispose();
    for (const m of this.#boxMaterials) m.dispose();
  }
}
