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
// polynomial reaches p2 only up to rounding). The track sampler uses the same
// weights, computed once per sample and shared by all components.

/**
 * Scalar uniform Catmull-Rom: the value at t ∈ [0, 1] of the segment from p1
 * to p2, with p0 and p3 the neighbouring control values. Exact at t = 0 (p1)
 * and t = 1 (p2); t outside [0, 1] evaluates the same cubic.
 */
export function catmullRom(p0: number, p1: number, p2: number, p3: number, t: number): number {
  const t2 = t * t;
  const t3 = t2 * t;
  const u = 1 - t;
  return (
    -0.5 * t * u * u * p0 +
    (1 - 2.5 * t2 + 1.5 * t3) * p1 +
    0.5 * (t + 4 * t2 - 3 * t3) * p2 +
    -0.5 * t2 * u * p3
  );
}
