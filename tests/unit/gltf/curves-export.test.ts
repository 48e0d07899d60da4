// Per-key curves on export (keyed-curves.ts): Constant → STEP, Bezier with
// time handles at the thirds → CUBICSPLINE, both exact between frames as
// three.js plays them; eased and Smooth segments and Euler-mode channels are
// sampled at every frame (exact there) and said so in the notes (mixes of
// exact and sampled segments: segment-sampling.test.ts). Validator-clean.

import validator from 'gltf-validator';
import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { exportGlb } from '../../../src/gltf/index.ts';
import {
  addNode,
  type ChannelCurve,
  createMesh,
  createScene,
  type Key,
  ROOT_ID,
  type Scene,
} from '../../../src/scene/index.ts';
import { evaluatedWorldPoses, loadWithThree, objectsById, playerOf, poseError } from './helpers.ts';

const TOLERANCE = 1e-5;

function sceneWith(keys: Key[], rotationMode?: 'euler'): { scene: Scene; id: string } {
  const scene = createScene({ name: 'Curves', fps: 10, endFrame: 30, interpolation: 'linear' });
  const box = createMesh(scene, 'box', 'Box');
  box.keys = keys;
  if (rotationMode) box.rotationMode = rotationMode;
  addNode(scene, ROOT_ID, box);
  return { scene, id: box.id };
}

const T = (x: number, y = 0, z = 0): Pick<Key, 'translation'> => ({ translation: [x, y, z] });
const R = (x: number, y = 0, z = 0): Pick<Key, 'rotation'> => ({ rotation: [x, y, z] });
const rest: Pick<Key, 'translation' | 'rotation' | 'scale'> = {
  translation: [0, 0, 0],
  rotation: [0, 0, 0],
  scale: [1, 1, 1],
};

/** Worst pose error of three.js playing the export against evaluateScene, at `step`-frame steps. */
async function playbackError(scene: Scene, step: number) {
  const { bytes, notes } = await exportGlb(scene);
  const report = await validator.validateBytes(bytes);
  expect(report.issues.messages.filter((m) => m.severity <= 1)).toEqual([]);
  const gltf = await loadWithThree(bytes);
  const player = playerOf(gltf);
  const objects = objectsById(player.root);
  let worst = 0;
  for (let frame = 0; frame <= scene.endFrame; frame += step) {
    player.setTime(frame / scene.fps);
    for (const [id, pose] of evaluatedWorldPoses(scene, frame, scene.interpolation)) {
      const object = objects.get(id)!;
      const error = poseError(
        {
          position: object.getWorldPosition(new THREE.Vector3()),
          quaternion: object.getWorldQuaternion(new THREE.Quaternion()),
          scale: object.getWorldScale(new THREE.Vector3()),
        },
        pose,
      );
      worst = Math.max(worst, error.position, error.rotationRad, error.scale);
    }
  }
  const json = JSON.parse(
    new TextDecoder().decode(
      bytes.subarray(20, 20 + new DataView(bytes.buffer).getUint32(12, true)),
    ),
  );
  const interpolations = (json.animations?.[0]?.samplers ?? []).map(
    (s: { interpolation?: string }) => s.interpolation ?? 'LINEAR',
  );
  return { worst, notes, interpolations };
}

const curve = (c: ChannelCurve) => c;

describe('per-key curves on export', () => {
  test('Constant keys → STEP, exact at every half frame', async () => {
    const constant = { translation: curve({ interpolation: 'constant' }) };
    const { scene } = sceneWith([
      { frame: 0, ...rest, curves: constant },
      { frame: 10, ...T(2), curves: constant },
      { frame: 30, ...T(-1) },
    ]);
    const { worst, notes, interpolations } = await playbackError(scene, 0.5);
    expect(interpolations).toContain('STEP');
    expect(notes).toEqual([]);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });

  test('Bezier keys (auto-clamped and free handles at the thirds) → CUBICSPLINE, exact at every half frame', async () => {
    const auto = { translation: curve({ interpolation: 'bezier' }) };
    const free = {
      translation: curve({
        interpolation: 'bezier',
        handleType: 'free',
        handles: [
          { in: [-10 / 3, 1], out: [20 / 3, -2] },
          { in: [-10 / 3, 0], out: [20 / 3, 0.5] },
          { in: [-10 / 3, 0], out: [20 / 3, 0] },
        ],
      }),
    };
    const { scene } = sceneWith([
      { frame: 0, ...rest, curves: auto },
      { frame: 10, ...T(2, 1), curves: free },
      { frame: 30, ...T(-1, 0.5), curves: auto },
    ]);
    const { worst, notes, interpolations } = await playbackError(scene, 0.5);
    expect(interpolations).toContain('CUBICSPLINE');
    expect(notes).toEqual([]);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });

  test('eased keys are sampled at every frame: exact there, and the notes say so', async () => {
    const eased = { translation: curve({ interpolation: 'linear', easing: 'ease-in-out' }) };
    const { scene } = sceneWith([
      { frame: 0, ...rest, curves: eased },
      { frame: 10, ...T(3), curves: eased },
      { frame: 30, ...T(0) },
    ]);
    const { worst, notes } = await playbackError(scene, 1);
    expect(notes.join(' ')).toMatch(/^2 eased.* segment\(s\) were sampled at every frame/);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });

  test('Constant and Smooth rotations, and an Euler-mode spin, play as evaluated', async () => {
    const constant = { rotation: curve({ interpolation: 'constant' }) };
    const smooth = { rotation: curve({ interpolation: 'smooth' }) };
    const a = sceneWith([
      { frame: 0, ...rest, curves: constant },
      { frame: 10, ...R(90), curves: constant },
      { frame: 30, ...R(0, 45) },
    ]);
    const stepped = await playbackError(a.scene, 0.5);
    expect(stepped.interpolations).toContain('STEP');
    expect(stepped.worst).toBeLessThanOrEqual(TOLERANCE);

    const b = sceneWith([
      { frame: 0, ...rest, curves: smooth },
      { frame: 10, ...R(90), curves: smooth },
      { frame: 20, ...R(90, 90), curves: smooth },
      { frame: 30, ...R(0, 45) },
    ]);
    const smoothed = await playbackError(b.scene, 1);
    expect(smoothed.worst).toBeLessThanOrEqual(TOLERANCE);

    // 0° → 720° in Euler mode spins twice: sampled per frame (no quaternion sampler spins).
    const c = sceneWith(
      [
        { frame: 0, ...rest },
        { frame: 30, ...R(0, 720) },
      ],
      'euler',
    );
    const spun = await playbackError(c.scene, 1);
    expect(spun.notes.join(' ')).toMatch(/sampled at every frame/);
    expect(spun.worst).toBeLessThanOrEqual(TOLERANCE);
  });
});
