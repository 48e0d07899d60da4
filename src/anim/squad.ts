// Smooth rotation: Shoemake's spherical quadrangle interpolation (SQUAD)
// through the keys, the 'smooth' mode's kernel. Between keys q1 and q2 with
// neighbours q0 and q3,
//   squad(t) = slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2t(1 − t)),
//   s_i = q_i · exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4),
// (K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985;
// E. B. Dam, M. Koch, M. Lillholm, "Quaternions, Interpolation and
// Animation", 1998, §6.2.1: with these s_i the curve is C¹ at the keys for
// evenly spaced keys).
//
// Unevenly spaced keys. The angular velocity (per unit t, in q_i's frame)
// leaving key i is L_{i,i+1} + 2·log(q_i⁻¹ s_i), arriving at it
// −L_{i,i−1} − 2·log(q_i⁻¹ s_i), with L_{a,b} = log(q_a⁻¹ q_b); per frame they
// are divided by the intervals' lengths h_out = f_{i+1} − f_i and
// h_in = f_i − f_{i−1}. Giving each segment its own control points
//   s1 = q1 · exp(−(L12 + r_in·L10) / 4),   r_in  = (f2 − f1) / (f1 − f0),
//   s2 = q2 · exp(−(L21 + r_out·L23) / 4),  r_out = (f2 − f1) / (f3 − f2),
// makes both sides equal (L_{i,i+1}/h_out − L_{i,i−1}/h_in)/2 per frame, the
// mean of the two secant angular velocities: C¹ in time for any spacing, and
// exactly Shoemake's SQUAD (r = 1) for even spacing. It passes exactly through the keys (t = 0, 1 give
// q1, q2 as slerp does), and every slerp takes the shorter arc of
// hemisphere-aligned neighbours (the quadrangle's inner ones keep their
// signs, as Shoemake's do), so it never flips. Missing neighbours at
// the ends are duplicated (q0 = q1, q3 = q2), which makes the log term 0.
// Keys need not be unit length: they are normalised first.

import { SLERP_PREPARED_LENGTH, slerpApply, slerpPrepare } from './slerp.ts';
import type { NumberBuffer } from './types.ts';

/** Numbers `squadPrepare` writes: s1, s2 (4 each), slerp constants of (q1, q2) and (s1, s2). */
export const SQUAD_PREPARED_LENGTH = 8 + 2 * SLERP_PREPARED_LENGTH;

// Private scratch: unit keys q0..q3 (16 numbers), two logs (8) and the two
// inner slerps (8): avoids allocating per interval or per sample.
const keys = new Float64Array(16);
const logs = new Float64Array(8);
const inner = new Float64Array(8);
const outer = new Float64Array(SLERP_PREPARED_LENGTH);

/** keys[at ..] = src[o ..] normalised and negated when needed to share `ref`'s hemisphere. */
function loadUnit(src: ArrayLike<number>, o: number, at: number, ref: number): void {
  const x = src[o];
  const y = src[o + 1];
  const z = src[o + 2];
  const w = src[o + 3];
  let k = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  if (ref >= 0) {
    const dot = x * keys[ref] + y * keys[ref + 1] + z * keys[ref + 2] + w * keys[ref + 3];
    if (dot < 0) k = -k;
  }
  keys[at] = x * k;
  keys[at + 1] = y * k;
  keys[at + 2] = z * k;
  keys[at + 3] = w * k;
}

/** logs[to ..] (x, y, z; w unused) = log(a⁻¹ b) for unit a = keys[a ..], b = keys[b ..]. */
function logRelative(a: number, b: number, to: number): void {
  // a⁻¹ = conj(a) for unit a; conj(a)·b, Hamilton product, x y z w.
  const ax = -keys[a];
  const ay = -keys[a + 1];
  const az = -keys[a + 2];
  const aw = keys[a + 3];
  const bx = keys[b];
  const by = keys[b + 1];
  const bz = keys[b + 2];
  const bw = keys[b + 3];
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  const w = aw * bw - ax * bx - ay * by - az * bz;
  const sinHalf = Math.sqrt(x * x + y * y + z * z);
  // log(q) = (θ/2)·axis with θ/2 = atan2(|v|, w); → v itself as |v| → 0.
  const k = sinHalf < 1e-300 ? 1 : Math.atan2(sinHalf, w) / sinHalf;
  logs[to] = x * k;
  logs[to + 1] = y * k;
  logs[to + 2] = z * k;
}

/**
 * prepared[at ..] = s for key q = keys[q ..]:
 * q · exp(−(wNext·logs[0..2] + wPrev·logs[4..6]) / 4), the weights being the
 * spacing ratios of the header (1 and 1 for evenly spaced keys: Shoemake's).
 */
function controlPoint(
  q: number,
  prepared: Float64Array,
  at: number,
  wNext: number,
  wPrev: number,
): void {
  const vx = -(wNext * logs[0] + wPrev * logs[4]) / 4;
  const vy = -(wNext * logs[1] + wPrev * logs[5]) / 4;
  const vz = -(wNext * logs[2] + wPrev * logs[6]) / 4;
  const angle = Math.sqrt(vx * vx + vy * vy + vz * vz);
  const k = angle < 1e-300 ? 1 : Math.sin(angle) / angle;
  const ex = vx * k;
  const ey = vy * k;
  const ez = vz * k;
  const ew = Math.cos(angle);
  const qx = keys[q];
  const qy = keys[q + 1];
  const qz = keys[q + 2];
  const qw = keys[q + 3];
  prepared[at] = qw * ex + qx * ew + qy * ez - qz * ey;
  prepared[at + 1] = qw * ey - qx * ez + qy * ew + qz * ex;
  prepared[at + 2] = qw * ez + qx * ey - qy * ex + qz * ew;
  prepared[at + 3] = qw * ew - qx * ex - qy * ey - qz * ez;
}

/**
 * intervalChanged_ for 'smooth': the control points s1, s2 of the segment
 * q1 = src[o1 ..] → q2 = src[o2 ..] with neighbours src[o0 ..], src[o3 ..]
 * (pass o0 = o1 / o3 = o2 at the ends), and the slerp constants of (q1, q2)
 * and (s1, s2), written to prepared[at .. at + SQUAD_PREPARED_LENGTH − 1].
 * `ratioIn` = (f2 − f1)/(f1 − f0) and `ratioOut` = (f2 − f1)/(f3 − f2) are the
 * spacing ratios of the keys' frames f0 … f3 (1 at a duplicated end key).
 */
export function squadPrepare(
  prepared: Float64Array,
  at: number,
  src: ArrayLike<number>,
  o0: number,
  o1: number,
  o2: number,
  o3: number,
  ratioIn: number,
  ratioOut: number,
): void {
  loadUnit(src, o1, 4, -1);
  loadUnit(src, o0, 0, 4);
  loadUnit(src, o2, 8, 4);
  loadUnit(src, o3, 12, 8);
  logRelative(4, 8, 0);
  logRelative(4, 0, 4);
  controlPoint(4, prepared, at, 1, ratioIn);
  logRelative(8, 12, 0);
  logRelative(8, 4, 4);
  controlPoint(8, prepared, at + 4, ratioOut, 1);
  slerpPrepare(prepared, at + 8, src, o1, src, o2);
  // The quadrangle's sides as given (no shorter-arc flip): flipping one of
  // them mid-sequence is what would make the curve jump.
  slerpPrepare(prepared, at + 8 + SLERP_PREPARED_LENGTH, prepared, at, prepared, at + 4, false);
}

/** squad(t) of the segment `squadPrepare` wrote prepared[at ..] for, to out[o .. o + 3]. */
export function squadApply(
  out: NumberBuffer,
  o: number,
  prepared: Float64Array,
  at: number,
  src: ArrayLike<number>,
  o1: number,
  o2: number,
  t: number,
): void {
  slerpApply(inner, 0, prepared, at + 8, src, o1, src, o2, t);
  slerpApply(inner, 4, prepared, at + 8 + SLERP_PREPARED_LENGTH, prepared, at, prepared, at + 4, t);
  slerpPrepare(outer, 0, inner, 0, inner, 4, false);
  slerpApply(out, o, outer, 0, inner, 0, inner, 4, 2 * t * (1 - t));
}
