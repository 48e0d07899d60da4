// Per-key curves (format v2, Key.curves) on export: which glTF sampler holds
// a channel whose segments carry their own interpolation.
//   every segment Constant                       → STEP (exact)
//   rotation, every segment auto / Linear        → LINEAR slerp (exact; curves.ts)
//   vectors, every segment auto / Linear /
//     Catmull-Rom / Bezier whose time handles
//     sit at 1/3 and 2/3, none eased             → CUBICSPLINE (exact): a Bezier
//                                                  segment is the Hermite one with
//                                                  tangents 3(y1 − v_k) and
//                                                  3(v_k+1 − y2) per unit s
//   anything else (eased, Smooth, Bezier off the
//     thirds, Constant among others, Euler
//     rotation mode)                             → the channel sampled at every
//                                                  frame from its first to its last
//                                                  key, LINEAR (exact at frames;
//                                                  reported in the export's notes)
// Channels without curves (format v1) take curves.ts's samplerFor as before.

import {
  alignQuatHemispheres,
  eulerToQuat,
  type InterpolationMode,
  sampleTrack,
  type Track,
} from '../../anim/index.ts';
import type { Channel, ReadonlySceneNode } from '../../scene/index.ts';
import { type SamplerData, segmentTangents } from './curves.ts';

/** How far a Bezier time handle may sit from 1/3 (2/3) of its segment and still be CUBICSPLINE. */
const THIRDS_TOLERANCE = 1e-9;

/** What a channel's per-key curves ask of the exporter: null = no curves (curves.ts as before). */
export function curvedSampler(
  node: ReadonlySceneNode,
  channel: Channel,
  track: Track,
  defaultMode: InterpolationMode,
  fps: number,
  eulerTrack?: Track,
): { data: SamplerData; sampled: boolean } | null {
  const count = track.times.length;
  if (count < 2) return null;
  const keyed = node.keys.filter((key) => key[channel] !== undefined);
  const segments = keyed.slice(0, -1).map((key) => key.curves?.[channel]);
  const euler = channel === 'rotation' && eulerTrack !== undefined;
  const plain = segments.every(
    (c) => (c?.interpolation ?? 'auto') === 'auto' && c?.easing === undefined,
  );
  if (plain && !euler) return null;
  const input = new Float32Array(count);
  for (let k = 0; k < count; k++) input[k] = track.times[k] / fps;
  const eased = segments.some((c) => c?.easing !== undefined);
  const modes = segments.map((c) => c?.interpolation ?? 'auto');
  if (!euler && !eased && modes.every((m) => m === 'constant')) {
    return {
      data: { interpolation: 'STEP', input, output: Float32Array.from(track.values) },
      sampled: false,
    };
  }
  if (!euler && !eased && channel !== 'rotation' && cubicFits(track, modes)) {
    return {
      data: {
        interpolation: 'CUBICSPLINE',
        input,
        output: cubicOutput(track, modes, defaultMode, fps),
      },
      sampled: false,
    };
  }
  if (
    !euler &&
    !eased &&
    channel === 'rotation' &&
    modes.every((m) => m === 'auto' || m === 'linear')
  )
    return null;
  return { data: sampledEveryFrame(track, defaultMode, fps, eulerTrack), sampled: true };
}

/** Whether every segment is a Hermite segment: Linear, Catmull-Rom, or Bezier with time handles at the thirds. */
function cubicFits(track: Track, modes: readonly string[]): boolean {
  const { stride, bezier } = track;
  return modes.every((mode, k) => {
    if (mode === 'auto' || mode === 'linear' || mode === 'catmull-rom') return true;
    if (mode !== 'bezier' || !bezier) return false;
    for (let c = 0; c < stride; c++) {
      const at = (k * stride + c) * 4;
      if (Math.abs(bezier[at] - 1 / 3) > THIRDS_TOLERANCE) return false;
      if (Math.abs(bezier[at + 2] - 2 / 3) > THIRDS_TOLERANCE) return false;
    }
    return true;
  });
}

function cubicOutput(
  track: Track,
  modes: readonly string[],
  defaultMode: InterpolationMode,
  fps: number,
): Float32Array {
  const { times, values, stride, bezier } = track;
  const count = times.length;
  const output = new Float32Array(count * 3 * stride);
  const tangents = new Float64Array(2 * stride);
  const keys = { frames: times, values, stride };
  for (let k = 0; k < count; k++) {
    for (let c = 0; c < stride; c++) output[(3 * k + 1) * stride + c] = values[k * stride + c];
  }
  for (let k = 0; k + 1 < count; k++) {
    const mode = modes[k] === 'auto' ? defaultMode : modes[k];
    if (mode === 'bezier') {
      // P1 = v_k + tangent_start / 3, P2 = v_k+1 − tangent_end / 3 (per unit s).
      for (let c = 0; c < stride; c++) {
        const at = (k * stride + c) * 4;
        tangents[c] = 3 * (bezier![at + 1] - values[k * stride + c]);
        tangents[stride + c] = 3 * (values[(k + 1) * stride + c] - bezier![at + 3]);
      }
    } else {
      segmentTangents(keys, k, mode === 'catmull-rom' ? 'catmull-rom' : 'linear', tangents);
    }
    const durationSec = (times[k + 1] - times[k]) / fps;
    for (let c = 0; c < stride; c++) {
      output[(3 * k + 2) * stride + c] = tangents[c] / durationSec;
      output[3 * (k + 1) * stride + c] = tangents[stride + c] / durationSec;
    }
  }
  return output;
}

/** The channel at every whole frame of its key range, as evaluation gives it (LINEAR). */
function sampledEveryFrame(
  track: Track,
  defaultMode: InterpolationMode,
  fps: number,
  eulerTrack?: Track,
): SamplerData {
  const first = Math.ceil(track.times[0]);
  const last = Math.floor(track.times[track.times.length - 1]);
  const frames = last - first + 1;
  const stride = track.stride;
  const input = new Float32Array(frames);
  const values = new Float64Array(frames * stride);
  const value = new Float64Array(stride);
  const angles = new Float64Array(3);
  for (let i = 0; i < frames; i++) {
    const frame = first + i;
    input[i] = frame / fps;
    if (eulerTrack !== undefined) {
      // Euler rotation mode: the angles per component, then q = qz·qy·qx.
      sampleTrack(eulerTrack, frame, defaultMode === 'slerp' ? 'linear' : defaultMode, angles);
      eulerToQuat(angles, value);
    } else {
      sampleTrack(track, frame, defaultMode, value);
    }
    values.set(value, i * stride);
  }
  if (stride === 4) alignQuatHemispheres(values);
  return { interpolation: 'LINEAR', input, output: Float32Array.from(values) };
}
