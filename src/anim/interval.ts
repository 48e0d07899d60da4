// THE interval search of src/anim: which key interval holds a time. Every
// sampler (sampleTrack, TrackBank and so compileScene) finds its interval
// here and nowhere else.
//
// Regions. A track of K keys cuts the time line into K + 1 regions, numbered
// as `bracket` answers: r = −1 is (−∞, times[0]) and holds key 0; r in
// 0 … K−2 is the interval [times[r], times[r+1]) between keys r and r + 1;
// r = K−1 is [times[K−1], +∞) and holds the last key. NaN falls in r = −1.
//
// The cursor. A sampler remembers the region it answered last (its cursor:
// `track.cursor`, or one slot per track in a TrackBank) and, before anything
// else, tests whether the new time is still inside it (two comparisons, done
// by the sampler on the bounds it already has at hand). `seekRegion` is what
// a sampler calls when it is not: it tries the next region (playback
// forwards, or a step that crossed one key), then the previous one (playback
// backwards), and only then looks the time up from scratch with `locateKey`.
// So sequential playback in either direction costs O(1) per sample. A cursor
// that is stale, out of range or not even an integer is harmless: it reads
// `undefined` from `times`, every comparison fails and the look-up runs.
//
// The look-up. Tracks of 64 keys or more carry a bucket index over their
// times (`track.index`, built once by `createTrack`, see bracket.ts): a
// multiply-add, at most one table read and a short scan, O(1) expected for
// any spacing, so scrubbing and random access cost nearly the same at
// K = 100 000 as at K = 10. Smaller tracks, hand-built tracks and tracks whose
// index no longer matches their times are binary-searched: O(log K).
//
// Work that depends only on the interval (Catmull-Rom's neighbour offsets,
// slerp's angle and scale factors, later a Bezier segment's coefficients) is
// done when the region changes, not per sample: see interpolant.ts.

import { bracketBetween, findIndexed, type KeyIndex } from './bracket.ts';
import type { Track } from './track.ts';

/**
 * The region (see the header) of `time` in ascending `times`, trying the
 * regions next to `previous` (the caller's cursor, already found not to hold
 * `time`) before a look-up through `index` (or a binary search). Throws
 * RangeError for an empty `times`.
 */
export function seekRegion(
  times: Float64Array,
  index: KeyIndex | null | undefined,
  previous: number,
  time: number,
): number {
  const last = times.length - 1;
  if (last < 0) throw new RangeError('sampleTrack: the track has no keys');
  const next = previous + 1;
  // times[next + 1] is undefined past the end, so the last region passes on `next === last`.
  if (time >= times[next] && (time < times[next + 1] || next === last)) return next;
  const before = previous - 1;
  if (time < times[previous] && (before === -1 || time >= times[before])) return before;
  return lookUp(times, index, time);
}

/** The region of `time` from scratch: the key index when there is one, else a binary search. */
function lookUp(times: Float64Array, index: KeyIndex | null | undefined, time: number): number {
  const last = times.length - 1;
  if (!(time >= times[0])) return -1;
  if (time >= times[last]) return last;
  // times[0] ≤ time < times[last]
  const i = index ? findIndexed(times, index, time) : -1;
  return i < 0 ? bracketBetween(times, time, 0, last) : i;
}

/**
 * The key at or before frame `time`: the index of the last key with
 * times[i] ≤ time, −1 before the first key (and for NaN), the last index at or
 * after the last key — `bracket(track.times, time)`, but through the track's
 * index when it has one (O(1) expected rather than O(log K)). Reads the track
 * only (neither its cursor nor any other cache changes).
 */
export function locateKey(track: Track, time: number): number {
  return lookUp(track.times, track.index, time);
}
