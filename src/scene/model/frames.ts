// Small shared helpers for frame numbers and sorted key lists.

import type { ReadonlyKey } from './readonly.ts';
import type { Channel, Key } from './types.ts';

/**
 * Throws a RangeError unless `frame` is an integer >= 0 (the only frames a
 * key may sit on); returns it with −0 made +0, so no key ever stores −0.
 */
export function assertFrame(frame: number, what = 'Frame'): number {
  if (!(Number.isInteger(frame) && frame >= 0)) {
    throw new RangeError(`${what} must be an integer >= 0, got ${frame}`);
  }
  return frame + 0;
}

/**
 * Binary search of a node's keys (sorted, strictly increasing frames): the
 * index of the key at `frame`, or `~insertionIndex` (negative) when absent.
 */
export function searchKeys(keys: readonly ReadonlyKey[], frame: number): number {
  let lo = 0;
  let hi = keys.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >>> 1;
    const f = keys[mid].frame;
    if (f < frame) lo = mid + 1;
    else if (f > frame) hi = mid - 1;
    else return mid;
  }
  return ~lo;
}

/** Copies a channel's value from one key to another (vectors copied, never shared). */
export function copyChannel(from: ReadonlyKey, to: Key, channel: Channel): void {
  const value = from[channel];
  if (value === undefined) return;
  if (channel === 'intensity') to.intensity = value as number;
  else to[channel] = [...(value as readonly number[])] as [number, number, number];
}
