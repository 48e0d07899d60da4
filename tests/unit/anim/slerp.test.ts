import fc from 'fast-check';
import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { eulerToQuat, normalizeQuat, slerp, slerpFlat } from '../../../src/anim/index.ts';
import { maxAbsDiff, referenceSlerp } from './reference.ts';

const RUNS = { numRuns: 1000 };
const comp = fc.double({ min: -2, max: 2, noNaN: true });
const anyQuat = fc.tuple(comp, comp, comp, comp).filter((q) => Math.hypot(...q) > 1e-3);
const unitT = fc.double({ min: 0, max: 1, noNaN: true });
/**
 * Two quaternions whose shorter arc is one arc. Rotations half a turn apart
 * (â · b̂ = 0) have two shortest arcs, to b and to −b, and which one a slerp
 * takes follows the sign of the dot product's rounding (subnormal inputs
 * such as 1e-323 decide it): both are right, they differ by 2 sin(tθ). That
 * case has its own tests below (θ = 180°, a = −b).
 */
const onePair = fc.tuple(anyQuat, anyQuat).filter(([a, b]) => {
  const ua = normalizeQuat(a);
  const ub = normalizeQuat(b);
  return Math.abs(ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2] + ua[3] * ub[3]) > 1e-9;
});

function norm(q: ArrayLike<number>): number {
  return Math.hypot(q[0], q[1], q[2], q[3]);
}
function hasNaN(q: ArrayLike<number>): boolean {
  return Array.from(q).some(Number.isNaN);
}
/** Same rotation: q and -q are the same. */
function rotDiff(p: ArrayLike<number>, q: ArrayLike<number>): number {
  const neg = Array.from(q, (v) => -v);
  return Math.min(maxAbsDiff(p, q), maxAbsDiff(p, neg));
}
/** b nudged by ~eps in a random direction. */
const nearPair = fc
  .tuple(anyQuat, fc.tuple(comp, comp, comp, comp), fc.double({ min: 4, max: 15, noNaN: true }))
  .map(([a, d, e]) => {
    const k = 10 ** -e;
    return [a, a.map((v, i) => v + d[i] * k)] as const;
  });

describe('slerp', () => {
  it('agrees with an axis-angle reference on random pairs (any length, any t)', () => {
    fc.assert(
      fc.property(onePair, fc.double({ min: -1, max: 2, noNaN: true }), ([a, b], t) => {
        const q = slerp(a, b, t);
        expect(maxAbsDiff(q, referenceSlerp(a, b, t))).toBeLessThan(2e-15);
        expect(Math.abs(norm(q) - 1)).toBeLessThan(2e-15);
      }),
      RUNS,
    );
  });

  it('stays exact for nearly equal rotations (1e-4 .. 1e-15 apart), where lerp would not', () => {
    fc.assert(
      fc.property(nearPair, unitT, ([a, b], t) => {
        const q = slerp(a, b, t);
        expect(hasNaN(q)).toBe(false);
        expect(maxAbsDiff(q, referenceSlerp(a, b, t))).toBeLessThan(2e-15);
      }),
      RUNS,
    );
  });

  it('is within three.js accuracy of three.js Quaternion.slerp (a coarse check)', () => {
    fc.assert(
      fc.property(onePair, unitT, ([a, b], t) => {
        const ua = normalizeQuat(a);
        const ub = normalizeQuat(b);
        const ref = new Quaternion(ua[0], ua[1], ua[2], ua[3]).slerp(
          new Quaternion(ub[0], ub[1], ub[2], ub[3]),
          t,
        );
        expect(rotDiff(slerp(a, b, t), [ref.x, ref.y, ref.z, ref.w])).toBeLessThan(1e-5);
      }),
      RUNS,
    );
  });

  it('is exact at t = 0 and t = 1 (normalised a; normalised b with the shorter-arc sign)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        expect(Array.from(slerp(a, b, 0))).toEqual(Array.from(normalizeQuat(a)));
        const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        const shortB = dot < 0 ? b.map((v) => -v) : b;
        expect(Array.from(slerp(a, b, 1))).toEqual(Array.from(normalizeQuat(shortB)));
      }),
      RUNS,
    );
  });

  it('returns unit inputs unchanged at the ends', () => {
    const a = [0, 0, 0, 1];
    const b = [0, 0, 1, 0];
    expect(Array.from(slerp(a, b, 0))).toEqual(a);
    expect(Array.from(slerp(a, b, 1))).toEqual(b);
    // dot < 0: t = 1 lands on −b, the same rotation, reached continuously.
    expect(maxAbsDiff(slerp([0, 0, 0, 1], [0, 0, 0, -1], 1), [0, 0, 0, 1])).toBe(0);
  });

  it('takes the shorter arc', () => {
    const a = eulerToQuat([0, 0, 10]);
    const b = eulerToQuat([0, 0, 350]); // a · b < 0: the direct path is the long way round
    const mid = slerp(a, b, 0.5);
    expect(maxAbsDiff(mid, [0, 0, 0, 1])).toBeLessThan(1e-15);
  });

  it('handles a = −b: no NaN, the rotation a throughout', () => {
    const a = normalizeQuat([0.1, -0.7, 0.3, 0.5]);
    const b = Array.from(a, (v) => -v);
    for (const t of [0, 0.25, 0.5, 1]) {
      const q = slerp(a, b, t);
      expect(hasNaN(q)).toBe(false);
      expect(rotDiff(q, normalizeQuat(a))).toBe(0);
    }
  });

  it('handles a = b exactly, and parallel inputs of different lengths', () => {
    const a = [0.2, 0.4, -0.4, 0.8];
    for (const t of [0, 1e-9, 0.5, 1]) {
      expect(maxAbsDiff(slerp(a, a, t), normalizeQuat(a))).toBeLessThan(1e-16);
      expect(maxAbsDiff(slerp(a, [0.4, 0.8, -0.8, 1.6], t), normalizeQuat(a))).toBeLessThan(2e-16);
    }
  });

  it('handles θ = 180° (rotations half a turn apart, dot = 0)', () => {
    const a = [0, 0, 0, 1];
    const b = [1, 0, 0, 0];
    const mid = slerp(a, b, 0.5);
    expect(maxAbsDiff(mid, [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(2e-16);
    const quarter = slerp(a, b, 0.25);
    expect(maxAbsDiff(quarter, [Math.sin(Math.PI / 8), 0, 0, Math.cos(Math.PI / 8)])).toBeLessThan(
      2e-16,
    );
  });

  it('takes one of the two shortest arcs when a rounding-sized dot decides (subnormal inputs)', () => {
    // Found by the three.js comparison: a and b half a turn apart, the sign
    // of a · b set by 1e-323-sized components.
    const a = [-0.9, 0, -1e-323, 0];
    const b = [2.5e-323, 0, -2, 0];
    const t = 3.1830988618511703e-6;
    const q = slerp(a, b, t);
    const toB = referenceSlerp(a, b, t);
    const toMinusB = referenceSlerp(
      a,
      b.map((v) => -v),
      t,
    );
    expect(Math.min(maxAbsDiff(q, toB), maxAbsDiff(q, toMinusB))).toBeLessThan(2e-16);
  });

  it('handles a and b 1e-12 apart without NaN, on the great circle', () => {
    const a = normalizeQuat([0.3, -0.2, 0.6, 0.7]);
    const b = normalizeQuat([0.3 + 1e-12, -0.2, 0.6, 0.7 - 1e-12]);
    for (const t of [0.1, 0.5, 0.9]) {
      const q = slerp(a, b, t);
      expect(hasNaN(q)).toBe(false);
      expect(maxAbsDiff(q, referenceSlerp(a, b, t))).toBeLessThan(3e-16);
    }
  });

  it('writes into and returns out, which may alias an input', () => {
    const out = [0, 0, 0, 0];
    expect(slerp([0, 0, 0, 1], [1, 0, 0, 0], 0.5, out)).toBe(out);
    const a = new Float64Array([0, 0, 0, 1]);
    const expected = slerp(a, [0, 1, 0, 0], 0.3);
    expect(slerp(a, [0, 1, 0, 0], 0.3, a)).toBe(a);
    expect(Array.from(a)).toEqual(Array.from(expected));
  });

  it('rejects zero and non-finite inputs', () => {
    expect(() => slerp([0, 0, 0, 0], [0, 0, 0, 1], 0.5)).toThrow(RangeError);
    expect(() => slerp([0, 0, 0, 1], [Number.NaN, 0, 0, 1], 0.5)).toThrow(/b must be/);
  });
});

describe('slerpFlat', () => {
  it('reads and writes at offsets, touching nothing else, and matches slerp', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, unitT, (a, b, t) => {
        const src = new Float64Array([7, ...a, 8, 9, ...b]);
        const dst = new Float64Array(7).fill(5);
        expect(slerpFlat(dst, 2, src, 1, src, 7, t)).toBe(dst);
        expect(Array.from(dst.subarray(2, 6))).toEqual(Array.from(slerp(a, b, t)));
        expect([dst[0], dst[1], dst[6]]).toEqual([5, 5, 5]);
      }),
      { numRuns: 200 },
    );
  });
});
