// Naming single keys: a KeyRef is one channel of one node's key at one frame,
// `{ nodeId, channel, frame }` — what a diamond in a dope-sheet channel row
// stands for. The document keeps its per-node key lists (a Key at a frame
// carries any subset of the node's channels); refs are a view on top of them.
//
// KeySelection is the ephemeral set of selected refs (not undoable, like the
// node selection): an ordered list plus a nested map (KeyRefMap) for O(1)
// tests, so drawing 10 000 diamonds asks `has` 10 000 times without
// searching or building an id string.

import { type Channel, hasKey, nodeChannels, type SceneNode, searchKeys } from '../scene/index.ts';
import type { DocumentStore } from './document.ts';
import type { SelectMode } from './selection.ts';

export interface KeyRef {
  readonly nodeId: string;
  readonly channel: Channel;
  /** A whole frame >= 0. */
  readonly frame: number;
}

/** Which keys keyRefs() lists; every field narrows (absent = any). */
export interface KeyQuery {
  nodeIds?: readonly string[];
  channels?: readonly Channel[];
  /** Inclusive frame range. */
  fromFrame?: number;
  toFrame?: number;
}

export const KEY_CHANNELS: readonly Channel[] = [
  'translation',
  'rotation',
  'scale',
  'color',
  'intensity',
];
const CHANNEL_SET: ReadonlySet<string> = new Set(KEY_CHANNELS);

/** Display names of the channels, as the dope sheet's rows and the messages say them. */
export const CHANNEL_NAMES: Readonly<Record<Channel, string>> = {
  translation: 'Translation',
  rotation: 'Rotation',
  scale: 'Scale',
  color: 'Color',
  intensity: 'Intensity',
};

/** A string naming the ref (Map / Set key). NUL cannot occur in ids typed by people. */
export function keyRefId(nodeId: string, channel: Channel, frame: number): string {
  return `${nodeId}\u0000${channel}\u0000${frame}`;
}

/** Whether `value` is shaped like a KeyRef (from a script: anything may come). */
export function isKeyRef(value: unknown): value is KeyRef {
  if (typeof value !== 'object' || value === null) return false;
  const ref = value as Record<string, unknown>;
  return (
    typeof ref.nodeId === 'string' &&
    typeof ref.channel === 'string' &&
    CHANNEL_SET.has(ref.channel) &&
    Number.isInteger(ref.frame) &&
    (ref.frame as number) >= 0
  );
}

export function isChannel(value: unknown): value is Channel {
  return typeof value === 'string' && CHANNEL_SET.has(value);
}

/** Whether the ref names a key that is in the document. */
export function refExists(store: DocumentStore, ref: KeyRef): boolean {
  const node = store.node(ref.nodeId);
  return node !== undefined && hasKey(node, ref.frame, ref.channel);
}

/** Every key matching `query`, in document order, then channel order, then frame. */
export function queryKeyRefs(store: DocumentStore, query: KeyQuery = {}): KeyRef[] {
  const from = query.fromFrame ?? 0;
  const to = query.toFrame ?? Number.POSITIVE_INFINITY;
  const channels = query.channels === undefined ? null : new Set(query.channels);
  const nodes: Iterable<SceneNode> =
    query.nodeIds === undefined
      ? store.nodes()
      : [...new Set(query.nodeIds)].flatMap((id) => store.node(id) ?? []);
  const out: KeyRef[] = [];
  for (const node of nodes) {
    const keys = node.keys;
    // Keys are sorted by frame: a range (a box select over a few frames) visits only its own keys.
    const found = from > 0 ? searchKeys(keys, from) : 0;
    const first = found < 0 ? ~found : found;
    for (const channel of nodeChannels(node)) {
      if (channels !== null && !channels.has(channel)) continue;
      for (let i = first; i < keys.length; i++) {
        const key = keys[i];
        if (key.frame > to) break;
        if (key[channel] !== undefined) out.push({ nodeId: node.id, channel, frame: key.frame });
      }
    }
  }
  return out;
}

/**
 * Values by key ref, nested node id → channel → frame: no id string is built
 * per ref (a 10 000-key move used to build and hash two strings a key).
 */
export class KeyRefMap<T> {
  readonly #nodes = new Map<string, Map<Channel, Map<number, T>>>();
  #size = 0;

  get size(): number {
    return this.#size;
  }

  get(nodeId: string, channel: Channel, frame: number): T | undefined {
    return this.#nodes.get(nodeId)?.get(channel)?.get(frame);
  }

  has(nodeId: string, channel: Channel, frame: number): boolean {
    return this.#nodes.get(nodeId)?.get(channel)?.has(frame) === true;
  }

  set(nodeId: string, channel: Channel, frame: number, value: T): void {
    let channels = this.#nodes.get(nodeId);
    if (channels === undefined) {
      channels = new Map();
      this.#nodes.set(nodeId, channels);
    }
    let frames = channels.get(channel);
    if (frames === undefined) {
      frames = new Map();
      channels.set(channel, frames);
    }
    if (!frames.has(frame)) this.#size++;
    frames.set(frame, value);
  }
}

export class KeySelection {
  #refs: readonly KeyRef[] = Object.freeze([]);
  /** The refs of #refs by node, channel and frame: our own frozen copies (so no gesture copies them again). */
  #index = new KeyRefMap<KeyRef>();

  get refs(): readonly KeyRef[] {
    return this.#refs;
  }

  get size(): number {
    return this.#refs.length;
  }

  has(nodeId: string, channel: Channel, frame: number): boolean {
    return this.#index.has(nodeId, channel, frame);
  }

  /** Applies a selection gesture with already-checked refs. Returns whether it changed. */
  select(refs: readonly KeyRef[], mode: SelectMode): boolean {
    switch (mode) {
      case 'replace':
        return this.#set(refs);
      case 'add':
        return this.#set([...this.#refs, ...refs]);
      case 'toggle': {
        const given = new KeyRefMap<true>();
        for (const ref of refs) given.set(ref.nodeId, ref.channel, ref.frame, true);
        const kept = this.#refs.filter((ref) => !given.has(ref.nodeId, ref.channel, ref.frame));
        const added = refs.filter((ref) => !this.has(ref.nodeId, ref.channel, ref.frame));
        return this.#set([...kept, ...added]);
      }
      default:
        throw new TypeError(`Unknown selection mode '${String(mode satisfies never)}'`);
    }
  }

  /** Keeps only the refs `keep` accepts. Returns whether it changed. */
  prune(keep: (ref: KeyRef) => boolean): boolean {
    // Most document changes drop nothing: check first, build only when needed.
    if (this.#refs.every(keep)) return false;
    return this.#set(this.#refs.filter(keep));
  }

  /** Renames refs that moved (`moved`: old place -> new ref), keeps the rest, drops those `keep` rejects. */
  follow(moved: KeyRefMap<KeyRef>, keep: (ref: KeyRef) => boolean): boolean {
    const next: KeyRef[] = [];
    for (const ref of this.#refs) {
      const to = moved.get(ref.nodeId, ref.channel, ref.frame);
      if (to === undefined) {
        if (keep(ref)) next.push(ref);
      } else if (keep(to)) next.push(to);
    }
    return this.#set(next);
  }

  /** Selects `refs` (in order; a repeated ref counts once, where it first comes). */
  #set(refs: readonly KeyRef[]): boolean {
    const current = this.#index;
    const index = new KeyRefMap<KeyRef>();
    const list: KeyRef[] = [];
    let same = true;
    for (const ref of refs) {
      const { nodeId, channel, frame } = ref;
      if (index.has(nodeId, channel, frame)) continue;
      // Refs already selected are our own frozen copies: kept, not copied again.
      // A literal, not a spread: V8 freezes a spread copy ~10x slower.
      let own = current.get(nodeId, channel, frame);
      if (own === undefined) {
        same = false;
        own = Object.freeze({ nodeId, channel, frame });
      }
      index.set(nodeId, channel, frame, own);
      list.push(own);
    }
    if (same && list.length === this.#refs.length) return false;
    this.#index = index;
    this.#refs = Object.freeze(list);
    return true;
  }
}
