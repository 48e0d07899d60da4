// Per-interval modes, the Bezier kernel and the handle rules (issue 11), in
// sampleTrack and TrackBank alike, against hand-computed values.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  alignHandle,
  computeHandles,
  createTrack,
  cubicBezierEase,
  eulerToQuat,
  type InterpolationMode,
  quatDot,
  sampleTrack,
  setIntervalBezier,
  setIntervalEasing,
  setIntervalMode,
  slerp,
  type Track,
  TrackBank,
} from '../../../src/anim/index.ts';
import { angularVelocity, SPIN_EULERS } from './reference.ts';

const sample = (track: Track, time: number, mode: InterpolationMode) =>
  Array.from(sampleTrack(track, time, mode, new Float64Array(track.stride)));

/** One component, keys (0, 0) and (10, 10), the interval a Bezier with these handles (offsets). */
function bezier(out: [number, number], into: [number, number]): Track {
  const track = createTrack([0, 10], [0, 10], 1);
  setIntervalBezier(track, 0, [out[0], out[1], into[0], into[1]]);
  return track;
}

describe('the Bezier kernel', () => {
  it('with ⅓-interval handles is the cubic in u itself: y = v1 + (v2 − v1)(3u² − 2u³) for flat handles', () => {
    const track = bezier([10 / 3, 0], [-10 / 3, 0]);
    for (const u of [0.1, 0.25, 0.5, 0.8]) {
      expect(sample(track, 10 * u, 'linear')[0]).toBeCloseTo(10 * (3 * u * u - 2 * u ** 3), 12);
    }
    expect(sample(track, 2.5, 'linear')[0]).toBeCloseTo(1.5625, 12);
  });

  it('solves x(s) = u for handles that bend time: x1 = x2 = 1 gives x = 1 − (1 − s)³', () => {
    // u = 0.875 → (1 − s)³ = 0.125 → s = ½ → y = 10·(3·½·¼ + ⅛) = 5.
    const track = bezier([10, 0], [0, 0]);
    expect(sample(track, 8.75, 'linear')[0]).toBeCloseTo(5, 10);
    // u = 0.488: s = 0.2 → y = 10·(3·0.8·0.04 + 0.008) = 1.04.
    expect(sample(track, 4.88, 'linear')[0]).toBeCloseTo(1.04, 10);
  });

  it('uses the handles’ values: out (⅓h, 5) and in (−⅓h, 0)', () => {
    // x linear in s = u; y = 3(1−u)²u·5 + 3(1−u)u²·10 + u³·10; at u = ½: 1.875 + 3.75 + 1.25.
    const track = bezier([10 / 3, 5], [-10 / 3, 0]);
    expect(sample(track, 5, 'linear')[0]).toBeCloseTo(6.875, 12);
  });

  it('clamps the handles’ frames into the interval, so time never runs backwards', () => {
    const clamped = bezier([30, 0], [5, 0]); // out reaches past the next key, in points forwards
    const reference = bezier([10, 0], [0, 0]);
    for (const frame of [0.5, 3, 8.75, 9.9]) {
      expect(sample(clamped, frame, 'linear')).toEqual(sample(reference, frame, 'linear'));
    }
    let previous = -1;
    for (let frame = 0; frame <= 10; frame += 0.05) {
      const v = sample(clamped, frame, 'linear')[0];
      expect(v).toBeGreaterThanOrEqual(previous);
      previous = v;
    }
  });

  it('is exact at the keys and holds the ends, as every mode', () => {
    const track = bezier([3, 7], [-3, -7]);
    expect(sample(track, 0, 'linear')).toEqual([0]);
    expect(sample(track, 10, 'linear')).toEqual([10]);
    expect(sample(track, -4, 'catmull-rom')).toEqual([0]);
    expect(sample(track, 14, 'catmull-rom')).toEqual([10]);
  });

  it('solves each component with its own handles', () => {
    const track = createTrack([0, 10], [0, 0, 10, 20], 2);
    setIntervalBezier(track, 0, [10 / 3, 0, -10 / 3, 0, 10, 0, 0, 0]);
    const [a, b] = sample(track, 8.75, 'linear');
    expect(a).toBeCloseTo(10 * (3 * 0.875 ** 2 - 2 * 0.875 ** 3), 12);
    expect(b).toBeCloseTo(10, 10); // 20 · ½
  });

  it('refuses bad intervals and handles', () => {
    const track = createTrack([0, 10], [0, 10], 1);
    expect(() => setIntervalBezier(track, 1, [1, 0, -1, 0])).toThrow(RangeError);
    expect(() => setIntervalBezier(track, 0, [1, 0, -1])).toThrow(RangeError);
    expect(() => setIntervalBezier(track, 0, [1, Number.NaN, -1, 0])).toThrow(RangeError);
    expect(() => setIntervalMode(track, 0, 'bezier' as never)).toThrow(RangeError);
    expect(() => setIntervalMode(track, 0, 'cubic' as never)).toThrow(RangeError);
    expect(() => setIntervalMode(track, -1, 'linear')).toThrow(RangeError);
  });
});

describe('handle rules', () => {
  const times = [0, 10, 30];
  const values = [0, 10, 20];
  const handles = (type: 'auto-clamped' | 'vector', key: number, v = values, t = times) =>
    Array.from(computeHandles(t, v, 1, 0, key, type, new Float64Array(4)));

  it('auto-clamped: ⅓ of each interval along the mean secant slope', () => {
    // Secants 1 and 0.5: m = 0.75 → in (−10/3, −2.5), out (20/3, 5).
    const [inX, inY, outX, outY] = handles('auto-clamped', 1);
    expect([inX, outX]).toEqual([-10 / 3, 20 / 3]);
    expect(inY).toBeCloseTo(-2.5, 14);
    expect(outY).toBeCloseTo(5, 14);
  });

  it('auto-clamped: flat at the first and last key, at extrema and plateaus', () => {
    expect(handles('auto-clamped', 0)).toEqual([0, 0, 10 / 3, 0]);
    expect(handles('auto-clamped', 2)).toEqual([-20 / 3, 0, 0, 0]);
    expect(handles('auto-clamped', 1, [0, 10, 0])).toEqual([-10 / 3, 0, 20 / 3, 0]);
    expect(handles('auto-clamped', 1, [0, 10, 10])).toEqual([-10 / 3, 0, 20 / 3, 0]);
  });

  it('auto-clamped: the slope is clamped so no handle passes its neighbour’s value', () => {
    // Secants 10 and 0.5 (frames 0, 1, 2; values 0, 10, 10.5): mean 5.25, clamped to 3 · 0.5.
    const [, inY, outX, outY] = handles('auto-clamped', 1, [0, 10, 10.5], [0, 1, 2]);
    expect(outX).toBeCloseTo(1 / 3, 15);
    expect(10 + outY).toBeCloseTo(10.5, 14);
    expect(inY).toBeCloseTo(-0.5, 14);
  });

  it('auto-clamped curves never overshoot monotone keys', () => {
    const t = [0, 1, 2, 12];
    const v = [0, 10, 10.5, 11];
    const track = createTrack(t, v, 1);
    for (let i = 0; i < 3; i++) {
      const a = computeHandles(t, v, 1, 0, i, 'auto-clamped', new Float64Array(4));
      const b = computeHandles(t, v, 1, 0, i + 1, 'auto-clamped', new Float64Array(4));
      setIntervalBezier(track, i, [a[2], a[3], b[0], b[1]]);
    }
    let previous = 0;
    for (let frame = 0; frame <= 12; frame += 0.01) {
      const value = sample(track, frame, 'linear')[0];
      expect(value).toBeGreaterThanOrEqual(previous - 1e-12);
      expect(value).toBeLessThanOrEqual(11);
      previous = value;
    }
  });

  it('vector: ⅓ of the way to each neighbour key; (0, 0) where there is none', () => {
    const [inX, inY, outX, outY] = handles('vector', 1);
    expect([inX, inY, outX, outY]).toEqual([-10 / 3, -10 / 3, 20 / 3, 10 / 3]);
    expect(handles('vector', 0)).toEqual([0, 0, 10 / 3, 10 / 3]);
    expect(handles('vector', 2)).toEqual([-20 / 3, -10 / 3, 0, 0]);
  });

  it('two vector keys make a straight line', () => {
    const track = createTrack([0, 10], [2, 12], 1);
    const a = computeHandles([0, 10], [2, 12], 1, 0, 0, 'vector', new Float64Array(4));
    const b = computeHandles([0, 10], [2, 12], 1, 0, 1, 'vector', new Float64Array(4));
    setIntervalBezier(track, 0, [a[2], a[3], b[0], b[1]]);
    for (const frame of [1, 2.5, 7.7])
      expect(sample(track, frame, 'linear')[0]).toBeCloseTo(2 + frame, 12);
  });

  it('aligned: the other handle turns opposite the moved one, keeping its length', () => {
    const out = alignHandle([3, 4], [-1, 0], [0, 0]);
    expect(out[0]).toBeCloseTo(-0.6, 15);
    expect(out[1]).toBeCloseTo(-0.8, 15);
    expect(alignHandle([0, 0], [-1, 2], [0, 0])).toEqual([-1, 2]);
  });
});

describe('per-interval modes', () => {
  /** Keys at 0, 10, 20, 30 (values 0, 10, 40, 90 in one component). */
  const track = () => createTrack([0, 10, 20, 30], [0, 10, 40, 90], 1);

  it("replace the sampler's mode on their interval only", () => {
    const t = track();
    setIntervalMode(t, 1, 'constant');
    expect(sample(t, 5, 'linear')).toEqual([5]);
    expect(sample(t, 15, 'linear')).toEqual([10]);
    expect(sample(t, 19.999, 'linear')).toEqual([10]);
    expect(sample(t, 20, 'linear')).toEqual([40]);
    expect(sample(t, 25, 'linear')).toEqual([65]);
    // Catmull-Rom default around it: 25 on the last interval of p = 10, 40, 90, 90.
    expect(sample(t, 25, 'catmull-rom')[0]).toBeCloseTo(
      0.5 *
        (2 * 40 +
          (-10 + 90) * 0.5 +
          (2 * 10 - 5 * 40 + 4 * 90 - 90) * 0.25 +
          (-10 + 3 * 40 - 3 * 90 + 90) * 0.125),
      12,
    );
    setIntervalMode(t, 1, null);
    expect(sample(t, 15, 'linear')).toEqual([25]);
  });

  it('a Linear interval inside a Catmull-Rom track, a Catmull-Rom one inside a linear track', () => {
    const t = track();
    setIntervalMode(t, 0, 'linear');
    setIntervalMode(t, 2, 'catmull-rom');
    expect(sample(t, 5, 'catmull-rom')).toEqual([5]);
    // Interval 2: p0..p3 = 10, 40, 90, 90 at t = ½.
    const expected =
      0.5 *
      (2 * 40 + (90 - 10) * 0.5 + (20 - 200 + 360 - 90) * 0.25 + (-10 + 120 - 270 + 90) * 0.125);
    expect(sample(t, 25, 'linear')[0]).toBeCloseTo(expected, 12);
  });

  it('easing applies to the interval’s own mode', () => {
    const t = track();
    setIntervalMode(t, 2, 'linear');
    setIntervalEasing(t, 2, 'ease-in');
    const e = cubicBezierEase(0.42, 0, 1, 1, 0.3);
    expect(sample(t, 23, 'catmull-rom')[0]).toBe(40 + 50 * e);
  });

  it('write into the caller’s buffer and return it (no allocation)', () => {
    const t = track();
    setIntervalMode(t, 0, 'constant');
    const out = new Float64Array(3);
    expect(sampleTrack(t, 4, 'linear', out, 2)).toBe(out);
    expect(out[2]).toBe(0);
  });

  it('on quaternions: constant holds, smooth and slerp as their own modes', () => {
    const keys = [
      [0, 0, 0],
      [0, 0, 90],
      [0, 90, 90],
      [90, 90, 90],
    ].flatMap((e) => [...eulerToQuat(e)]);
    const t = createTrack([0, 10, 20, 30], keys, 4);
    setIntervalMode(t, 0, 'constant');
    setIntervalMode(t, 1, 'smooth');
    expect(sample(t, 7, 'slerp')).toEqual(keys.slice(0, 4));
    const mid = sample(t, 25, 'slerp');
    const exact = slerp(keys.slice(8, 12), keys.slice(12, 16), 0.5);
    for (let k = 0; k < 4; k++) expect(mid[k]).toBeCloseTo(exact[k], 15);
    expect(Math.hypot(...sample(t, 15, 'slerp'))).toBeCloseTo(1, 14);
  });
});

describe('TrackBank with per-interval modes', () => {
  const MODES_3 = [null, 'constant', 'linear', 'catmull-rom', 'bezier'] as const;
  const MODES_4 = [null, 'constant', 'slerp', 'smooth'] as const;

  /** A track with random modes, easings and Bezier handles on its intervals. */
  function curvedArb(stride: 3 | 4) {
    const modes = stride === 3 ? MODES_3 : MODES_4;
    return fc
      .array(fc.integer({ min: -40, max: 40 }), { minLength: 1, maxLength: 12 })
      .map((ts) => [...new Set(ts)].sort((a, b) => a - b))
      .chain((times) =>
        fc.tuple(
          fc.constant(times),
          fc.array(fc.double({ min: -5, max: 5, noNaN: true }), {
            minLength: times.length * stride,
            maxLength: times.length * stride,
          }),
          fc.array(
            fc.tuple(
              fc.constantFrom(...modes),
              fc.option(
                fc.constantFrom('ease-in', 'ease-out', 'ease-in-out') as fc.Arbitrary<'ease-in'>,
              ),
              fc.array(fc.double({ min: -20, max: 20, noNaN: true }), {
                minLength: 4 * stride,
                maxLength: 4 * stride,
              }),
            ),
            { minLength: times.length, maxLength: times.length },
          ),
        ),
      );
  }

  function build(
    stride: 3 | 4,
    [times, values, intervals]: [number[], number[], [string | null, 'ease-in' | null, number[]][]],
  ) {
    // Quaternions must be non-zero: w is nudged away from 0 (on a copy: specs are built twice).
    const keyValues = [...values];
    if (stride === 4) for (let j = 3; j < keyValues.length; j += 4) keyValues[j] += 6;
    const track = createTrack(times, keyValues, stride);
    for (let i = 0; i + 1 < times.length; i++) {
      const [mode, easing, handles] = intervals[i];
      if (mode === 'bezier') setIntervalBezier(track, i, handles);
      else setIntervalMode(track, i, mode as 'linear' | null);
      setIntervalEasing(track, i, easing);
    }
    return track;
  }

  for (const stride of [3, 4] as const) {
    it(`equals sampleTrack bit for bit, playing and scrubbing (stride ${stride})`, () => {
      const defaults: InterpolationMode[] = stride === 3 ? ['linear', 'catmull-rom'] : ['slerp'];
      fc.assert(
        fc.property(
          fc.array(curvedArb(stride), { minLength: 1, maxLength: 4 }),
          fc.array(
            fc.tuple(fc.double({ min: -45, max: 45, noNaN: true }), fc.constantFrom(...defaults)),
            {
              minLength: 1,
              maxLength: 30,
            },
          ),
          (specs, samples) => {
            const bank = new TrackBank(
              specs.map((spec) => build(stride, spec)),
              stride,
            );
            const out = new Float64Array(specs.length * stride);
            for (const [time, mode] of samples) {
              bank.sampleAll(time, mode, out, 0, stride);
              specs.forEach((spec, j) => {
                const expected = sampleTrack(
                  build(stride, spec),
                  time,
                  mode,
                  new Float64Array(stride),
                );
                for (let k = 0; k < stride; k++) {
                  if (!Object.is(out[j * stride + k], expected[k])) {
                    expect([time, mode, j, k, out[j * stride + k]]).toEqual([
                      time,
                      mode,
                      j,
                      k,
                      expected[k],
                    ]);
                  }
                }
              });
            }
          },
        ),
        { numRuns: 80, seed: 11 },
      );
    });
  }
});

describe("'smooth' on unevenly spaced keys", () => {
  const frames = [0, 4, 20, 23, 40];
  function spin(): Track {
    const values = SPIN_EULERS.flatMap((e) => [...eulerToQuat(e)]);
    for (let j = 4; j < values.length; j += 4) {
      if (quatDot(values.slice(j - 4, j), values.slice(j, j + 4)) < 0) {
        for (let k = 0; k < 4; k++) values[j + k] = -values[j + k];
      }
    }
    return createTrack(frames, values, 4);
  }

  it('is C¹ in time: the angular velocity (per frame) is the same on both sides of every interior key', () => {
    const track = spin();
    const h = 1e-6;
    for (const key of [4, 20, 23]) {
      const before = angularVelocity((f) => sample(track, f, 'smooth'), key - h / 2, h / 2);
      const after = angularVelocity((f) => sample(track, f, 'smooth'), key + h / 2, h / 2);
      const speed = Math.hypot(...before);
      expect(speed).toBeGreaterThan(0.01);
      expect(Math.hypot(...before.map((v, c) => v - after[c]))).toBeLessThan(1e-4 * speed);
    }
  });

  it('still passes exactly through the keys, unit length, without flips', () => {
    const track = spin();
    frames.forEach((frame, k) => {
      expect(sample(track, frame, 'smooth')).toEqual(
        Array.from(track.values.subarray(4 * k, 4 * k + 4)),
      );
    });
    let previous = sample(track, 0, 'smooth');
    for (let frame = 0.1; frame <= 40; frame += 0.1) {
      const q = sample(track, frame, 'smooth');
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-14);
      expect(quatDot(previous, q)).toBeGreaterThan(0.99);
      previous = q;
    }
  });
});
