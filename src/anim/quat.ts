// Quaternion building blocks, components stored [x, y, z, w], double precision.
//
// slerp is written by hand: gl-matrix's `quat.slerp` switches to plain lerp
// (unnormalised) when 1 − cos θ < 1e-6, takes θ from `acos` (which loses half
// its digits near 0), and has no exact t = 0 / t = 1. three.js r187 does the
// same below ~3.6°. Here the angle comes from Kahan's formula
//   θ/2 = atan2(‖ |b|a − |a|b ‖, ‖ |b|a + |a|b ‖)
// (W. Kahan, "How Futile are Mindless Assessments of Roundoff in
// Floating-Point Computation?", 2006, §12), which is accurate for every angle,
// and the weights sin((1 − t)θ) / sin θ, sin(tθ) / sin θ stay accurate down to
// θ ≈ 1e-17 because both sines are of small, accurately known arguments.
// Multiply / normalise / dot come from gl-matrix.

import { quat } from 'gl-matrix';
import type { NumberBuffer } from './types.ts';

type GlQuatIn = Parameters<typeof quat.dot>[0];
type GlQuatOut = Parameters<typeof quat.normalize>[0];

/**
 * Spherical linear interpolation of the rotations src0[off0..off0+3] and
 * src1[off1..off1+3] (x, y, z, w) at t (0 → first, 1 → second; values outside
 * [0, 1] extrapolate along the same great circle), written to
 * dst[dstOffset..dstOffset+3]. Takes the shorter arc: the second quaternion is
 * negated when the 4-D dot product is negative (not when it is 0). Inputs need
 * not be unit length (they are normalised) but must be finite and non-zero:
 * this hot-path kernel does not check. The result is unit length; at t = 0 it
 * is exactly `normalizeQuat(first)`, at t = 1 exactly `normalizeQuat(±second)`
 * with the shorter-arc sign (so it is −second when the dot product is
 * negative), and it is the first quaternion, never NaN, when the two are equal
 * or opposite. No allocation. dst may alias either source. Returns dst.
 */
export function slerpFlat<T extends NumberBuffer>(
  dst: T,
  dstOffset: number,
  src0: ArrayLike<number>,
  off0: number,
  src1: ArrayLike<number>,
  off1: number,
  t: number,
): T {
  const ax = src0[off0];
  const ay = src0[off0 + 1];
  const az = src0[off0 + 2];
  const aw = src0[off0 + 3];
  let bx = src1[off1];
  let by = src1[off1 + 1];
  let bz = src1[off1 + 2];
  let bw = src1[off1 + 3];
  // Squared lengths summed in gl-matrix's order, so the t = 0 / 1 and a = b
  // results are bit-identical to normalizeQuat.
  const na2 = ax * ax + ay * ay + az * az + aw * aw;
  const nb2 = bx * bx + by * by + bz * bz + bw * bw;
  if (ax * bx + ay * by + az * bz + aw * bw < 0) {
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  if (t === 0) return writeScaled(dst, dstOffset, ax, ay, az, aw, 1 / Math.sqrt(na2));
  if (t === 1) return writeScaled(dst, dstOffset, bx, by, bz, bw, 1 / Math.sqrt(nb2));
  const na = Math.sqrt(na2);
  const nb = Math.sqrt(nb2);
  // u = |b|a − |a|b and v = |b|a + |a|b: |u| = 2|a||b| sin(θ/2),
  // |v| = 2|a||b| cos(θ/2), with θ ∈ [0, π/2] the 4-D angle between a and b.
  const ux = nb * ax - na * bx;
  const uy = nb * ay - na * by;
  const uz = nb * az - na * bz;
  const uw = nb * aw - na * bw;
  const vx = nb * ax + na * bx;
  const vy = nb * ay + na * by;
  const vz = nb * az + na * bz;
  const vw = nb * aw + na * bw;
  const u2 = ux * ux + uy * uy + uz * uz + uw * uw;
  // The same rotation (after the flip this also covers a = −b): θ = 0.
  if (u2 === 0) return writeScaled(dst, dstOffset, ax, ay, az, aw, 1 / na);
  const v2 = vx * vx + vy * vy + vz * vz + vw * vw;
  const lu = Math.sqrt(u2);
  const lv = Math.sqrt(v2);
  const theta = 2 * Math.atan2(lu, lv);
  // 1 / sin θ = (|u|² + |v|²) / (2|u||v|): the |a||b| scale cancels.
  const invSin = (u2 + v2) / (2 * lu * lv);
  const s0 = (Math.sin((1 - t) * theta) * invSin) / na;
  const s1 = (Math.sin(t * theta) * invSin) / nb;
  dst[dstOffset] = s0 * ax + s1 * bx;
  dst[dstOffset + 1] = s0 * ay + s1 * by;
  dst[dstOffset + 2] = s0 * az + s1 * bz;
  dst[dstOffset + 3] = s0 * aw + s1 * bw;
  return dst;
}

/** dst[o..o+3] = (x, y, z, w)·k; returns dst. */
function writeScaled<T extends NumberBuffer>(
  dst: T,
  o: number,
  x: number,
  y: number,
  z: number,
  w: number,
  k: number,
): T {
  dst[o] = x * k;
  dst[o + 1] = y * k;
  dst[o + 2] = z * k;
  dst[o + 3] = w * k;
  return dst;
}

/** Throws RangeError unless q[0..3] are finite and not all zero. */
function assertUsableQuat(q: ArrayLike<number>, fn: string, name: string): void {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(n2 > 0 && n2 < Infinity)) {
    throw new RangeError(
      `${fn}: ${name} must be a finite, non-zero quaternion, got [${q[0]}, ${q[1]}, ${q[2]}, ${q[3]}]`,
    );
  }
}

/**
 * Spherical linear interpolation between rotations a and b ([x, y, z, w], any
 * non-zero length) at t; see `slerpFlat` for the exact guarantees (shorter
 * arc, unit result, exact endpoints with t = 1 giving the sign-adjusted b, no
 * NaN for a = ±b). Throws RangeError for a zero or non-finite input. Writes
 * into `out` (may alias a or b) when given, else returns a new Float64Array(4).
 */
export function slerp(a: ArrayLike<number>, b: ArrayLike<number>, t: number): Float64Array;
export function slerp<T extends NumberBuffer>(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  out: T,
): T;
export function slerp(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  out: NumberBuffer = new Float64Array(4),
): NumberBuffer {
  assertUsableQuat(a, 'slerp', 'a');
  assertUsableQuat(b, 'slerp', 'b');
  return slerpFlat(out, 0, a, 0, b, 0, t);
}

/**
 * Hamilton product a·b ([x, y, z, w]): the rotation b followed by a. gl-matrix
 * `quat.multiply`. Writes into `out` (may alias a or b) when given.
 */
export function quatMultiply(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array;
export function quatMultiply<T extends NumberBuffer>(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  out: T,
): T;
export function quatMultiply(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  out: NumberBuffer = new Float64Array(4),
): NumberBuffer {
  // gl-matrix only indexes its arguments; its types merely ask for Iterable.
  quat.multiply(out as GlQuatOut, a as GlQuatIn, b as GlQuatIn);
  return out;
}

/**
 * q / |q| ([x, y, z, w]), gl-matrix `quat.normalize` (multiplies by 1/√(q·q)).
 * Throws RangeError for a zero or non-finite quaternion instead of returning
 * zeros. Writes into `out` (may alias q) when given.
 */
export function normalizeQuat(q: ArrayLike<number>): Float64Array;
export function normalizeQuat<T extends NumberBuffer>(q: ArrayLike<number>, out: T): T;
export function normalizeQuat(
  q: ArrayLike<number>,
  out: NumberBuffer = new Float64Array(4),
): NumberBuffer {
  assertUsableQuat(q, 'normalizeQuat', 'q');
  quat.normalize(out as GlQuatOut, q as GlQuatIn);
  return out;
}

/** 4-D dot product a·b: cos of half the angle between two unit rotations (±). */
export function quatDot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return quat.dot(a as GlQuatIn, b as GlQuatIn);
}

/**
 * Makes a flat list of quaternions (stride 4, x y z w each) hemisphere-
 * consistent in place: each one whose dot product with its (already fixed)
 * predecessor is negative is negated, so consecutive keys of a slerp or
 * per-component track take the short way. Rotations are unchanged. Returns
 * `values`.
 */
export function alignQuatHemispheres<T extends NumberBuffer>(values: T): T {
  if (values.length % 4 !== 0) {
    throw new RangeError(
      `alignQuatHemispheres: length ${values.length} is not a multiple of 4 (x, y, z, w per key)`,
    );
  }
  for (let o = 4; o < values.length; o += 4) {
    const dot =
      values[o - 4] * values[o] +
      values[o - 3] * values[o + 1] +
      values[o - 2] * values[o + 2] +
      values[o - 1] * values[o + 3];
    if (dot < 0) {
      values[o] = -values[o];
      values[o + 1] = -values[o + 1];
      values[o + 2] = -values[o + 2];
      values[o + 3] = -values[o + 3];
    }
  }
  return values;
}
