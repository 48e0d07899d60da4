import { describe, expect, it } from 'vitest';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  evaluateNode,
  evaluateScene,
  type Key,
  type Quat,
  type SceneNode,
  stateAt,
} from '../../../src/scene/index.ts';

function nodeWithKeys(keys: Key[]): SceneNode {
  const node = createGroup(createScene());
  const identity = { translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] };
  node.keys = keys.map((k) => (k.frame === 0 ? { ...identity, ...k } : k)) as Key[];
  return node;
}

const rad = (deg: number) => (deg * Math.PI) / 180;
const aboutX = (deg: number): Quat => [Math.sin(rad(deg) / 2), 0, 0, Math.cos(rad(deg) / 2)];
const aboutZ = (deg: number): Quat => [0, 0, Math.sin(rad(deg) / 2), Math.cos(rad(deg) / 2)];

/** q and p are the same rotation (q = ±p) and q is unit length. */
function expectSameRotation(q: readonly number[], p: readonly number[]): void {
  expect(q.every(Number.isFinite)).toBe(true);
  expect(Math.hypot(...q)).toBeCloseTo(1, 12);
  const dot = q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3];
  expect(Math.abs(dot)).toBeCloseTo(1, 10);
}

function expectVec(actual: readonly number[], expected: readonly number[], digits = 10): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((v, i) => {
    expect(v).toBeCloseTo(expected[i], digits);
  });
}

describe('linear', () => {
  const node = nodeWithKeys([
    { frame: 0, translation: [0, 0, 0], scale: [1, 1, 1] },
    { frame: 10, translation: [10, 20, -30], scale: [3, 1, 0] },
  ]);

  it('interpolates at fractional frames', () => {
    const pose = evaluateNode(node, 2.5, 'linear');
    expectVec(pose.translation, [2.5, 5, -7.5]);
    expectVec(pose.scale, [1.5, 1, 0.75]);
  });

  it('holds the first value before and the last after the keys', () => {
    expect(evaluateNode(node, -5, 'linear').translation).toEqual([0, 0, 0]);
    expect(evaluateNode(node, 1000.5, 'linear').translation).toEqual([10, 20, -30]);
    expect(evaluateNode(node, 10, 'catmull-rom').scale).toEqual([3, 1, 0]);
  });

  it('rejects a non-finite frame', () => {
    expect(() => evaluateNode(node, Number.NaN, 'linear')).toThrow(RangeError);
  });
});

describe('Catmull-Rom', () => {
  // Uniform Catmull-Rom: p(t) = ½(2p1 + (p2−p0)t + (2p0−5p1+4p2−p3)t² + (3p1−p0−3p2+p3)t³).
  it('duplicates the end keys where a neighbour is missing', () => {
    const node = nodeWithKeys([
      { frame: 0, translation: [0, 0, 0] },
      { frame: 10, translation: [10, 0, 0] },
      { frame: 20, translation: [30, 0, 0] },
    ]);
    // First segment: p0 = p1 = 0, p2 = 10, p3 = 30, t = ½ → ½(0 + 5 + 10/4 + 0) = 3.75.
    expect(evaluateNode(node, 5, 'catmull-rom').translation[0]).toBeCloseTo(3.75, 12);
    // Last segment: p0 = 0, p1 = 10, p2 = p3 = 30, t = ½ → ½(20 + 15 + 40/4 − 30/8) = 20.625.
    expect(evaluateNode(node, 15, 'catmull-rom').translation[0]).toBeCloseTo(20.625, 12);
    expect(evaluateNode(node, 10, 'catmull-rom').translation[0]).toBe(10);
  });

  it('with two keys eases between them', () => {
    const node = nodeWithKeys([
      { frame: 0, scale: [0, 0, 0] },
      { frame: 8, scale: [8, -8, 4] },
    ]);
    // p0 = p1 = a, p2 = p3 = b → a + (b − a)(t/2 + 3t²/2 − t³); t = ¼ → 0.203125.
    expectVec(evaluateNode(node, 2, 'catmull-rom').scale, [1.625, -1.625, 0.8125], 12);
    expectVec(evaluateNode(node, 4, 'catmull-rom').scale, [4, -4, 2], 12);
  });
});

describe('rotation', () => {
  it('slerps between keys (the same in both modes)', () => {
    const node = nodeWithKeys([{ frame: 0 }, { frame: 30, rotation: [0, 0, 90] }]);
    for (const mode of ['linear', 'catmull-rom'] as const) {
      const pose = evaluateNode(node, 10, mode);
      expectSameRotation(pose.quaternion, aboutZ(30));
      expectVec(pose.rotation, [0, 0, 30]);
    }
  });

  it('is a valid unit rotation halfway between keys 180° apart', () => {
    const node = nodeWithKeys([{ frame: 0 }, { frame: 10, rotation: [180, 0, 0] }]);
    const pose = evaluateNode(node, 5, 'linear');
    expectSameRotation(pose.quaternion, aboutX(90));
    expectVec(pose.rotation, [90, 0, 0]);
    const quarter = evaluateNode(node, 2.5, 'catmull-rom');
    expectSameRotation(quarter.quaternion, aboutX(45));
  });

  it('returns the key’s own Euler angles on a rotation key, and takes the short way between', () => {
    const node = nodeWithKeys([
      { frame: 0 },
      { frame: 10, rotation: [200, 0, 0] },
      { frame: 20, rotation: [0, 0, 0] },
    ]);
    expect(evaluateNode(node, 10, 'linear').rotation).toEqual([200, 0, 0]);
    expectSameRotation(evaluateNode(node, 10, 'linear').quaternion, aboutX(200));
    // 0° → 200° the short way is 0° → −160°, so halfway is −80°.
    const mid = evaluateNode(node, 5, 'linear');
    expectSameRotation(mid.quaternion, aboutX(-80));
    expectVec(mid.rotation, [-80, 0, 0]);
  });

  it('holds the key’s own Euler angles outside the keyed range', () => {
    const node = nodeWithKeys([{ frame: 0, rotation: [0, 0, 270] }]);
    expect(evaluateNode(node, -2, 'linear').rotation).toEqual([0, 0, 270]);
    expect(evaluateNode(node, 99.5, 'linear').rotation).toEqual([0, 0, 270]);
    expectSameRotation(evaluateNode(node, 99.5, 'linear').quaternion, aboutZ(270));
  });
});

describe('channels keyed on different frames', () => {
  // rotation keyed at 0 and 20; translation at 0, 10 and 30.
  const node = nodeWithKeys([
    { frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0] },
    { frame: 10, translation: [10, 0, 0] },
    { frame: 20, rotation: [0, 0, 60] },
    { frame: 30, translation: [30, 0, 0] },
  ]);

  it('each channel interpolates over the keys that carry it', () => {
    const at10 = evaluateNode(node, 10, 'linear');
    expect(at10.translation).toEqual([10, 0, 0]);
    expectVec(at10.rotation, [0, 0, 30]); // halfway 0 → 20, the key at 10 has no rotation
    const at20 = evaluateNode(node, 20, 'linear');
    expectVec(at20.translation, [20, 0, 0]); // halfway 10 → 30
    expect(at20.rotation).toEqual([0, 0, 60]);
    const at25 = evaluateNode(node, 25, 'linear');
    expectVec(at25.rotation, [0, 0, 60]);
    expectVec(at25.translation, [25, 0, 0]);
    expect(at25.scale).toEqual([1, 1, 1]);
  });
});

describe('lights and scenes', () => {
  it('evaluates colour and intensity for lights only', () => {
    const scene = createScene();
    const light = createLight(scene, 'point');
    light.keys.push({ frame: 4, color: [0, 0.5, 1], intensity: 3 });
    const mesh = createMesh(scene, 'box');
    addNode(scene, 'root', light);
    addNode(scene, 'root', mesh);
    const pose = evaluateNode(light, 1, 'linear');
    expectVec(pose.color!, [0.75, 0.875, 1]);
    expect(pose.intensity).toBeCloseTo(1.5, 12);
    const meshPose = evaluateNode(mesh, 1, 'linear');
    expect(meshPose.color).toBeUndefined();
    expect(meshPose.intensity).toBeUndefined();
    const state = stateAt(light, 2, 'linear');
    expect(state).toEqual({
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
      color: [0.5, 0.75, 1],
      intensity: 2,
    });
  });

  it('evaluateScene gives every node by id, with the scene interpolation by default', () => {
    const scene = createScene({ interpolation: 'catmull-rom' });
    const box = createMesh(scene, 'box');
    box.keys.push({ frame: 10, translation: [10, 0, 0] }, { frame: 20, translation: [30, 0, 0] });
    addNode(scene, 'root', box);
    const poses = evaluateScene(scene, 5);
    expect([...poses.keys()]).toEqual(['root', 'box']);
    expect(poses.get('box')!.translation[0]).toBeCloseTo(3.75, 12);
    expect(evaluateScene(scene, 5, 'linear').get('box')!.translation[0]).toBeCloseTo(5, 12);
    expect(poses.get('root')).toEqual({
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      quaternion: [0, 0, 0, 1],
      scale: [1, 1, 1],
    });
  });
});
