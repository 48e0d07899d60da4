// The sample model scenes/models/desk-lamp.glb: made by scripts/make-models.ts
// (and up to date with it), valid glTF, and it imports with its joints and keys.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import validator from 'gltf-validator';
import { describe, expect, test } from 'vitest';
import { makeDeskLamp } from '../../../scripts/samples/desk-lamp.ts';
import { exportGlb, readGltfModel } from '../../../src/gltf/index.ts';
import { REPO } from './helpers.ts';

const LAMP = resolve(REPO, 'scenes/models/desk-lamp.glb');

describe('sample model: desk lamp', () => {
  const bytes = new Uint8Array(readFileSync(LAMP));

  test('is what scripts/make-models.ts writes (re-run it after changing the lamp)', async () => {
    const { bytes: fresh } = await exportGlb(makeDeskLamp());
    expect(Buffer.from(fresh).equals(Buffer.from(bytes))).toBe(true);
  });

  test('is small and valid', async () => {
    expect(bytes.byteLength).toBeLessThan(200 * 1024);
    const report = await validator.validateBytes(bytes);
    expect(report.issues.numErrors + report.issues.numWarnings).toBe(0);
  });

  test('imports as a jointed hierarchy with its nod animation', async () => {
    const model = await readGltfModel(bytes, 'desk-lamp.glb', { fps: 30, interpolation: 'linear' });
    expect(model.name).toBe('desk-lamp');
    expect(model.warnings).toEqual([]);
    const names: string[] = [];
    const walk = (node: (typeof model.roots)[number]) => {
      names.push(node.name);
      node.children.forEach(walk);
    };
    model.roots.forEach(walk);
    expect(names).toEqual([
      'Desk Lamp',
      'Base',
      'Swivel',
      'Shoulder',
      'Shoulder Hinge',
      'Lower Arm',
      'Elbow',
      'Elbow Hinge',
      'Upper Arm',
      'Head',
      'Head Hinge',
      'Shade',
      'Bulb',
    ]);
    const head = model.roots[0].children[1].children[0].children[2].children[2];
    expect(head.name).toBe('Head');
    expect(head.keys.map((k) => k.frame)).toEqual([0, 30, 60]);
    expect(head.keys[1].rotation![0]).toBeCloseTo(35, 5);
    expect(model.lastFrame).toBe(60);
  });
});
