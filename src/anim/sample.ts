// Sampling one Track at a frame: find the interval (interval.ts: the cursor
// on the track, its neighbours, then the key index or a binary search), then
// run the mode's kernel (interpolant.ts) into the caller's buffer.
//
// What depends only on the interval is memoised per interval on the track
// (`track.intervalCache`, modes that need it only: slerp's angle and scale
// factors), so a slerp sample mostly costs two sines, in playback and in
// random access alike. An entry is keyed by its interval index and the mode,
// computed from the key values the first time that interval is sampled:
// a track's times and values are read-only once created (edit them in place
// and call `resetTrackCaches`, or build a new track). No allocation (beyond
// that cache, once per track), closures or generic array methods in this
// path; tracks are validated once by `createTrack`, never here.
//
// Rules: at a key → exactly that key's stored value (a copy, no arithmetic);
// before the first key → the first key; after the last → the last; a NaN
// time → the first key (as `bracket` gives −1 for it). Otherwise, with
// f1 ≤ time < f2 adjacent keys, t = (time − f1) / (f2 − f1) and the mode's
// kernel (interpolant.ts) on the key values, the end keys duplicated as
// Catmull-Rom's missing neighbours.
//
// Per-interval modes (`track.modes`, modes.ts): a track that has them — and
// every eased track has them (setIntervalEasing) — is sampled by
// `sampleMixed`, which picks each interval's own mode (or the one
// sampleTrack was called with), remaps its progress by the interval's
// easing and runs the same kernels; tracks without them keep the one-mode
// paths below, which never look for easing.

import { catmullRomSegment } from './catmull-rom.ts';
import { easeProgress } from './easing.ts';
import {
  checkMode,
  interpolateSegment,
  lerpSegment,
  preparedLength,
  prepareSegment,
  spacingAfter,
  spacingBefore,
} from './interpolant.ts';
import { seekRegion } from './interval.ts';
import { type IntervalMode, MODE_OF_CODE } from './modes.ts';
import type { Track } from './track.ts';
import type { InterpolationMode, NumberBuffer } from './types.ts';

/**
 * Writes the value of `track` at frame `time` to out[outOffset ..
 * outOffset + stride − 1] and returns `out` (the same object; nothing is
 * allocated). `mode`: 'linear' | 'catmull-rom' (per component) | 'slerp'
 * (stride a multiple of 4, quaternions x y z w, shorter arc). Updates the
 * track's caches. Throws RangeError for an empty track or 'slerp' on a stride
 * that is not a multiple of 4, TypeError for an unknown mode.
 */
export function sampleTrack<T extends NumberBuffer>(
  track: Track,
  time: number,
  mode: InterpolationMode,
  out: T,
  outOffset = 0,
): T {
  // One entry per mode, so that each keeps its own (monomorphic) type
  // feedback however callers mix the modes (measured: one body serving all
  // three modes samples 1.3–2× slower).
  switch (mode) {
    case 'linear':
      return sampleLinear(track, time, out, outOffset);
    case 'constant':
      return sampleConstant(track, time, out, outOffset);
    case 'catmull-rom':
      return sampleCatmullRom(track, time, out, outOffset);
    case 'slerp':
      return sampleSlerp(track, time, out, outOffset);
    case 'smooth':
      return sampleSmooth(track, time, out, outOffset);
  }
  checkMode(mode, track.stride, 'sampleTrack');
  return out; // not reached: checkMode threw
}

/** `sampleTrack(track, time, 'linear', out, outOffset)`. */
export function sampleLinear<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  if (track.modes) return sampleMixed(track, time, 'linear', out, outOffset);
  const i = intervalAt(track, time);
  if (holdsKey(track, i, time)) return holdKey(track, i, out, outOffset);
  const stride = track.stride;
  const o1 = i * stride;
  lerpSegment(out, outOffset, track.values, o1, o1 + stride, stride, plainProgress(track, i, time));
  return out;
}

/** `sampleTrack(track, time, 'constant', out, outOffset)`: each key holds until the next. */
export function sampleConstant<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  if (track.modes) return sampleMixed(track, time, 'constant', out, outOffset);
  return holdKey(track, intervalAt(track, time), out, outOffset);
}

/** `sampleTrack(track, time, 'catmull-rom', out, outOffset)`. */
export function sampleCatmullRom<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  if (track.modes) return sampleMixed(track, time, 'catmull-rom', out, outOffset);
  const i = intervalAt(track, time);
  if (holdsKey(track, i, time)) return holdKey(track, i, out, outOffset);
  const stride = track.stride;
  const o1 = i * stride;
  const o2 = o1 + stride;
  // Duplicated end keys stand in for the missing outer neighbours.
  const o0 = i === 0 ? o1 : o1 - stride;
  const o3 = i + 2 === track.times.length ? o2 : o2 + stride;
  catmullRomSegment(
    out,
    outOffset,
    track.values,
    o0,
    o1,
    o2,
    o3,
    stride,
    plainProgress(track, i, time),
  );
  return out;
}

/** `sampleTrack(track, time, 'slerp', out, outOffset)`. */
export function sampleSlerp<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  return samplePrepared(track, time, 'slerp', MODE_TAG.slerp, out, outOffset);
}

/** `sampleTrack(track, time, 'smooth', out, outOffset)`: a C¹ SQUAD spline through the quaternion keys. */
export function sampleSmooth<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  return samplePrepared(track, time, 'smooth', MODE_TAG.smooth, out, outOffset);
}

/** The modes with per-interval constants (memoised in the interval cache): quaternion strides only. */
function samplePrepared<T extends NumberBuffer>(
  track: Track,
  time: number,
  mode: 'slerp' | 'smooth',
  tag: number,
  out: T,
  outOffset: number,
): T {
  if (track.modes) return sampleMixed(track, time, mode, out, outOffset);
  const stride = track.stride;
  const length = preparedLength(mode, stride); // throws for a stride that is not 4k
  const i = intervalAt(track, time);
  if (holdsKey(track, i, time)) return holdKey(track, i, out, outOffset);
  const at = intervalEntry(track, mode, tag, i, length);
  const cache = track.intervalCache as Float64Array;
  const o1 = i * stride;
  const o2 = o1 + stride;
  // The outer neighbours (smooth) are read by intervalEntry's prepare, not here.
  const t = plainProgress(track, i, time);
  interpolateSegment(mode, t, track.values, o1, o1, o2, o2, stride, cache, at, out, outOffset);
  return out;
}

/**
 * Any track with per-interval modes: interval i interpolates with its own
 * mode (`track.modes[i]`), or `mode` where that is 0. The same kernels, the
 * same interval cache and the same key rules as the one-mode paths.
 */
function sampleMixed<T extends NumberBuffer>(
  track: Track,
  time: number,
  mode: InterpolationMode,
  out: T,
  outOffset: number,
): T {
  const i = intervalAt(track, time);
  if (holdsKey(track, i, time)) return holdKey(track, i, out, outOffset);
  const code = (track.modes as Uint8Array)[i];
  const own: IntervalMode = code === 0 ? mode : MODE_OF_CODE[code];
  const stride = track.stride;
  const values = track.values;
  const o1 = i * stride;
  const o2 = o1 + stride;
  switch (own) {
    case 'constant':
      return holdKey(track, i, out, outOffset);
    case 'linear':
      lerpSegment(out, outOffset, values, o1, o2, stride, progress(track, i, time));
      return out;
    case 'catmull-rom': {
      const o0 = i === 0 ? o1 : o1 - stride;
      const o3 = i + 2 === track.times.length ? o2 : o2 + stride;
      catmullRomSegment(out, outOffset, values, o0, o1, o2, o3, stride, progress(track, i, time));
      return out;
    }
    case 'bezier': {
      // The interval's control points are the track's data: no cache needed.
      const at = i * preparedLength('bezier', stride);
      const t = progress(track, i, time);
      const bezier = track.bezier as Float64Array;
      interpolateSegment(own, t, values, o1, o1, o2, o2, stride, bezier, at, out, outOffset);
      return out;
    }
    case 'slerp':
    case 'smooth': {
      const at = intervalEntry(track, own, MODE_TAG[own], i, preparedLength(own, stride));
      const t = progress(track, i, time);
      const cache = track.intervalCache as Float64Array;
      interpolateSegment(own, t, values, o1, o1, o2, o2, stride, cache, at, out, outOffset);
      return out;
    }
  }
}

/** The region of `time` (interval.ts), from the track's cursor, which it updates. */
function intervalAt(track: Track, time: number): number {
  const times = track.times;
  let i = track.cursor as number;
  // Still inside the cursor's interval? (A stale cursor reads undefined: no.)
  if (!(time >= times[i] && time < times[i + 1])) {
    // Playback's common case, the next interval, inline (seekRegion would find it too, one call deeper).
    if (time >= times[i + 1] && time < times[i + 2]) i += 1;
    else i = seekRegion(times, track.index, i, time);
    track.cursor = i;
  }
  return i;
}

/** Whether region i at `time` is a key's value: before the first key, after the last, or on key i. */
function holdsKey(track: Track, i: number, time: number): boolean {
  const times = track.times;
  return i < 0 || i >= times.length - 1 || time === times[i];
}

/** t = (time − f1) / (f2 − f1) on interval i, remapped by the interval's easing if it has one. */
function progress(track: Track, i: number, time: number): number {
  const t = plainProgress(track, i, time);
  const easing = track.easing;
  return easing ? easeProgress(easing, i, t) : t;
}

/** t = (time − f1) / (f2 − f1) on interval i: the one-mode paths (no track there is eased). */
function plainProgress(track: Track, i: number, time: number): number {
  const times = track.times;
  const t0 = times[i];
  return (time - t0) / (times[i + 1] - t0);
}

/**
 * Forgets everything sampling memoised on `track` (its cursor and interval
 * cache): call it after editing `times` or `values` in place. The key index
 * needs no reset (a stale one only costs a binary search).
 */
export function resetTrackCaches(track: Track): void {
  track.cursor = 0;
  track.intervalCache = null;
}

/** Copies the key that region i holds (i itself, or the first / last key) to out, bit for bit. */
function holdKey<T extends NumberBuffer>(track: Track, i: number, out: T, o: number): T {
  const stride = track.stride;
  const values = track.values;
  const from = Math.max(i, 0) * stride; // region −1 holds key 0; no region is past the last key
  for (let k = 0; k < stride; k++) out[o + k] = values[from + k];
  return out;
}

// The interval cache: slot s holds [interval index, mode tag, prepared …];
// interval i uses slot i & (slots − 1), so every interval of a track with up
// to MAX_SLOTS has its own slot and longer tracks share them (playback still
// hits: it stays in one interval for several samples). ≤ 32 KiB per quaternion
// group.
const MAX_SLOTS = 1024;
const SLOT_KEY = 0;
const SLOT_MODE = 1;
const SLOT_HEADER = 2;
/** Mode tags stored in a slot (a number, so the cache stays one Float64Array). */
const MODE_TAG = { slerp: 1, smooth: 2 } as const satisfies Partial<
  Record<InterpolationMode, number>
>;

/** Slot count for a track of `intervals` key intervals: the next power of two, capped. */
function slotCount(intervals: number): number {
  return intervals >= MAX_SLOTS ? MAX_SLOTS : 1 << (32 - Math.clz32(intervals - 1));
}

/**
 * The offset in `track.intervalCache` of interval i's prepared constants for
 * `mode`, computed now when its slot holds another interval or mode (or the
 * cache does not exist yet).
 */
function intervalEntry(
  track: Track,
  mode: InterpolationMode,
  tag: number,
  i: number,
  length: number,
): number {
  const slots = slotCount(track.times.length - 1);
  const width = SLOT_HEADER + length;
  let cache = track.intervalCache;
  if (!cache || cache.length !== slots * width) {
    // NaN keys match no interval: every slot is computed on first use.
    cache = new Float64Array(slots * width).fill(Number.NaN);
    track.intervalCache = cache;
  }
  const slot = (i & (slots - 1)) * width;
  if (cache[slot + SLOT_KEY] !== i || cache[slot + SLOT_MODE] !== tag) {
    cache[slot + SLOT_KEY] = i;
    cache[slot + SLOT_MODE] = tag;
    const stride = track.stride;
    const o1 = i * stride;
    const o2 = o1 + stride;
    // Duplicated end keys stand in for the missing outer neighbours.
    const o0 = i === 0 ? o1 : o1 - stride;
    const o3 = i + 2 === track.times.length ? o2 : o2 + stride;
    const times = track.times;
    const ratioIn = spacingBefore(times, i);
    const ratioOut = spacingAfter(times, i);
    const at = slot + SLOT_HEADER;
    prepareSegment(mode, track.values, o0, o1, o2, o3, stride, cache, at, ratioIn, ratioOut);
  }
  return slot + SLOT_HEADER;
}
