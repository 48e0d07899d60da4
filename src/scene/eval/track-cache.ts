// Each node's tracks, kept between compiles of a document whose key lists are
// replaced, never edited in place (the editor's rule,
// src/editor/commands/edits.ts). Per node id, the last build and the key list
// it was built from:
// - the same key list (and node type and rotation mode): the same tracks;
// - another key list of a plain node (plain-tracks.ts): a new build that
//   copies the numbers of every key object the two lists share, so moving a
//   few keys of every node, or undoing it, reads only the keys it touched;
// - anything else: a full build (buildNodeTracks).
// The tracks it returns are the ones buildNodeTracks builds, number for
// number; callers treat them as read-only like any compiled track.

import type { ReadonlySceneNode } from '../model/readonly.ts';
import { type PlainTracks, plainNodeTracks } from './plain-tracks.ts';
import { buildNodeTracks, type NodeTracks } from './tracks.ts';

interface Entry {
  readonly keys: ReadonlySceneNode['keys'];
  readonly type: ReadonlySceneNode['type'];
  readonly rotationMode: ReadonlySceneNode['rotationMode'];
  readonly tracks: NodeTracks;
  /** The plain build, when the node was plain: what the next build may copy from. */
  readonly plain: PlainTracks | null;
}

export class TrackCache {
  #entries = new Map<string, Entry>();

  /** The node's tracks (see the header): built, rebuilt from the last build, or the last build itself. */
  tracks(node: ReadonlySceneNode): NodeTracks {
    const entry = this.#entries.get(node.id);
    if (
      entry !== undefined &&
      entry.keys === node.keys &&
      entry.type === node.type &&
      entry.rotationMode === node.rotationMode
    ) {
      return entry.tracks;
    }
    const plain = plainNodeTracks(node, entry?.plain ?? null);
    const tracks = plain?.tracks ?? buildNodeTracks(node);
    this.#entries.set(node.id, {
      keys: node.keys,
      type: node.type,
      rotationMode: node.rotationMode,
      tracks,
      plain,
    });
    return tracks;
  }

  /** Forgets every node but `ids` (a compile's nodes): removed nodes' tracks are not kept. */
  keepOnly(ids: readonly string[]): void {
    const kept = new Map<string, Entry>();
    for (const id of ids) {
      const entry = this.#entries.get(id);
      if (entry !== undefined) kept.set(id, entry);
    }
    this.#entries = kept;
  }
}
