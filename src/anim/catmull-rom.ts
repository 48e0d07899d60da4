// Uniform Catmull-Rom spline segment between p1 (t = 0) and p2 (t = 1):
//   P(t) = ½ · [1 t t² t³] · M · [p0 p1 p2 p3]ᵀ,
//   M = [[0, 2, 0, 0], [−1, 0, 1, 0], [2, −5, 4, −1], [−1, 3, −3, 1]]
// (E. Catmull, R. Rom, "A class of local interpolating splines", 1974), i.e.
// the cubic Hermite segment with tangents (p2 − p0)/2 and (p3 − p1)/2.
//
// It is evaluated as a weighted sum of the four points, with weights
//   w0 = −½ t (1 − t)²           w1 = 1 − 2.5 t² + 1.5 t³
//   w2 = ½ (t + 4 t² − 3 t³)      w3 = −½ t² (1 − t)
// which are exactly (0, 1, 0, 0) at t = 0 and (0, 0, 1, 0) at t = 1 in floating
// point, so P(0) = p1 and P(1) = p2 hold bit for bit (a Horner form of the
// polynomial reaches p2 only up to rounding). `catmullRomSegment` computes the
// weights once per sample and shares them by all components; the scalar
// `catmullRom` is that kernel on one component, so both agree bit for bit.

import type { NumberBuffer } from './types.ts';

/**
 * The segment kernel: out[o + k] = Catmull-Rom of src[o0 + k], src[o1 + k],
 * src[o2 + k], src[o3 + k] at t, for k < n (the weights above, once for all).
 */
export function catmullRomSegment(
  out: NumberBuffer,
  o: number,
  src: ArrayLike<number>,
  o0: number,
  o1: number,
  o2: number,
  o3: number,
  n: number,
  t: number,
): void {
  const t2 = t * t;
  const t3 = t2 * t;
  const u = 1 - t;
  const w0 = -0.5 * t * u * u;
  const w1 = 1 - 2.5 * t2 + 1.5 * t3;
  const w2 = 0.5 * (t + 4 * t2 - 3 * t3);
  const w3 = -0.5 * t2 * u;
  for (let k = 0; k < n; k++) {
    out[o + k] = w0 * src[o0 + k] + w1 * src[o1 + k] + w2 * src[o2 + k] + w3 * src[o3 + k];
  }
}

/** Private scratch for the scalar form's points and result: avoids an allocation per call. */
const points = new Float64Array(5);

/**
 * Scalar uniform Catmull-Rom: the value at t ∈ [0, 1] of the segment from p1
 * to p2, with p0 and p3 the neighbouring control values. Exact at t = 0 (p1)
 * and t = 1 (p2); t outside [0, 1] evaluates the same cubic.
 */
export function catmullRom(p0: number, p1: number, p2: number, p3: number, t: number): number {
  points[0] = p0;
  points[1] = p1;
  points[2] = p2;
  points[3] = p3;
  catmullRomSegment(points, 4, points, 0, 1, 2, 3, 1, t);
  return points[4];
}
