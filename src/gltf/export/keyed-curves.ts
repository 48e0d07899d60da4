// Per-key curves (format v2, Key.curves) on export: one glTF sampler for a
// channel whose segments carry their own interpolation, exact wherever glTF
// can be, and sampled only on the segments where it cannot.
//
// Each segment (key k → k + 1) is one of:
//   exact   — kept as the one sampler segment between its keys:
//             vectors: Linear, Catmull-Rom, a Bezier whose time handles sit
//             at 1/3 and 2/3 (x(s) = s: the Hermite segment with tangents
//             3(y1 − v_k) and 3(v_k+1 − y2) per unit s); rotations: slerp
//             (auto, Linear), which glTF's LINEAR rotation is.
//   hold    — Constant: key k's value again one float32 step before key
//             k + 1, whose time is rounded DOWN to float32 (as all of a STEP
//             sampler's are), so the sampler holds over the segment and has
//             jumped by the key's exact time. The jump takes that one float32
//             step (2^-24 … 2^-23 of the key's time: ~1e-7 s around 1 s, at most
//             0.12 frame at the 1e6-frame limit): a player whose clock is
//             float32 never lands inside it, one in doubles only within that
//             step. Better than sampling the hold (one key instead of one per
//             frame, and exact at half frames too).
//   sampled — everything else (an eased segment, Smooth rotation, a Bezier
//             off the thirds): a sub-key at every whole frame strictly inside
//             the segment, linear (slerp for rotations) between them: exact at
//             frames. Counted, for the export's notes.
// A channel whose segments are all holds is STEP. Rotations are LINEAR (the
// quaternions hemisphere-aligned after the sub-keys are in). Vectors are
// CUBICSPLINE when a Catmull-Rom or Bezier segment needs Hermite tangents
// (sub-segments get linear tangents, difference / duration), else LINEAR.
// A rotation in Euler mode is sampled at every frame of its key range
// (0° → 720° spins twice, no quaternion sampler does), all its segments
// counted. Tangents are per second of the FLOAT32 input (what a player
// divides by), so the 1-ulp jump of a hold is linear as written.
// Channels without curves (format v1) take curves.ts's samplerFor as before.

import {
  alignQuatHemispheres,
  eulerToQuat,
  type InterpolationMode,
  sampleTrack,
  type Track,
} from '../../anim/index.ts';
import {
  type Channel,
  isValidEasing,
  type KeyEasing,
  type ReadonlySceneNode,
  segmentInterpolation,
} from '../../scene/index.ts';
import { type SamplerData, type SamplerInterpolation, segmentTangents } from './curves.ts';

/** How far a Bezier time handle may sit from 1/3 (2/3) of its segment and still be CUBICSPLINE. */
const THIRDS_TOLERANCE = 1e-9;

/** What one segment becomes in the sampler (see the header). */
type SegmentPlan = 'linear' | 'catmull-rom' | 'bezier' | 'hold' | 'sampled';

export interface CurvedSampler {
  readonly data: SamplerData;
  /** Segments sampled at every whole frame inside them (the export's notes count them). */
  readonly sampledSegments: number;
}

/**
 * The sampler of `channel` of `node` from its evaluation `track` (built by
 * buildNodeTracks, values possibly rescaled), or null when no segment has
 * curves (curves.ts as before). `defaultMode`: what 'auto' interpolates with
 * ('slerp' for rotations). `euler`: the node is in Euler rotation mode, its
 * angles' track and what their 'auto' segments interpolate with.
 */
export function curvedSampler(
  node: ReadonlySceneNode,
  channel: Channel,
  track: Track,
  defaultMode: InterpolationMode,
  fps: number,
  euler?: { readonly track: Track; readonly mode: InterpolationMode },
): CurvedSampler | null {
  const count = track.times.length;
  if (count < 2) return null;
  if (channel === 'rotation' && euler !== undefined) {
    const data = sampledEveryFrame(euler.track, euler.mode, fps);
    return { data, sampledSegments: count - 1 };
  }
  const plans = planSegments(node, channel, track, defaultMode);
  if (plans === null) return null;
  let interpolation: SamplerInterpolation = 'LINEAR';
  if (plans.every((plan) => plan === 'hold')) interpolation = 'STEP';
  else if (plans.some((plan) => plan === 'catmull-rom' || plan === 'bezier')) {
    interpolation = 'CUBICSPLINE';
  }
  const keys = new KeyList(track.stride);
  const value = new Float64Array(track.stride);
  let sampledSegments = 0;
  for (let k = 0; k < count; k++) {
    // A key a hold jumps to sits at or before its time, so the jump is done by then.
    const jump = interpolation === 'STEP' || plans[k - 1] === 'hold';
    const timeSec = track.times[k] / fps;
    keys.push(
      jump ? float32AtOrBelow(timeSec) : Math.fround(timeSec),
      track.values,
      k * track.stride,
    );
    if (k === count - 1 || interpolation === 'STEP') continue;
    const plan = plans[k];
    if (plan === 'catmull-rom' || plan === 'bezier') {
      keys.setTangents(cubicTangents(track, k, plan));
    } else if (plan === 'hold') {
      const before = float32Below(float32AtOrBelow(track.times[k + 1] / fps));
      // Keys ≥ 1 frame apart are ≥ 8 float32 steps apart within the frame limit: never skipped there.
      if (before > keys.lastTime) keys.push(before, track.values, k * track.stride);
    } else if (plan === 'sampled') {
      sampledSegments++;
      const end = Math.ceil(track.times[k + 1]);
      for (let frame = Math.floor(track.times[k]) + 1; frame < end; frame++) {
        sampleTrack(track, frame, defaultMode, value);
        keys.push(Math.fround(frame / fps), value, 0);
      }
    }
  }
  return { data: keys.sampler(interpolation), sampledSegments };
}

/**
 * Each segment's plan, from the keys' curves as evaluation reads them
 * (segmentInterpolation, isValidEasing: what evaluation ignores is ignored
 * here too); null when no segment has an interpolation or easing of its own.
 */
function planSegments(
  node: ReadonlySceneNode,
  channel: Channel,
  track: Track,
  defaultMode: InterpolationMode,
): SegmentPlan[] | null {
  const keyed = node.keys.filter((key) => key[channel] !== undefined);
  if (keyed.length !== track.times.length) return null; // not this node's track: curves.ts
  const rotation = channel === 'rotation';
  const plans: SegmentPlan[] = [];
  let plain = true;
  for (let k = 0; k + 1 < keyed.length; k++) {
    const interpolation = segmentInterpolation(node, keyed[k], channel);
    const easing = keyed[k].curves?.[channel]?.easing;
    const eased = easing !== undefined && isValidEasing(easing) && !isIdentity(easing);
    if (interpolation !== 'auto' || eased) plain = false;
    const mode = interpolation === 'auto' ? defaultMode : interpolation;
    if (mode === 'constant') plans.push('hold');
    else if (eased || mode === 'smooth') plans.push('sampled');
    else if (rotation || mode === 'linear') plans.push('linear');
    else if (mode === 'catmull-rom') plans.push('catmull-rom');
    else plans.push(atThirds(track, k) ? 'bezier' : 'sampled');
  }
  return plain ? null : plans;
}

/** cubic-bezier(a, a, b, b) is the identity: no easing at all. */
function isIdentity(easing: KeyEasing): boolean {
  return typeof easing !== 'string' && easing[0] === easing[1] && easing[2] === easing[3];
}

/** Whether Bezier segment k has every component's time handles at 1/3 and 2/3. */
function atThirds(track: Track, k: number): boolean {
  const { stride, bezier } = track;
  if (!bezier) return false;
  for (let c = 0; c < stride; c++) {
    const at = (k * stride + c) * 4;
    if (Math.abs(bezier[at] - 1 / 3) > THIRDS_TOLERANCE) return false;
    if (Math.abs(bezier[at + 2] - 2 / 3) > THIRDS_TOLERANCE) return false;
  }
  return true;
}

/** Hermite tangents per unit s of segment k: at its start, then at its end (stride each). */
function cubicTangents(track: Track, k: number, plan: 'catmull-rom' | 'bezier'): Float64Array {
  const { values, stride, bezier } = track;
  const tangents = new Float64Array(2 * stride);
  if (plan === 'catmull-rom') {
    segmentTangents({ frames: track.times, values, stride }, k, 'catmull-rom', tangents);
    return tangents;
  }
  // P1 = v_k + tangent_start / 3, P2 = v_k+1 − tangent_end / 3 (bezier: x1, y1, x2, y2 per component).
  for (let c = 0; c < stride; c++) {
    const at = (k * stride + c) * 4;
    tangents[c] = 3 * (bezier![at + 1] - values[k * stride + c]);
    tangents[stride + c] = 3 * (values[(k + 1) * stride + c] - bezier![at + 3]);
  }
  return tangents;
}

// The float32 just below a positive float32 (its bit pattern minus one).
const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
function float32Below(x: number): number {
  f32[0] = x;
  u32[0] -= 1;
  return f32[0];
}

/** The largest float32 ≤ x (x ≥ 0). */
function float32AtOrBelow(x: number): number {
  const nearest = Math.fround(x);
  return nearest > x ? float32Below(nearest) : nearest;
}

/**
 * A sampler's keys as they are laid out: times (float32 seconds, strictly
 * increasing), values, and for each segment between two consecutive keys its
 * Hermite tangents per unit s (absent: linear, both the difference).
 */
class KeyList {
  readonly #stride: number;
  readonly #times: number[] = [];
  readonly #values: number[] = [];
  readonly #tangents: (Float64Array | undefined)[] = [];

  constructor(stride: number) {
    this.#stride = stride;
  }

  get lastTime(): number {
    return this.#times[this.#times.length - 1];
  }

  /** Appends a key at `timeSec` (a float32) with source[offset .. offset + stride − 1]. */
  push(timeSec: number, source: ArrayLike<number>, offset: number): void {
    this.#times.push(timeSec);
    for (let c = 0; c < this.#stride; c++) this.#values.push(source[offset + c]);
  }

  /** The Hermite tangents (start, end; per unit s) of the segment leaving the last key. */
  setTangents(tangents: Float64Array): void {
    this.#tangents[this.#times.length - 1] = tangents;
  }

  /** The sampler: rotations (stride 4) hemisphere-aligned; CUBICSPLINE tangents per float32 second. */
  sampler(interpolation: SamplerInterpolation): SamplerData {
    const stride = this.#stride;
    const input = Float32Array.from(this.#times);
    const values = Float64Array.from(this.#values);
    if (stride === 4) alignQuatHemispheres(values);
    if (interpolation !== 'CUBICSPLINE') {
      return { interpolation, input, output: Float32Array.from(values) };
    }
    const count = input.length;
    const output = new Float32Array(3 * count * stride);
    for (let j = 0; j < count; j++) {
      for (let c = 0; c < stride; c++) output[(3 * j + 1) * stride + c] = values[j * stride + c];
    }
    for (let j = 0; j + 1 < count; j++) {
      const durationSec = input[j + 1] - input[j];
      const tangents = this.#tangents[j];
      for (let c = 0; c < stride; c++) {
        const slope = values[(j + 1) * stride + c] - values[j * stride + c];
        const start = tangents === undefined ? slope : tangents[c];
        const end = tangents === undefined ? slope : tangents[stride + c];
        output[(3 * j + 2) * stride + c] = start / durationSec; // out-tangent of key j
        output[3 * (j + 1) * stride + c] = end / durationSec; // in-tangent of key j + 1
      }
    }
    return { interpolation, input, output };
  }
}

/** The whole key range at every whole frame, Euler angles per component then q = qz·qy·qx (LINEAR). */
function sampledEveryFrame(eulerTrack: Track, mode: InterpolationMode, fps: number): SamplerData {
  const first = Math.ceil(eulerTrack.times[0]);
  const last = Math.floor(eulerTrack.times[eulerTrack.times.length - 1]);
  const keys = new KeyList(4);
  const angles = new Float64Array(3);
  const value = new Float64Array(4);
  for (let frame = first; frame <= last; frame++) {
    sampleTrack(eulerTrack, frame, mode, angles);
    keys.push(Math.fround(frame / fps), eulerToQuat(angles, value), 0);
  }
  return keys.sampler('LINEAR');
}
