// Building blocks for the sample scenes (scripts/make-samples.ts): colours,
// materials, node factories that key frame 0, light aiming, and 4×4 matrices
// for world positions.

import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  type LightKind,
  type LightNode,
  type Material,
  type MeshNode,
  type NodeState,
  type Primitive,
  ROOT_ID,
  type Scene,
  type SceneNode,
  type Vec3,
} from '../../src/scene/index.ts';

/** sRGB hex ('#f28c28') → linear RGB in [0, 1]. */
export function srgb(hex: string): [number, number, number] {
  const n = Number.parseInt(hex.slice(1), 16);
  const channel = (c: number) => {
    const v = c / 255;
    const linear = v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
    return Math.round(linear * 1e4) / 1e4;
  };
  return [channel((n >> 16) & 255), channel((n >> 8) & 255), channel(n & 255)];
}

export function material(hex: string, shininess = 40, specular = 0.3): Material {
  return {
    color: srgb(hex),
    ambient: [0, 0, 0],
    specular: [specular, specular, specular],
    shininess,
    opacity: 1,
  };
}

export const round = (x: number, digits = 4) => Math.round(x * 10 ** digits) / 10 ** digits || 0;
export const roundVec = (v: readonly number[]) => v.map((x) => round(x)) as Vec3;

/** Sets (or merges into) a node's key at `frame`, values rounded to 4 decimals. */
export function key(node: SceneNode, frame: number, state: Partial<NodeState>): void {
  const rounded: Partial<NodeState> = {};
  for (const [channel, value] of Object.entries(state)) {
    (rounded as Record<string, unknown>)[channel] =
      typeof value === 'number' ? round(value) : roundVec(value as number[]);
  }
  const existing = node.keys.find((k) => k.frame === frame);
  if (existing) Object.assign(existing, rounded);
  else {
    node.keys.push({ frame, ...rounded });
    node.keys.sort((a, b) => a.frame - b.frame);
  }
}

export function group(
  scene: Scene,
  parent: SceneNode | string,
  name: string,
  at: Vec3 = [0, 0, 0],
) {
  const node = createGroup(scene, name);
  node.keys[0].translation = [...at];
  addNode(scene, typeof parent === 'string' ? parent : parent.id, node);
  return node;
}

export function mesh(
  scene: Scene,
  parent: SceneNode | string,
  name: string,
  primitive: Primitive,
  mat: Material,
  at: Vec3 = [0, 0, 0],
  rotation: Vec3 = [0, 0, 0],
): MeshNode {
  const node = createMesh(scene, primitive, name);
  node.material = mat;
  node.keys[0].translation = [...at];
  node.keys[0].rotation = [...rotation];
  addNode(scene, typeof parent === 'string' ? parent : parent.id, node);
  return node;
}

export function light(
  scene: Scene,
  kind: LightKind,
  name: string,
  state: Partial<NodeState>,
  params: Partial<LightNode['light']> = {},
): LightNode {
  const node = createLight(scene, kind, name);
  Object.assign(node.light, params);
  Object.assign(node.keys[0], state);
  addNode(scene, ROOT_ID, node);
  return node;
}

/** Euler angles [x, y, 0] (degrees) that turn the local −Z axis (where lights shine) toward `to` from `from`. */
export function aim(from: Vec3, to: Vec3): Vec3 {
  const d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const len = Math.hypot(d[0], d[1], d[2]);
  const [dx, dy, dz] = d.map((x) => x / len);
  // R = Ry(yaw)·Rx(pitch) maps (0, 0, −1) to (−cos p·sin y, sin p, −cos p·cos y).
  const pitch = Math.asin(dy);
  const yaw = Math.atan2(-dx, -dz);
  return [round((pitch * 180) / Math.PI, 2), round((yaw * 180) / Math.PI, 2), 0];
}

// 4×4 matrices for world positions: column-major, column vectors, local matrix
// T·Rz·Ry·Rx (the document convention; no scale, which the arm's joints never use).
export type Mat4 = number[];
const identity = (): Mat4 => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
export function multiply(a: Mat4, b: Mat4): Mat4 {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) out[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return out;
}
export function localMatrix(t: Vec3, rotationDeg: Vec3): Mat4 {
  const [ax, ay, az] = rotationDeg.map((d) => (d * Math.PI) / 180);
  const rx = [
    1,
    0,
    0,
    0,
    0,
    Math.cos(ax),
    Math.sin(ax),
    0,
    0,
    -Math.sin(ax),
    Math.cos(ax),
    0,
    0,
    0,
    0,
    1,
  ];
  const ry = [
    Math.cos(ay),
    0,
    -Math.sin(ay),
    0,
    0,
    1,
    0,
    0,
    Math.sin(ay),
    0,
    Math.cos(ay),
    0,
    0,
    0,
    0,
    1,
  ];
  const rz = [
    Math.cos(az),
    Math.sin(az),
    0,
    0,
    -Math.sin(az),
    Math.cos(az),
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    0,
    0,
    1,
  ];
  const tm = identity();
  tm[12] = t[0];
  tm[13] = t[1];
  tm[14] = t[2];
  return multiply(tm, multiply(rz, multiply(ry, rx)));
}
export const applyPoint = (m: Mat4, p: Vec3): Vec3 => [
  m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
  m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
  m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
];
