import fc from 'fast-check';
import { Euler, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { eulerToQuat, quatToEuler } from '../../../src/anim/index.ts';
import { eulerMatrix, maxAbsDiff, quatMatrix, rotationDistance, wrap180 } from './reference.ts';

const D = Math.PI / 180;
const RUNS = { numRuns: 1000 };

const angle = (max: number) => fc.double({ min: -max, max, noNaN: true });
/** Four doubles, not all tiny: any usable (non-unit) quaternion. */
const anyQuat = fc
  .tuple(angle(3), angle(3), angle(3), angle(3))
  .filter((q) => Math.hypot(...q) > 1e-3);
/** b within 1e-12 .. 1e-3 degrees of ±90, or exactly ±90. */
const nearPoleB = fc.oneof(
  fc
    .tuple(fc.boolean(), fc.double({ min: 3, max: 12, noNaN: true }))
    .map(([north, e]) => (north ? 1 : -1) * (90 - 10 ** -e)),
  fc.constantFrom(90, -90),
);

function threeQuat(e: number[]): number[] {
  const q = new Quaternion().setFromEuler(new Euler(e[0] * D, e[1] * D, e[2] * D, 'ZYX'));
  return [q.x, q.y, q.z, q.w];
}

describe('eulerToQuat', () => {
  it('gives exact quaternions for multiples of 90°', () => {
    expect(Array.from(eulerToQuat([0, 0, 0]))).toEqual([0, 0, 0, 1]);
    expect(Array.from(eulerToQuat([180, 0, 0]))).toEqual([1, 0, 0, 0]);
    expect(Array.from(eulerToQuat([0, 180, 0]))).toEqual([0, 1, 0, 0]);
    expect(Array.from(eulerToQuat([0, 0, 180]))).toEqual([0, 0, 1, 0]);
    expect(Array.from(eulerToQuat([90, 0, 0]))).toEqual([Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    expect(Array.from(eulerToQuat([0, -90, 0]))).toEqual([0, -Math.SQRT1_2, 0, Math.SQRT1_2]);
    expect(Array.from(eulerToQuat([0, 0, 60]))).toEqual([0, 0, 0.5, Math.sqrt(3) / 2]);
  });

  it('follows the half-angle formulas literally, sign included (period 720°)', () => {
    // qx for a = 270° is (sin 135°, 0, 0, cos 135°): w < 0.
    const q = eulerToQuat([270, 0, 0]);
    expect(q[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(q[3]).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(Array.from(eulerToQuat([360, 0, 0]))).toEqual([0, 0, 0, -1]);
    expect(Array.from(eulerToQuat([720, 0, 0]))).toEqual([0, 0, 0, 1]);
  });

  it('matches three.js Euler order ZYX, component for component', () => {
    fc.assert(
      fc.property(angle(1000), angle(1000), angle(1000), (a, b, c) => {
        const q = eulerToQuat([a, b, c]);
        expect(maxAbsDiff(q, threeQuat([a, b, c]))).toBeLessThan(1e-13);
      }),
      RUNS,
    );
  });

  it('is the rotation Rz(c)·Ry(b)·Rx(a) and a unit quaternion', () => {
    fc.assert(
      fc.property(angle(720), angle(720), angle(720), (a, b, c) => {
        const q = eulerToQuat([a, b, c]);
        expect(maxAbsDiff(quatMatrix(q), eulerMatrix(a, b, c))).toBeLessThan(1e-12);
        expect(Math.abs(Math.hypot(q[0], q[1], q[2], q[3]) - 1)).toBeLessThan(1e-15);
      }),
      RUNS,
    );
  });

  it('stays accurate for huge angles (exact reduction)', () => {
    const q = eulerToQuat([360 * 1e6 + 90, 0, 0]);
    expect(q[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(Math.abs(q[3])).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('writes into and returns out; accepts plain arrays and typed arrays', () => {
    const out = [9, 9, 9, 9];
    expect(eulerToQuat(new Float32Array([90, 0, 0]), out)).toBe(out);
    expect(out).toEqual([Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    const fresh = eulerToQuat([1, 2, 3]);
    expect(fresh).toBeInstanceOf(Float64Array);
    expect(fresh).toHaveLength(4);
  });

  it('rejects non-finite angles', () => {
    expect(() => eulerToQuat([Number.NaN, 0, 0])).toThrow(RangeError);
    expect(() => eulerToQuat([0, Number.POSITIVE_INFINITY, 0])).toThrow(/finite/);
    expect(() => eulerToQuat([0, 0])).toThrow(RangeError);
  });
});

describe('quatToEuler', () => {
  it('returns the angles it was given away from gimbal lock', () => {
    fc.assert(
      fc.property(angle(180), angle(89.9), angle(180), (a, b, c) => {
        const e = quatToEuler(eulerToQuat([a, b, c]));
        expect(Math.abs(wrap180(e[0] - a))).toBeLessThan(1e-9);
        expect(Math.abs(e[1] - b)).toBeLessThan(1e-9);
        expect(Math.abs(wrap180(e[2] - c))).toBeLessThan(1e-9);
      }),
      RUNS,
    );
  });

  it('round-trips any non-zero quaternion to the same rotation, in range', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const e = quatToEuler(q);
        expect(e[0]).toBeGreaterThan(-180);
        expect(e[0]).toBeLessThanOrEqual(180);
        expect(e[1]).toBeGreaterThanOrEqual(-90);
        expect(e[1]).toBeLessThanOrEqual(90);
        expect(e[2]).toBeGreaterThan(-180);
        expect(e[2]).toBeLessThanOrEqual(180);
        expect(rotationDistance(eulerToQuat(e), q)).toBeLessThan(1e-13);
      }),
      RUNS,
    );
  });

  it('round-trips at and near gimbal lock (b within 1e-12..1e-3° of ±90°, or exactly)', () => {
    fc.assert(
      fc.property(angle(720), nearPoleB, angle(720), fc.boolean(), (a, b, c, viaThree) => {
        const q = viaThree ? threeQuat([a, b, c]) : Array.from(eulerToQuat([a, b, c]));
        const e = quatToEuler(q);
        expect(rotationDistance(eulerToQuat(e), q)).toBeLessThan(1e-13);
        expect(maxAbsDiff(quatMatrix(eulerToQuat(e)), eulerMatrix(a, b, c))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('gives a = 2·atan2(x, w), c = 0 at both poles', () => {
    fc.assert(
      fc.property(angle(180), fc.constantFrom(90, -90), angle(180), (a, b, c) => {
        for (const q of [Array.from(eulerToQuat([a, b, c])), threeQuat([a, b, c])]) {
          const e = quatToEuler(q);
          expect(e[1]).toBe(b);
          expect(e[2]).toBe(0);
          const expected = wrap180((2 * Math.atan2(q[0], q[3])) / D);
          expect(Math.abs(wrap180(e[0] - expected))).toBeLessThan(1e-12);
          // Only a − c (north) or a + c (south) is defined there.
          expect(Math.abs(wrap180(e[0] - (b > 0 ? a - c : a + c)))).toBeLessThan(1e-9);
        }
      }),
      RUNS,
    );
  });

  it('does not snap to the pole early: b = ±(90° − 1e-4°) keeps its own a, b and c', () => {
    for (const b of [90 - 1e-4, -90 + 1e-4]) {
      const e = quatToEuler(eulerToQuat([30, b, 20]));
      expect(e[0]).toBeCloseTo(30, 6);
      expect(e[1]).toBeCloseTo(b, 12);
      expect(e[2]).toBeCloseTo(20, 6);
    }
  });

  it('ignores the sign and length of the quaternion', () => {
    fc.assert(
      fc.property(anyQuat, fc.double({ min: 1e-6, max: 1e6, noNaN: true }), (q, k) => {
        const e = quatToEuler(q);
        const scaled = quatToEuler(q.map((v) => -k * v));
        expect(Math.abs(scaled[1] - e[1])).toBeLessThan(1e-12);
        // a and c on their own are ill-conditioned right at the poles.
        if (Math.abs(e[1]) < 89.99) {
          expect(Math.abs(wrap180(scaled[0] - e[0]))).toBeLessThan(1e-9);
          expect(Math.abs(wrap180(scaled[2] - e[2]))).toBeLessThan(1e-9);
        }
        expect(rotationDistance(eulerToQuat(scaled), q)).toBeLessThan(1e-13);
      }),
      RUNS,
    );
  });

  it('handles extreme magnitudes', () => {
    const q = eulerToQuat([10, 20, 30]);
    for (const k of [1e-300, 1e300]) {
      const e = quatToEuler(Array.from(q, (v) => v * k));
      expect(e[0]).toBeCloseTo(10, 10);
      expect(e[1]).toBeCloseTo(20, 10);
      expect(e[2]).toBeCloseTo(30, 10);
    }
  });

  it('writes into and returns out', () => {
    const out = new Float64Array(3);
    expect(quatToEuler([0, 0, Math.SQRT1_2, Math.SQRT1_2], out)).toBe(out);
    expect(Array.from(out)).toEqual([0, 0, 90]);
  });

  it('rejects zero and non-finite quaternions', () => {
    expect(() => quatToEuler([0, 0, 0, 0])).toThrow(RangeError);
    expect(() => quatToEuler([0, Number.NaN, 0, 1])).toThrow(/non-zero/);
    expect(() => quatToEuler([0, 0, Number.POSITIVE_INFINITY, 1])).toThrow(RangeError);
  });
});
