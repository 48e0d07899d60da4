// What the single-key commands share: checking and grouping key refs, the
// frame-0 rule, and the wording of their messages.

import { hasKey, type SceneNode } from '../../scene/index.ts';
import { CHANNEL_NAMES, isKeyRef, type KeyRef } from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import type { ChannelValue } from './key-table.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';

export const FRAME_ZERO = 'every node keeps its full state at frame 0';

export function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

/** Refs grouped by node (first-appearance order), checked to exist and deduplicated. */
export interface NodeRefs {
  node: SceneNode;
  refs: KeyRef[];
}

export function checkRefs(tx: Transaction, refs: readonly KeyRef[]): Map<string, NodeRefs> {
  if (!Array.isArray(refs as unknown)) refuse('Keys must be a list of { nodeId, channel, frame }');
  const groups = new Map<string, NodeRefs>();
  // Per node and channel, the frames already taken (numbers, not id strings: 10 000 refs are common).
  const seen = new Map<string, Map<string, Set<number>>>();
  let count = 0;
  for (const ref of refs) {
    if (!isKeyRef(ref)) refuse(`Not a key: ${JSON.stringify(ref)} (needs nodeId, channel, frame)`);
    let channels = seen.get(ref.nodeId);
    if (channels === undefined) {
      channels = new Map();
      seen.set(ref.nodeId, channels);
    }
    let frames = channels.get(ref.channel);
    if (frames === undefined) {
      frames = new Set();
      channels.set(ref.channel, frames);
    }
    if (frames.has(ref.frame)) continue;
    frames.add(ref.frame);
    count++;
    let group = groups.get(ref.nodeId);
    if (group === undefined) {
      group = { node: requireNode(tx, ref.nodeId), refs: [] };
      groups.set(ref.nodeId, group);
    }
    if (!hasKey(group.node, ref.frame, ref.channel)) {
      refuse(`${group.node.name} has no ${CHANNEL_NAMES[ref.channel]} key at frame ${ref.frame}`);
    }
    group.refs.push({ nodeId: ref.nodeId, channel: ref.channel, frame: ref.frame });
  }
  if (count === 0) refuse('No keys selected');
  return groups;
}

export function countRefs(groups: ReadonlyMap<string, NodeRefs>): number {
  let n = 0;
  for (const group of groups.values()) n += group.refs.length;
  return n;
}

/**
 * Drops the frame-0 refs (when the command would move or delete them: `touches`).
 * Refuses when nothing else is left; otherwise returns the warning to give.
 */
export function keepFrameZero(
  groups: Map<string, NodeRefs>,
  touches: boolean,
  verb: string,
): string | undefined {
  if (!touches) return undefined;
  let kept = 0;
  let left = 0;
  for (const group of groups.values()) {
    group.refs = group.refs.filter((ref) => {
      if (ref.frame === 0) kept++;
      return ref.frame !== 0;
    });
    left += group.refs.length;
  }
  if (kept > 0 && left === 0) refuse(`Frame-0 keys cannot be ${verb}: ${FRAME_ZERO}`);
  return kept > 0 ? `${plural(kept, 'frame-0 key')} stayed at frame 0: ${FRAME_ZERO}` : undefined;
}

export function joinWarnings(...warnings: (string | undefined)[]): string | undefined {
  const given = warnings.filter((w): w is string => w !== undefined);
  return given.length === 0 ? undefined : given.join('. ');
}

export function pastEnd(tx: Transaction, frames: Iterable<number>): string | undefined {
  let n = 0;
  for (const frame of frames) if (frame > tx.scene.endFrame) n++;
  return n === 0 ? undefined : `${plural(n, 'key')} now past the end frame (${tx.scene.endFrame})`;
}

/** A copy of a channel value (vectors copied, never shared with the clipboard). */
export function copyValue(value: ChannelValue): ChannelValue {
  return typeof value === 'number' ? value : ([...value] as ChannelValue);
}
