// One glTF animation channel → keys of one of our channels.
//
// Our keys sit on whole frames and a channel interpolates the way the scene
// says (translation / scale linear or Catmull-Rom, rotation slerp). A glTF
// channel is taken key for key when that gives the same curve: its key times
// are whole frames at the scene's fps (within 1e-3 frame) and its sampler is
// LINEAR where we interpolate linearly (rotations: always; translation and
// scale: in a linear scene). Anything else — STEP, CUBICSPLINE (until our
// keys carry Bezier handles, issue 11), LINEAR in a cubic scene, or key times
// between frames — is resampled at every whole frame of its time range:
// exact at every frame, our interpolation in between. The result reports how
// many source keys were off-frame and the worst deviation between our curve
// and the source, measured at every frame and half frame and at the source keys.
// Runs of equal values are thinned to their ends where that changes nothing
// (linear and slerp; Catmull-Rom tangents need every key).

import { createTrack, type InterpolationMode, quatDot, sampleTrack } from '../../anim/index.ts';
import { evaluateSampler, type GltfSampler } from './sampler.ts';

/** How close to a whole frame a key time must be to count as on it, in frames. */
export const FRAME_SNAP = 1e-3;
const PROBES_PER_FRAME = 2;

export interface ImportedChannel {
  /** Whole frames ≥ 0, increasing. */
  readonly frames: number[];
  /** `stride` numbers per key (rotations: unit quaternions x y z w). */
  readonly values: number[];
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

/** `mode`: how our scene will interpolate this channel. */
export function importChannel(
  sampler: GltfSampler,
  fps: number,
  mode: InterpolationMode,
): ImportedChannel {
  const { input, stride } = sampler;
  const sourceFrames = Array.from(input, (t) => t * fps);
  const offFrameKeys = sourceFrames.filter(
    (f) => Math.abs(f - Math.round(f)) > FRAME_SNAP || f < -FRAME_SNAP,
  ).length;
  const sameCurve = sampler.interpolation === 'LINEAR' && (sampler.quaternion || mode === 'linear');
  const rounded = sourceFrames.map((f) => Math.max(0, Math.round(f)));
  const direct =
    offFrameKeys === 0 &&
    (sameCurve || input.length === 1) &&
    rounded.every((f, k) => k === 0 || f > rounded[k - 1]);
  let frames: number[];
  let values: number[];
  if (direct) {
    frames = rounded;
    values = [];
    for (let k = 0; k < input.length; k++) pushValueAt(sampler, input[k], values);
  } else {
    const first = Math.max(0, Math.floor(sourceFrames[0] + FRAME_SNAP));
    const last = Math.max(first, Math.ceil(sourceFrames[sourceFrames.length - 1] - FRAME_SNAP));
    frames = [];
    values = [];
    for (let f = first; f <= last; f++) {
      frames.push(f);
      pushValueAt(sampler, f / fps, values);
    }
  }
  if (sampler.quaternion) alignHemispheres(values);
  if (mode !== 'catmull-rom') ({ frames, values } = thinConstantRuns(frames, values, stride));
  return {
    frames,
    values,
    resampled: !direct,
    offFrameKeys,
    // Taken key for key, the curve is the same: nothing to measure.
    deviation: direct ? 0 : deviation(sampler, fps, mode, frames, values),
  };
}

function alignHemispheres(values: number[]): void {
  for (let i = 4; i < values.length; i += 4) {
    const dot =
      values[i - 4] * values[i] +
      values[i - 3] * values[i + 1] +
      values[i - 2] * values[i + 2] +
      values[i - 1] * values[i + 3];
    if (dot < 0) for (let c = 0; c < 4; c++) values[i + c] = -values[i + c];
  }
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
