// Bezier handle rules (Blender's handle types, F-curve flavour): the handles
// a key gets when none are stored, computed from its neighbouring keys on the
// same track. A handle is an OFFSET (dFrame, dValue) from its key; the
// in-handle points back (dFrame ≤ 0), the out-handle forward (dFrame ≥ 0).
//
// For key i with frame f and value v of one component, h_in = f − f_prev and
// h_out = f_next − f (the neighbouring intervals):
//
//   auto-clamped (Blender's default, "Auto Clamped"): each handle is 1/3 of
//     its interval long in frames (so a segment between two such keys has
//     x(s) linear in s), along one slope m:
//       in = (−h_in/3, −m·h_in/3),  out = (h_out/3, m·h_out/3).
//     m = 0 at the first and last key (the track holds its end values, so the
//     curve arrives flat, as Blender does with constant extrapolation) and at
//     a local extremum or plateau ((v_prev − v)·(v_next − v) ≥ 0). Elsewhere
//     m is the mean of the two secant slopes s_in = (v − v_prev)/h_in and
//     s_out = (v_next − v)/h_out, clamped to |m| ≤ 3·min(|s_in|, |s_out|) so
//     that neither handle passes its neighbour's value: every control point
//     of a segment then lies between its two key values and the curve never
//     overshoots (Bernstein convex hull).
//   vector: each handle points at its neighbour key, 1/3 of the way:
//       in = ((f_prev − f)/3, (v_prev − v)/3),  out = ((f_next − f)/3, (v_next − v)/3);
//     (0, 0) where there is no neighbour. Two vector keys make a straight line.
//   aligned / free: stored with the key (the document's `handles`); the
//     rules above are only their starting point.
//
// No allocation: results go into the caller's buffer.

import type { NumberBuffer } from './types.ts';

/** The handle types with a rule (aligned and free handles are stored, not computed). */
export type ComputedHandleType = 'auto-clamped' | 'vector';

/**
 * Writes key `key`'s handles for component `component` of a track's keys
 * (`times` ascending, `values` key-major with `stride` numbers per key) by
 * the `type` rule (header), as in dFrame, in dValue, out dFrame, out dValue
 * to out[o … o + 3]; returns out.
 */
export function computeHandles<T extends NumberBuffer>(
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  stride: number,
  component: number,
  key: number,
  type: ComputedHandleType,
  out: T,
  o = 0,
): T {
  const last = times.length - 1;
  const f = times[key];
  const v = values[key * stride + component];
  const hasPrev = key > 0;
  const hasNext = key < last;
  const hIn = hasPrev ? f - times[key - 1] : 0;
  const hOut = hasNext ? times[key + 1] - f : 0;
  const dIn = hasPrev ? values[(key - 1) * stride + component] - v : 0;
  const dOut = hasNext ? values[(key + 1) * stride + component] - v : 0;
  if (type === 'vector') {
    // + 0: no −0 in a document that stores these (a missing neighbour gives 0 · −1).
    out[o] = -hIn / 3 + 0;
    out[o + 1] = dIn / 3 + 0;
    out[o + 2] = hOut / 3 + 0;
    out[o + 3] = dOut / 3 + 0;
    return out;
  }
  const m = hasPrev && hasNext ? clampedSlope(-dIn / hIn, dOut / hOut, dIn * dOut >= 0) : 0;
  out[o] = -hIn / 3 + 0;
  out[o + 1] = (-m * hIn) / 3 + 0;
  out[o + 2] = hOut / 3 + 0;
  out[o + 3] = (m * hOut) / 3 + 0;
  return out;
}

/** Auto-clamped slope of an interior key from its secant slopes (header). */
function clampedSlope(sIn: number, sOut: number, extremum: boolean): number {
  if (extremum) return 0;
  const mean = (sIn + sOut) / 2;
  const limit = 3 * Math.min(Math.abs(sIn), Math.abs(sOut));
  return Math.min(Math.max(mean, -limit), limit);
}

/**
 * Aligned handles: `moved` was just edited; returns in `out` (2 numbers) the
 * other handle turned to point the opposite way, keeping its length, so the
 * two stay collinear through the key. A zero-length `moved` leaves `other`
 * as it is.
 */
export function alignHandle<T extends NumberBuffer>(
  moved: ArrayLike<number>,
  other: ArrayLike<number>,
  out: T,
): T {
  const movedLength = Math.hypot(moved[0], moved[1]);
  if (movedLength === 0) {
    out[0] = other[0];
    out[1] = other[1];
    return out;
  }
  const k = -Math.hypot(other[0], other[1]) / movedLength;
  out[0] = moved[0] * k + 0;
  out[1] = moved[1] * k + 0;
  return out;
}
