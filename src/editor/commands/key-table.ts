// One node's keys seen per channel — frame -> value maps — for edits that
// move single channel keys in time. A node's Key at a frame carries any subset
// of its channels; moving the Translation key of frame 12 to 14 splits it out
// of the key at 12 and merges it into the key at 14. A channel's map is built
// from the key list on first use (an edit of Translation never decomposes
// Rotation and Scale), edited, and turned back into a new key list; the
// original Key objects are reused wherever their frame kept exactly the same
// channel values, so an edit of a few keys replaces few objects, and undo
// (which keeps the old list) restores exactly. Values are shared, never mutated.

import { type Channel, type Key, nodeChannels, type SceneNode } from '../../scene/index.ts';

export type ChannelValue = NonNullable<Key[Channel]>;

function sameValue(a: ChannelValue | undefined, b: ChannelValue | undefined): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b)) return false;
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

export class NodeKeyTable {
  readonly node: SceneNode;
  /** The node's channels, in key order. */
  readonly channels: readonly Channel[];
  /** The channels touched so far, each as frame -> value. */
  readonly #values = new Map<Channel, Map<number, ChannelValue>>();

  constructor(node: SceneNode) {
    this.node = node;
    this.channels = nodeChannels(node);
  }

  has(channel: Channel, frame: number): boolean {
    return this.#map(channel).has(frame);
  }

  get(channel: Channel, frame: number): ChannelValue | undefined {
    return this.#map(channel).get(frame);
  }

  /** Sets (or replaces) one channel key. */
  set(channel: Channel, frame: number, value: ChannelValue): void {
    this.#map(channel).set(frame + 0, value);
  }

  delete(channel: Channel, frame: number): void {
    this.#map(channel).delete(frame);
  }

  /** The key list: one Key per frame that carries any channel, sorted. */
  toKeys(): Key[] {
    const edited = [...this.#values.keys()];
    const kept = this.channels.filter((channel) => !this.#values.has(channel));
    const original = new Map<number, Key>();
    const frames = new Set<number>();
    for (const key of this.node.keys) {
      original.set(key.frame, key);
      if (kept.some((channel) => key[channel] !== undefined)) frames.add(key.frame);
    }
    for (const values of this.#values.values())
      for (const frame of values.keys()) frames.add(frame);
    const keys: Key[] = [];
    for (const frame of [...frames].sort((a, b) => a - b)) {
      const old = original.get(frame);
      if (
        old !== undefined &&
        edited.every((channel) => sameValue(this.#values.get(channel)!.get(frame), old[channel]))
      ) {
        keys.push(old);
        continue;
      }
      const key: Key = { frame };
      for (const channel of this.channels) {
        const values = this.#values.get(channel);
        const value = values === undefined ? old?.[channel] : values.get(frame);
        if (value !== undefined) (key as Record<Channel, ChannelValue>)[channel] = value;
      }
      keys.push(key);
    }
    return keys;
  }

  /** The channel's frame -> value map, decomposed from the key list on first use. */
  #map(channel: Channel): Map<number, ChannelValue> {
    let values = this.#values.get(channel);
    if (values === undefined) {
      values = new Map();
      for (const key of this.node.keys) {
        const value = key[channel];
        if (value !== undefined) values.set(key.frame, value);
      }
      this.#values.set(channel, values);
    }
    return values;
  }
}
