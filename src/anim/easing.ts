// Easing: a remap of a segment's progress t ∈ [0, 1] before its kernel runs
// (Theatre.js-style tweens, CSS `cubic-bezier`). Because only t changes, an
// eased slerp is still exactly the shortest arc between its keys, and every
// mode keeps its exact key values at t = 0 and t = 1.
//
// A CSS cubic-bezier(x1, y1, x2, y2) is the Bezier curve from (0, 0) to (1, 1)
// with control points (x1, y1) and (x2, y2), x1 and x2 in [0, 1] so that x is
// monotone in the curve parameter s:
//   x(s) = 3(1 − s)²s·x1 + 3(1 − s)s²·x2 + s³,   y(s) likewise with y1, y2.
// The eased progress at t is y(s) for the s with x(s) = t (CSS Easing
// Functions Level 1, §2.2). s is found by Newton's method from s = t, falling
// back to bisection when the slope is too flat, to 1e-12 in x (≤ 40 steps).

import type { Track } from './track.ts';

/** CSS presets (CSS Easing Functions Level 1): the control points x1, y1, x2, y2. */
export const EASING_PRESETS = {
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
} as const satisfies Record<string, readonly [number, number, number, number]>;

export type EasingPreset = keyof typeof EASING_PRESETS;

/** x(s) or y(s) of a unit cubic Bezier with inner control values p1, p2 (Horner form). */
function bezierAt(p1: number, p2: number, s: number): number {
  // 3(1−s)²s·p1 + 3(1−s)s²·p2 + s³ = ((1 + 3p1 − 3p2)s − 6p1 + 3p2)s² + 3p1·s
  return ((1 + 3 * p1 - 3 * p2) * s + (3 * p2 - 6 * p1)) * s * s + 3 * p1 * s;
}

/** dx/ds of the same curve. */
function bezierSlope(p1: number, p2: number, s: number): number {
  return (3 * (1 + 3 * p1 - 3 * p2) * s + 2 * (3 * p2 - 6 * p1)) * s + 3 * p1;
}

/** Tolerance in x for the solve, and its step limit. */
const SOLVE_EPSILON = 1e-12;
const SOLVE_STEPS = 40;

/**
 * The eased progress of cubic-bezier(x1, y1, x2, y2) at t: exactly 0 at
 * t ≤ 0 and exactly 1 at t ≥ 1 (so keys stay exact), y(s) with x(s) = t in
 * between. x1 and x2 must be in [0, 1] (checked where easings are loaded, not
 * here); y1 and y2 may leave [0, 1] (overshoot).
 */
export function cubicBezierEase(x1: number, y1: number, x2: number, y2: number, t: number): number {
  if (!(t > 0)) return 0;
  if (t >= 1) return 1;
  return bezierAt(y1, y2, solveBezierParameter(x1, x2, t));
}

/**
 * The curve parameter s ∈ [0, 1] at which the unit cubic Bezier with inner
 * x control values x1, x2 ∈ [0, 1] reaches x(s) = t, for t in (0, 1) (0 for
 * t ≤ 0, 1 for t ≥ 1): the easing's solve, shared by the Bezier interpolation
 * kernel (bezier.ts) so that both solve exactly alike.
 */
export function solveBezierParameter(x1: number, x2: number, t: number): number {
  if (!(t > 0)) return 0;
  if (t >= 1) return 1;
  let s = t;
  for (let n = 0; n < 8; n++) {
    const dx = bezierAt(x1, x2, s) - t;
    if (Math.abs(dx) < SOLVE_EPSILON) return s;
    const slope = bezierSlope(x1, x2, s);
    if (Math.abs(slope) < 1e-6) break;
    s -= dx / slope;
    if (!(s > 0 && s < 1)) break;
  }
  // Bisection on [0, 1]: x is monotone there.
  let lo = 0;
  let hi = 1;
  s = t;
  for (let n = 0; n < SOLVE_STEPS; n++) {
    const x = bezierAt(x1, x2, s);
    if (Math.abs(x - t) < SOLVE_EPSILON) break;
    if (x < t) lo = s;
    else hi = s;
    s = 0.5 * (lo + hi);
  }
  return s;
}

/**
 * Easing of a track's interval i, when the track has any: `easing` holds 4
 * numbers per interval (x1, y1, x2, y2; x1 = NaN for none). Returns t itself
 * for an interval without easing.
 */
export function easeProgress(easing: Float64Array, i: number, t: number): number {
  const e = i * 4;
  const x1 = easing[e];
  if (Number.isNaN(x1)) return t; // no easing on this interval
  return cubicBezierEase(x1, easing[e + 1], easing[e + 2], easing[e + 3], t);
}

/** An easing as the document names it: a CSS preset or cubic-bezier control points. */
export type Easing = EasingPreset | readonly [number, number, number, number];

/**
 * Sets (or with null clears) the easing of `track`'s key interval `interval`
 * (from key `interval` to the next), allocating `track.easing` on first use.
 * RangeError for an interval that does not exist, an unknown preset, a
 * non-finite control value or x1 / x2 outside [0, 1] (time would run
 * backwards). Sampling caches need no reset: the cursor and interval cache do
 * not depend on easing, and a TrackBank reads it when it enters an interval
 * (build the bank after setting easings).
 */
export function setIntervalEasing(track: Track, interval: number, easing: Easing | null): void {
  const intervals = track.times.length - 1;
  if (!(Number.isInteger(interval) && interval >= 0 && interval < intervals)) {
    throw new RangeError(
      `setIntervalEasing: no key interval ${interval} (the track has ${intervals})`,
    );
  }
  let points: readonly number[];
  if (easing === null) points = [Number.NaN, Number.NaN, Number.NaN, Number.NaN];
  else if (typeof easing === 'string') {
    if (!Object.hasOwn(EASING_PRESETS, easing)) {
      throw new RangeError(`setIntervalEasing: unknown easing '${String(easing)}'`);
    }
    points = EASING_PRESETS[easing];
  } else {
    points = easing;
    const [x1, y1, x2, y2] = easing;
    if (![x1, y1, x2, y2].every(Number.isFinite) || x1 < 0 || x1 > 1 || x2 < 0 || x2 > 1) {
      throw new RangeError(
        `setIntervalEasing: cubic-bezier needs finite numbers with x1, x2 in [0, 1], got [${easing.join(', ')}]`,
      );
    }
  }
  if (!track.easing) {
    if (easing === null) return;
    track.easing = new Float64Array(intervals * 4).fill(Number.NaN);
    // An eased track takes the samplers' per-interval path (sample.ts), so
    // the one-mode paths never look for easing: all 0 = the sampler's mode.
    track.modes ??= new Uint8Array(intervals);
  }
  track.easing.set(points, interval * 4);
}
