// Euler angles (degrees) <-> unit quaternions (x, y, z, w).
//
// Convention: Euler (a, b, c) rotates a about X, then b about Y, then c about
// Z, i.e. q = qz · qy · qx with qx = (sin(a/2), 0, 0, cos(a/2)) and so on: the
// rotation three.js calls `Euler(a, b, c, 'ZYX')` (gl-matrix's
// `quat.fromEuler(out, a, b, c, 'zyx')`).
//
// Written by hand rather than with gl-matrix's `fromEuler`, because that one
// multiplies the raw degrees by π/360 before `Math.sin`: 180° then gives a
// cosine of 6e-17 instead of 0 and huge angles lose digits. Here angles are
// reduced exactly first (see `sinDeg`). gl-matrix has no quaternion → Euler.
//
// quatToEuler uses only atan2 of half-angle sums. With α = a/2, β = b/2,
// γ = c/2 the product expands to
//   w = cα cβ cγ + sα sβ sγ      x = sα cβ cγ − cα sβ sγ
//   y = cα sβ cγ + sα cβ sγ      z = cα cβ sγ − sα sβ cγ
// hence
//   w + y = (cβ + sβ) cos(α − γ)   x − z = (cβ + sβ) sin(α − γ)
//   w − y = (cβ − sβ) cos(α + γ)   x + z = (cβ − sβ) sin(α + γ)
// and, for |β| ≤ 45°, p = |(w + y, x − z)| = cβ + sβ, m = |(w − y, x + z)| =
// cβ − sβ, so tan β = (p − m) / (p + m). Every angle is an atan2 of quantities
// computed without cancellation, which keeps the result ~1e-15 accurate right
// up to gimbal lock, where textbook asin(2(wy − zx)) loses half its digits.

import type { NumberBuffer } from './types.ts';

const RAD_PER_DEG = Math.PI / 180;
const SQRT3_2 = Math.sqrt(3) / 2;

/**
 * Below this ratio m / p (or p / m) the pair (w − y, x + z) (or (w + y, x − z))
 * is rounding noise: its direction, and so α + γ (α − γ), carries no
 * information, while dropping it moves the rotation by less than ~5e-15. Only
 * then is the pose treated as the pole b = ±90° with c = 0; any larger m, however
 * small, is a well-defined pose and goes through the general formulas.
 * Quaternions built at the pole in floating point (three.js `setFromEuler`,
 * products, slerps of pole poses) have m / p below ~4e-16; 2^-49 ≈ 1.8e-15 is
 * a few times above that.
 */
const POLE_RATIO = 2 ** -49;

/**
 * Reduces an angle in degrees exactly (no rounding) to (−360, 360]. The
 * period is 720° because the half-angle, and so the quaternion's sign, has
 * period 360°: qx for a = 270° is cos 135° < 0, and stays so here.
 */
function reduceDeg720(deg: number): number {
  let r = deg % 720; // fmod is exact
  if (r > 360)
    r -= 720; // exact by Sterbenz' lemma (360 ≤ r ≤ 720)
  else if (r <= -360) r += 720;
  return r;
}

/**
 * sin of an angle in degrees, |deg| ≤ 360, with exact quadrant reduction so
 * that multiples of 90° give exact 0 / ±1, and 30° / 45° give exact 0.5 / √½.
 */
function sinDeg(deg: number): number {
  const quadrant = Math.round(deg / 90);
  const r = deg - quadrant * 90; // exact (Sterbenz), |r| ≤ 45
  switch (quadrant & 3) {
    case 0:
      return sinSmallDeg(r);
    case 1:
      return cosSmallDeg(r);
    case 2:
      return -sinSmallDeg(r);
    default:
      return -cosSmallDeg(r);
  }
}

/** cos of an angle in degrees, |deg| ≤ 360, reduced like `sinDeg`. */
function cosDeg(deg: number): number {
  const quadrant = Math.round(deg / 90);
  const r = deg - quadrant * 90;
  switch (quadrant & 3) {
    case 0:
      return cosSmallDeg(r);
    case 1:
      return -sinSmallDeg(r);
    case 2:
      return -cosSmallDeg(r);
    default:
      return sinSmallDeg(r);
  }
}

/** sin for |deg| ≤ 45; Math.sin(π/4) and Math.sin(π/6) are one ulp low. */
function sinSmallDeg(deg: number): number {
  if (deg === 45) return Math.SQRT1_2;
  if (deg === -45) return -Math.SQRT1_2;
  if (deg === 30) return 0.5;
  if (deg === -30) return -0.5;
  return Math.sin(deg * RAD_PER_DEG);
}

/** cos for |deg| ≤ 45; Math.cos(π/6) is one ulp high. */
function cosSmallDeg(deg: number): number {
  if (deg === 45 || deg === -45) return Math.SQRT1_2;
  if (deg === 30 || deg === -30) return SQRT3_2;
  return Math.cos(deg * RAD_PER_DEG);
}

/** Radians → degrees; exact for the multiples of π/4 that atan2 returns. */
function toDeg(rad: number): number {
  return (rad / Math.PI) * 180;
}

/** Wraps an angle in degrees from [−360, 360] into (−180, 180]. */
function wrapDeg180(deg: number): number {
  if (deg > 180) return deg - 360;
  if (deg <= -180) return deg + 360;
  return deg;
}

/**
 * Euler angles in DEGREES → unit quaternion [x, y, z, w]. (a, b, c) rotates a
 * about X, then b about Y, then c about Z: q = qz·qy·qx (three.js order
 * 'ZYX'). Any finite angles; the sign of q follows the half-angle formulas
 * literally (a = 270° gives qx.w = cos 135° < 0). Throws RangeError for
 * non-finite angles. Writes into `out` (length ≥ 4) when given.
 */
export function eulerToQuat(eulerDeg: ArrayLike<number>): Float64Array;
export function eulerToQuat<T extends NumberBuffer>(eulerDeg: ArrayLike<number>, out: T): T;
export function eulerToQuat(
  eulerDeg: ArrayLike<number>,
  out: NumberBuffer = new Float64Array(4),
): NumberBuffer {
  const aDeg = eulerDeg[0];
  const bDeg = eulerDeg[1];
  const cDeg = eulerDeg[2];
  if (!Number.isFinite(aDeg) || !Number.isFinite(bDeg) || !Number.isFinite(cDeg)) {
    throw new RangeError(
      `eulerToQuat: angles must be 3 finite numbers (degrees), got [${aDeg}, ${bDeg}, ${cDeg}]`,
    );
  }
  // Half angles in degrees, (−180, 180]; halving is exact.
  const ha = reduceDeg720(aDeg) / 2;
  const hb = reduceDeg720(bDeg) / 2;
  const hc = reduceDeg720(cDeg) / 2;
  const sa = sinDeg(ha);
  const ca = cosDeg(ha);
  const sb = sinDeg(hb);
  const cb = cosDeg(hb);
  const sc = sinDeg(hc);
  const cc = cosDeg(hc);
  // qz·qy·qx expanded (see the header); `+ 0` turns −0 into +0.
  out[0] = sa * cb * cc - ca * sb * sc + 0;
  out[1] = ca * sb * cc + sa * cb * sc + 0;
  out[2] = ca * cb * sc - sa * sb * cc + 0;
  out[3] = ca * cb * cc + sa * sb * sc + 0;
  return out;
}

/**
 * Quaternion [x, y, z, w] (any non-zero length; it is normalised implicitly,
 * the formulas being scale-free) → Euler DEGREES [a, b, c] in the convention of
 * `eulerToQuat`, with a, c in (−180, 180] and b in [−90, 90]. q and −q give the
 * same angles. At gimbal lock (b = ±90°, where only a ∓ c is defined) the
 * result is a = 2·atan2(x, w), c = 0; near it the general formulas are kept
 * until the free pair is pure rounding noise (see POLE_RATIO), so
 * `eulerToQuat(quatToEuler(q))` is q's rotation to ~1e-15 everywhere. Throws
 * RangeError for a zero or non-finite quaternion. Writes into `out` when given.
 */
export function quatToEuler(q: ArrayLike<number>): Float64Array;
export function quatToEuler<T extends NumberBuffer>(q: ArrayLike<number>, out: T): T;
export function quatToEuler(
  q: ArrayLike<number>,
  out: NumberBuffer = new Float64Array(3),
): NumberBuffer {
  let x = q[0];
  let y = q[1];
  let z = q[2];
  let w = q[3];
  const big = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w)); // NaN if any is
  if (!(big > 0 && big < Infinity)) {
    throw new RangeError(
      `quatToEuler: quaternion must be finite and non-zero, got [${x}, ${y}, ${z}, ${w}]`,
    );
  }
  if (big > 2 ** 500 || big < 2 ** -500) {
    // Keep the squares below from overflowing / underflowing; the angles are
    // scale-free, so this (rounded) rescale costs nothing in accuracy.
    const k = 1 / big;
    x *= k;
    y *= k;
    z *= k;
    w *= k;
  }
  const wPlusY = w + y;
  const xMinusZ = x - z;
  const wMinusY = w - y;
  const xPlusZ = x + z;
  const p = Math.sqrt(wPlusY * wPlusY + xMinusZ * xMinusZ); // ∝ cβ + sβ
  const m = Math.sqrt(wMinusY * wMinusY + xPlusZ * xPlusZ); // ∝ cβ − sβ
  let a: number;
  let b: number;
  let c: number;
  if (m <= POLE_RATIO * p) {
    // b = +90°: α + γ is undefined; take c = 0, a = 2(α − γ) = 2·atan2(x, w).
    a = 2 * toDeg(Math.atan2(xMinusZ, wPlusY));
    b = 90;
    c = 0;
  } else if (p <= POLE_RATIO * m) {
    // b = −90°: α − γ is undefined; take c = 0, a = 2(α + γ) = 2·atan2(x, w).
    a = 2 * toDeg(Math.atan2(xPlusZ, wMinusY));
    b = -90;
    c = 0;
  } else {
    const diff = Math.atan2(xMinusZ, wPlusY); // α − γ
    const sum = Math.atan2(xPlusZ, wMinusY); // α + γ
    a = toDeg(sum + diff);
    c = toDeg(sum - diff);
    b = 2 * toDeg(Math.atan2(p - m, p + m));
  }
  out[0] = wrapDeg180(a) + 0;
  out[1] = b + 0;
  out[2] = wrapDeg180(c) + 0;
  return out;
}
