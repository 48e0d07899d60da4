// One node's keys seen per channel, for edits that move single channel keys
// in time. A node's Key at a frame carries any subset of its channels; moving
// the Translation key of frame 12 to 14 splits it out of the key at 12 and
// merges it into the key at 14. The table records only the edits (per
// channel, frame -> new value or deleted) over the node's key list, read by
// binary search, and turns them into a new key list; the original Key objects
// are reused wherever their frame kept exactly the same channel values, so an
// edit of a few keys replaces few objects and costs little more than copying
// the list, and undo (which keeps the old list) restores exactly. Values are
// shared, never mutated.
//
// A channel key's curve (format v2 `key.curves[channel]`: the segment leaving
// it) travels with its value: `set` takes the curve to store with it (by
// default the one already at that frame, so keying over a key keeps its
// interpolation, as in Blender), and a deleted channel key drops its curve.

import {
  type Channel,
  type ChannelCurve,
  type Key,
  nodeChannels,
  type SceneNode,
  searchKeys,
} from '../../scene/index.ts';

export type ChannelValue = NonNullable<Key[Channel]>;

/** One edited channel key: its value and curve (undefined: none). */
interface Entry {
  value: ChannelValue;
  curve: ChannelCurve | undefined;
}

function sameCurve(a: ChannelCurve | undefined, b: ChannelCurve | undefined): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}

function sameValue(a: ChannelValue | undefined, b: ChannelValue | undefined): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b)) return false;
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

function carriesAny(key: Key, channels: readonly Channel[]): boolean {
  for (const channel of channels) if (key[channel] !== undefined) return true;
  return false;
}

export class NodeKeyTable {
  readonly node: SceneNode;
  /** The node's channels, in key order. */
  readonly channels: readonly Channel[];
  /** The edits so far, per channel: frame -> the new value and curve, or null where the key was deleted. */
  readonly #edits = new Map<Channel, Map<number, Entry | null>>();

  constructor(node: SceneNode) {
    this.node = node;
    this.channels = nodeChannels(node);
  }

  has(channel: Channel, frame: number): boolean {
    return this.get(channel, frame) !== undefined;
  }

  get(channel: Channel, frame: number): ChannelValue | undefined {
    const edits = this.#edits.get(channel);
    if (edits?.has(frame)) return edits.get(frame)?.value;
    const i = searchKeys(this.node.keys, frame);
    return i >= 0 ? this.node.keys[i][channel] : undefined;
  }

  /** The curve of the channel key at `frame` (undefined: none, or no such key). */
  curve(channel: Channel, frame: number): ChannelCurve | undefined {
    const edits = this.#edits.get(channel);
    if (edits?.has(frame)) return edits.get(frame)?.curve;
    const i = searchKeys(this.node.keys, frame);
    return i >= 0 && this.node.keys[i][channel] !== undefined
      ? this.node.keys[i].curves?.[channel]
      : undefined;
  }

  /**
   * Sets (or replaces) one channel key. `curve`: the curve to store with it;
   * undefined keeps the one of the key already there (none if there is
   * none), null stores none.
   */
  set(channel: Channel, frame: number, value: ChannelValue, curve?: ChannelCurve | null): void {
    const kept = curve === undefined ? this.curve(channel, frame) : (curve ?? undefined);
    this.#editsOf(channel).set(frame + 0, { value, curve: kept });
  }

  delete(channel: Channel, frame: number): void {
    this.#editsOf(channel).set(frame + 0, null);
  }

  /**
   * The key list: one Key per frame that carries any channel, sorted. The
   * node's list is sorted with unique frames; only the edited frames (sorted
   * alone) are rebuilt, the other keys are merged in as they are.
   */
  toKeys(): Key[] {
    const touched = new Set<number>();
    for (const edits of this.#edits.values()) for (const frame of edits.keys()) touched.add(frame);
    const frames = [...touched].sort((a, b) => a - b);
    const keys: Key[] = [];
    let next = 0;
    for (const old of this.node.keys) {
      while (next < frames.length && frames[next] < old.frame) {
        this.#rebuild(keys, frames[next++], undefined);
      }
      if (next < frames.length && frames[next] === old.frame) {
        next++;
        this.#rebuild(keys, old.frame, old);
      } else if (carriesAny(old, this.channels)) keys.push(old);
    }
    while (next < frames.length) this.#rebuild(keys, frames[next++], undefined);
    return keys;
  }

  /** Pushes the key at an edited frame: `old` itself when its values did not change, none when it carries nothing. */
  #rebuild(keys: Key[], frame: number, old: Key | undefined): void {
    const key: Key = { frame };
    const curves: Partial<Record<Channel, ChannelCurve>> = {};
    let carries = false;
    let curved = false;
    let same = old !== undefined;
    for (const channel of this.channels) {
      const edits = this.#edits.get(channel);
      const edited = edits?.has(frame) === true;
      const entry = edited ? edits!.get(frame) : undefined;
      const value = edited ? entry?.value : old?.[channel];
      if (value === undefined) {
        if (old?.[channel] !== undefined) same = false;
        continue;
      }
      carries = true;
      const curve = edited ? entry?.curve : old?.curves?.[channel];
      if (same && !(sameValue(value, old?.[channel]) && sameCurve(curve, old?.curves?.[channel]))) {
        same = false;
      }
      (key as Record<Channel, ChannelValue>)[channel] = value;
      if (curve !== undefined) {
        curves[channel] = curve;
        curved = true;
      }
    }
    if (!carries) return;
    if (curved) key.curves = curves;
    keys.push(same ? (old as Key) : key);
  }

  #editsOf(channel: Channel): Map<number, Entry | null> {
    let edits = this.#edits.get(channel);
    if (edits === undefined) {
      edits = new Map();
      this.#edits.set(channel, edits);
    }
    return edits;
  }
}
