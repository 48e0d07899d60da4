// One glTF animation channel → keys of one of our channels.
//
// Our keys sit on whole frames. A glTF channel whose key times are whole
// frames at the scene's fps (within 1e-3 frame) is taken key for key, the
// sampler's interpolation becoming each key's curve (format v2, Key.curves):
//   LINEAR      → 'auto' where the scene interpolates linearly (rotations:
//                 always, glTF's LINEAR rotation is our slerp), else 'linear';
//   STEP        → 'constant';
//   CUBICSPLINE → 'bezier' with handles converted exactly (translation,
//                 scale): glTF's Hermite segment over d seconds,
//                 p(s) = h00·v_k + h10·d·b_k + h01·v_k+1 + h11·d·a_k+1, is the
//                 cubic Bezier with P1 = v_k + d·b_k / 3, P2 = v_k+1 − d·a_k+1 / 3
//                 at times 1/3 and 2/3 of the segment (so time stays linear in
//                 s and our x(s) solve is exact). As offsets (frames, value)
//                 with D = the segment in frames and m = tangent / fps (value
//                 per frame): out_k = (D_k / 3, m_out,k · D_k / 3), in_k+1 =
//                 (−D_k / 3, −m_in,k+1 · D_k / 3). End keys' unused outer
//                 handles mirror their inner segment. Handle type 'aligned'
//                 where in- and out-tangents agree, else 'free'. Tangents that
//                 are our uniform Catmull-Rom's (what our exporter writes)
//                 come back as Catmull-Rom keys ('auto' in a cubic scene).
// CUBICSPLINE rotations (quaternion components spline-interpolated then
// normalised: no quaternion mode of ours is that curve) and key times between
// frames are resampled at every whole frame of their time range: exact at
// every frame, our interpolation in between. The result reports how many
// source keys were off-frame and the worst deviation between our curve and
// the source, measured at every frame and half frame and at the source keys.
// Runs of equal resampled values are thinned to their ends where that changes
// nothing (linear and slerp; Catmull-Rom tangents need every key).
// Our exporter's holds (export/keyed-curves.ts: a Constant segment among
// others is the held value again within a float32 step before the next
// key, flat in a CUBICSPLINE) are recognised first: that extra key is dropped
// and the key before it becomes Constant again, so our own files come back
// key for key rather than resampled.

import {
  alignQuatHemispheres,
  createTrack,
  type InterpolationMode,
  quatDot,
  sampleTrack,
} from '../../anim/index.ts';
import type { ChannelCurve, ComponentHandles } from '../../scene/index.ts';
import { evaluateSampler, type GltfSampler } from './sampler.ts';

/** How close to a whole frame a key time must be to count as on it, in frames. */
export const FRAME_SNAP = 1e-3;
const PROBES_PER_FRAME = 2;

export interface ImportedChannel {
  /** Whole frames ≥ 0, increasing. */
  readonly frames: number[];
  /** `stride` numbers per key (rotations: unit quaternions x y z w). */
  readonly values: number[];
  /** Per key, how the segment leaving it interpolates (absent, or an absent entry: the scene's rule, 'auto'). */
  readonly curves?: (ChannelCurve | undefined)[];
  readonly resampled: boolean;
  /** Source keys whose time was not a whole frame. */
  readonly offFrameKeys: number;
  /** Worst difference between our curve and the source: max |Δ| per component, or degrees for rotations. */
  readonly deviation: number;
}

// One sampler value; read at once by the caller (no allocation per sample).
const scratch = new Float64Array(4);

/** Appends the sampler's value at `timeSec` to `values`. */
function pushValueAt(sampler: GltfSampler, timeSec: number, values: number[]): void {
  evaluateSampler(sampler, timeSec, scratch);
  for (let c = 0; c < sampler.stride; c++) values.push(scratch[c]);
}

/** How a channel on whole frames is taken over: its values as they are, with these curves. */
type Direct = 'auto' | 'constant' | 'linear' | 'catmull-rom' | 'bezier';

function directMode(sampler: GltfSampler, mode: InterpolationMode): Direct | null {
  switch (sampler.interpolation) {
    case 'LINEAR':
      return sampler.quaternion || mode === 'linear' ? 'auto' : 'linear';
    case 'STEP':
      return 'constant';
    case 'CUBICSPLINE':
      return sampler.quaternion ? null : 'bezier';
    default:
      return null;
  }
}

/** `mode`: how our scene interpolates this channel ('auto' keys). */
export function importChannel(
  source: GltfSampler,
  fps: number,
  mode: InterpolationMode,
): ImportedChannel {
  const held = withoutHoldKeys(source, fps);
  if (held !== null) {
    const channel = importKeys(held.sampler, fps, mode);
    if (!channel.resampled) {
      const curves = channel.curves ?? channel.frames.map(() => undefined);
      // Constant leaving the key; its handles stay (the in-handle shapes the segment before it).
      for (const k of held.holds) curves[k] = { ...curves[k], interpolation: 'constant' };
      return { ...channel, curves };
    }
  }
  return importKeys(source, fps, mode);
}

/**
 * The sampler without our exporter's hold keys (see the header), with the
 * indices of the keys that hold; null when it has none. A hold key: not an
 * end key, less than FRAME_SNAP before the next key, the value of the key
 * before it, and (CUBICSPLINE) flat from that key.
 */
function withoutHoldKeys(
  sampler: GltfSampler,
  fps: number,
): { sampler: GltfSampler; holds: number[] } | null {
  const { input, output, stride, interpolation } = sampler;
  if (interpolation === 'STEP' || input.length < 3) return null;
  const cubic = interpolation === 'CUBICSPLINE';
  const width = cubic ? 3 * stride : stride;
  const at = cubic ? stride : 0; // the value within a key's output
  const drop: boolean[] = [];
  let dropped = 0;
  for (let k = 1; k + 1 < input.length; k++) {
    const gap = (input[k + 1] - input[k]) * fps;
    if (!(gap > 0 && gap < FRAME_SNAP) || drop[k - 1]) continue;
    let hold = true;
    for (let c = 0; c < stride && hold; c++) {
      hold = output[k * width + at + c] === output[(k - 1) * width + at + c];
      // Flat: the out-tangent of the key before and the hold key's in-tangent.
      if (cubic && hold)
        hold = output[(k - 1) * width + 2 * stride + c] === 0 && output[k * width + c] === 0;
    }
    if (hold) {
      drop[k] = true;
      dropped++;
    }
  }
  if (dropped === 0) return null;
  const keptInput: number[] = [];
  const keptOutput: number[] = [];
  const holds: number[] = [];
  for (let k = 0; k < input.length; k++) {
    if (drop[k]) {
      holds.push(keptInput.length - 1);
      continue;
    }
    keptInput.push(input[k]);
    for (let c = 0; c < width; c++) keptOutput.push(output[k * width + c]);
    // The key a hold jumps to: its in-tangent belongs to the dropped jump, no segment of ours.
    if (cubic && drop[k - 1])
      for (let c = 0; c < stride; c++) keptOutput[keptOutput.length - width + c] = 0;
  }
  return { sampler: { ...sampler, input: keptInput, output: keptOutput }, holds };
}

function importKeys(sampler: GltfSampler, fps: number, mode: InterpolationMode): ImportedChannel {
  const { input, stride } = sampler;
  const sourceFrames = Array.from(input, (t) => t * fps);
  const offFrameKeys = sourceFrames.filter(
    (f) => Math.abs(f - Math.round(f)) > FRAME_SNAP || f < -FRAME_SNAP,
  ).length;
  const rounded = sourceFrames.map((f) => Math.max(0, Math.round(f)));
  const onFrames = offFrameKeys === 0 && rounded.every((f, k) => k === 0 || f > rounded[k - 1]);
  const direct = !onFrames ? null : input.length === 1 ? 'auto' : directMode(sampler, mode);
  let frames: number[];
  let values: number[] = [];
  let curves: ChannelCurve[] | undefined;
  if (direct !== null) {
    frames = rounded;
    for (let k = 0; k < input.length; k++) pushValueAt(sampler, input[k], values);
    let how = direct;
    // Our own Catmull-Rom as CUBICSPLINE (what our exporter writes): Catmull-Rom keys again,
    // editable as such, not frozen Bezier handles.
    if (how === 'bezier' && isCatmullRom(sampler, frames, fps))
      how = mode === 'catmull-rom' ? 'auto' : 'catmull-rom';
    if (how === 'bezier') curves = bezierCurves(sampler, frames, fps);
    else if (how !== 'auto') {
      const curve: ChannelCurve = { interpolation: how };
      curves = frames.map(() => curve);
    }
  } else {
    const first = Math.max(0, Math.floor(sourceFrames[0] + FRAME_SNAP));
    const last = Math.max(first, Math.ceil(sourceFrames[sourceFrames.length - 1] - FRAME_SNAP));
    frames = [];
    for (let f = first; f <= last; f++) {
      frames.push(f);
      pushValueAt(sampler, f / fps, values);
    }
  }
  if (sampler.quaternion) alignQuatHemispheres(values);
  // Resampled holds need not be a key per frame; the file's own keys are kept as they are.
  if (direct === null && mode !== 'catmull-rom')
    ({ frames, values } = thinConstantRuns(frames, values, stride));
  return {
    frames,
    values,
    ...(curves === undefined ? {} : { curves }),
    resampled: direct === null,
    offFrameKeys,
    // Taken key for key, the curve is the same: nothing to measure.
    deviation: direct !== null ? 0 : deviation(sampler, fps, mode, frames, values),
  };
}

/** Agreement, relative to the values' size, of float32 tangents with ours (float32 has ~6e-8). */
const CATMULL_ROM_TOLERANCE = 1e-6;

/**
 * Whether a CUBICSPLINE channel's tangents are our uniform Catmull-Rom's:
 * b_k·d_k = (p_k+1 − p_k−1) / 2 and a_k+1·d_k = (p_k+2 − p_k) / 2 with the
 * end keys duplicated (export/curves.ts writes exactly these).
 */
function isCatmullRom(sampler: GltfSampler, frames: number[], fps: number): boolean {
  const { output, stride } = sampler;
  const last = frames.length - 1;
  const value = (k: number, c: number) =>
    output[(3 * Math.min(last, Math.max(0, k)) + 1) * stride + c];
  for (let k = 0; k < last; k++) {
    const durationSec = (frames[k + 1] - frames[k]) / fps;
    for (let c = 0; c < stride; c++) {
      const outTangent = output[(3 * k + 2) * stride + c] * durationSec;
      const inTangent = output[3 * (k + 1) * stride + c] * durationSec;
      const m0 = (value(k + 1, c) - value(k - 1, c)) / 2;
      const m1 = (value(k + 2, c) - value(k, c)) / 2;
      const scale =
        CATMULL_ROM_TOLERANCE * Math.max(1, Math.abs(value(k, c)), Math.abs(value(k + 1, c)));
      if (Math.abs(outTangent - m0) > scale || Math.abs(inTangent - m1) > scale) return false;
    }
  }
  return true;
}

/** Relative agreement of an in- and out-tangent for the handle type 'aligned'. */
const ALIGNED_TOLERANCE = 1e-9;

/** Bezier curves of a CUBICSPLINE channel on whole `frames` (see the header for the formulas). */
function bezierCurves(sampler: GltfSampler, frames: number[], fps: number): ChannelCurve[] {
  const { output, stride } = sampler;
  const last = frames.length - 1;
  return frames.map((frame, k) => {
    const before = k > 0 ? frame - frames[k - 1] : frames[1] - frame;
    const after = k < last ? frames[k + 1] - frame : frame - frames[k - 1];
    let aligned = true;
    const handles: ComponentHandles[] = [];
    for (let c = 0; c < stride; c++) {
      // Tangents are in value per second: / fps gives value per frame.
      const slopeIn = output[3 * k * stride + c] / fps;
      const slopeOut = output[(3 * k + 2) * stride + c] / fps;
      const scale = Math.max(Math.abs(slopeIn), Math.abs(slopeOut), 1e-300);
      if (Math.abs(slopeIn - slopeOut) > ALIGNED_TOLERANCE * scale) aligned = false;
      handles.push({
        in: [-before / 3, (-slopeIn * before) / 3],
        out: [after / 3, (slopeOut * after) / 3],
      });
    }
    return { interpolation: 'bezier', handleType: aligned ? 'aligned' : 'free', handles };
  });
}

/** Drops keys equal to both neighbours (they change no linear or slerp segment). */
function thinConstantRuns(frames: number[], values: number[], stride: number) {
  const same = (a: number, b: number) => {
    for (let c = 0; c < stride; c++)
      if (values[a * stride + c] !== values[b * stride + c]) return false;
    return true;
  };
  const keptFrames: number[] = [];
  const keptValues: number[] = [];
  for (let k = 0; k < frames.length; k++) {
    const interior = k > 0 && k < frames.length - 1;
    if (interior && same(k, k - 1) && same(k, k + 1)) continue;
    keptFrames.push(frames[k]);
    for (let c = 0; c < stride; c++) keptValues.push(values[k * stride + c]);
  }
  return { frames: keptFrames, values: keptValues };
}

/** Worst difference between our interpolation of the keys and the source sampler. */
function deviation(
  sampler: GltfSampler,
  fps: number,
  mode: InterpolationMode,
  frames: number[],
  values: number[],
): number {
  const track = createTrack(frames, values, sampler.stride);
  const ours = new Float64Array(sampler.stride);
  const probes: number[] = Array.from(sampler.input, (t) => t * fps);
  const first = Math.max(0, Math.floor(probes[0]));
  const last = Math.ceil(probes[probes.length - 1]);
  for (let f = first; f < last; f++) {
    for (let p = 0; p < PROBES_PER_FRAME; p++) probes.push(f + p / PROBES_PER_FRAME);
  }
  let worst = 0;
  for (const frame of probes) {
    sampleTrack(track, Math.max(0, frame), sampler.quaternion ? 'slerp' : mode, ours);
    const source = evaluateSampler(sampler, Math.max(0, frame) / fps, scratch);
    if (sampler.quaternion) {
      const dot = Math.min(1, Math.abs(quatDot(ours, source)));
      worst = Math.max(worst, (2 * Math.acos(dot) * 180) / Math.PI);
    } else {
      for (let c = 0; c < sampler.stride; c++)
        worst = Math.max(worst, Math.abs(ours[c] - source[c]));
    }
  }
  return worst;
}
