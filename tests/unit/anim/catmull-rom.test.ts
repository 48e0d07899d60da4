import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRom } from '../../../src/anim/index.ts';

const RUNS = { numRuns: 1000 };
const value = fc.double({ min: -1e6, max: 1e6, noNaN: true });

/** ½ · [1 t t² t³] · M · [p0 p1 p2 p3]ᵀ, evaluated literally. */
function matrixForm(p: number[], t: number): number {
  const M = [
    [0, 2, 0, 0],
    [-1, 0, 1, 0],
    [2, -5, 4, -1],
    [-1, 3, -3, 1],
  ];
  const T = [1, t, t * t, t * t * t];
  let sum = 0;
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) sum += T[r] * M[r][c] * p[c];
  return sum / 2;
}

describe('catmullRom', () => {
  it('is exactly p1 at t = 0 and p2 at t = 1', () => {
    fc.assert(
      fc.property(value, value, value, value, (p0, p1, p2, p3) => {
        // === rather than toBe: the sign of a zero result is not part of the contract.
        expect(catmullRom(p0, p1, p2, p3, 0) === p1).toBe(true);
        expect(catmullRom(p0, p1, p2, p3, 1) === p2).toBe(true);
      }),
      RUNS,
    );
  });

  it('equals the matrix form for any t', () => {
    fc.assert(
      fc.property(
        value,
        value,
        value,
        value,
        fc.double({ min: -1, max: 2, noNaN: true }),
        (p0, p1, p2, p3, t) => {
          const scale = Math.max(1, Math.abs(p0), Math.abs(p1), Math.abs(p2), Math.abs(p3));
          expect(
            Math.abs(catmullRom(p0, p1, p2, p3, t) - matrixForm([p0, p1, p2, p3], t)),
          ).toBeLessThan(1e-14 * scale * 8);
        },
      ),
      RUNS,
    );
  });

  it('reproduces straight lines and constants', () => {
    for (const t of [0.1, 0.25, 0.5, 0.9]) {
      expect(catmullRom(0, 1, 2, 3, t)).toBeCloseTo(1 + t, 15);
      expect(catmullRom(5, 5, 5, 5, t)).toBeCloseTo(5, 14);
    }
    expect(catmullRom(0, 1, 2, 3, 0.5)).toBe(1.5);
  });

  it('has the tangents (p2 − p0)/2 at t = 0 and (p3 − p1)/2 at t = 1', () => {
    const h = 1e-6;
    const [p0, p1, p2, p3] = [1, 4, -2, 7];
    const d0 = (catmullRom(p0, p1, p2, p3, h) - catmullRom(p0, p1, p2, p3, -h)) / (2 * h);
    const d1 = (catmullRom(p0, p1, p2, p3, 1 + h) - catmullRom(p0, p1, p2, p3, 1 - h)) / (2 * h);
    expect(d0).toBeCloseTo((p2 - p0) / 2, 6);
    expect(d1).toBeCloseTo((p3 - p1) / 2, 6);
  });
});
