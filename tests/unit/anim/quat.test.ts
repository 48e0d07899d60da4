import fc from 'fast-check';
import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  alignQuatHemispheres,
  eulerToQuat,
  normalizeQuat,
  quatDot,
  quatMultiply,
} from '../../../src/anim/index.ts';
import { eulerMatrix, maxAbsDiff, mul3, quatMatrix } from './reference.ts';

const comp = fc.double({ min: -2, max: 2, noNaN: true });
const anyQuat = fc.tuple(comp, comp, comp, comp).filter((q) => Math.hypot(...q) > 1e-3);

describe('quatMultiply', () => {
  it('is the Hamilton product (three.js a.multiply(b))', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const ref = new Quaternion(...a).multiply(new Quaternion(...b));
        expect(maxAbsDiff(quatMultiply(a, b), [ref.x, ref.y, ref.z, ref.w])).toBeLessThan(1e-14);
      }),
      { numRuns: 300 },
    );
  });

  it('composes rotations: q(a)·q(b) rotates by b first, then a', () => {
    const qa = eulerToQuat([0, 0, 30]);
    const qb = eulerToQuat([50, 0, 0]);
    const expected = mul3(eulerMatrix(0, 0, 30), eulerMatrix(50, 0, 0));
    expect(maxAbsDiff(quatMatrix(quatMultiply(qa, qb)), expected)).toBeLessThan(1e-15);
  });

  it('writes into and returns out, which may alias an input', () => {
    const a = new Float64Array([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    const expected = quatMultiply(a, a);
    expect(quatMultiply(a, a, a)).toBe(a);
    expect(Array.from(a)).toEqual(Array.from(expected));
  });
});

describe('normalizeQuat and quatDot', () => {
  it('normalises to unit length without changing the direction', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const u = normalizeQuat(q);
        expect(Math.abs(Math.hypot(...u) - 1)).toBeLessThan(5e-16);
        const n = Math.hypot(...q);
        const direction = q.map((v) => v / n);
        expect(maxAbsDiff(u, direction)).toBeLessThan(5e-16);
        expect(quatDot(u, q)).toBeCloseTo(n, 12);
      }),
      { numRuns: 300 },
    );
  });

  it('throws for zero or non-finite input instead of returning zeros', () => {
    expect(() => normalizeQuat([0, 0, 0, 0])).toThrow(RangeError);
    expect(() => normalizeQuat([1, 0, Number.NaN, 0])).toThrow(/normalizeQuat/);
  });
});

describe('alignQuatHemispheres', () => {
  it('negates each quaternion that points away from its predecessor, in place', () => {
    const values = new Float64Array([0, 0, 0, 1, 0, 0, 0.1, -1, 0, 0, -0.2, 1, 0, 0, 0.3, 1]);
    expect(alignQuatHemispheres(values)).toBe(values);
    // Key 1 flipped; key 2 now agrees with the flipped key 1; key 3 is fine.
    expect(Array.from(values)).toEqual([0, 0, 0, 1, -0, -0, -0.1, 1, 0, 0, -0.2, 1, 0, 0, 0.3, 1]);
  });

  it('keeps every rotation and leaves no consecutive dot product negative', () => {
    fc.assert(
      fc.property(fc.array(anyQuat, { minLength: 1, maxLength: 10 }), (quats) => {
        const values = Float64Array.from(quats.flat());
        alignQuatHemispheres(values);
        for (let i = 0; i < quats.length; i++) {
          const q = values.subarray(i * 4, i * 4 + 4);
          expect(maxAbsDiff(quatMatrix(q), quatMatrix(quats[i]))).toBeLessThan(1e-15);
          if (i > 0)
            expect(quatDot(values.subarray(i * 4 - 4, i * 4), q)).toBeGreaterThanOrEqual(0);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('rejects a length that is not a multiple of 4', () => {
    expect(() => alignQuatHemispheres(new Float64Array(6))).toThrow(RangeError);
  });
});
