// The geometry of the document's mesh primitives as three.js BufferGeometry:
// the one description that the viewport draws and the glTF exporter writes.
// Pure (three.js core only, no renderer, no DOM), so it runs in Node.
//
// Orientation follows src/scene/types.ts: cylinder and cone along +Y, torus
// ring in the XY plane (three's TorusGeometry already is), plane in XZ facing
// +Y (three's PlaneGeometry lies in XY: rotated), teapot up +Y with its spout
// toward +X, scaled to the original modeler's box (see TEAPOT_BOX).

import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import type { Primitive } from '../scene/index.ts';

/** Segments for round primitives: smooth under the default camera, cheap for SwiftShader. */
const RADIAL_SEGMENTS = 32;
const TEAPOT_SEGMENTS = 10;

/**
 * The original modeler's teapot, per unit of `size` (half-width in X):
 * x ∈ [−1, 1], y ∈ [−0.512, 0.512], z ∈ [−0.622, 0.622] (cs4621 FORMAT.md).
 * three's teapot has nearly these proportions but is off-centre in X (the
 * spout is longer than the handle) and 4 % flatter, so it is fitted per axis.
 */
const TEAPOT_BOX = new THREE.Vector3(1, 0.512, 0.622);

/** The edge of the wire box drawn for a primitive we cannot build: the original's unit cube [−1, 1]³. */
export const PLACEHOLDER_SIZE = 2;

/** A string that is equal for primitives that build the same geometry. */
export function primitiveKey(primitive: Primitive): string {
  switch (primitive.kind) {
    case 'box':
      return `box:${primitive.width}:${primitive.height}:${primitive.depth}`;
    case 'sphere':
      return `sphere:${primitive.radius}`;
    case 'cylinder':
      return `cylinder:${primitive.radiusTop}:${primitive.radiusBottom}:${primitive.height}`;
    case 'cone':
      return `cone:${primitive.radius}:${primitive.height}`;
    case 'torus':
      return `torus:${primitive.radius}:${primitive.tube}`;
    case 'plane':
      return `plane:${primitive.width}:${primitive.height}`;
    case 'teapot':
      return `teapot:${primitive.size}`;
    case 'placeholder':
      // Every placeholder is the same wire box whatever it stood for.
      return 'placeholder';
    case 'model':
      // The view draws the asset's own meshes; this box only stands in for them.
      return 'placeholder';
    default:
      throw new TypeError(`Unknown primitive '${String(primitive satisfies never as unknown)}'`);
  }
}

/** A size usable by three.js: positive and finite (a zero-size box still needs a valid bounding sphere). */
function len(value: number): number {
  return Number.isFinite(value) && value > 1e-6 ? value : 1e-6;
}

function buildTeapot(size: number): THREE.BufferGeometry {
  const geometry = new TeapotGeometry(1, TEAPOT_SEGMENTS);
  geometry.computeBoundingBox();
  const box = geometry.boundingBox!;
  const centre = box.getCenter(new THREE.Vector3());
  const extent = box.getSize(new THREE.Vector3()).multiplyScalar(0.5);
  geometry.translate(-centre.x, -centre.y, -centre.z);
  // Non-uniform scale: normals are recomputed below so shading stays right.
  geometry.scale(
    (TEAPOT_BOX.x * size) / extent.x,
    (TEAPOT_BOX.y * size) / extent.y,
    (TEAPOT_BOX.z * size) / extent.z,
  );
  geometry.computeVertexNormals();
  return geometry;
}

/** Builds the (unshared) geometry of a primitive. Placeholders get a solid box: see placeholderEdges. */
export function buildGeometry(primitive: Primitive): THREE.BufferGeometry {
  switch (primitive.kind) {
    case 'box':
      return new THREE.BoxGeometry(
        len(primitive.width),
        len(primitive.height),
        len(primitive.depth),
      );
    case 'sphere':
      return new THREE.SphereGeometry(len(primitive.radius), RADIAL_SEGMENTS, RADIAL_SEGMENTS / 2);
    case 'cylinder':
      return new THREE.CylinderGeometry(
        Math.max(0, primitive.radiusTop),
        Math.max(0, primitive.radiusBottom),
        len(primitive.height),
        RADIAL_SEGMENTS,
      );
    case 'cone':
      return new THREE.ConeGeometry(len(primitive.radius), len(primitive.height), RADIAL_SEGMENTS);
    case 'torus':
      return new THREE.TorusGeometry(
        len(primitive.radius),
        len(primitive.tube),
        RADIAL_SEGMENTS / 2,
        RADIAL_SEGMENTS * 2,
      );
    case 'plane':
      // XY facing +Z -> XZ facing +Y; PlaneGeometry's `height` ends up along Z.
      return new THREE.PlaneGeometry(len(primitive.width), len(primitive.height)).rotateX(
        -Math.PI / 2,
      );
    case 'teapot':
      return buildTeapot(len(primitive.size));
    case 'placeholder':
    case 'model':
      return new THREE.BoxGeometry(PLACEHOLDER_SIZE, PLACEHOLDER_SIZE, PLACEHOLDER_SIZE);
    default:
      throw new TypeError(`Unknown primitive '${String(primitive satisfies never as unknown)}'`);
  }
}

/**
 * Geometries by primitiveKey, shared by every mesh that uses them. `sweep`
 * disposes the ones no mesh asked for since the previous sweep, so the GPU
 * buffers of a deleted or resized primitive are freed after the next rebuild.
 */
/** The 12 edges of the placeholder box [−1, 1]³, as line segments (what the viewport draws for it). */
export function buildPlaceholderEdges(): THREE.BufferGeometry {
  return new THREE.EdgesGeometry(
    new THREE.BoxGeometry(PLACEHOLDER_SIZE, PLACEHOLDER_SIZE, PLACEHOLDER_SIZE),
  );
}
