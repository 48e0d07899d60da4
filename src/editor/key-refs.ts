// Naming single keys: a KeyRef is one channel of one node's key at one frame,
// `{ nodeId, channel, frame }` — what a diamond in a dope-sheet channel row
// stands for. The document keeps its per-node key lists (a Key at a frame
// carries any subset of the node's channels); refs are a view on top of them.
//
// KeySelection is the ephemeral set of selected refs (not undoable, like the
// node selection): an ordered list plus a Map of string ids for O(1) tests,
// so drawing 10 000 diamonds asks `has` 10 000 times without searching.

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

export class KeySelection {
  #refs: readonly KeyRef[] = Object.freeze([]);
  /** keyRefId -> the frozen ref, in the order of #refs (so no gesture rebuilds the ids). */
  #byId = new Map<string, KeyRef>();

  get refs(): readonly KeyRef[] {
    return this.#refs;
  }

  get size(): number {
    return this.#refs.length;
  }

  has(nodeId: string, channel: Channel, frame: number): boolean {
    return this.#byId.has(keyRefId(nodeId, channel, frame));
  }

  /** Applies a selection gesture with already-checked refs. Returns whether it changed. */
  select(refs: readonly KeyRef[], mode: SelectMode): boolean {
    const given = new Map<string, KeyRef>();
    for (const ref of refs) given.set(keyRefId(ref.nodeId, ref.channel, ref.frame), ref);
    let next: Map<string, KeyRef>;
    switch (mode) {
      case 'replace':
        next = given;
        break;
      case 'add':
        next = new Map(this.#byId);
        for (const [id, ref] of given) next.set(id, ref);
        break;
      case 'toggle':
        next = new Map(this.#byId);
        for (const [id, ref] of given) {
          if (next.has(id)) next.delete(id);
          else next.set(id, ref);
        }
        break;
      default:
        throw new TypeError(`Unknown selection mode '${String(mode satisfies never)}'`);
    }
    return this.#set(next);
  }

  /** Keeps only the refs `keep` accepts. Returns whether it changed. */
  prune(keep: (ref: KeyRef) => boolean): boolean {
    // Most document changes drop nothing: check first, build only when needed.
    if (this.#refs.every(keep)) return false;
    const next = new Map<string, KeyRef>();
    for (const [id, ref] of this.#byId) if (keep(ref)) next.set(id, ref);
    return this.#set(next);
  }

  /** Renames refs that moved (`moved`: old id -> new ref), keeps the rest, drops those `keep` rejects. */
  follow(moved: ReadonlyMap<string, KeyRef>, keep: (ref: KeyRef) => boolean): boolean {
    const next = new Map<string, KeyRef>();
    for (const [id, ref] of this.#byId) {
      const to = moved.get(id);
      if (to === undefined) {
        if (keep(ref)) next.set(id, ref);
      } else if (keep(to)) next.set(keyRefId(to.nodeId, to.channel, to.frame), to);
    }
    return this.#set(next);
  }

  #set(next: Map<string, KeyRef>): boolean {
    const current = this.#byId;
    if (next.size === current.size) {
      let same = true;
      for (const id of next.keys()) {
        if (!current.has(id)) {
          same = false;
          break;
        }
      }
      if (same) return false;
    }
    // Refs already selected are our own frozen copies: kept, not copied again.
    // A literal, not a spread: V8 freezes a spread copy ~10x slower. Replacing
    // the values in place keeps `next`'s order and saves building another Map.
    for (const [id, ref] of next) {
      if (current.get(id) !== ref) {
        next.set(id, Object.freeze({ nodeId: ref.nodeId, channel: ref.channel, frame: ref.frame }));
      }
    }
    this.#byId = next;
    this.#refs = Object.freeze([...next.values()]);
    return true;
  }
}
