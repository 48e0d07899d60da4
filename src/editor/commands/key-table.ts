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

import {
  type Channel,
  type Key,
  nodeChannels,
  type SceneNode,
  searchKeys,
} from '../../scene/index.ts';

export type ChannelValue = NonNullable<Key[Channel]>;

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
  /** The edits so far, per channel: frame -> the new value, or null where the key was deleted. */
  readonly #edits = new Map<Channel, Map<number, ChannelValue | null>>();

  constructor(node: SceneNode) {
    this.node = node;
    this.channels = nodeChannels(node);
  }

  has(channel: Channel, frame: number): boolean {
    return this.get(channel, frame) !== undefined;
  }

  get(channel: Channel, frame: number): ChannelValue | undefined {
    const edits = this.#edits.get(channel);
    if (edits?.has(frame)) return edits.get(frame) ?? undefined;
    const i = searchKeys(this.node.keys, frame);
    return i >= 0 ? this.node.keys[i][channel] : undefined;
  }

  /** Sets (or replaces) one channel key. */
  set(channel: Channel, frame: number, value: ChannelValue): void {
    this.#editsOf(channel).set(frame + 0, value);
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
    let carries = false;
    let same = old !== undefined;
    for (const channel of this.channels) {
      const edits = this.#edits.get(channel);
      const value = edits?.has(frame) === true ? (edits.get(frame) ?? undefined) : old?.[channel];
      if (value === undefined) {
        if (old?.[channel] !== undefined) same = false;
        continue;
      }
      carries = true;
      if (same && !sameValue(value, old?.[channel])) same = false;
      (key as Record<Channel, ChannelValue>)[channel] = value;
    }
    if (!carries) return;
    keys.push(same ? (old as Key) : key);
  }

  #editsOf(channel: Channel): Map<number, ChannelValue | null> {
    let edits = this.#edits.get(channel);
    if (edits === undefined) {
      edits = new Map();
      this.#edits.set(channel, edits);
    }
    return edits;
  }
}
