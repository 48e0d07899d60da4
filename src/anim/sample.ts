// Sampling a Track at a frame: find the key interval, then run one small
// per-segment kernel ('linear', 'catmull-rom' or 'slerp') into the caller's
// buffer. `sampleTrack` dispatches on the mode to one sampler per mode
// (also exported), so each stays monomorphic when callers mix modes.
//
// Cost: the interval found last is cached on the track (`track.cursor`) and is
// tried first, then the next one, then the previous one, so sequential
// playback, forwards or backwards, is O(1) per sample. Anything else
// (scrubbing, random access, playback faster than a key per sample) looks the
// time up in the track's bucket index (`track.index`, built by `createTrack`
// for K ≥ 64 keys: a multiply-add, at most one table read and a short scan, O(1)
// expected for any spacing and nearly independent of K, see bracket.ts), and
// binary-searches smaller tracks (at most 6 probes) and tracks without an
// index: O(log K). For 'slerp' the pair-only
// work (angle, normalisation) is kept per key interval (`track.slerpCache`,
// up to 1024 slots) and redone only when the interval's key values change or
// its slot was reused, so a sample mostly costs two sines. No allocation
// (beyond that cache, once per track), closures or generic array methods in
// this path; tracks are validated once by `createTrack`, never here.
//
// Rules: at a key → exactly that key's stored value (a copy, no arithmetic);
// before the first key → the first key; after the last → the last; a NaN
// time → the first key (as `bracket` gives −1 for it). Otherwise, with
// f1 ≤ time < f2 adjacent keys, t = (time − f1) / (f2 − f1) and
//   linear:      v1 + (v2 − v1)·t per component (constant stretches stay exact)
//   catmull-rom: uniform Catmull-Rom per component on the key VALUES p0..p3,
//                p0 / p3 being the keys before f1 / after f2, duplicated at the
//                ends (p0 = p1 at the first interval, p3 = p2 at the last)
//   slerp:       `slerpFlat` on each group of 4 (x, y, z, w) of the stride,
//                bit for bit (the cache only skips recomputing the same numbers)

import { bracketBetween, findIndexed } from './bracket.ts';
import { SLERP_PREPARED_LENGTH, slerpApply, slerpPrepare } from './slerp.ts';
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
  // One sampler per mode, so that each keeps its own (monomorphic) type
  // feedback however the modes are mixed at the call site.
  if (mode === 'linear') return sampleLinear(track, time, out, outOffset);
  if (mode === 'catmull-rom') return sampleCatmullRom(track, time, out, outOffset);
  if (mode === 'slerp') return sampleSlerp(track, time, out, outOffset);
  throw unknownMode(mode);
}

// The three samplers below share their first lines on purpose (see above).
// Fast path: still inside the cached interval. A missing, stale or
// out-of-range cursor reads undefined there, which fails the test (no separate
// bounds checks on the hot path); then the next interval (playback), then
// `seekInterval`.

/** `sampleTrack(track, time, 'linear', out, outOffset)`. */
export function sampleLinear<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  const times = track.times;
  let i = track.cursor as number;
  let t0 = times[i];
  let t1 = times[i + 1];
  if (!(time >= t0 && time < t1)) {
    if (time >= t1 && time < times[i + 2]) {
      i += 1;
      t0 = t1;
      t1 = times[i + 1];
      track.cursor = i;
    } else {
      i = seekInterval(track, time);
      if (i < 0) return holdKey(track, i === HOLD_FIRST ? 0 : times.length - 1, out, outOffset);
      t0 = times[i];
      t1 = times[i + 1];
    }
  }
  if (time === t0) return holdKey(track, i, out, outOffset);
  linearSegment(track, i, (time - t0) / (t1 - t0), out, outOffset);
  return out;
}

/** `sampleTrack(track, time, 'catmull-rom', out, outOffset)`. */
export function sampleCatmullRom<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  const times = track.times;
  let i = track.cursor as number;
  let t0 = times[i];
  let t1 = times[i + 1];
  if (!(time >= t0 && time < t1)) {
    if (time >= t1 && time < times[i + 2]) {
      i += 1;
      t0 = t1;
      t1 = times[i + 1];
      track.cursor = i;
    } else {
      i = seekInterval(track, time);
      if (i < 0) return holdKey(track, i === HOLD_FIRST ? 0 : times.length - 1, out, outOffset);
      t0 = times[i];
      t1 = times[i + 1];
    }
  }
  if (time === t0) return holdKey(track, i, out, outOffset);
  catmullRomSegment(track, i, (time - t0) / (t1 - t0), out, outOffset);
  return out;
}

/** `sampleTrack(track, time, 'slerp', out, outOffset)`. */
export function sampleSlerp<T extends NumberBuffer>(
  track: Track,
  time: number,
  out: T,
  outOffset = 0,
): T {
  const stride = track.stride;
  if ((stride & 3) !== 0 || stride === 0) throw slerpStrideError(stride);
  const times = track.times;
  let i = track.cursor as number;
  let t0 = times[i];
  let t1 = times[i + 1];
  if (!(time >= t0 && time < t1)) {
    if (time >= t1 && time < times[i + 2]) {
      i += 1;
      t0 = t1;
      t1 = times[i + 1];
      track.cursor = i;
    } else {
      i = seekInterval(track, time);
      if (i < 0) return holdKey(track, i === HOLD_FIRST ? 0 : times.length - 1, out, outOffset);
      t0 = times[i];
      t1 = times[i + 1];
    }
  }
  if (time === t0) return holdKey(track, i, out, outOffset);
  slerpSegment(track, i, (time - t0) / (t1 - t0), out, outOffset);
  return out;
}

/** `seekInterval` results meaning "hold a key": the first (time before it, or NaN) / the last. */
const HOLD_FIRST = -1;
const HOLD_LAST = -2;

function unknownMode(mode: string): TypeError {
  return new TypeError(
    `sampleTrack: unknown interpolation mode '${mode}' (expected 'linear', 'catmull-rom' or 'slerp')`,
  );
}

function slerpStrideError(stride: number): RangeError {
  return new RangeError(
    `sampleTrack: 'slerp' needs a stride that is a multiple of 4, got ${stride}`,
  );
}

/** Copies key `index` to out, bit for bit. */
function holdKey<T extends NumberBuffer>(track: Track, index: number, out: T, o: number): T {
  const stride = track.stride;
  const values = track.values;
  const from = index * stride;
  for (let k = 0; k < stride; k++) out[o + k] = values[from + k];
  return out;
}

/**
 * The key interval i (times[i] ≤ time < times[i + 1]) for a time outside the
 * cached one and the next (the samplers tried both), also stored as the new
 * cursor; or HOLD_FIRST / HOLD_LAST when the time is at or before the first
 * key (or NaN) / at or after the last. Tries the previous interval (backwards
 * playback), else looks the time up: the track's index when it has one, a
 * binary search otherwise (or when the index does not match `times`).
 *
 * Deliberately no wider neighbour scan: random access at small K pays for
 * every extra unpredictable comparison, and a bigger seekInterval no longer
 * fits V8's inlining budget once it is inlined into all three samplers; the
 * index already makes any jump on a large track O(1).
 */
function seekInterval(track: Track, time: number): number {
  const times = track.times;
  const from = track.cursor as number;
  // A cursor that is not a valid index (or 0) reads undefined here, which
  // fails the test, so it falls through to the look-up.
  let i = from - 1;
  if (!(time < times[from] && time >= times[i])) {
    const last = times.length - 1;
    if (last < 0) throw new RangeError('sampleTrack: the track has no keys');
    if (!(time > times[0])) return HOLD_FIRST;
    if (time >= times[last]) return HOLD_LAST;
    // times[0] < time < times[last]
    const index = track.index;
    i = index ? findIndexed(times, index, time) : -1;
    if (i < 0) i = bracketBetween(times, time, 0, last);
  }
  track.cursor = i;
  return i;
}

/**
 * The key at or before frame `time`: the index of the last key with
 * times[i] ≤ time, −1 before the first key (and for NaN), the last index at or
 * after the last key — `bracket(track.times, time)`, but through the track's
 * index when it has one (O(1) expected rather than O(log K)). Reads the track
 * only (neither its cursor nor any other cache changes), so callers with their
 * own playback cache can use it for their misses.
 */
export function locateKey(track: Track, time: number): number {
  const times = track.times;
  const last = times.length - 1;
  if (!(time >= times[0])) return -1;
  if (time >= times[last]) return last;
  const index = track.index;
  const i = index ? findIndexed(times, index, time) : -1;
  return i < 0 ? bracketBetween(times, time, 0, last) : i;
}

/** Per-component lerp between key i and key i + 1. */
function linearSegment(track: Track, i: number, t: number, out: NumberBuffer, o: number): void {
  const values = track.values;
  const stride = track.stride;
  const o1 = i * stride;
  const o2 = o1 + stride;
  for (let k = 0; k < stride; k++) {
    const v1 = values[o1 + k];
    out[o + k] = v1 + (values[o2 + k] - v1) * t;
  }
}

/**
 * Per-component Catmull-Rom between key i (p1) and key i + 1 (p2), with the
 * weights of `catmullRom` (see catmull-rom.ts) computed once for all
 * components, so each component matches `catmullRom` bit for bit. p0 = p1 on
 * the first interval and p3 = p2 on the last (duplicated end keys).
 */
function catmullRomSegment(track: Track, i: number, t: number, out: NumberBuffer, o: number): void {
  const values = track.values;
  const stride = track.stride;
  const o1 = i * stride;
  const o2 = o1 + stride;
  const o0 = i === 0 ? o1 : o1 - stride;
  const o3 = i + 2 === track.times.length ? o2 : o2 + stride;
  const t2 = t * t;
  const t3 = t2 * t;
  const u = 1 - t;
  const w0 = -0.5 * t * u * u;
  const w1 = 1 - 2.5 * t2 + 1.5 * t3;
  const w2 = 0.5 * (t + 4 * t2 - 3 * t3);
  const w3 = -0.5 * t2 * u;
  for (let k = 0; k < stride; k++) {
    out[o + k] =
      w0 * values[o0 + k] + w1 * values[o1 + k] + w2 * values[o2 + k] + w3 * values[o3 + k];
  }
}

/** Numbers per slot and quaternion group in `track.slerpCache`: 8 key values + prepared. */
const SLERP_ENTRY = 8 + SLERP_PREPARED_LENGTH;
/**
 * Most slots a slerp cache has (a power of two). Interval i uses slot
 * i & (slots − 1): every interval of a track with up to this many has its own
 * slot, longer tracks share them (playback still hits: it stays in one
 * interval for several samples), and the cache stays ≤ 88 KiB per group.
 */
const MAX_SLERP_SLOTS = 1024;

/** Slot count for a track of `intervals` key intervals: the next power of two, capped. */
function slerpSlots(intervals: number): number {
  return intervals >= MAX_SLERP_SLOTS ? MAX_SLERP_SLOTS : 1 << (32 - Math.clz32(intervals - 1));
}

/**
 * slerpFlat on each group of 4 between key i and key i + 1, with the pair's
 * prepared constants from track.slerpCache, refreshed when the cached key
 * values differ from the current ones (always at first use: the cache starts
 * as NaN, which equals nothing).
 */
function slerpSegment(track: Track, i: number, t: number, out: NumberBuffer, o: number): void {
  const values = track.values;
  const stride = track.stride;
  const groups = stride >> 2;
  const slots = slerpSlots(track.times.length - 1);
  let cache = track.slerpCache;
  if (!cache || cache.length !== slots * groups * SLERP_ENTRY)
    cache = resetSlerpCache(track, slots);
  const o1 = i * stride;
  const o2 = o1 + stride;
  const base = (i & (slots - 1)) * groups * SLERP_ENTRY;
  for (let k = 0, c = base; k < stride; k += 4, c += SLERP_ENTRY) {
    const a = o1 + k;
    const b = o2 + k;
    if (
      cache[c] !== values[a] ||
      cache[c + 1] !== values[a + 1] ||
      cache[c + 2] !== values[a + 2] ||
      cache[c + 3] !== values[a + 3] ||
      cache[c + 4] !== values[b] ||
      cache[c + 5] !== values[b + 1] ||
      cache[c + 6] !== values[b + 2] ||
      cache[c + 7] !== values[b + 3]
    ) {
      refreshSlerpEntry(cache, c, values, a, b);
    }
    slerpApply(out, o + k, cache, c + 8, values, a, values, b, t);
  }
}

/** A fresh slerp cache for the track, stored on it. */
function resetSlerpCache(track: Track, slots: number): Float64Array {
  const cache = new Float64Array(slots * (track.stride >> 2) * SLERP_ENTRY).fill(Number.NaN);
  track.slerpCache = cache;
  return cache;
}

/** Stores the key pair at a, b and its prepared slerp constants at cache[c ..]. */
function refreshSlerpEntry(
  cache: Float64Array,
  c: number,
  values: Float64Array,
  a: number,
  b: number,
): void {
  for (let j = 0; j < 4; j++) {
    cache[c + j] = values[a + j];
    cache[c + 4 + j] = values[b + j];
  }
  slerpPrepare(cache, c + 8, values, a, values, b);
}
