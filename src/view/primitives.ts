// Geometry for the document's mesh primitives, shared between every mesh with
// the same parameters (a 1000-node scene of unit boxes holds ONE BoxGeometry).
// The geometry itself is built by src/geometry (shared with the glTF exporter).

import type * as THREE from 'three';
import { buildGeometry, buildPlaceholderEdges, primitiveKey } from '../geometry/index.ts';
import type { Primitive } from '../scene/index.ts';

export { buildGeometry };

export class GeometryCache {
  readonly #byKey = new Map<string, THREE.BufferGeometry>();
  readonly #used = new Set<string>();
  #placeholderEdges: THREE.BufferGeometry | undefined;

  get(primitive: Primitive): THREE.BufferGeometry {
    const key = primitiveKey(primitive);
    this.#used.add(key);
    let geometry = this.#byKey.get(key);
    if (geometry === undefined) {
      geometry = buildGeometry(primitive);
      this.#byKey.set(key, geometry);
    }
    return geometry;
  }

  /** The 12 edges of the placeholder box, as line segments. */
  placeholderEdges(): THREE.BufferGeometry {
    this.#placeholderEdges ??= buildPlaceholderEdges();
    return this.#placeholderEdges;
  }

  /** Starts a rebuild: geometries not requested with get() before sweep() are disposed. */
  mark(): void {
    this.#used.clear();
  }

  sweep(): void {
    for (const [key, geometry] of this.#byKey) {
      if (this.#used.has(key)) continue;
      geometry.dispose();
      this.#byKey.delete(key);
    }
  }

  dispose(): void {
    for (const geometry of this.#byKey.values()) geometry.dispose();
    this.#byKey.clear();
    this.#placeholderEdges?.dispose();
  }
}
