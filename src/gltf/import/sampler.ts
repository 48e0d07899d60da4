// Evaluating a glTF animation sampler at any time, as glTF 2.0 defines it
// (§3.11 and Appendix C): STEP holds the previous key; LINEAR interpolates
// per component, or by shortest-arc slerp for rotations; CUBICSPLINE is the
// Hermite segment with the key's out-tangent and the next key's in-tangent
// scaled by the segment duration (rotations normalised afterwards). Before
// the first key: the first value; after the last: the last.
//
// Used by the importer to resample what our keys cannot hold as they are.

import { bracket, normalizeQuat, slerp } from '../../anim/index.ts';

export type GltfInterpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

export interface GltfSampler {
  readonly interpolation: GltfInterpolation;
  /** Key times in seconds, increasing. */
  readonly input: ArrayLike<number>;
  /** Values (CUBICSPLINE: in-tangent, value, out-tangent per key), denormalised. */
  readonly output: ArrayLike<number>;
  /** Components per value: 3 (translation, scale, colour), 4 (rotation), 1. */
  readonly stride: number;
  /** Rotation: slerp instead of per-component LINEAR, normalise the cubic result. */
  readonly quaternion: boolean;
}

// Key pair scratch for slerp (read-only inputs, copied out at once).
const qa = new Float64Array(4);
const qb = new Float64Array(4);

/** The value key k stores (CUBICSPLINE: the middle of its triple). */
function valueOffset(sampler: GltfSampler, k: number): number {
  return sampler.interpolation === 'CUBICSPLINE'
    ? (3 * k + 1) * sampler.stride
    : k * sampler.stride;
}

/** Writes the sampler's value at `timeSec` into out[0 .. stride − 1] and returns out. */
export function evaluateSampler(
  sampler: GltfSampler,
  timeSec: number,
  out: Float64Array,
): Float64Array {
  const { input, output, stride } = sampler;
  const last = input.length - 1;
  const k = bracket(input, timeSec);
  if (k < 0 || k >= last || sampler.interpolation === 'STEP' || timeSec === input[k]) {
    const from = valueOffset(sampler, Math.max(0, Math.min(last, k)));
    for (let c = 0; c < stride; c++) out[c] = output[from + c];
    return out;
  }
  const durationSec = input[k + 1] - input[k];
  const s = (timeSec - input[k]) / durationSec;
  if (sampler.interpolation === 'LINEAR') {
    const a = valueOffset(sampler, k);
    const b = valueOffset(sampler, k + 1);
    if (sampler.quaternion) {
      for (let c = 0; c < 4; c++) {
        qa[c] = output[a + c];
        qb[c] = output[b + c];
      }
      return slerp(qa, qb, s, out);
    }
    for (let c = 0; c < stride; c++) out[c] = output[a + c] + (output[b + c] - output[a + c]) * s;
    return out;
  }
  // CUBICSPLINE: p(s) = h00·v_k + h10·d·b_k + h01·v_{k+1} + h11·d·a_{k+1}
  const s2 = s * s;
  const s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1;
  const h10 = s3 - 2 * s2 + s;
  const h01 = -2 * s3 + 3 * s2;
  const h11 = s3 - s2;
  const v0 = (3 * k + 1) * stride;
  const b0 = (3 * k + 2) * stride;
  const a1 = 3 * (k + 1) * stride;
  const v1 = (3 * (k + 1) + 1) * stride;
  for (let c = 0; c < stride; c++) {
    out[c] =
      h00 * output[v0 + c] +
      h10 * durationSec * output[b0 + c] +
      h01 * output[v1 + c] +
      h11 * durationSec * output[a1 + c];
  }
  if (sampler.quaternion) normalizeQuat(out, out);
  return out;
}
