// The floor grid (XZ plane, y = 0), Blender-like: thin lines every unit,
// slightly stronger every 5, the X axis in red and the Z axis in blue, all
// fading out with distance from the origin so the grid has no hard edge.
// The fade is baked into per-vertex alpha of short segments (no shader).

import * as THREE from 'three';

/** Half the grid's extent in scene units. */
const HALF_EXTENT = 20;
const MAJOR_EVERY = 5;

const MINOR = new THREE.Color(0x2c313b);
const MAJOR = new THREE.Color(0x3a404c);
const AXIS_X = new THREE.Color(0x9a4444);
const AXIS_Z = new THREE.Color(0x3d6a9c);

/** Opacity at distance `d` from the origin: 1 near the middle, 0 at the edge. */
function fade(d: number): number {
  const t = Math.min(1, d / HALF_EXTENT);
  return (1 - t * t) ** 2;
}

export function buildGrid(): THREE.Group {
  const positions: number[] = [];
  const colors: number[] = [];
  const push = (x: number, z: number, c: THREE.Color, strength: number): void => {
    positions.push(x, 0, z);
    colors.push(c.r, c.g, c.b, fade(Math.hypot(x, z)) * strength);
  };
  for (let i = -HALF_EXTENT; i <= HALF_EXTENT; i++) {
    const major = i % MAJOR_EVERY === 0;
    for (let j = -HALF_EXTENT; j < HALF_EXTENT; j++) {
      // Line x = i along Z (the Z axis when i = 0), then line z = i along X.
      const cz = i === 0 ? AXIS_Z : major ? MAJOR : MINOR;
      push(i, j, cz, i === 0 ? 1 : 0.9);
      push(i, j + 1, cz, i === 0 ? 1 : 0.9);
      const cx = i === 0 ? AXIS_X : major ? MAJOR : MINOR;
      push(j, i, cx, i === 0 ? 1 : 0.9);
      push(j + 1, i, cx, i === 0 ? 1 : 0.9);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 4));
  // Blended, yet in three's OPAQUE pass (transparent: false + custom blending)
  // with renderOrder −1: drawn first and without writing depth, so every
  // model, even a floor plane lying exactly at y = 0, covers it cleanly
  // instead of z-fighting with it.
  const material = new THREE.LineBasicMaterial({
    vertexColors: true,
    transparent: false,
    blending: THREE.CustomBlending,
    blendSrc: THREE.SrcAlphaFactor,
    blendDst: THREE.OneMinusSrcAlphaFactor,
    depthWrite: false,
    toneMapped: false,
  });
  const lines = new THREE.LineSegments(geometry, material);
  lines.name = 'grid';
  lines.renderOrder = -1;
  lines.raycast = () => {};

  const group = new THREE.Group();
  group.name = 'grid';
  group.add(lines);
  return group;
}

export function disposeGrid(grid: THREE.Object3D): void {
  grid.traverse((o) => {
    if (o instanceof THREE.LineSegments) {
      o.geometry.dispose();
      (o.material as THREE.Material).dispose();
    }
  });
}
