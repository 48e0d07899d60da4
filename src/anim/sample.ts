// Sampling a Track at a frame: find the key interval, then run one small
// per-segment kernel ('linear', 'catmull-rom' or 'slerp') into the caller's
// buffer.
//
// Cost: the interval found last is cached on the track (`track.cursor`) and is
// tried first, then its neighbour in the direction of travel, so sequential
// playback, forwards or backwards, is amortised O(1) per sample; anything else
// (scrubbing, random access) falls back to a binary search over the part of
// the array that can still hold the time: O(log K). No allocation, closures or
// generic array methods in this path; the only per-sample work is what depends
// on the sample time. Tracks are validated once by `createTrack`, never here.
//
// Rules: at a key → exactly that key's stored value (a copy, no arithmetic);
// before the first key → the first key; after the last → the last; a NaN
// time → the first key (as `bracket` gives −1 for it). Otherwise, with
// f1 ≤ time < f2 adjacent keys, t = (time − f1) / (f2 − f1) and
//   linear:      v1 + (v2 − v1)·t per component (constant stretches stay exact)
//   catmull-rom: uniform Catmull-Rom per component on the key VALUES p0..p3,
//                p0 / p3 being the keys before f1 / after f2, duplicated at the
//                ends (p0 = p1 at the first interval, p3 = p2 at the last)
//   slerp:       `slerpFlat` on each group of 4 (x, y, z, w) of the stride

import { bracketBetween } from './bracket.ts';
import { slerpFlat } from './quat.ts';
import type { Track } from './track.ts';
import type { InterpolationMode, NumberBuffer } from './types.ts';

/**
 * Writes the value of `track` at frame `time` to out[outOffset ..
 * outOffset + stride − 1] and returns `out` (the same object; nothing is
 * allocated). `mode`: 'linear' | 'catmull-rom' (per component) | 'slerp'
 * (stride a multiple of 4, quaternions x y z w, shorter arc). Updates
 * `track.cursor`. Throws RangeError for an empty track or 'slerp' on a stride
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
  if (last < 0) throw new RangeError('sampleTrack: the track has no keys');
  if (mode === 'slerp' && stride % 4 !== 0) {
    throw new RangeError(
      `sampleTrack: 'slerp' needs a stride that is a multiple of 4, got ${stride}`,
    );
  }
  // Also true for NaN: hold the first key.
  if (!(time > times[0])) return copyKey(values, 0, stride, out, outOffset);
  if (time >= times[last]) return copyKey(values, last * stride, stride, out, outOffset);

  // Here times[0] < time < times[last], so last ≥ 1 and the interval index i
  // (times[i] ≤ time < times[i + 1]) lies in [0, last − 1].
  let i = track.cursor ?? 0;
  if (!(i >= 0 && i < last)) i = 0; // stale, foreign or non-integer-safe cursor
  i |= 0;
  if (time < times[i]) {
    // Moving backwards: the previous interval, else search [0, i).
    if (i > 0 && time >= times[i - 1]) i -= 1;
    else i = bracketBetween(times, time, 0, i);
  } else if (time >= times[i + 1]) {
    // Moving forwards: the next interval, else search [i + 1, last).
    if (time < times[i + 2]) i += 1;
    else i = bracketBetween(times, time, i + 1, last);
  }
  track.cursor = i;

  const t0 = times[i];
  const o1 = i * stride;
  if (time === t0) return copyKey(values, o1, stride, out, outOffset);
  const t = (time - t0) / (times[i + 1] - t0);
  switch (mode) {
    case 'linear':
      linearSegment(values, o1, stride, t, out, outOffset);
      return out;
    case 'catmull-rom':
      catmullRomSegment(values, o1, stride, i === 0, i + 1 === last, t, out, outOffset);
      return out;
    case 'slerp':
      for (let k = 0; k < stride; k += 4) {
        slerpFlat(out, outOffset + k, values, o1 + k, values, o1 + stride + k, t);
      }
      return out;
    default:
      throw new TypeError(`sampleTrack: unknown interpolation mode ${String(mode as never)}`);
  }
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
 * with the weights of `catmullRom` (see catmull-rom.ts) computed once for all
 * components. first / lastInterval: p0 = p1 / p3 = p2 (duplicated end keys).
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
