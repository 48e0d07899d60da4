// Commands on single channel keys (the dope sheet's). This file: delete, key
// some nodes or one channel, unkey one channel; it re-exports the retimes
// (key-retime.ts: move, scale, reverse, Scale time…, keep-timing frame rate)
// and the clipboard (key-clipboard.ts), so the editor imports one module.
// Each checks its arguments first and refuses with a message; then it
// rewrites the touched nodes' key lists through NodeKeyTable, one 'keys' edit
// per node.
//
// Rules (the original's, and Blender's):
// - frame 0 stays fully keyed: a frame-0 key is never moved or deleted. Given
//   among others it stays where it is (said in a warning); given alone, the
//   command is refused. Keys may land ON frame 0 (they replace its values).
// - a key landing where the same channel already has a key replaces it; undo
//   brings both back (the old key list is kept whole).
// - retimed frames are rounded to whole frames; retimed keys landing on the
//   same frame merge, the one that was later in time wins (a warning says so).

import type { Channel, NodeState, SceneNode } from '../../scene/index.ts';
import { CHANNEL_NAMES, isChannel, isKeyRef, type KeyRef } from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import {
  checkRefs,
  copyValue,
  countRefs,
  FRAME_ZERO,
  keepFrameZero,
  plural,
} from './key-checks.ts';
import { NodeKeyTable } from './key-table.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';

export function deleteKeys(tx: Transaction, refs: readonly KeyRef[]): CommandInfo {
  const groups = checkRefs(tx, refs);
  const frameZero = keepFrameZero(groups, true, 'deleted');
  for (const { node, refs: nodeRefs } of groups.values()) {
    if (nodeRefs.length === 0) continue;
    const table = new NodeKeyTable(node);
    for (const ref of nodeRefs) table.delete(ref.channel, ref.frame);
    tx.replaceKeys(node, table.toKeys());
  }
  const deleted = countRefs(groups);
  return { label: `Delete ${plural(deleted, 'key')}`, warning: frameZero };
}

/** Keys the given channels (default: all of each node's) at `frame` with the values `stateOf` gives. */
export function keyNodes(
  tx: Transaction,
  ids: readonly string[],
  channels: readonly Channel[] | undefined,
  frame: number,
  stateOf: (node: SceneNode) => NodeState,
): CommandInfo {
  if (!Array.isArray(ids as unknown)) refuse('Nodes to key must be a list of ids');
  const nodes = [...new Set(ids)].map((id) => requireNode(tx, id));
  if (nodes.length === 0) refuse('No nodes to key: select some first');
  if (channels !== undefined) {
    if (!Array.isArray(channels as unknown) || channels.length === 0)
      refuse('Give at least one channel to key');
    for (const c of channels) if (!isChannel(c)) refuse(`Unknown channel ${JSON.stringify(c)}`);
  }
  let keyed = 0;
  for (const node of nodes) {
    const table = new NodeKeyTable(node);
    const state = stateOf(node);
    for (const channel of table.channels) {
      if (channels !== undefined && !channels.includes(channel)) continue;
      const value = state[channel];
      if (value === undefined) continue;
      table.set(channel, frame, copyValue(value));
      keyed++;
    }
    tx.replaceKeys(node, table.toKeys());
  }
  if (keyed === 0)
    refuse(`${nodes.length === 1 ? nodes[0].name : 'These nodes'} have no such channel`);
  const only = channels?.length === 1 ? ` ${CHANNEL_NAMES[channels[0]]}` : '';
  const what = nodes.length === 1 ? nodes[0].name : plural(nodes.length, 'node');
  return { label: `Key ${what}${only}` };
}

export function unkeyChannel(
  tx: Transaction,
  id: string,
  channel: Channel,
  frame: number,
): CommandInfo {
  const node = requireNode(tx, id);
  const ref: unknown = { nodeId: id, channel, frame };
  if (!isKeyRef(ref)) refuse(`Not a key: ${JSON.stringify(ref)}`);
  if (frame === 0) refuse(`Frame-0 keys cannot be removed: ${FRAME_ZERO}`);
  deleteKeys(tx, [ref]);
  return { label: `Unkey ${node.name} ${CHANNEL_NAMES[ref.channel]}` };
}

export { checkRefs } from './key-checks.ts';
export { copyKeyClip, type KeyClip, pasteKeys } from './key-clipboard.ts';
export {
  moveKeys,
  reverseKeys,
  scaledFrame,
  scaleKeys,
  scaleTime,
  setFpsKeepTiming,
} from './key-retime.ts';
