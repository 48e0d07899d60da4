// Deterministic benchmark data: the same numbers go to our code and to
// three.js. Values are rounded to float32 (Math.fround) before either side
// sees them, because three.js stores keyframes in Float32Arrays by default;
// that way both sides interpolate exactly the same key values and the linear
// results can be compared to float32 precision.

import { alignQuatHemispheres, eulerToQuat } from '../src/anim/index.ts';
import {
  addNode,
  createGroup,
  createMesh,
  createScene,
  keyNode,
  ROOT_ID,
  type Scene,
  type SceneNode,
  type Vec3,
} from '../src/scene/index.ts';

/** mulberry32: a tiny seeded PRNG, uniform in [0, 1). Good enough for test data, not for anything else. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface TrackData {
  /** Key times in frames: 0, 1, …, K − 1 (exact in float32). */
  times: Float64Array;
  /** K × stride values, already float32-exact. */
  values: Float64Array;
  stride: number;
}

/** Key times 0 … keyCount − 1 (frames). */
function unitTimes(keyCount: number): Float64Array {
  const times = new Float64Array(keyCount);
  for (let i = 0; i < keyCount; i++) times[i] = i;
  return times;
}

/** A vec3 random walk (steps in [−1, 1) per component), like a keyed position. */
export function vec3TrackData(keyCount: number, seed: number): TrackData {
  const random = seededRandom(seed);
  const values = new Float64Array(keyCount * 3);
  let x = 0;
  let y = 0;
  let z = 0;
  for (let i = 0; i < keyCount; i++) {
    x += 2 * random() - 1;
    y += 2 * random() - 1;
    z += 2 * random() - 1;
    values[i * 3] = Math.fround(x);
    values[i * 3 + 1] = Math.fround(y);
    values[i * 3 + 2] = Math.fround(z);
  }
  return { times: unitTimes(keyCount), values, stride: 3 };
}

/**
 * Unit quaternions [x, y, z, w] from an Euler random walk (steps up to ±15°
 * per axis between keys, so consecutive keys are typically 5–25° apart, like
 * hand-keyed rotations), hemisphere-aligned, then rounded to float32.
 */
export function quatTrackData(keyCount: number, seed: number): TrackData {
  const random = seededRandom(seed);
  const values = new Float64Array(keyCount * 4);
  const eulerDeg = [0, 0, 0];
  const q = new Float64Array(4);
  for (let i = 0; i < keyCount; i++) {
    for (let k = 0; k < 3; k++) eulerDeg[k] += 30 * random() - 15;
    values.set(eulerToQuat(eulerDeg, q), i * 4);
  }
  alignQuatHemispheres(values);
  for (let j = 0; j < values.length; j++) values[j] = Math.fround(values[j]);
  return { times: unitTimes(keyCount), values, stride: 4 };
}

/** `count` uniform random times in [0, end), for scrubbing: the same sequence for both sides. */
export function randomTimes(count: number, end: number, seed: number): Float64Array {
  const random = seededRandom(seed);
  const times = new Float64Array(count);
  for (let i = 0; i < count; i++) times[i] = random() * end;
  return times;
}

export interface BenchScene {
  scene: Scene;
  /** Every non-root node, in creation order. */
  nodes: SceneNode[];
  /** The key frames every channel of every non-root node carries. */
  keyFrames: number[];
}

/**
 * `groupCount` groups under the root, each holding `meshesPerGroup` meshes,
 * the first three directly under the group and each later one under the mesh
 * three before it (so depth up to 2 + meshesPerGroup / 3). Every non-root
 * node is keyed at `keyCount` frames 0, step, 2·step, … with translation,
 * rotation (Euler degrees) and scale, all random walks.
 */
export function generateScene(
  groupCount: number,
  meshesPerGroup: number,
  keyCount: number,
  frameStep: number,
  seed: number,
): BenchScene {
  const random = seededRandom(seed);
  const keyFrames: number[] = [];
  for (let k = 0; k < keyCount; k++) keyFrames.push(k * frameStep);
  const scene = createScene({
    name: 'bench',
    fps: 30,
    endFrame: keyFrames[keyFrames.length - 1] + frameStep,
    interpolation: 'linear',
  });
  const nodes: SceneNode[] = [];
  const keyIt = (node: SceneNode) => {
    const t: Vec3 = [0, 0, 0];
    const r: Vec3 = [0, 0, 0];
    const s: Vec3 = [1, 1, 1];
    for (const frame of keyFrames) {
      for (let c = 0; c < 3; c++) {
        t[c] += 2 * random() - 1;
        r[c] += 40 * random() - 20;
        s[c] = 0.5 + random();
      }
      keyNode(node, frame, { translation: [...t], rotation: [...r], scale: [...s] });
    }
    nodes.push(node);
  };
  for (let g = 0; g < groupCount; g++) {
    const group = createGroup(scene, `Group ${g}`);
    addNode(scene, ROOT_ID, group);
    keyIt(group);
    const meshes: SceneNode[] = [];
    for (let m = 0; m < meshesPerGroup; m++) {
      const mesh = createMesh(scene, m % 2 === 0 ? 'box' : 'sphere', `Mesh ${g} ${m}`);
      addNode(scene, m < 3 ? group.id : meshes[m - 3].id, mesh);
      keyIt(mesh);
      meshes.push(mesh);
    }
  }
  return { scene, nodes, keyFrames };
}
