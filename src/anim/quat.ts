// Small quaternion helpers, components stored [x, y, z, w], double precision.
// Multiply, normalise and dot are gl-matrix's (`quat.*`), called with the
// caller's buffers, so gl-matrix's global array type is never touched. slerp
// lives in slerp.ts (gl-matrix's is not accurate enough, see there).

import { quat } from 'gl-matrix';
import type { NumberBuffer } from './types.ts';

type GlQuatIn = Parameters<typeof quat.dot>[0];
type GlQuatOut = Parameters<typeof quat.normalize>[0];

/** Throws RangeError unless q[0..3] are finite and not all zero. */
function assertUsableQuat(q: ArrayLike<number>, fn: string): void {
  const n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(n2 > 0 && n2 < Infinity)) {
    throw new RangeError(
      `${fn}: expected a finite, non-zero quaternion, got [${q[0]}, ${q[1]}, ${q[2]}, ${q[3]}]`,
    );
  }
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
  assertUsableQuat(q, 'normalizeQuat');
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
