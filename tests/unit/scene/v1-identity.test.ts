// Format v1 scenes evaluate BIT-IDENTICALLY to how main evaluated them before
// per-key curves existed (a724e9d): tests/fixtures/v1-eval/v1-poses.json holds
// a digest of every node's pose bits per sampled frame, made by
// tests/fixtures/v1-eval/make.ts with that evaluator. Samples: the three
// scenes in scenes/ and a synthetic one with irregular, partial keys.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { poseDigest, sampledFrames, v1Scenes } from '../../fixtures/v1-eval/make.ts';

const expected: Record<string, Record<'linear' | 'catmull-rom', string[]>> = JSON.parse(
  readFileSync(resolve(import.meta.dirname, '../../fixtures/v1-eval/v1-poses.json'), 'utf8'),
);

describe('v1 scenes evaluate bit-identically to format v1', () => {
  const scenes = v1Scenes();
  for (const [name, scene] of Object.entries(scenes)) {
    for (const interpolation of ['linear', 'catmull-rom'] as const) {
      it(`${name}, ${interpolation}`, () => {
        const want = expected[name][interpolation];
        const frames = sampledFrames(scene);
        expect(frames.length).toBe(want.length);
        const differing = frames.filter((f, i) => poseDigest(scene, f, interpolation) !== want[i]);
        expect(differing).toEqual([]);
      });
    }
  }
});
