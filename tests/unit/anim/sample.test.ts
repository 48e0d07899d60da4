import fc from 'fast-check';
import { LinearInterpolant } from 'three';
import { describe, expect, it } from 'vitest';
import {
  catmullRom,
  createTrack,
  eulerToQuat,
  type InterpolationMode,
  resetTrackCaches,
  sampleCatmullRom,
  sampleConstant,
  sampleLinear,
  sampleSlerp,
  sampleSmooth,
  sampleTrack,
  slerpFlat,
  type Track,
} from '../../../src/anim/index.ts';
import { maxAbsDiff } from './reference.ts';

const MODES: InterpolationMode[] = ['linear', 'catmull-rom', 'slerp'];

function sample(track: Track, time: number, mode: InterpolationMode): number[] {
  return Array.from(sampleTrack(track, time, mode, new Float64Array(track.stride)));
}

/** Keys at fractional, uneven frames; 4 components (a quaternion for 'slerp'). */
function demoTrack(): Track {
  const times = [-2.5, 0, 1.25, 4, 10];
  const values: number[] = [];
  const eulers = [
    [0, 0, 0],
    [40, 10, -30],
    [170, -60, 80],
    [-120, 85, 10],
    [30, 30, 30],
  ];
  for (const e of eulers) values.push(...eulerToQuat(e));
  return createTrack(times, values, 4);
}

/** Strictly increasing frames and stride-3 values, for property tests. */
const trackArb = fc
  .array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 1, maxLength: 25 })
  .map((ts) => [...new Set(ts)].sort((a, b) => a - b))
  .chain((times) =>
    fc
      .array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), {
        minLength: times.length * 4,
        maxLength: times.length * 4,
      })
      .map((values) => ({ times, values })),
  );

describe('sampleTrack: key values and ends', () => {
  it('returns exactly each key value at its frame, in every mode', () => {
    const track = demoTrack();
    for (const mode of MODES) {
      for (let i = 0; i < track.times.length; i++) {
        expect(sample(track, track.times[i], mode)).toEqual(
          Array.from(track.values.subarray(i * 4, i * 4 + 4)),
        );
      }
    }
  });

  it('returns exact key values even for non-unit quaternion keys under slerp', () => {
    const track = createTrack([0, 1], [0, 0, 0, 2, 0, 3, 0, 0], 4);
    expect(sample(track, 0, 'slerp')).toEqual([0, 0, 0, 2]);
    expect(sample(track, 1, 'slerp')).toEqual([0, 3, 0, 0]);
    const mid = sample(track, 0.5, 'slerp');
    expect(maxAbsDiff(mid, [0, Math.SQRT1_2, 0, Math.SQRT1_2])).toBeLessThan(2e-16);
  });

  it('holds the first key before it and the last key after it', () => {
    const track = demoTrack();
    for (const mode of MODES) {
      expect(sample(track, -1e9, mode)).toEqual(Array.from(track.values.subarray(0, 4)));
      expect(sample(track, -2.6, mode)).toEqual(Array.from(track.values.subarray(0, 4)));
      expect(sample(track, 10.0001, mode)).toEqual(Array.from(track.values.subarray(16, 20)));
      expect(sample(track, Number.POSITIVE_INFINITY, mode)).toEqual(
        Array.from(track.values.subarray(16, 20)),
      );
    }
  });

  it('holds the first key for a NaN time', () => {
    const track = demoTrack();
    for (const mode of MODES) {
      expect(sample(track, Number.NaN, mode)).toEqual(Array.from(track.values.subarray(0, 4)));
    }
  });

  it('returns the only key of a one-key track at any time', () => {
    const track = createTrack([7.5], [0.1, 0.2, 0.3, 0.9], 4);
    for (const mode of MODES) {
      for (const time of [-1, 7.5, 8, 1e6]) {
        expect(sample(track, time, mode)).toEqual([0.1, 0.2, 0.3, 0.9]);
      }
    }
  });
});

describe('sampleTrack: between keys', () => {
  it('interpolates linearly on the local interval, with fractional frames', () => {
    const track = createTrack([0.5, 2.5, 3], [10, -1, 20, 1, 0, 0], 2);
    expect(sample(track, 1, 'linear')).toEqual([12.5, -0.5]);
    expect(sample(track, 1.5, 'linear')).toEqual([15, 0]);
    expect(sample(track, 2.75, 'linear')).toEqual([10, 0.5]);
  });

  it('agrees with three.js LinearInterpolant', () => {
    fc.assert(
      fc.property(
        trackArb,
        fc.double({ min: -120, max: 120, noNaN: true }),
        ({ times, values }, time) => {
          const track = createTrack(times, values, 4);
          const three = new LinearInterpolant(
            Float64Array.from(times),
            Float64Array.from(values),
            4,
            new Float64Array(4),
          );
          const expected = three.evaluate(time);
          expect(maxAbsDiff(sample(track, time, 'linear'), expected)).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('uses the neighbouring key values for Catmull-Rom, duplicating the end keys', () => {
    const times = [0, 1, 3, 4, 6];
    const v = [0, 2, 1, 5, -3];
    const track = createTrack(times, v, 1);
    const at = (time: number) => sample(track, time, 'catmull-rom')[0];
    expect(at(0.5)).toBe(catmullRom(v[0], v[0], v[1], v[2], 0.5)); // first interval: p0 = p1
    expect(at(2)).toBe(catmullRom(v[0], v[1], v[2], v[3], 0.5)); // t from the local interval
    expect(at(3.25)).toBe(catmullRom(v[1], v[2], v[3], v[4], 0.25));
    expect(at(5.5)).toBe(catmullRom(v[2], v[3], v[4], v[4], 0.75)); // last interval: p3 = p2
  });

  it('handles a two-key Catmull-Rom track (both ends duplicated)', () => {
    const track = createTrack([0, 2], [1, 5], 1);
    expect(sample(track, 0.5, 'catmull-rom')[0]).toBe(catmullRom(1, 1, 5, 5, 0.25));
  });

  it('Catmull-Rom passes through every key and is C¹ at interior keys on uniform spacing', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 3, maxLength: 12 }),
        fc.double({ min: 0.25, max: 4, noNaN: true }),
        (v, spacing) => {
          const times = v.map((_, i) => i * spacing);
          const track = createTrack(times, v, 1);
          const at = (time: number) => sample(track, time, 'catmull-rom')[0];
          const h = 1e-5 * spacing;
          for (let i = 0; i < v.length; i++) expect(at(times[i])).toBe(v[i]);
          for (let i = 1; i < v.length - 1; i++) {
            const left = (at(times[i]) - at(times[i] - h)) / h;
            const right = (at(times[i] + h) - at(times[i])) / h;
            const expected = (v[i + 1] - v[i - 1]) / (2 * spacing);
            const tol = 1e-3 * (1 + Math.max(...v.map(Math.abs)) / spacing);
            expect(Math.abs(left - expected)).toBeLessThan(tol);
            expect(Math.abs(right - expected)).toBeLessThan(tol);
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('slerps each quaternion exactly as slerpFlat does', () => {
    const track = demoTrack();
    for (const time of [-2, -0.1, 0.3, 1.25 + 1e-12, 2, 3.99, 7]) {
      let i = 0;
      while (track.times[i + 1] <= time) i++;
      const t = (time - track.times[i]) / (track.times[i + 1] - track.times[i]);
      const expected = slerpFlat(
        new Float64Array(4),
        0,
        track.values,
        i * 4,
        track.values,
        i * 4 + 4,
        t,
      );
      expect(sample(track, time, 'slerp')).toEqual(Array.from(expected));
    }
  });

  it('slerps every group of 4 in a stride-8 track', () => {
    // Key 0 = (identity, X 90°), key 1 = (Z 90°, Y 90°).
    const q = [
      [0, 0, 0],
      [90, 0, 0],
      [0, 0, 90],
      [0, 90, 0],
    ].map((e) => eulerToQuat(e));
    const track = createTrack([0, 1], [...q[0], ...q[1], ...q[2], ...q[3]], 8);
    const out = sample(track, 0.5, 'slerp');
    expect(maxAbsDiff(out.slice(0, 4), eulerToQuat([0, 0, 45]))).toBeLessThan(1e-15);
    const second = slerpFlat(new Float64Array(4), 0, q[1], 0, q[3], 0, 0.5);
    expect(out.slice(4)).toEqual(Array.from(second));
  });
});

describe('sampleTrack: buffers, caches and validation', () => {
  it('returns the same out buffer and writes only out[outOffset .. outOffset + stride)', () => {
    const track = demoTrack();
    for (const mode of MODES) {
      const out = [9, 9, 9, 9, 9, 9, 9];
      const returned = sampleTrack(track, 0.7, mode, out, 2);
      expect(returned).toBe(out);
      expect([out[0], out[1], out[6]]).toEqual([9, 9, 9]);
      expect(out.slice(2, 6)).toEqual(sample(track, 0.7, mode));
      const typed = new Float64Array(4);
      expect(sampleTrack(track, 3, mode, typed)).toBe(typed);
      expect(sampleTrack(track, 11, mode, typed)).toBe(typed); // after the last key, too
    }
  });

  it('gives the same results sequentially (forwards and backwards) as fresh random access', () => {
    fc.assert(
      fc.property(
        trackArb,
        fc.array(fc.double({ min: -120, max: 120, noNaN: true }), { minLength: 1, maxLength: 40 }),
        fc.constantFrom(...MODES),
        ({ times, values }, raw, mode) => {
          const forwards = [...raw].sort((a, b) => a - b);
          const playback = [...forwards, ...[...forwards].reverse(), ...raw];
          const track = createTrack(times, values, 4);
          const out = new Float64Array(4);
          for (const time of playback) {
            sampleTrack(track, time, mode, out);
            const fresh = sample(createTrack(times, values, 4), time, mode);
            expect(Array.from(out)).toEqual(fresh);
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('has one exported sampler per mode, equal to sampleTrack with that mode', () => {
    const samplers = {
      linear: sampleLinear,
      'catmull-rom': sampleCatmullRom,
      slerp: sampleSlerp,
      constant: sampleConstant,
      smooth: sampleSmooth,
    };
    for (const mode of MODES) {
      for (const time of [-3, 0, 0.6, 1.25, 3.9, 12]) {
        const out = new Float64Array(6);
        expect(samplers[mode](demoTrack(), time, out, 1)).toBe(out);
        expect(Array.from(out.subarray(1, 5))).toEqual(sample(demoTrack(), time, mode));
      }
    }
  });

  it('works from any cursor value, and on hand-built tracks without caches', () => {
    const track = demoTrack();
    const expected = sample(demoTrack(), 3, 'slerp');
    for (const cursor of [-5, 0, 2, 3, 4, 99, 2.5, Number.NaN]) {
      track.cursor = cursor;
      expect(sample(track, 3, 'slerp')).toEqual(expected);
    }
    const bare: Track = { times: track.times, values: track.values, stride: 4 };
    expect(sample(bare, 3, 'slerp')).toEqual(expected);
    expect(sample(bare, 3, 'linear')).toEqual(sample(demoTrack(), 3, 'linear'));
  });

  it('shares slerp cache slots on long tracks without mixing intervals up', () => {
    const keyCount = 3000; // more intervals than cache slots
    const times = Array.from({ length: keyCount }, (_, i) => i);
    const values: number[] = [];
    for (let i = 0; i < keyCount; i++) values.push(...eulerToQuat([i * 7.1, i * 3.3, i * 1.7]));
    const track = createTrack(times, values, 4);
    const expected = (time: number) => {
      const i = Math.floor(time);
      const t = time - i;
      return Array.from(
        slerpFlat(new Float64Array(4), 0, track.values, i * 4, track.values, i * 4 + 4, t),
      );
    };
    // i and i + 1024 land in the same slot: alternate between them.
    for (const time of [10.5, 1034.5, 10.25, 2058.75, 1034.5, 10.5]) {
      expect(sample(track, time, 'slerp')).toEqual(expected(time));
    }
  });

  it('serves fresh slerp results after values are edited in place and the caches reset', () => {
    const track = demoTrack();
    sample(track, 0.5, 'slerp');
    track.values.set(eulerToQuat([0, 0, 170]), 4);
    resetTrackCaches(track);
    const fresh = createTrack(track.times, track.values, 4);
    expect(sample(track, 0.6, 'slerp')).toEqual(sample(fresh, 0.6, 'slerp'));
  });

  it('rejects slerp on a stride that is not a multiple of 4, unknown modes and empty tracks', () => {
    const track = createTrack([0, 1], [0, 0, 0, 1, 1, 1], 3);
    expect(() => sampleTrack(track, 0.5, 'slerp', [0, 0, 0])).toThrow(RangeError);
    expect(() => sampleTrack(track, 0.5, 'cubic' as InterpolationMode, [0, 0, 0])).toThrow(
      TypeError,
    );
    // The same checks hold when the time falls on a key or outside the keys.
    expect(() => sampleTrack(track, 1, 'slerp', [0, 0, 0])).toThrow(RangeError);
    expect(() => sampleTrack(track, -5, 'cubic' as InterpolationMode, [0, 0, 0])).toThrow(
      TypeError,
    );
    const empty: Track = { times: new Float64Array(0), values: new Float64Array(0), stride: 1 };
    expect(() => sampleTrack(empty, 0, 'linear', [0])).toThrow(RangeError);
  });
});
