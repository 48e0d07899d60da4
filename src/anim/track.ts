// A keyframe track: flat typed arrays with a stride, validated once on load,
// plus what sampling keeps on it (a cursor, an interval cache and, for tracks of
// KEY_INDEX_MIN_KEYS = 64 keys or more, a bucket index over the times).

import { buildKeyIndex, type KeyIndex } from './bracket.ts';

/**
 * K keys of `stride` numbers each. `times` are frame numbers (fractional
 * allowed), strictly increasing; key i's value is
 * values[i·stride .. i·stride + stride − 1] (`values.length === times.length ·
 * stride`). For 'slerp' sampling the stride is 4 (or a multiple of 4) and each
 * group of 4 is a quaternion x, y, z, w.
 *
 * The optional fields are caches for sampling, not data (`createTrack` sets
 * all three up front, so all tracks share one object shape; a hand-built
 * track may omit them):
 * - `cursor`: the region (interval.ts) sampled last, tried first next time,
 *   which makes playback O(1) per sample. Any value is safe; a stale or
 *   out-of-range cursor only costs a look-up.
 * - `intervalCache`: for modes with per-interval constants ('slerp'), those
 *   constants per key interval (up to 1024 slots, shared by longer tracks),
 *   keyed by interval index and mode, so that they are computed once per
 *   interval rather than once per sample. Allocated on the first such sample
 *   between two keys (`null` until then; ≤ 40 KiB per quaternion group).
 *   Hence `times` and `values` are read-only once sampled: after editing them
 *   in place call `resetTrackCaches(track)`.
 * - `index`: for tracks of 64 keys or more, a bucket index over `times`
 *   (bracket.ts) that makes random access O(1) expected instead of a binary
 *   search: a table of K + 1 int32 (4 bytes per key) for irregular keys, no
 *   table at all for evenly spaced ones. null for smaller tracks (and for a
 *   span of times too short or long to cut into K buckets). Built once by
 *   `createTrack` in O(K), read-only afterwards. Any value is safe: an index
 *   that no longer matches `times` (replaced or edited in place) only costs
 *   a binary search.
 * - `easing` (data, not a cache): per key interval, a cubic-bezier
 *   (x1, y1, x2, y2; x1 = NaN for none) that remaps the interval's progress
 *   before its kernel (easing.ts); null when no interval is eased. Set it
 *   with `setIntervalEasing`, which also allocates `modes` (samplers honour
 *   easing on their per-interval path, the one a track with `modes` takes).
 * - `modes` (data): per key interval, the mode it interpolates with (a
 *   modes.ts code; 0 = the mode the sampler is called with); null when every
 *   interval uses the sampler's. Set it with `setIntervalMode`.
 * - `bezier` (data): per key interval, 4 numbers per component (bezier.ts:
 *   x1, y1, x2, y2 of its control points) for the intervals whose mode is
 *   'bezier'; null when none is. Set it with `setIntervalBezier`.
 * Hence a track object must stay writable (not frozen).
 */
export type Track = {
  times: Float64Array;
  values: Float64Array;
  stride: number;
  cursor?: number;
  intervalCache?: Float64Array | null;
  easing?: Float64Array | null;
  modes?: Uint8Array | null;
  bezier?: Float64Array | null;
  index?: KeyIndex | null;
};

function showValue(value: unknown): string {
  return typeof value === 'number' ? String(value) : `${typeof value} ${String(value)}`;
}

function whereValue(j: number, stride: number): string {
  return `values[${j}] (key ${Math.floor(j / stride)}, component ${j % stride})`;
}

function isArrayLike(value: unknown): value is ArrayLike<unknown> {
  return (
    value !== null &&
    typeof value === 'object' &&
    typeof (value as { length?: unknown }).length === 'number'
  );
}

/**
 * Validating constructor. Copies `times` (frame numbers) and `values` (K·stride
 * numbers, key-major) from any array-like into fresh Float64Arrays and sets
 * up the sampling caches (`cursor` 0, `intervalCache` null, `index` built for
 * K ≥ 64 keys, in O(K)). Throws TypeError when an argument is not an array-like or an
 * entry is not a number, and RangeError (naming the offending index) for: no
 * keys, stride not an integer ≥ 1, values.length ≠ times.length·stride, a
 * non-finite time or value, times not strictly increasing (unsorted or
 * duplicate).
 *
 * Kept as its own copy-and-check loop and literal rather than a call of
 * adoptTrack: routing it through adoptTrack measured the sequential
 * Catmull-Rom bench 0.92 -> 1.16 × three.js, twice each (V8 compiles the
 * samplers differently depending on where their tracks' object is made).
 */
export function createTrack(
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  stride: number,
): Track {
  if (!isArrayLike(times))
    throw new TypeError('createTrack: times must be an array-like of numbers');
  if (!isArrayLike(values)) {
    throw new TypeError('createTrack: values must be an array-like of numbers');
  }
  if (typeof stride !== 'number' || !Number.isInteger(stride) || stride < 1) {
    throw new RangeError(`createTrack: stride must be an integer >= 1, got ${showValue(stride)}`);
  }
  const keyCount = times.length;
  if (keyCount === 0) throw new RangeError('createTrack: a track needs at least one key');
  if (values.length !== keyCount * stride) {
    throw new RangeError(
      `createTrack: values.length is ${values.length}, expected times.length * stride = ${keyCount} * ${stride} = ${keyCount * stride}`,
    );
  }
  const timesCopy = new Float64Array(keyCount);
  for (let i = 0; i < keyCount; i++) {
    const time: unknown = times[i];
    if (typeof time !== 'number') {
      throw new TypeError(`createTrack: times[${i}] is not a number (${showValue(time)})`);
    }
    if (!Number.isFinite(time)) throw new RangeError(`createTrack: times[${i}] is ${time}`);
    if (i > 0 && !(time > timesCopy[i - 1])) {
      const kind = time === timesCopy[i - 1] ? 'duplicates' : 'is before';
      throw new RangeError(
        `createTrack: times[${i}] = ${time} ${kind} times[${i - 1}] = ${timesCopy[i - 1]}; times must be strictly increasing`,
      );
    }
    timesCopy[i] = time;
  }
  const valuesCopy = new Float64Array(values.length);
  for (let j = 0; j < values.length; j++) {
    const value: unknown = values[j];
    if (typeof value !== 'number') {
      throw new TypeError(
        `createTrack: ${whereValue(j, stride)} is not a number (${showValue(value)})`,
      );
    }
    if (!Number.isFinite(value)) {
      throw new RangeError(`createTrack: ${whereValue(j, stride)} is ${value}`);
    }
    valuesCopy[j] = value;
  }
  return {
    times: timesCopy,
    values: valuesCopy,
    stride,
    cursor: 0,
    intervalCache: null,
    easing: null,
    modes: null,
    bezier: null,
    index: buildKeyIndex(timesCopy),
  };
}

/**
 * createTrack without the copies, for code that builds the Float64Arrays
 * itself (src/scene's compile: one allocation fewer per array, and tracks of
 * one node may share one `times`): the track keeps `times` and `values`, so
 * the caller must never change them afterwards. Validated as createTrack
 * validates (same RangeErrors). `index`: the key index of these very times,
 * when another track over the same `times` has one (else built here).
 */
export function adoptTrack(
  times: Float64Array,
  values: Float64Array,
  stride: number,
  index?: KeyIndex | null,
): Track {
  checkShape(times.length, values.length, stride);
  checkTimes(times);
  for (let j = 0; j < values.length; j++) {
    if (!Number.isFinite(values[j])) {
      throw new RangeError(`createTrack: ${whereValue(j, stride)} is ${values[j]}`);
    }
  }
  return newTrack(times, values, stride, index);
}

/** A track over checked arrays, with every field set (one object shape for all tracks). */
function newTrack(
  times: Float64Array,
  values: Float64Array,
  stride: number,
  index: KeyIndex | null | undefined,
): Track {
  return {
    times,
    values,
    stride,
    cursor: 0,
    intervalCache: null,
    easing: null,
    modes: null,
    bezier: null,
    index: index === undefined ? buildKeyIndex(times) : index,
  };
}

/**
 * `track`'s values at new `times` (same count, strictly increasing, finite:
 * RangeError otherwise): a new track sharing `track.values`, for keys that
 * moved in time without changing order or value (src/scene's recompile after
 * a retime). Only for tracks without per-interval data (modes, easing,
 * Bezier: they depend on the times), RangeError otherwise. `index` as for
 * adoptTrack.
 */
export function retimeTrack(track: Track, times: Float64Array, index?: KeyIndex | null): Track {
  if (times.length !== track.times.length) {
    throw new RangeError(
      `retimeTrack: ${times.length} times for a track of ${track.times.length} keys`,
    );
  }
  if (track.modes || track.easing || track.bezier) {
    throw new RangeError('retimeTrack: the track has per-interval modes, easing or Bezier data');
  }
  checkTimes(times);
  return newTrack(times, track.values, track.stride, index);
}

function checkTimes(times: Float64Array): void {
  for (let i = 0; i < times.length; i++) {
    const time = times[i];
    if (!Number.isFinite(time)) throw new RangeError(`createTrack: times[${i}] is ${time}`);
    if (i > 0 && !(time > times[i - 1])) {
      const kind = time === times[i - 1] ? 'duplicates' : 'is before';
      throw new RangeError(
        `createTrack: times[${i}] = ${time} ${kind} times[${i - 1}] = ${times[i - 1]}; times must be strictly increasing`,
      );
    }
  }
}

function checkShape(keyCount: number, valueCount: number, stride: number): void {
  if (typeof stride !== 'number' || !Number.isInteger(stride) || stride < 1) {
    throw new RangeError(`createTrack: stride must be an integer >= 1, got ${showValue(stride)}`);
  }
  if (keyCount === 0) throw new RangeError('createTrack: a track needs at least one key');
  if (valueCount !== keyCount * stride) {
    throw new RangeError(
      `createTrack: values.length is ${valueCount}, expected times.length * stride = ${keyCount} * ${stride} = ${keyCount * stride}`,
    );
  }
}
