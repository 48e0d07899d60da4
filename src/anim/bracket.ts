// Finding the key interval that holds a time: a binary search (O(log K)), and
// for large tracks a bucket index that makes random access O(1) expected.
//
// Why an index: at K = 100 000 the 17 probes of a binary search over an
// 800 KB times array mostly miss the CPU cache, so random access costs ~4×
// what it does at K = 10. The index cuts the time line into K equal buckets,
// one per key, centred on where evenly spaced keys would be: bucket b holds
// the times t with b ≤ (t − times[0])·(K − 1)/(times[last] − times[0]) + ½
// < b + 1. A lookup is one multiply-add, then a short forward scan from the
// last key of an earlier bucket (about one key for even or moderately
// irregular spacing). That key comes from a table, `start` (an Int32Array of
// K + 1 entries: 4 bytes per key), unless the keys are evenly spaced (each
// key j alone in bucket j, e.g. a key every n frames): then it is always
// key b − 1 and no table is kept, so the look-up touches only the two or
// three keys it needs anyway. A time in a crowded bucket (more than MAX_SCAN
// keys clustered within a bucket's length) is binary-searched.
//
// Exactness does not depend on floating-point luck: build and lookup use the
// same bucket function, which is monotone in the time (correctly rounded
// subtraction, multiplication by a positive constant and addition, then
// truncation), so every key in an earlier bucket is before the time and every
// key in a later one after it. A lookup also checks its answer against
// `times` and reports a miss when it does not hold (the caller then
// binary-searches), so an index that no longer matches `times` only costs
// speed, like a stale cursor.

/**
 * Fewest keys for which `createTrack` builds a `KeyIndex`. Below this a
 * binary search is a handful of probes within a few cache lines, and the
 * table would only cost memory.
 */
export const KEY_INDEX_MIN_KEYS = 64;

/** Most keys a lookup steps over from its bucket's start before giving up (crowded bucket). */
const MAX_SCAN = 8;

/**
 * A bucket index over K ascending key times (see the header): time t is in
 * bucket min(⌊(t − origin)·scale + ½⌋, K − 1), and `start[b]` (b = 0 … K) is
 * the last key in a bucket before b (0 for b = 0; `start[K]` is the last key).
 */
export type KeyIndex = {
  /** times[0], in frames. */
  readonly origin: number;
  /** Buckets per frame: (K − 1) / (times[last] − times[0]). */
  readonly scale: number;
  /** K + 1 key indices; null when start[b] = b − 1 for every b ≥ 1 (evenly spaced keys). */
  readonly start: Int32Array | null;
};

/**
 * Index of the last entry of the ascending array `times` that is ≤ t, or −1
 * when t is before the first entry (or `times` is empty). t = +Infinity gives
 * the last index; NaN gives −1, since no entry is ≤ NaN (so a sampler holds
 * the first key). With equal entries the last of them is found.
 */
export function bracket(times: ArrayLike<number>, t: number): number {
  return bracketBetween(times, t, -1, times.length);
}

/**
 * `bracket` restricted to the open range (lo, hi) of indices, for callers that
 * already know times[lo] ≤ t (or lo = −1) and t < times[hi] (or hi = length).
 * Returns an index in [lo, hi − 1].
 */
export function bracketBetween(
  times: ArrayLike<number>,
  t: number,
  lo: number,
  hi: number,
): number {
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** The bucket of time t (≥ origin) among `buckets`; NaN lands in the last. */
function bucketOf(t: number, origin: number, scale: number, buckets: number): number {
  const x = (t - origin) * scale + 0.5;
  return x < buckets ? x | 0 : buckets - 1;
}

/**
 * A `KeyIndex` over strictly increasing, finite `times`, or null when there
 * are fewer than KEY_INDEX_MIN_KEYS keys or the span is too short or too long
 * for its bucket length to be a finite positive number. O(K). `allocate`
 * gives the table's zeroed Int32Array (a view of a shared buffer, say).
 */
export function buildKeyIndex(
  times: Float64Array,
  allocate: (length: number) => Int32Array = (length) => new Int32Array(length),
): KeyIndex | null {
  const keyCount = times.length;
  if (keyCount < KEY_INDEX_MIN_KEYS) return null;
  const last = keyCount - 1;
  const origin = times[0];
  const scale = last / (times[last] - origin);
  if (!(scale > 0 && scale < Number.POSITIVE_INFINITY)) return null;
  let even = true;
  for (let j = 0; j < keyCount && even; j++)
    even = bucketOf(times[j], origin, scale, keyCount) === j;
  if (even) return { origin, scale, start: null };
  const start = allocate(keyCount + 1);
  // start[b] = last key whose bucket is < b; the keys' buckets never decrease.
  for (let b = 0, j = 0; b <= keyCount; b++) {
    while (j < last && bucketOf(times[j + 1], origin, scale, keyCount) < b) j++;
    start[b] = j;
  }
  return { origin, scale, start };
}

/**
 * The key interval i with times[i] ≤ t < times[i + 1] through `index`, for a
 * t with times[0] ≤ t < times[last]; −1 when the index does not match `times`
 * (see the header) or t's bucket is crowded (more than MAX_SCAN keys to step
 * over): the caller binary-searches then. Kept this small on purpose: it is
 * inlined into each sampler, and a larger one pushes the samplers past V8's
 * inlining budget (measured: K = 10 random access then gets ~10 % slower).
 */
export function findIndexed(times: Float64Array, index: KeyIndex, t: number): number {
  const start = index.start;
  const b = bucketOf(t, index.origin, index.scale, times.length);
  let i = start === null ? (b > 0 ? b - 1 : 0) : start[b];
  for (let n = 0; n < MAX_SCAN && times[i + 1] <= t; n++) i++;
  return times[i] <= t && t < times[i + 1] ? i : -1;
}
