// Sampling a Track at a frame: find the key interval, then run one small
// per-segment kernel ('linear', 'catmull-rom' or 'slerp') into the caller's
// buffer.
//
// Cost: the interval found last is cached on the track (`track.cursor`) and is
// tried first, then its neighbour in the direction of travel, so sequential
// playback, forwards or backwards, is amortised O(1) per sample; anything else
// (scrubbing, random access) falls back to a binary search over the part of
// the array that can still hold the time: O(log K). For 'slerp' the pair-only
// work (angle, normalisation) is also kept per track (`track.slerpCache`) and
// redone only when the pair of key values changes. No allocation, closures or
// generic array methods in this path (a hand-built track that lacks a
// `slerpCache` gets one on its first slerp sample); tracks are validated once
// by `createTrack`, never here.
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

import { bracketBetween } from './bracket.ts';
import { slerpApply, slerpPrepare } from './slerp.ts';
import { createSlerpCache, SLERP_CACHE_STRIDE, type Track } from './track.ts';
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
  const times = track.times;
  const values = track.values;
  const stride = track.stride;
  const last = times.length - 1;
  if (mode !== 'linear' && mode !== 'catmull-rom') checkSlerpMode(mode, stride);
  let i = track.cursor ?? 0;
  // Fast path: still inside the interval of the previous sample.
  if (!(i >= 0 && i < last && time >= times[i] && time < times[i + 1])) {
    if (last < 0) throw new RangeError('sampleTrack: the track has no keys');
    // Also true for NaN: hold the first key.
    if (!(time > times[0])) return copyKey(values, 0, stride, out, outOffset);
    if (time >= times[last]) return copyKey(values, last * stride, stride, out, outOffset);
    i = seekInterval(times, last, time, i);
    track.cursor = i;
  }
  const t0 = times[i];
  const o1 = i * stride;
  if (time === t0) return copyKey(values, o1, stride, out, outOffset);
  const t = (time - t0) / (times[i + 1] - t0);
  if (mode === 'linear') linearSegment(values, o1, stride, t, out, outOffset);
  else if (mode === 'catmull-rom') {
    catmullRomSegment(values, o1, stride, i === 0, i + 1 === last, t, out, outOffset);
  } else slerpSegment(track, values, o1, stride, t, out, outOffset);
  return out;
}

/** Throws unless mode is 'slerp' (TypeError) on a stride that is a multiple of 4 (RangeError). */
function checkSlerpMode(mode: string, stride: number): void {
  if (mode !== 'slerp') {
    throw new TypeError(
      `sampleTrack: unknown interpolation mode '${mode}' (expected 'linear', 'catmull-rom' or 'slerp')`,
    );
  }
  if ((stride & 3) !== 0 || stride === 0) {
    throw new RangeError(
      `sampleTrack: 'slerp' needs a stride that is a multiple of 4, got ${stride}`,
    );
  }
}

/**
 * Index i with times[i] ≤ time < times[i + 1], given times[0] < time <
 * times[last]: the neighbour of the cached interval `from` in the direction of
 * travel, else a binary search of the remaining range.
 */
function seekInterval(times: Float64Array, last: number, time: number, from: number): number {
  if (!(Number.isInteger(from) && from >= 0 && from < last)) {
    return bracketBetween(times, time, 0, last);
  }
  if (time < times[from]) {
    // Backwards (from ≥ 1 here, as time > times[0]).
    if (time >= times[from - 1]) return from - 1;
    return bracketBetween(times, time, 0, from - 1);
  }
  // Forwards: time ≥ times[from + 1], and from + 2 ≤ last as time < times[last].
  if (time < times[from + 2]) return from + 1;
  return bracketBetween(times, time, from + 2, last);
}

/** out[o ..] = values[from .. from + stride − 1], bit for bit. */
function copyKey<T extends NumberBuffer>(
  values: Float64Array,
  from: number,
  stride: number,
  out: T,
  o: number,
): T {
  for (let k = 0; k < stride; k++) out[o + k] = values[from + k];
  return out;
}

/** Per-component lerp between the key at o1 and the next one. */
function linearSegment(
  values: Float64Array,
  o1: number,
  stride: number,
  t: number,
  out: NumberBuffer,
  o: number,
): void {
  const o2 = o1 + stride;
  for (let k = 0; k < stride; k++) {
    const v1 = values[o1 + k];
    out[o + k] = v1 + (values[o2 + k] - v1) * t;
  }
}

/**
 * Per-component Catmull-Rom between the key at o1 (p1) and the next (p2),
 * with the weights of `catmullRom` (see catmull-rom.ts), computed once for all
 * components, so each component matches `catmullRom` bit for bit.
 * firstInterval / lastInterval: p0 = p1 / p3 = p2 (duplicated end keys).
 */
function catmullRomSegment(
  values: Float64Array,
  o1: number,
  stride: number,
  firstInterval: boolean,
  lastInterval: boolean,
  t: number,
  out: NumberBuffer,
  o: number,
): void {
  const o2 = o1 + stride;
  const o0 = firstInterval ? o1 : o1 - stride;
  const o3 = lastInterval ? o2 : o2 + stride;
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

/**
 * slerpFlat on each group of 4 between the key at o1 and the next, reusing
 * the pair's prepared constants from track.slerpCache when the cached key
 * values are identical to the current ones.
 */
function slerpSegment(
  track: Track,
  values: Float64Array,
  o1: number,
  stride: number,
  t: number,
  out: NumberBuffer,
  o: number,
): void {
  if ((stride & 3) !== 0) {
    throw new RangeError(
      `sampleTrack: 'slerp' needs a stride that is a multiple of 4, got ${stride}`,
    );
  }
  let cache = track.slerpCache;
  if (!cache || cache.length !== (stride >> 2) * SLERP_CACHE_STRIDE) {
    cache = createSlerpCache(stride)!;
    track.slerpCache = cache;
  }
  const o2 = o1 + stride;
  for (let k = 0, c = 0; k < stride; k += 4, c += SLERP_CACHE_STRIDE) {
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
      for (let j = 0; j < 4; j++) {
        cache[c + j] = values[a + j];
        cache[c + 4 + j] = values[b + j];
      }
      slerpPrepare(cache, c + 8, values, a, values, b);
    }
    slerpApply(out, o + k, cache, c + 8, values, a, values, b, t);
  }
}
