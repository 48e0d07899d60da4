// Shared by the scene I/O tests (format, bad-input, schema, samples, legacy).

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect } from 'vitest';
import {
  evaluateScene,
  type Quat,
  type Scene,
  SceneFormatError,
  type SceneNode,
  type Vec3,
  walkNodes,
} from '../../../src/scene/index.ts';

export const REPO = resolve(__dirname, '../../..');
export const SCENES_DIR = resolve(REPO, 'scenes');
export const SAMPLE_FILES = ['robot-arm.json', 'pendulum-chain.json', 'light-show.json'];

export function readSample(file: string): string {
  return readFileSync(resolve(SCENES_DIR, file), 'utf8');
}

/** Parsed JSON that tests poke at freely (deep property access without casts). */
// biome-ignore lint/suspicious/noExplicitAny: test fixtures are edited field by field
export type LooseFile = Record<string, any>;

/** A small valid scene file (as parsed JSON): a root group with one box child. */
export function validFile(): LooseFile {
  return {
    format: 'keyframe-editor-scene',
    version: 1,
    name: 'Test',
    fps: 30,
    endFrame: 100,
    interpolation: 'linear',
    root: {
      id: 'root',
      name: 'Root',
      type: 'group',
      keys: [{ frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] }],
      children: [
        {
          id: 'box',
          name: 'Box',
          type: 'mesh',
          primitive: { kind: 'box', width: 1, height: 2, depth: 3 },
          material: {
            color: [0.5, 0.5, 0.5],
            ambient: [0, 0, 0],
            specular: [1, 1, 1],
            shininess: 40,
            opacity: 1,
          },
          keys: [
            { frame: 0, translation: [1, 2, 3], rotation: [0, 45, 0], scale: [1, 1, 1] },
            { frame: 10, rotation: [0, 90, 0] },
          ],
          children: [],
        },
      ],
    },
  };
}

/** Runs `fn`, expects a SceneFormatError whose message contains every fragment; returns it. */
export function expectFormatError(fn: () => unknown, ...fragments: string[]): SceneFormatError {
  let caught: unknown;
  try {
    fn();
  } catch (error) {
    caught = error;
  }
  expect(caught, 'expected a SceneFormatError to be thrown').toBeInstanceOf(SceneFormatError);
  const error = caught as SceneFormatError;
  expect(error.name).toBe('SceneFormatError');
  for (const fragment of fragments) expect(error.message).toContain(fragment);
  expect(error.problems.length).toBeGreaterThan(0);
  return error;
}

export function byName(scene: Scene, name: string): SceneNode {
  const found = walkNodes(scene).filter((n) => n.name === name);
  expect(found, `exactly one node named ${name}`).toHaveLength(1);
  return found[0];
}

export function parentOf(scene: Scene, node: SceneNode): SceneNode | undefined {
  return walkNodes(scene).find((n) => n.children.includes(node));
}

// Independent rotation maths (not src/anim), so tests check the document's
// convention: R = Rz·Ry·Rx from Euler degrees, q = qz·qy·qx, stored x, y, z, w.

function quatMul(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export function quatFromEulerDeg([x, y, z]: Vec3): Quat {
  const h = Math.PI / 360;
  const qx: Quat = [Math.sin(x * h), 0, 0, Math.cos(x * h)];
  const qy: Quat = [0, Math.sin(y * h), 0, Math.cos(y * h)];
  const qz: Quat = [0, 0, Math.sin(z * h), Math.cos(z * h)];
  return quatMul(qz, quatMul(qy, qx));
}

/** q and −q are the same rotation: compares up to sign. */
export function expectSameRotation(actual: readonly number[], expected: Quat, digits = 6): void {
  const dot = actual.reduce((s, v, i) => s + v * expected[i], 0);
  const sign = dot < 0 ? -1 : 1;
  for (let i = 0; i < 4; i++) expect(actual[i] * sign).toBeCloseTo(expected[i], digits);
}

export function rotate(q: Quat, v: Vec3): Vec3 {
  const [x, y, z, w] = quatMul(quatMul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  void w;
  return [x, y, z];
}

/** World position of `point` (local to node `id`) at `frame`, composed from evaluateScene's local poses. */
export function worldPoint(scene: Scene, id: string, frame: number, point: Vec3 = [0, 0, 0]): Vec3 {
  const poses = evaluateScene(scene, frame);
  const chain: SceneNode[] = [];
  const find = (node: SceneNode, path: SceneNode[]): boolean => {
    if (node.id === id) {
      chain.push(...path, node);
      return true;
    }
    return node.children.some((c) => find(c, [...path, node]));
  };
  expect(find(scene.root, []), `node ${id} exists`).toBe(true);
  let p: Vec3 = [...point];
  for (let i = chain.length - 1; i >= 0; i--) {
    const pose = poses.get(chain[i].id)!;
    const scaled: Vec3 = [p[0] * pose.scale[0], p[1] * pose.scale[1], p[2] * pose.scale[2]];
    const r = rotate(pose.quaternion, scaled);
    p = [r[0] + pose.translation[0], r[1] + pose.translation[1], r[2] + pose.translation[2]];
  }
  return p;
}

export function expectVecClose(actual: readonly number[], expected: readonly number[], digits = 6) {
  expect(actual).toHaveLength(expected.length);
  for (let i = 0; i < expected.length; i++) expect(actual[i]).toBeCloseTo(expected[i], digits);
}
