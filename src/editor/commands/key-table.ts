// One node's keys seen per channel — frame -> value maps — for edits that
// move single channel keys in time. A node's Key at a frame carries any subset
// of its channels; moving the Translation key of frame 12 to 14 splits it out
// of the key at 12 and merges it into the key at 14. The table is built from
// the key list, edited, and turned back into a new key list; the original Key
// objects are reused wherever their frame kept exactly the same channel values,
// so an edit of a few keys replaces few objects, and undo (which keeps the old
// list) restores exactly. Values are shared, never mutated.

import { type Channel, type Key, nodeChannels, type SceneNode } from '../../scene/index.ts';

export type ChannelValue = NonNullable<Key[Channel]>;

function sameValue(a: ChannelValue | undefined, b: ChannelValue | undefined): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b)) return false;
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

export class NodeKeyTable {
  readonly node: SceneNode;
  readonly channels: readonly Channel[];
  readonly #values = new Map<Channel, Map<number, ChannelValue>>();

  constructor(node: SceneNode) {
    this.node = node;
    this.channels = nodeChannels(node);
    for (const channel of this.channels) this.#values.set(channel, new Map());
    for (const key of node.keys) {
      for (const channel of this.channels) {
        const value = key[channel];
        if (value !== undefined) this.#values.get(channel)!.set(key.frame, value);
      }
    }
  }

  has(channel: Channel, frame: number): boolean {
    return this.#values.get(channel)?.has(frame) ?? false;
  }

  get(channel: Channel, frame: number): ChannelValue | undefined {
    return this.#values.get(channel)?.get(frame);
  }

  /** Sets (or replaces) one channel key. */
  set(channel: Channel, frame: number, value: ChannelValue): void {
    this.#values.get(channel)!.set(frame + 0, value);
  }

  delete(channel: Channel, frame: number): void {
    this.#values.get(channel)?.delete(frame);
  }

  /** The key list: one Key per frame that carries any channel, sorted. */
  toKeys(): Key[] {
    const original = new Map<number, Key>();
    for (const key of this.node.keys) original.set(key.frame, key);
    const frames = new Set<number>();
    for (const values of this.#values.values())
      for (const frame of values.keys()) frames.add(frame);
    const keys: Key[] = [];
    for (const frame of [...frames].sort((a, b) => a - b)) {
      const old = original.get(frame);
      if (old !== undefined && this.#sameAs(old)) {
        keys.push(old);
        continue;
      }
      const key: Key = { frame };
      for (const channel of this.channels) {
        const value = this.#values.get(channel)!.get(frame);
        if (value !== undefined) (key as Record<Channel, ChannelValue>)[channel] = value;
      }
      keys.push(key);
    }
    return keys;
  }

  /** Whether `key` carries exactly the table's values at its frame (so re-keying equal values changes nothing). */
  #sameAs(key: Key): boolean {
    return this.channels.every((channel) =>
      sameValue(this.#values.get(channel)!.get(key.frame), key[channel]),
    );
  }
}
