// Binary search for the key interval that holds a time: O(log K).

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
