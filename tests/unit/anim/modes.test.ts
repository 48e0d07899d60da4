// The curves issue's first kernels: 'constant' and per-interval easing, in
// sampleTrack and TrackBank alike, against hand-computed values.

import { describe, expect, it } from 'vitest';
import {
  alignQuatHemispheres,
  createTrack,
  cubicBezierEase,
  EASING_PRESETS,
  eulerToQuat,
  type InterpolationMode,
  quatDot,
  sampleTrack,
  setIntervalEasing,
  slerp,
  TrackBank,
} from '../../../src/anim/index.ts';
import { angularVelocity, SPIN_EULERS } from './reference.ts';

const sample = (track: ReturnType<typeof createTrack>, time: number, mode: InterpolationMode) =>
  Array.from(sampleTrack(track, time, mode, new Float64Array(track.stride)));

describe("'constant' interpolation", () => {
  const track = () => createTrack([0, 10, 20], [1, 2, 3, 4, 5, 6, 7, 8, 9], 3);

  it('holds each key until the next, exactly, and the ends as every mode does', () => {
    const t = track();
    expect(sample(t, -5, 'constant')).toEqual([1, 2, 3]);
    expect(sample(t, 0, 'constant')).toEqual([1, 2, 3]);
    expect(sample(t, 9.999, 'constant')).toEqual([1, 2, 3]);
    expect(sample(t, 10, 'constant')).toEqual([4, 5, 6]);
    expect(sample(t, 15, 'constant')).toEqual([4, 5, 6]);
    expect(sample(t, 20, 'constant')).toEqual([7, 8, 9]);
    expect(sample(t, 99, 'constant')).toEqual([7, 8, 9]);
    expect(sample(t, Number.NaN, 'constant')).toEqual([1, 2, 3]);
  });

  it('gives the same numbers in a TrackBank', () => {
    const bank = new TrackBank([track(), track()], 3);
    const out = new Float64Array(6);
    for (const time of [-1, 0, 3, 10, 12.5, 19.99, 20, 30]) {
      bank.sampleAll(time, 'constant', out, 0, 3);
      const expected = sample(track(), time, 'constant');
      expect([...out]).toEqual([...expected, ...expected]);
    }
  });
});

describe('cubicBezierEase', () => {
  it('is the identity for cubic-bezier(0, 0, 1, 1) and for (⅓, ⅓, ⅔, ⅔)', () => {
    for (const t of [0.1, 0.25, 0.5, 0.9]) {
      expect(cubicBezierEase(0, 0, 1, 1, t)).toBeCloseTo(t, 11);
      expect(cubicBezierEase(1 / 3, 1 / 3, 2 / 3, 2 / 3, t)).toBeCloseTo(t, 11);
    }
  });

  it('is exactly 0 and 1 at (and beyond) the ends, so keys stay exact', () => {
    for (const [x1, y1, x2, y2] of Object.values(EASING_PRESETS)) {
      expect(cubicBezierEase(x1, y1, x2, y2, 0)).toBe(0);
      expect(cubicBezierEase(x1, y1, x2, y2, -1)).toBe(0);
      expect(cubicBezierEase(x1, y1, x2, y2, 1)).toBe(1);
      expect(cubicBezierEase(x1, y1, x2, y2, 2)).toBe(1);
    }
  });

  it('matches hand-computed points of the CSS presets', () => {
    // ease-in-out is symmetric: f(½) = ½ and f(1 − t) = 1 − f(t).
    const [a, b, c, d] = EASING_PRESETS['ease-in-out'];
    expect(cubicBezierEase(a, b, c, d, 0.5)).toBeCloseTo(0.5, 12);
    expect(cubicBezierEase(a, b, c, d, 0.2) + cubicBezierEase(a, b, c, d, 0.8)).toBeCloseTo(1, 12);
    // ease-in at curve parameter s = ½: x = 3·¼·½·0.42 + 3·½·¼·1 + ⅛ = 0.6575,
    // y = 3·½·¼·1 + ⅛ = 0.5.
    const [e, f, g, h] = EASING_PRESETS['ease-in'];
    expect(cubicBezierEase(e, f, g, h, 0.6575)).toBeCloseTo(0.5, 11);
    // ease-out mirrors ease-in: f_out(t) = 1 − f_in(1 − t).
    const [i, j, k, l] = EASING_PRESETS['ease-out'];
    for (const t of [0.1, 0.3, 0.7]) {
      expect(cubicBezierEase(i, j, k, l, t)).toBeCloseTo(
        1 - cubicBezierEase(e, f, g, h, 1 - t),
        11,
      );
    }
  });

  it('overshoots with y outside [0, 1] (back-out style)', () => {
    // cubic-bezier(0.3, 1.5, 0.7, 1.5): at s = ½, x = ½ and y = 3·⅛·1.5·2 + ⅛ = 1.25.
    expect(cubicBezierEase(0.3, 1.5, 0.7, 1.5, 0.5)).toBeCloseTo(1.25, 11);
  });

  it('solves flat-sloped curves too (x1 = x2 = 1: a vertical start)', () => {
    // cubic-bezier(1, 0, 1, 1): x(s) = 3(1−s)²s + 3(1−s)s² + s³ = 3s − 3s² + s³, y(s) = 3(1−s)s² + s³.
    for (const s of [0.05, 0.5, 0.95]) {
      const x = 3 * s - 3 * s * s + s ** 3;
      const y = 3 * (1 - s) * s * s + s ** 3;
      expect(cubicBezierEase(1, 0, 1, 1, x)).toBeCloseTo(y, 9);
    }
  });
});

describe('per-interval easing', () => {
  it('remaps the progress of that interval only, keeping the keys exact', () => {
    const track = createTrack([0, 10, 20], [0, 10, 20], 1);
    setIntervalEasing(track, 0, 'ease-in');
    const [a, b, c, d] = EASING_PRESETS['ease-in'];
    expect(sample(track, 0, 'linear')).toEqual([0]);
    expect(sample(track, 10, 'linear')).toEqual([10]);
    expect(sample(track, 6.575, 'linear')[0]).toBeCloseTo(5, 10);
    expect(sample(track, 4, 'linear')[0]).toBe(10 * cubicBezierEase(a, b, c, d, 0.4));
    expect(sample(track, 15, 'linear')).toEqual([15]); // interval 1 is not eased
    setIntervalEasing(track, 0, null);
    expect(sample(track, 4, 'linear')).toEqual([4]);
  });

  it('keeps an eased slerp unit length and on the shortest arc', () => {
    const qa = eulerToQuat([10, 20, 30]);
    const qb = eulerToQuat([170, -60, 200]);
    const track = createTrack([0, 1], [...qa, ...qb], 4);
    setIntervalEasing(track, 0, [0.8, -0.4, 0.2, 1.4]);
    for (let n = 1; n < 20; n++) {
      const q = sample(track, n / 20, 'slerp');
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
      // On the great circle through a and b: equal to slerp at the eased t.
      const eased = cubicBezierEase(0.8, -0.4, 0.2, 1.4, n / 20);
      expect(q).toEqual([...slerp(qa, qb, eased)]);
      // Shorter arc: never further from the path's ends than the arc between them allows.
      const arc = Math.acos(Math.min(1, Math.abs(quatDot(qa, qb))));
      if (eased >= 0 && eased <= 1) {
        expect(Math.acos(Math.min(1, Math.abs(quatDot(q, qa))))).toBeLessThanOrEqual(arc + 1e-12);
      }
    }
  });

  it('is honoured by TrackBank bit for bit', () => {
    const track = createTrack([0, 4, 8], [0, 1, 5], 1);
    setIntervalEasing(track, 1, 'ease-in-out');
    const bank = new TrackBank([track], 1);
    const out = new Float64Array(1);
    for (const time of [0, 1, 4, 5, 6, 7.5, 8]) {
      bank.sampleAll(time, 'catmull-rom', out, 0, 1);
      expect(out[0]).toBe(sampleTrack(track, time, 'catmull-rom', new Float64Array(1))[0]);
    }
  });

  it('refuses bad intervals, presets and control points', () => {
    const track = createTrack([0, 1], [0, 1], 1);
    expect(() => setIntervalEasing(track, 1, 'ease-in')).toThrow(RangeError);
    expect(() => setIntervalEasing(track, 0, 'bounce' as never)).toThrow(RangeError);
    expect(() => setIntervalEasing(track, 0, [1.2, 0, 0.5, 1])).toThrow(RangeError);
    expect(() => setIntervalEasing(track, 0, [0.2, Number.NaN, 0.5, 1])).toThrow(RangeError);
    expect(track.easing).toBeNull();
  });
});

describe("'smooth' rotation (SQUAD)", () => {
  /** Evenly spaced rotation keys, 10 frames apart, hemisphere-aligned as the scene's tracks are. */
  function spin() {
    const values: number[] = [];
    for (const e of SPIN_EULERS) values.push(...eulerToQuat(e));
    alignQuatHemispheres(values);
    return createTrack([0, 10, 20, 30, 40], values, 4);
  }

  const angularVelocityOf = (
    track: ReturnType<typeof createTrack>,
    frame: number,
    h: number,
    mode: InterpolationMode = 'smooth',
  ) => angularVelocity((f) => sample(track, f, mode), frame, h);

  const slerpVelocity = (track: ReturnType<typeof createTrack>, frame: number, h: number) =>
    angularVelocityOf(track, frame, h, 'slerp');

  it('passes exactly through every key and stays unit length between them', () => {
    const track = spin();
    for (let k = 0; k < 5; k++) {
      expect(sample(track, k * 10, 'smooth')).toEqual(
        Array.from(track.values.subarray(k * 4, k * 4 + 4)),
      );
    }
    for (let frame = 0.25; frame < 40; frame += 0.5) {
      expect(Math.abs(Math.hypot(...sample(track, frame, 'smooth')) - 1)).toBeLessThan(1e-14);
    }
  });

  it('is C¹: the angular velocity is continuous across the interior keys', () => {
    const track = spin();
    const h = 1e-6;
    for (const key of [10, 20, 30]) {
      // One-sided differences at the key: from the segment before and after it.
      const before = angularVelocityOf(track, key - h / 2, h / 2);
      const after = angularVelocityOf(track, key + h / 2, h / 2);
      const speed = Math.hypot(...before);
      expect(speed).toBeGreaterThan(0.01);
      const jump = Math.hypot(...before.map((v, c) => v - after[c]));
      expect(jump).toBeLessThan(1e-4 * speed);
      // Plain slerp turns a corner there: the same measure sees it.
      const slerpBefore = slerpVelocity(track, key - h / 2, h / 2);
      const slerpAfter = slerpVelocity(track, key + h / 2, h / 2);
      expect(Math.hypot(...slerpBefore.map((v, c) => v - slerpAfter[c]))).toBeGreaterThan(
        0.1 * speed,
      );
    }
  });

  it('never flips: consecutive samples stay close on the sphere', () => {
    const track = spin();
    let previous = sample(track, 0, 'smooth');
    for (let frame = 0.1; frame <= 40; frame += 0.1) {
      const q = sample(track, frame, 'smooth');
      expect(quatDot(previous, q)).toBeGreaterThan(0.99);
      previous = q;
    }
  });

  it('is bit for bit the same in a TrackBank, and refuses strides that are not quaternions', () => {
    const bank = new TrackBank([spin()], 4);
    const out = new Float64Array(4);
    for (const frame of [-1, 0, 3.3, 10, 17.5, 39.9, 45]) {
      bank.sampleAll(frame, 'smooth', out, 0, 4);
      expect([...out]).toEqual(sample(spin(), frame, 'smooth'));
    }
    expect(() =>
      sampleTrack(createTrack([0, 1], [0, 0, 0, 1, 1, 1], 3), 0.5, 'smooth', [0, 0, 0]),
    ).toThrow(RangeError);
  });
});
