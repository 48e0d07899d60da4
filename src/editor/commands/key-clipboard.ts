// The key clipboard: copy single keys (values and curves copied, frames
// relative to the earliest) and paste them at a frame, onto the same nodes and channels or
// onto other nodes' matching channels. Pasting replaces keys where it lands,
// frame 0 included (frame 0 stays fully keyed: only its values change).

import {
  type Channel,
  type ChannelCurve,
  fitCurve,
  SCENE_LIMITS,
  type SceneNode,
} from '../../scene/index.ts';
import type { KeyRef } from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import { checkRefs, copyValue, joinWarnings, pastEnd, plural } from './key-checks.ts';
import { type ChannelValue, NodeKeyTable } from './key-table.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';

/** Copied keys: values copied, frames relative to the earliest copied key. */
export interface KeyClip {
  readonly entries: readonly {
    readonly nodeId: string;
    readonly channel: Channel;
    readonly offset: number;
    readonly value: ChannelValue;
    /** The key's curve on that channel (format v2), a copy; undefined: none. */
    readonly curve: ChannelCurve | undefined;
  }[];
  /** Source node ids in document order. */
  readonly nodeIds: readonly string[];
}

export function copyKeyClip(tx: Transaction, refs: readonly KeyRef[]): KeyClip {
  const groups = checkRefs(tx, refs);
  let first = Number.POSITIVE_INFINITY;
  for (const { refs: nodeRefs } of groups.values()) {
    for (const ref of nodeRefs) first = Math.min(first, ref.frame);
  }
  const entries: KeyClip['entries'][number][] = [];
  const order = new Map<string, number>();
  let i = 0;
  for (const node of tx.store.nodes()) order.set(node.id, i++);
  for (const { node, refs: nodeRefs } of groups.values()) {
    for (const ref of nodeRefs) {
      const key = node.keys.find((k) => k.frame === ref.frame)!;
      entries.push({
        nodeId: node.id,
        channel: ref.channel,
        offset: ref.frame - first,
        value: copyValue(key[ref.channel]!),
        curve: copyCurve(key.curves?.[ref.channel]),
      });
    }
  }
  const nodeIds = [...groups.keys()].sort((a, b) => order.get(a)! - order.get(b)!);
  return { entries, nodeIds };
}

/** A copy of a curve, never shared between the clipboard and the document. */
function copyCurve(curve: ChannelCurve | undefined): ChannelCurve | undefined {
  return curve === undefined ? undefined : structuredClone(curve);
}

/** Which node each source node's keys go to: themselves, every target (one source), or pairwise. */
function pasteTargets(
  tx: Transaction,
  clip: KeyClip,
  targetNodeIds: readonly string[] | undefined,
): Map<string, SceneNode[]> {
  const map = new Map<string, SceneNode[]>();
  if (targetNodeIds === undefined) {
    for (const id of clip.nodeIds) {
      const node = tx.store.node(id);
      if (node !== undefined) map.set(id, [node]);
    }
    if (map.size === 0)
      refuse('The nodes the keys were copied from are gone: select nodes to paste onto');
    return map;
  }
  if (!Array.isArray(targetNodeIds as unknown)) refuse('Target nodes must be a list of ids');
  const targets = [...new Set(targetNodeIds)].map((id) => requireNode(tx, id));
  if (targets.length === 0) refuse('No nodes to paste onto');
  if (clip.nodeIds.length === 1) {
    map.set(clip.nodeIds[0], targets);
  } else if (clip.nodeIds.length === targets.length) {
    clip.nodeIds.forEach((id, i) => {
      map.set(id, [targets[i]]);
    });
  } else {
    refuse(
      `Keys copied from ${clip.nodeIds.length} nodes paste onto 1 node each: select 1 or ${clip.nodeIds.length} nodes, not ${targets.length}`,
    );
  }
  return map;
}

export function pasteKeys(
  tx: Transaction,
  clip: KeyClip | null,
  frame: number,
  targetNodeIds?: readonly string[],
): CommandInfo {
  if (clip === null || clip.entries.length === 0) refuse('Nothing to paste: copy some keys first');
  if (!(Number.isInteger(frame) && frame >= 0))
    refuse(`Paste frame must be a whole frame >= 0, got ${frame}`);
  const span = Math.max(...clip.entries.map((e) => e.offset));
  if (frame + span > SCENE_LIMITS.maxFrame) {
    refuse(`The pasted keys would go past frame ${SCENE_LIMITS.maxFrame}`);
  }
  const targets = pasteTargets(tx, clip, targetNodeIds);
  const tables = new Map<SceneNode, NodeKeyTable>();
  const pasted: KeyRef[] = [];
  let skipped = 0;
  let unfit = 0;
  for (const entry of clip.entries) {
    for (const node of targets.get(entry.nodeId) ?? []) {
      let table = tables.get(node);
      if (table === undefined) {
        table = new NodeKeyTable(node);
        tables.set(node, table);
      }
      if (!table.channels.includes(entry.channel)) {
        skipped++;
        continue;
      }
      // A curve the target's channel cannot have (Bezier onto a quaternion rotation) loses what does not fit.
      const curve = fitCurve(node, entry.channel, copyCurve(entry.curve));
      if (JSON.stringify(curve) !== JSON.stringify(entry.curve)) unfit++;
      table.set(entry.channel, frame + entry.offset, copyValue(entry.value), curve ?? null);
      pasted.push({ nodeId: node.id, channel: entry.channel, frame: frame + entry.offset });
    }
  }
  if (pasted.length === 0) refuse('None of the copied channels exist on the target nodes');
  for (const [node, table] of tables) tx.replaceKeys(node, table.toKeys());
  return {
    label: `Paste ${plural(pasted.length, 'key')}`,
    keys: pasted,
    warning: joinWarnings(
      skipped > 0 ? `${plural(skipped, 'key')} skipped: the target has no such channel` : undefined,
      unfit > 0
        ? `${plural(unfit, 'pasted key')} lost an interpolation or handles the target's rotation mode does not allow`
        : undefined,
      pastEnd(
        tx,
        pasted.map((r) => r.frame),
      ),
    ),
  };
}
