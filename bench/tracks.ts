// Per-track cases: our sampleTrack against three.js interpolants on the same
// keys, for vec3 linear, vec3 smooth (our Catmull-Rom vs three's
// CubicInterpolant: a different spline, so only the cost is compared) and
// quaternion slerp, each in sequential playback and random scrubbing.

import {
  type Interpolant,
  InterpolateLinear,
  InterpolateSmooth,
  type KeyframeTrack,
  QuaternionKeyframeTrack,
  VectorKeyframeTrack,
} from 'three';
import { createTrack, type InterpolationMode, sampleTrack, type Track } from '../src/anim/index.ts';
import { quatTrackData, randomTimes, type TrackData, vec3TrackData } from './data.ts';
import type { Iteration } from './harness.ts';

/** Samples per benchmark iteration: enough that tinybench's per-call overhead is noise. */
export const SAMPLES_PER_ITERATION = 1000;
/** Sequential playback step, in key intervals per sample (keys are 1 frame apart). */
export const PLAYBACK_STEP = 0.3;
/** Length of the precomputed random-time sequence (a power of two: the index wraps with a mask). */
const RANDOM_TIME_COUNT = 1 << 16;

export type TrackKind = 'vec3 linear' | 'vec3 catmull-rom' | 'quat slerp';
export type Access = 'sequential' | 'random';

export interface TrackCase {
  kind: TrackKind;
  keyCount: number;
  access: Access;
  ours: Iteration;
  three: Iteration;
}

/** Accumulates every sampled value so that no sampling loop can be optimised away. */
export const sink = { value: 0 };

/** three.js sets `createInterpolant` per instance in setInterpolation(); @types/three does not declare it. */
function interpolantOf(track: KeyframeTrack): Interpolant {
  return (track as unknown as { createInterpolant(): Interpolant }).createInterpolant();
}

interface Pair {
  track: Track;
  mode: InterpolationMode;
  interpolant: Interpolant;
  stride: number;
  /** Last key time: sampling covers [0, end). */
  end: number;
}

function makePair(kind: TrackKind, data: TrackData): Pair {
  const track = createTrack(data.times, data.values, data.stride);
  const end = data.times[data.times.length - 1];
  switch (kind) {
    case 'vec3 linear':
      return {
        track,
        mode: 'linear',
        interpolant: interpolantOf(
          new VectorKeyframeTrack('.position', data.times, data.values, InterpolateLinear),
        ),
        stride: 3,
        end,
      };
    case 'vec3 catmull-rom':
      return {
        track,
        mode: 'catmull-rom',
        interpolant: interpolantOf(
          new VectorKeyframeTrack('.position', data.times, data.values, InterpolateSmooth),
        ),
        stride: 3,
        end,
      };
    case 'quat slerp':
      return {
        track,
        mode: 'slerp',
        interpolant: interpolantOf(
          new QuaternionKeyframeTrack('.quaternion', data.times, data.values, InterpolateLinear),
        ),
        stride: 4,
        end,
      };
    default:
      throw new TypeError(`unknown kind ${String(kind satisfies never)}`);
  }
}

function dataFor(kind: TrackKind, keyCount: number): TrackData {
  return kind === 'quat slerp' ? quatTrackData(keyCount, 7) : vec3TrackData(keyCount, 11);
}

// The four loops below are deliberately written the same way: only the call differs.

function oursSequential(pair: Pair): Iteration {
  const { track, mode, stride, end } = pair;
  const out = new Float64Array(stride);
  let t = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < SAMPLES_PER_ITERATION; n++) {
      t += PLAYBACK_STEP;
      if (t >= end) t -= end;
      const r = sampleTrack(track, t, mode, out);
      for (let k = 0; k < stride; k++) acc += r[k];
    }
    sink.value += acc;
  };
}

function threeSequential(pair: Pair): Iteration {
  const { interpolant, stride, end } = pair;
  let t = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < SAMPLES_PER_ITERATION; n++) {
      t += PLAYBACK_STEP;
      if (t >= end) t -= end;
      const r = interpolant.evaluate(t);
      for (let k = 0; k < stride; k++) acc += r[k];
    }
    sink.value += acc;
  };
}

function oursRandom(pair: Pair, times: Float64Array): Iteration {
  const { track, mode, stride } = pair;
  const out = new Float64Array(stride);
  const mask = times.length - 1;
  let next = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < SAMPLES_PER_ITERATION; n++) {
      const r = sampleTrack(track, times[next], mode, out);
      next = (next + 1) & mask;
      for (let k = 0; k < stride; k++) acc += r[k];
    }
    sink.value += acc;
  };
}

function threeRandom(pair: Pair, times: Float64Array): Iteration {
  const { interpolant, stride } = pair;
  const mask = times.length - 1;
  let next = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < SAMPLES_PER_ITERATION; n++) {
      const r = interpolant.evaluate(times[next]);
      next = (next + 1) & mask;
      for (let k = 0; k < stride; k++) acc += r[k];
    }
    sink.value += acc;
  };
}

export const TRACK_KINDS: readonly TrackKind[] = ['vec3 linear', 'vec3 catmull-rom', 'quat slerp'];
export const KEY_COUNTS: readonly number[] = [10, 1_000, 100_000];

/** Every (kind, K, access) case, each pair sharing one data set and one random-time sequence. */
export function trackCases(): TrackCase[] {
  const cases: TrackCase[] = [];
  for (const kind of TRACK_KINDS) {
    for (const keyCount of KEY_COUNTS) {
      const data = dataFor(kind, keyCount);
      // Separate track objects per access pattern, so that one's cursor does not disturb the other.
      const seq = makePair(kind, data);
      const rnd = makePair(kind, data);
      const times = randomTimes(RANDOM_TIME_COUNT, rnd.end, 3 + keyCount);
      cases.push({
        kind,
        keyCount,
        access: 'sequential',
        ours: oursSequential(seq),
        three: threeSequential(seq),
      });
      cases.push({
        kind,
        keyCount,
        access: 'random',
        ours: oursRandom(rnd, times),
        three: threeRandom(rnd, times),
      });
    }
  }
  return cases;
}

export interface AgreementResult {
  kind: TrackKind;
  /** Largest |ours − three.js| over the probe times, per component. */
  maxAbsDiff: number;
  /** Largest |value| seen, for scale. */
  maxAbs: number;
  tolerance: number;
  ok: boolean;
}

/**
 * Samples both sides at the same times (a sequential sweep, then random
 * times) on K = 1000 keys and compares. Linear must agree to float32
 * precision (three.js writes a Float32Array). Slerp is compared up to the
 * quaternion's sign, with a looser tolerance: three.js lerps and normalises
 * below a ~3.6° rotation and takes θ from acos.
 */
export function checkAgreement(kind: 'vec3 linear' | 'quat slerp'): AgreementResult {
  const pair = makePair(kind, dataFor(kind, 1000));
  const { track, mode, interpolant, stride, end } = pair;
  const probes = new Float64Array(20_000);
  for (let i = 0; i < 10_000; i++) probes[i] = (i * end) / 10_000;
  probes.set(randomTimes(10_000, end, 99), 10_000);
  const out = new Float64Array(stride);
  let maxAbsDiff = 0;
  let maxAbs = 0;
  for (const t of probes) {
    const a = sampleTrack(track, t, mode, out);
    const b = interpolant.evaluate(t);
    let same = 0;
    let flipped = 0;
    for (let k = 0; k < stride; k++) {
      same = Math.max(same, Math.abs(a[k] - b[k]));
      flipped = Math.max(flipped, Math.abs(a[k] + b[k]));
      maxAbs = Math.max(maxAbs, Math.abs(a[k]));
    }
    maxAbsDiff = Math.max(maxAbsDiff, kind === 'quat slerp' ? Math.min(same, flipped) : same);
  }
  // float32 has a 24-bit significand: one rounding of a value ≤ maxAbs is ≤ maxAbs · 2^-24.
  const tolerance = kind === 'vec3 linear' ? 4 * maxAbs * 2 ** -24 : 1e-5;
  return { kind, maxAbsDiff, maxAbs, tolerance, ok: maxAbsDiff <= tolerance };
}
