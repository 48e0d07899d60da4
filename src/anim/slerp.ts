// Spherical linear interpolation of quaternions [x, y, z, w], double precision.
//
// Written by hand: gl-matrix's `quat.slerp` switches to plain, unnormalised
// lerp when 1 − cos θ < 1e-6, takes θ from `acos` (which loses half its digits
// near θ = 0) and has no exact t = 0 / t = 1; three.js r187 lerps and
// normalises below ~3.6°, up to ~1e-6 rad off. Here, with θ the 4-D angle
// between a and the shorter-arc b (so θ ∈ [0, π/2], half the rotation angle):
//   θ = atan2(|a ∧ b|, |a · b|),  |a ∧ b|² = Σ_{i<j} (a_i b_j − a_j b_i)²
// (the Lagrange identity |a|²|b|² = (a·b)² + |a ∧ b|²): both arguments are
// computed without cancellation, so θ is accurate to ~1e-16 absolute at every
// angle, where acos(a·b) or √(1 − (a·b)²) are not. Then, with â = a/|a|,
//   slerp = sin((1 − t)θ)/sin θ · â + sin(tθ)/sin θ · b̂,  sin θ = |a∧b|/(|a||b|)
// whose weights stay accurate down to θ ≈ 1e-17: both sines are of small,
// accurately known arguments and errors in θ cancel to first order.
//
// θ comes from atan(|a∧b| / |a·b|), the same as the atan2 on this quadrant and
// cheaper. The work splits into what depends on the pair only
// (`slerpPrepare`: θ and two scale factors) and what depends on t
// (`slerpApply`: two sines and a weighted sum), so a track sampler can keep
// the first across samples.

import type { NumberBuffer } from './types.ts';

/** Numbers `slerpPrepare` writes per pair: θ, c0, c1 (see there). */
export const SLERP_PREPARED_LENGTH = 3;

/**
 * Pair-only part of slerp for a = src0[off0..+3], b = src1[off1..+3], written
 * to prepared[at..at+2]:
 *   θ   4-D angle between a and ±b (shorter arc), radians, in [0, π/2];
 *   c0  |b| / |a ∧ b|,  c1 = ±|a| / |a ∧ b|: the weights of the raw a and b
 *       per sine (the sign is b's shorter-arc sign), so that
 *       slerp = sin((1 − t)θ)·c0·a + sin(tθ)·c1·b.
 * For exactly parallel a and b (a = ±b) all three are 0 and `slerpApply`
 * returns â. Inputs must be finite and non-zero; not checked (hot path).
 * `shorterArc = false` keeps b's sign (θ ∈ [0, π], the 4-D great-circle arc
 * from a to b as given): what SQUAD's inner interpolations need (squad.ts).
 */
export function slerpPrepare(
  prepared: Float64Array,
  at: number,
  src0: ArrayLike<number>,
  off0: number,
  src1: ArrayLike<number>,
  off1: number,
  shorterArc = true,
): void {
  const ax = src0[off0];
  const ay = src0[off0 + 1];
  const az = src0[off0 + 2];
  const aw = src0[off0 + 3];
  const bx = src1[off1];
  const by = src1[off1 + 1];
  const bz = src1[off1 + 2];
  const bw = src1[off1 + 3];
  const dot = ax * bx + ay * by + az * bz + aw * bw;
  // Components of the bivector a ∧ b (6 planes of 4-D space).
  const wxy = ax * by - ay * bx;
  const wxz = ax * bz - az * bx;
  const wxw = ax * bw - aw * bx;
  const wyz = ay * bz - az * by;
  const wyw = ay * bw - aw * by;
  const wzw = az * bw - aw * bz;
  const wedge2 = wxy * wxy + wxz * wxz + wxw * wxw + wyz * wyz + wyw * wyw + wzw * wzw;
  if (wedge2 === 0) {
    prepared[at] = 0;
    prepared[at + 1] = 0;
    prepared[at + 2] = 0;
    return;
  }
  const wedge = Math.sqrt(wedge2);
  // atan(|a∧b| / |a·b|) = atan2(|a∧b|, |a·b|) on this quadrant (θ ≤ π/2, and
  // |a·b| = +0 gives atan(+∞) = π/2), at about half atan2's cost; the
  // division's rounding moves θ by at most one ulp.
  prepared[at] = shorterArc ? Math.atan(wedge / Math.abs(dot)) : Math.atan2(wedge, dot);
  const invWedge = 1 / wedge;
  // Shorter arc: use −b when a·b < 0 (a ∧ (−b) = −(a ∧ b), same length).
  const na = Math.sqrt(ax * ax + ay * ay + az * az + aw * aw);
  const nb = Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
  prepared[at + 1] = nb * invWedge;
  prepared[at + 2] = (shorterArc && dot < 0 ? -na : na) * invWedge;
}

/**
 * t-dependent part: dst[dstOffset..+3] = slerp(a, b, t) from the constants
 * `slerpPrepare` wrote to prepared[at..at+2] for the same a and b. Returns dst.
 */
export function slerpApply<T extends NumberBuffer>(
  dst: T,
  dstOffset: number,
  prepared: Float64Array,
  at: number,
  src0: ArrayLike<number>,
  off0: number,
  src1: ArrayLike<number>,
  off1: number,
  t: number,
): T {
  const theta = prepared[at];
  if (t === 0 || t === 1 || theta === 0) {
    return slerpEnd(dst, dstOffset, src0, off0, src1, off1, t === 1, prepared[at + 2]);
  }
  const s0 = Math.sin((1 - t) * theta) * prepared[at + 1];
  const s1 = Math.sin(t * theta) * prepared[at + 2];
  // All four of a read before dst is written, so dst may alias src0.
  const ax = src0[off0];
  const ay = src0[off0 + 1];
  const az = src0[off0 + 2];
  const aw = src0[off0 + 3];
  dst[dstOffset] = s0 * ax + s1 * src1[off1];
  dst[dstOffset + 1] = s0 * ay + s1 * src1[off1 + 1];
  dst[dstOffset + 2] = s0 * az + s1 * src1[off1 + 2];
  dst[dstOffset + 3] = s0 * aw + s1 * src1[off1 + 3];
  return dst;
}

/**
 * The exact ends: normalizeQuat(a) (t = 0, or a = ±b), or at t = 1
 * normalizeQuat(±b) with the shorter-arc sign, computed exactly as gl-matrix's
 * normalize does (q · 1/√(q·q), squares summed x, y, z, w), so bit-identical.
 * Kept out of the general formula so that no 0·b or −0 rounding creeps in.
 * `c1` is slerpPrepare's b weight: its sign is b's (shorter-arc or kept)
 * sign; when it is 0 (a = ±b) the sign of a·b decides.
 */
function slerpEnd<T extends NumberBuffer>(
  dst: T,
  o: number,
  src0: ArrayLike<number>,
  off0: number,
  src1: ArrayLike<number>,
  off1: number,
  atB: boolean,
  c1: number,
): T {
  const ax = src0[off0];
  const ay = src0[off0 + 1];
  const az = src0[off0 + 2];
  const aw = src0[off0 + 3];
  if (!atB) {
    const k = 1 / Math.sqrt(ax * ax + ay * ay + az * az + aw * aw);
    dst[o] = ax * k;
    dst[o + 1] = ay * k;
    dst[o + 2] = az * k;
    dst[o + 3] = aw * k;
    return dst;
  }
  const bx = src1[off1];
  const by = src1[off1 + 1];
  const bz = src1[off1 + 2];
  const bw = src1[off1 + 3];
  let k = 1 / Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
  if (c1 !== 0 ? c1 < 0 : ax * bx + ay * by + az * bz + aw * bw < 0) k = -k; // (−b)·k = −(b·k) exactly
  dst[o] = bx * k;
  dst[o + 1] = by * k;
  dst[o + 2] = bz * k;
  dst[o + 3] = bw * k;
  return dst;
}

/** Private scratch for slerpFlat's prepared constants: avoids an allocation per call. */
const scratch = new Float64Array(SLERP_PREPARED_LENGTH);

/**
 * Spherical linear interpolation of the rotations src0[off0..off0+3] and
 * src1[off1..off1+3] (x, y, z, w) at t (0 → first, 1 → second; values outside
 * [0, 1] extrapolate along the same great circle), written to
 * dst[dstOffset..dstOffset+3]. Takes the shorter arc: the second quaternion is
 * negated when the 4-D dot product is negative (not when it is 0). Inputs need
 * not be unit length (they are normalised) but must be finite and non-zero:
 * this hot-path kernel does not check. The result is unit length to ~1e-16;
 * at t = 0 it is exactly `normalizeQuat(first)`, at t = 1 exactly
 * `normalizeQuat(±second)` with the shorter-arc sign (so it is −second's
 * normalisation when the dot product is negative: the end the path reaches
 * continuously); for parallel inputs (a = b or a = −b) it is the first for t < 1,
 * never NaN. No allocation; dst may alias either source (at the same offset).
 * Returns dst.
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
  slerpPrepare(scratch, 0, src0, off0, src1, off1);
  return slerpApply(dst, dstOffset, scratch, 0, src0, off0, src1, off1, t);
}

/** Throws RangeError unless q[0..3] are finite and not all zero. */
function assertUsableQuat(q: ArrayLike<number>, name: string): void {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(n2 > 0 && n2 < Infinity)) {
    throw new RangeError(
      `slerp: ${name} must be a finite, non-zero quaternion, got [${q[0]}, ${q[1]}, ${q[2]}, ${q[3]}]`,
    );
  }
}

/**
 * Spherical linear interpolation between rotations a and b ([x, y, z, w], any
 * non-zero length) at t; see `slerpFlat` for the guarantees (shorter arc, unit
 * result, exact endpoints with t = 1 giving the sign-adjusted b, no NaN for
 * a = ±b). Throws RangeError for a zero or non-finite input. Writes into `out`
 * (may alias a or b) when given, else returns a new Float64Array(4).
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
  assertUsableQuat(a, 'a');
  assertUsableQuat(b, 'b');
  return slerpFlat(out, 0, a, 0, b, 0, t);
}
