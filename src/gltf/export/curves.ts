// One animated channel of the document → one glTF animation sampler, exactly.
//
// glTF samplers have ONE interpolation for all their keys, our channels have
// a mode per segment (the same for every segment of a channel without per-key
// curves: the scene's linear / Catmull-Rom for vectors and scalars, slerp for
// rotations; channels with per-key curves go through keyed-curves.ts, which
// shares segmentTangents). `samplerFor` maps the segment modes of a channel to
// a sampler:
//   every segment linear           → LINEAR (identical, per component)
//   every segment slerp            → LINEAR (glTF's LINEAR rotation is the
//                                    shortest-arc slerp; keys hemisphere-aligned)
//   otherwise (Catmull-Rom, mixes) → CUBICSPLINE with exact Hermite tangents
//                                    per segment (segmentTangents)
//
// CUBICSPLINE (glTF 2.0 §3.11, Appendix C): on the segment k → k+1 of duration
// d_k seconds, with s ∈ [0, 1],
//   p(s) = h00(s)·v_k + h10(s)·d_k·b_k + h01(s)·v_{k+1} + h11(s)·d_k·a_{k+1},
// b_k the out-tangent of key k and a_{k+1} the in-tangent of key k+1, both per
// second. Our uniform Catmull-Rom is the Hermite segment on the same s with
// tangents m_k = (p_{k+1} − p_{k−1})/2 per unit s (end keys duplicated: p_{−1} =
// p_0, p_K = p_{K−1}, as src/anim's sampler does), so b_k = m_k / d_k and
// a_k = m_k / d_{k−1}. A linear segment is the Hermite segment with both
// tangents v_{k+1} − v_k per unit s. Unused tangents (the first key's
// in-tangent, the last key's out-tangent) are 0.
//
// Times are seconds = frame / fps, written as float32 (glTF's only float).

import type { InterpolationMode } from '../../anim/index.ts';

/** How the segment that leaves a key interpolates: src/anim's modes (more with issue 11). */
export type SegmentMode = InterpolationMode;

export type SamplerInterpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

/** A channel's keys: frames strictly increasing, `stride` values per key. */
export interface ChannelKeys {
  readonly frames: ArrayLike<number>;
  readonly values: ArrayLike<number>;
  readonly stride: number;
}

/** A glTF sampler's data: input seconds, output values (CUBICSPLINE: in-tangent, value, out-tangent per key). */
export interface SamplerData {
  readonly interpolation: SamplerInterpolation;
  readonly input: Float32Array;
  readonly output: Float32Array;
}

/**
 * The sampler for a channel whose segment k (from key k to k + 1) uses
 * `modeOf(k)`. Throws for a mix glTF cannot hold in one sampler (slerp with a
 * per-component mode): the caller resamples such a channel.
 */
export function samplerFor(
  keys: ChannelKeys,
  modeOf: (segment: number) => SegmentMode,
  fps: number,
): SamplerData {
  const count = keys.frames.length;
  const input = new Float32Array(count);
  for (let k = 0; k < count; k++) input[k] = keys.frames[k] / fps;
  const modes = new Set<SegmentMode>();
  for (let k = 0; k + 1 < count; k++) modes.add(modeOf(k));
  if (modes.size <= 1 && !modes.has('catmull-rom')) {
    // All linear, all slerp, or a single key: the values as they are.
    return { interpolation: 'LINEAR', input, output: Float32Array.from(keys.values) };
  }
  if (modes.has('slerp')) {
    throw new RangeError(`samplerFor: slerp cannot share a sampler with ${[...modes].join(', ')}`);
  }
  return { interpolation: 'CUBICSPLINE', input, output: cubicOutput(keys, modeOf, fps) };
}

/** CUBICSPLINE output: per key [in-tangent, value, out-tangent], tangents per second. */
function cubicOutput(
  keys: ChannelKeys,
  modeOf: (segment: number) => SegmentMode,
  fps: number,
): Float32Array {
  const { frames, values, stride } = keys;
  const count = frames.length;
  const output = new Float32Array(count * 3 * stride);
  const tangents = new Float64Array(2 * stride);
  for (let k = 0; k < count; k++) {
    for (let c = 0; c < stride; c++) output[(3 * k + 1) * stride + c] = values[k * stride + c];
  }
  for (let k = 0; k + 1 < count; k++) {
    const durationSec = (frames[k + 1] - frames[k]) / fps;
    segmentTangents(keys, k, modeOf(k), tangents);
    for (let c = 0; c < stride; c++) {
      output[(3 * k + 2) * stride + c] = tangents[c] / durationSec; // out-tangent of key k
      output[3 * (k + 1) * stride + c] = tangents[stride + c] / durationSec; // in-tangent of k + 1
    }
  }
  return output;
}

/**
 * The Hermite tangents (per unit segment parameter) of segment k: at its start
 * into out[0 .. stride − 1], at its end into out[stride .. 2·stride − 1].
 */
export function segmentTangents(
  keys: ChannelKeys,
  k: number,
  mode: SegmentMode,
  out: Float64Array,
): void {
  const { values, stride } = keys;
  const last = keys.frames.length - 1;
  // Value offsets of keys k − 1, k, k + 1, k + 2, the ends duplicated.
  const o0 = Math.max(0, k - 1) * stride;
  const o1 = k * stride;
  const o2 = (k + 1) * stride;
  const o3 = Math.min(last, k + 2) * stride;
  for (let c = 0; c < stride; c++) {
    if (mode === 'catmull-rom') {
      // m_i = (p_{i+1} − p_{i−1}) / 2
      out[c] = (values[o2 + c] - values[o0 + c]) / 2;
      out[stride + c] = (values[o3 + c] - values[o1 + c]) / 2;
    } else {
      const slope = values[o2 + c] - values[o1 + c];
      out[c] = slope;
      out[stride + c] = slope;
    }
  }
}
