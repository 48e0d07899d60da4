// samplerFor against hand-computed tangents (uneven segments, duplicated ends).

import { describe, expect, test } from 'vitest';
import { samplerFor } from '../../../src/gltf/index.ts';

// Frames 0, 10, 40 at 10 fps: segment durations d0 = 1 s, d1 = 3 s.
const keys = { frames: [0, 10, 40], values: [0, 1, 3], stride: 1 };

describe('samplerFor', () => {
  test('linear → LINEAR, the key values, times in seconds', () => {
    const data = samplerFor(keys, () => 'linear', 10);
    expect(data.interpolation).toBe('LINEAR');
    expect([...data.input]).toEqual([0, 1, 4]);
    expect([...data.output]).toEqual([0, 1, 3]);
  });

  test('Catmull-Rom → CUBICSPLINE with out_k = m_k / d_k and in_k = m_k / d_(k-1)', () => {
    // m0 = (1 − 0)/2 = 0.5 (p_-1 = p_0), m1 = (3 − 0)/2 = 1.5, m2 = (3 − 1)/2 = 1 (p_3 = p_2).
    const data = samplerFor(keys, () => 'catmull-rom', 10);
    expect(data.interpolation).toBe('CUBICSPLINE');
    // Per key: in-tangent, value, out-tangent.
    const expected = [0, 0, 0.5, 1.5 / 1, 1, 1.5 / 3, 1 / 3, 3, 0];
    expect([...data.output].map((v, i) => v - expected[i]).every((d) => Math.abs(d) < 1e-7)).toBe(
      true,
    );
  });

  test('a linear segment among Catmull-Rom ones keeps its straight line (slope tangents)', () => {
    const data = samplerFor(keys, (segment) => (segment === 1 ? 'linear' : 'catmull-rom'), 10);
    expect(data.interpolation).toBe('CUBICSPLINE');
    // Segment 1 (1 → 3 over 3 s): out-tangent of key 1 and in-tangent of key 2 = 2 / 3 per s.
    expect(data.output[5]).toBeCloseTo(2 / 3, 7);
    expect(data.output[6]).toBeCloseTo(2 / 3, 7);
  });

  test('slerp cannot share a sampler with a per-component mode', () => {
    expect(() =>
      samplerFor(
        { frames: [0, 1, 2], values: new Array(12).fill(0.5), stride: 4 },
        (segment) => (segment === 0 ? 'slerp' : 'catmull-rom'),
        30,
      ),
    ).toThrow(RangeError);
  });
});
