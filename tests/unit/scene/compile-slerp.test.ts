// Slerp's edge cases through the compiled path (compileScene → src/anim
// TrackBank → slerpPrepare / slerpApply), the path the viewport plays: the
// same numbers as evaluateScene, bit for bit, and the right rotation.

import { describe, expect, it } from 'vitest';
import { eulerToQuat, slerp } from '../../../src/anim/index.ts';
import {
  addNode,
  compileScene,
  createMesh,
  createScene,
  evaluateScene,
  keyNode,
  POSE_STRIDE,
  type Scene,
  type Vec3,
} from '../../../src/scene/index.ts';

/** A scene with one mesh whose rotation is keyed `from` at frame 0 and `to` at frame 10 (degrees). */
function twoKeyScene(from: Vec3, to: Vec3): Scene {
  const scene = createScene();
  const mesh = createMesh(scene, 'box');
  addNode(scene, 'root', mesh);
  keyNode(mesh, 0, { rotation: from });
  keyNode(mesh, 10, { rotation: to });
  return scene;
}

/** The mesh's compiled quaternion at `frame`. */
function compiledQuat(scene: Scene, frame: number): number[] {
  const out = compileScene(scene).sample(frame, 'linear');
  return Array.from(out.subarray(POSE_STRIDE + 3, POSE_STRIDE + 7));
}

function evaluatedQuat(scene: Scene, frame: number): number[] {
  return [...evaluateScene(scene, frame, 'linear').get(scene.root.children[0].id)!.quaternion];
}

const norm = (q: readonly number[]) => Math.hypot(q[0], q[1], q[2], q[3]);

/** Frames at and between the keys, including t just after 0 and just before 1. */
const FRAMES = [0, 1e-12, 0.5, 2.5, 5, 7.5, 10 - 1e-12, 10];

describe('compileScene: slerp edge cases', () => {
  it('a = −b (0° and 360° about X: the same rotation) holds the identity, no NaN', () => {
    const scene = twoKeyScene([0, 0, 0], [360, 0, 0]);
    for (const frame of FRAMES) {
      const q = compiledQuat(scene, frame);
      expect(q).toEqual(evaluatedQuat(scene, frame));
      // Up to sign: the hemisphere-aligned key is −(0, 0, 0, −1).
      expect(Math.abs(q[3])).toBe(1);
      expect(Math.abs(q[0]) + Math.abs(q[1]) + Math.abs(q[2])).toBe(0);
    }
  });

  it('180° apart (4-D angle 90°) passes through the 90° rotation halfway, unit throughout', () => {
    const scene = twoKeyScene([0, 0, 0], [180, 0, 0]);
    for (const frame of FRAMES) {
      const q = compiledQuat(scene, frame);
      expect(q).toEqual(evaluatedQuat(scene, frame));
      expect(Math.abs(norm(q) - 1)).toBeLessThanOrEqual(2e-16);
      // A rotation about X by 180°·t: (sin(90°·t), 0, 0, cos(90°·t)).
      const half = (Math.PI / 2) * (frame / 10);
      expect(Math.abs(q[0] - Math.sin(half))).toBeLessThanOrEqual(2e-16);
      expect(Math.abs(q[3] - Math.cos(half))).toBeLessThanOrEqual(2e-16);
      expect(q[1]).toBe(0);
      expect(q[2]).toBe(0);
    }
    expect(compiledQuat(scene, 5)[0]).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('t = 0 and t = 1 give exactly the key quaternions; just inside, the nearest', () => {
    const from: Vec3 = [30, -40, 75];
    const to: Vec3 = [-100, 20, 170];
    const scene = twoKeyScene(from, to);
    const a = [...eulerToQuat(from)];
    const b = [...eulerToQuat(to)];
    const bAligned =
      a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? b.map((v) => -v) : b;
    expect(compiledQuat(scene, 0)).toEqual(a);
    expect(compiledQuat(scene, -3)).toEqual(a);
    expect(compiledQuat(scene, 10)).toEqual(bAligned);
    expect(compiledQuat(scene, 12)).toEqual(bAligned);
    const nearA = compiledQuat(scene, 1e-9);
    const nearB = compiledQuat(scene, 10 - 1e-9);
    for (let c = 0; c < 4; c++) {
      expect(Math.abs(nearA[c] - a[c])).toBeLessThan(1e-9);
      expect(Math.abs(nearB[c] - bAligned[c])).toBeLessThan(1e-9);
    }
  });

  it('equal keys hold that rotation exactly, with no drift between them', () => {
    const r: Vec3 = [12.5, 77, -140];
    const scene = twoKeyScene(r, r);
    const q = [...eulerToQuat(r)];
    for (const frame of FRAMES) {
      const got = compiledQuat(scene, frame);
      expect(got).toEqual(evaluatedQuat(scene, frame));
      for (let c = 0; c < 4; c++) expect(Math.abs(got[c] - q[c])).toBeLessThanOrEqual(2e-16);
    }
  });

  it('between keys equals src/anim slerp on the stored key quaternions, bit for bit', () => {
    const scene = twoKeyScene([10, 20, 30], [200, -70, 45]);
    const a = eulerToQuat([10, 20, 30]);
    const b = eulerToQuat([200, -70, 45]);
    for (const frame of [0.1, 3, 6.25, 9.9]) {
      expect(compiledQuat(scene, frame)).toEqual([...slerp(a, b, frame / 10)]);
    }
  });

  it('writes into the caller’s buffer, the same object every frame, and reuses its own', () => {
    const compiled = compileScene(twoKeyScene([0, 0, 0], [90, 0, 0]));
    const out = new Float64Array(2 * POSE_STRIDE).fill(7);
    for (const frame of FRAMES) expect(compiled.sample(frame, 'catmull-rom', out)).toBe(out);
    const own = compiled.sample(1, 'linear');
    expect(compiled.sample(2, 'linear')).toBe(own);
    expect(own).not.toBe(out);
  });
});
