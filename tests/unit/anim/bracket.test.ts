import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bracket } from '../../../src/anim/index.ts';

const RUNS = { numRuns: 1000 };

function linearScan(times: ArrayLike<number>, t: number): number {
  let found = -1;
  for (let i = 0; i < times.length; i++) if (times[i] <= t) found = i;
  return found;
}

const sorted = fc
  .array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { maxLength: 60 })
  .map((a) => Float64Array.from(a).sort());

describe('bracket', () => {
  it('agrees with a linear scan on random sorted arrays (duplicates included)', () => {
    fc.assert(
      fc.property(sorted, fc.double({ min: -1.1e3, max: 1.1e3, noNaN: true }), (times, t) => {
        expect(bracket(times, t)).toBe(linearScan(times, t));
      }),
      RUNS,
    );
  });

  it('agrees with a linear scan at, just below and just above every entry', () => {
    fc.assert(
      fc.property(sorted, (times) => {
        for (const v of times) {
          for (const t of [v, v - 1e-9, v + 1e-9]) {
            expect(bracket(times, t)).toBe(linearScan(times, t));
          }
        }
      }),
      { numRuns: 300 },
    );
  });

  it('gives −1 before the first key, the last index after the last key', () => {
    const times = [0, 1.5, 2, 10];
    expect(bracket(times, -1)).toBe(-1);
    expect(bracket(times, 0)).toBe(0);
    expect(bracket(times, 1.75)).toBe(1);
    expect(bracket(times, 10)).toBe(3);
    expect(bracket(times, 1e9)).toBe(3);
    expect(bracket(times, Number.POSITIVE_INFINITY)).toBe(3);
    expect(bracket(times, Number.NEGATIVE_INFINITY)).toBe(-1);
  });

  it('gives −1 for NaN and for an empty array', () => {
    expect(bracket([0, 1, 2], Number.NaN)).toBe(-1);
    expect(bracket([], 5)).toBe(-1);
  });

  it('finds the last of equal entries', () => {
    expect(bracket([0, 1, 1, 1, 2], 1)).toBe(3);
  });
});
