// The exported animation plays identically in three.js: GLTFLoader.parse +
// AnimationMixer (Node), at every frame and half-frame of each scene, in
// linear and in cubic mode, every node's world position, rotation and scale
// against evaluateScene. Prints the worst errors.

import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { exportGlb } from '../../../src/gltf/index.ts';
import type { Interpolation } from '../../../src/scene/index.ts';
import {
  courseScenes,
  evaluatedWorldPoses,
  legacyFixtureScenes,
  loadWithThree,
  type NamedScene,
  objectsById,
  playerOf,
  poseError,
  sampleScenes,
  WorstError,
} from './helpers.ts';

/** float32 precision, relative to max(1, magnitude) (radians for rotations). */
const TOLERANCE = 1e-5;

const worst = {
  position: new WorstError(),
  rotationRad: new WorstError(),
  scale: new WorstError(),
};

async function checkPlayback({ label, scene }: NamedScene, interpolation: Interpolation) {
  const { bytes } = await exportGlb(scene, { interpolation });
  const gltf = await loadWithThree(bytes);
  const player = playerOf(gltf);
  const objects = objectsById(player.root);
  let compared = 0;
  for (let halfFrames = 0; halfFrames <= 2 * scene.endFrame; halfFrames++) {
    const frame = halfFrames / 2;
    player.setTime(frame / scene.fps);
    const expected = evaluatedWorldPoses(scene, frame, interpolation);
    for (const [id, pose] of expected) {
      const object = objects.get(id);
      expect(object, `${label}: node ${id} in the glTF`).toBeDefined();
      const actual = {
        position: object!.getWorldPosition(new THREE.Vector3()),
        quaternion: object!.getWorldQuaternion(new THREE.Quaternion()),
        scale: object!.getWorldScale(new THREE.Vector3()),
      };
      const error = poseError(actual, pose);
      const where = () => `${label} ${interpolation} frame ${frame} node ${id}`;
      worst.position.note(error.position, where);
      worst.rotationRad.note(error.rotationRad, where);
      worst.scale.note(error.scale, where);
      if (error.position > TOLERANCE || error.rotationRad > TOLERANCE || error.scale > TOLERANCE) {
        expect.fail(`${where()}: ${JSON.stringify(error)}`);
      }
      compared++;
    }
  }
  return compared;
}

const scenes = [...sampleScenes(), ...legacyFixtureScenes(), ...courseScenes()];

describe('three.js plays the exported animation as evaluateScene does', () => {
  for (const entry of scenes) {
    for (const interpolation of ['linear', 'catmull-rom'] as const) {
      test(`${entry.label}, ${interpolation}`, async () => {
        const compared = await checkPlayback(entry, interpolation);
        expect(compared).toBeGreaterThan(0);
      });
    }
  }

  test('worst errors (printed)', () => {
    console.log(
      `glTF playback vs evaluateScene, worst: position ${worst.position}, rotation ${worst.rotationRad} rad, scale ${worst.scale}`,
    );
    expect(worst.position.value).toBeLessThanOrEqual(TOLERANCE);
  });
});
