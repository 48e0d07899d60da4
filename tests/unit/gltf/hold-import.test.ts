// Our exporter writes a Constant segment among others as one extra "hold"
// key (export/keyed-curves.ts); the importer recognises it, so our own file
// comes back key for key — the key Constant again, nothing resampled — with
// the same poses at every frame and half frame.

import { describe, expect, test } from 'vitest';
import { exportGlb, modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import {
  addNode,
  createMesh,
  createScene,
  findNode,
  type Interpolation,
  type Key,
  ROOT_ID,
  type Scene,
} from '../../../src/scene/index.ts';
import { angleBetweenRad, evaluatedWorldPoses } from './helpers.ts';

const TOLERANCE = 1e-5;

/** A box whose translation and rotation hold from frame 10 to 20 among linear / cubic segments. */
function holdScene(interpolation: Interpolation): { scene: Scene; id: string } {
  const scene = createScene({ name: 'Holds', fps: 30, endFrame: 40, interpolation });
  const box = createMesh(scene, 'box', 'Box');
  const constant = { interpolation: 'constant' } as const;
  const keys: Key[] = [
    { frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] },
    {
      frame: 10,
      translation: [1, 2, 0],
      rotation: [0, 40, 0],
      curves: { translation: constant, rotation: constant },
    },
    { frame: 20, translation: [3, -1, 2], rotation: [10, 90, 0] },
    { frame: 40, translation: [0, 1, 4], rotation: [0, 170, 30] },
  ];
  box.keys = keys;
  addNode(scene, ROOT_ID, box);
  return { scene, id: box.id };
}

describe('importing our own holds', () => {
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    test(`${interpolation}: the hold comes back as a Constant key, key for key, same poses`, async () => {
      const { scene, id } = holdScene(interpolation);
      const { bytes } = await exportGlb(scene);
      const model = await readGltfModel(bytes, 'holds.glb', { fps: 30, interpolation });
      expect(model.warnings.join(' ')).not.toMatch(/resampled/);
      const target = createScene({ fps: 30, interpolation, endFrame: 40 });
      const { group, gltfNodes } = modelToSceneNodes(model);
      addNode(target, ROOT_ID, group);
      const imported = [...gltfNodes].find(([, index]) => index === 1);
      expect(imported).toBeDefined();
      const node = findNode(target, imported![0])!;
      expect(node.keys.map((k) => k.frame)).toEqual([0, 10, 20, 40]);
      const held = node.keys.find((k) => k.frame === 10)!;
      expect(held.curves?.translation?.interpolation).toBe('constant');
      expect(held.curves?.rotation?.interpolation).toBe('constant');
      // The other keys keep the scene's rule (or their own cubic curves), never Constant.
      for (const key of node.keys.filter((k) => k.frame !== 10)) {
        expect(key.curves?.translation?.interpolation).not.toBe('constant');
      }
      for (let frame = 0; frame <= 40; frame += 0.5) {
        const expected = evaluatedWorldPoses(scene, frame, interpolation).get(id)!;
        const actual = evaluatedWorldPoses(target, frame, interpolation).get(node.id)!;
        const position =
          actual.position.distanceTo(expected.position) / Math.max(1, expected.position.length());
        const rotation = angleBetweenRad(actual.quaternion, expected.quaternion);
        if (position > TOLERANCE || rotation > TOLERANCE) {
          expect.fail(`frame ${frame}: position ${position}, rotation ${rotation} rad`);
        }
      }
    });
  }
});
