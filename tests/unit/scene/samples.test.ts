// The sample scenes in scenes/: valid, canonical, and animated the way their
// README entry says.

import { describe, expect, it } from 'vitest';
import {
  evaluateNode,
  evaluateScene,
  keyframeList,
  type LightNode,
  type MeshNode,
  parseScene,
  type Scene,
  type SceneNode,
  serializeScene,
  walkNodes,
} from '../../../src/scene/index.ts';
import {
  byName,
  expectVecClose,
  parentOf,
  readSample,
  SAMPLE_FILES,
  worldPoint,
} from './io-helpers.ts';

function load(file: string): Scene {
  const warnings: string[] = [];
  const scene = parseScene(readSample(file), { onWarning: (w) => warnings.push(w) });
  expect(warnings).toEqual([]);
  return scene;
}

/** min and max of one component of a channel over frames 0..endFrame (every 2nd frame). */
function range(scene: Scene, node: SceneNode, read: (pose: ReturnType<typeof poseOf>) => number) {
  let min = Number.POSITIVE_INFINITY;
  let max = Number.NEGATIVE_INFINITY;
  for (let f = 0; f <= scene.endFrame; f += 2) {
    const v = read(poseOf(scene, node, f));
    min = Math.min(min, v);
    max = Math.max(max, v);
  }
  return max - min;
}

function poseOf(scene: Scene, node: SceneNode, frame: number) {
  return evaluateNode(node, frame, scene.interpolation);
}

describe.each(SAMPLE_FILES)('%s', (file) => {
  it('loads without warnings, is written canonically, and every pose is finite', () => {
    const scene = load(file);
    expect(serializeScene(scene)).toBe(readSample(file));
    expect(scene.fps).toBe(30);
    for (const frame of [0, 17, scene.endFrame]) {
      for (const pose of evaluateScene(scene, frame).values()) {
        for (const v of [...pose.translation, ...pose.quaternion, ...pose.scale]) {
          expect(Number.isFinite(v)).toBe(true);
        }
      }
    }
  });
});

describe('robot-arm.json', () => {
  const scene = load('robot-arm.json');
  const [base, shoulder, elbow, wrist] = ['Base', 'Shoulder', 'Elbow', 'Wrist'].map((n) =>
    byName(scene, n),
  );
  const fingers = ['Left Finger', 'Right Finger'].map((n) => byName(scene, n));

  it('is a 240-frame, 30 fps scene with at least 5 keyframes', () => {
    expect(scene.endFrame).toBe(240);
    expect(keyframeList(scene).length).toBeGreaterThanOrEqual(5);
  });

  it('nests base → shoulder → elbow → wrist → two fingers', () => {
    expect(parentOf(scene, base)).toBe(scene.root);
    expect(parentOf(scene, shoulder)).toBe(base);
    expect(parentOf(scene, elbow)).toBe(shoulder);
    expect(parentOf(scene, wrist)).toBe(elbow);
    for (const finger of fingers) expect(parentOf(scene, finger)).toBe(wrist);
  });

  it('puts each joint at the end of the previous segment (pivots at the joints)', () => {
    // The elbow sits at the top of the upper arm: the arm mesh's far end.
    const upperArm = byName(scene, 'Upper Arm') as MeshNode;
    const forearm = byName(scene, 'Forearm') as MeshNode;
    expect(parentOf(scene, upperArm)).toBe(shoulder);
    expect(parentOf(scene, forearm)).toBe(elbow);
    if (upperArm.primitive.kind !== 'box' || forearm.primitive.kind !== 'box')
      throw new Error('boxes');
    expect(elbow.keys[0].translation).toEqual([0, upperArm.primitive.height, 0]);
    expect(wrist.keys[0].translation).toEqual([0, forearm.primitive.height, 0]);
    expect(upperArm.keys[0].translation).toEqual([0, upperArm.primitive.height / 2, 0]);
  });

  it('uses every degree of freedom: base yaw, shoulder and elbow pitch, wrist roll, fingers', () => {
    expect(range(scene, base, (p) => p.rotation[1])).toBeGreaterThan(90);
    expect(range(scene, shoulder, (p) => p.rotation[2])).toBeGreaterThan(30);
    expect(range(scene, elbow, (p) => p.rotation[2])).toBeGreaterThan(30);
    expect(range(scene, wrist, (p) => p.rotation[1])).toBeGreaterThan(45);
    for (const finger of fingers)
      expect(range(scene, finger, (p) => p.translation[0])).toBeGreaterThan(0.05);
  });

  it('closes the gripper on the ball and opens it again', () => {
    const gap = (frame: number) =>
      poseOf(scene, fingers[1], frame).translation[0] -
      poseOf(scene, fingers[0], frame).translation[0];
    expect(gap(60)).toBeLessThan(gap(50));
    expect(gap(100)).toBeCloseTo(gap(60), 6);
    expect(gap(170)).toBeGreaterThan(gap(100));
  });

  it('hands the ball over where the gripper is: carried ball and pedestal balls coincide at the swaps', () => {
    const carried = byName(scene, 'Carried Ball');
    const onA = byName(scene, 'Ball on A');
    const onB = byName(scene, 'Ball on B');
    expectVecClose(worldPoint(scene, carried.id, 60), worldPoint(scene, onA.id, 59), 4);
    expectVecClose(worldPoint(scene, carried.id, 59), worldPoint(scene, onA.id, 59), 4);
    expectVecClose(worldPoint(scene, carried.id, 145), worldPoint(scene, onB.id, 146), 4);
    expectVecClose(worldPoint(scene, carried.id, 146), worldPoint(scene, onB.id, 146), 4);
    // Shown and hidden in turn.
    expect(poseOf(scene, onA, 30).scale[0]).toBe(1);
    expect(poseOf(scene, carried, 30).scale[0]).toBeLessThan(0.01);
    expect(poseOf(scene, carried, 100).scale[0]).toBe(1);
    expect(poseOf(scene, onA, 100).scale[0]).toBeLessThan(0.01);
    expect(poseOf(scene, onB, 200).scale[0]).toBe(1);
    // The ball sits on its pedestal, above the ground.
    expect(worldPoint(scene, onA.id, 0)[1]).toBeGreaterThan(0.3);
  });

  it('has a ground plane and lights', () => {
    const ground = byName(scene, 'Ground') as MeshNode;
    expect(ground.primitive.kind).toBe('plane');
    const lights = walkNodes(scene).filter((n): n is LightNode => n.type === 'light');
    expect(lights.length).toBeGreaterThanOrEqual(2);
  });

  it('keeps the gripper above the ground all the time', () => {
    for (let f = 0; f <= 240; f += 3) {
      for (const finger of fingers)
        expect(worldPoint(scene, finger.id, f, [0, 0.36, 0])[1]).toBeGreaterThan(0.2);
    }
  });
});

describe('pendulum-chain.json', () => {
  const scene = load('pendulum-chain.json');
  const joints = walkNodes(scene).filter((n) => /^Joint \d$/.test(n.name));

  it('is a chain of at least 4 links, each hanging from the previous', () => {
    expect(joints.length).toBeGreaterThanOrEqual(4);
    for (let i = 1; i < joints.length; i++) expect(parentOf(scene, joints[i])).toBe(joints[i - 1]);
    expect(byName(scene, 'Bob')).toBeDefined();
  });

  it('sways: every joint swings, out of phase with its neighbour', () => {
    for (const joint of joints)
      expect(range(scene, joint, (p) => p.rotation[2])).toBeGreaterThan(10);
    const at = (joint: SceneNode, f: number) => poseOf(scene, joint, f).rotation[2];
    const lagging = [10, 30, 50].some((f) => Math.abs(at(joints[0], f) - at(joints[1], f)) > 3);
    expect(lagging).toBe(true);
  });
});

describe('light-show.json', () => {
  const scene = load('light-show.json');
  const lights = walkNodes(scene).filter((n): n is LightNode => n.type === 'light');

  it('has point, spot and directional lights lighting some meshes', () => {
    const kinds = new Set(lights.map((l) => l.light.kind));
    for (const kind of ['point', 'spot', 'directional'] as const)
      expect(kinds.has(kind)).toBe(true);
    expect(walkNodes(scene).filter((n) => n.type === 'mesh').length).toBeGreaterThanOrEqual(3);
  });

  it('changes the colour and intensity of its lights over time', () => {
    const animated = lights.filter((light) => {
      const colourRange = Math.max(
        ...[0, 1, 2].map((c) => range(scene, light, (p) => p.color![c])),
      );
      const intensityRange = range(scene, light, (p) => p.intensity!);
      return colourRange > 0.2 && intensityRange > 0.2;
    });
    expect(animated.length).toBeGreaterThanOrEqual(3);
  });
});
