// Commands on single channel keys (the dope sheet's): move, scale / reverse in
// time, delete, paste, key some nodes or one channel, unkey one channel, and
// the scene-wide retimes (Scale time…, frame rate with "keep timing"). Each
// checks its arguments first and refuses with a message; then it rewrites the
// touched nodes' key lists through NodeKeyTable, one 'keys' edit per node.
//
// Rules (the original's, and Blender's):
// - frame 0 stays fully keyed: a frame-0 key is never moved or deleted. Given
//   among others it stays where it is (said in a warning); given alone, the
//   command is refused. Keys may land ON frame 0 (they replace its values).
// - a key landing where the same channel already has a key replaces it; undo
//   brings both back (the old key list is kept whole).
// - retimed frames are rounded to whole frames; retimed keys landing on the
//   same frame merge, the one that was later in time wins (a warning says so).

import {
  type Channel,
  hasKey,
  type NodeState,
  SCENE_LIMITS,
  type SceneNode,
} from '../../scene/index.ts';
import {
  CHANNEL_NAMES,
  isChannel,
  isKeyRef,
  type KeyRef,
  keyRefId,
  queryKeyRefs,
} from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import { type ChannelValue, NodeKeyTable } from './key-table.ts';
import { requireNode } from './nodes.ts';
import { setFps } from './props.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import { isFiniteNumber } from './validate.ts';

const FRAME_ZERO = 'every node keeps its full state at frame 0';

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

/** Refs grouped by node (first-appearance order), checked to exist and deduplicated. */
interface NodeRefs {
  node: SceneNode;
  refs: KeyRef[];
}

export function checkRefs(tx: Transaction, refs: readonly KeyRef[]): Map<string, NodeRefs> {
  if (!Array.isArray(refs as unknown)) refuse('Keys must be a list of { nodeId, channel, frame }');
  const groups = new Map<string, NodeRefs>();
  const seen = new Set<string>();
  for (const ref of refs) {
    if (!isKeyRef(ref)) refuse(`Not a key: ${JSON.stringify(ref)} (needs nodeId, channel, frame)`);
    const id = keyRefId(ref.nodeId, ref.channel, ref.frame);
    if (seen.has(id)) continue;
    seen.add(id);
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
  if (seen.size === 0) refuse('No keys selected');
  return groups;
}

function countRefs(groups: ReadonlyMap<string, NodeRefs>): number {
  let n = 0;
  for (const group of groups.values()) n += group.refs.length;
  return n;
}

/**
 * Drops the frame-0 refs (when the command would move or delete them: `touches`).
 * Refuses when nothing else is left; otherwise returns the warning to give.
 */
function keepFrameZero(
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

function joinWarnings(...warnings: (string | undefined)[]): string | undefined {
  const given = warnings.filter((w): w is string => w !== undefined);
  return given.length === 0 ? undefined : given.join('. ');
}

function pastEnd(tx: Transaction, frames: Iterable<number>): string | undefined {
  let n = 0;
  for (const frame of frames) if (frame > tx.scene.endFrame) n++;
  return n === 0 ? undefined : `${plural(n, 'key')} now past the end frame (${tx.scene.endFrame})`;
}

interface RetimeResult {
  /** Old keyRefId -> new place, for every moved key. */
  moves: Map<string, KeyRef>;
  /** Where the keys landed (the copies, when duplicating). */
  landed: KeyRef[];
  /** Retimed keys that landed on the same frame as another retimed key (and lost to it). */
  merged: number;
}

/**
 * Moves every ref to `target(ref.frame)` (a whole frame >= 0, checked by the
 * caller). The sources are cleared first (unless `keepOriginals`: duplicate),
 * then the keys land in order of their old frame, so the later one wins.
 */
function retime(
  tx: Transaction,
  groups: ReadonlyMap<string, NodeRefs>,
  target: (frame: number) => number,
  keepOriginals = false,
): RetimeResult {
  const result: RetimeResult = { moves: new Map(), landed: [], merged: 0 };
  for (const { node, refs } of groups.values()) {
    if (refs.length === 0) continue;
    const table = new NodeKeyTable(node);
    const moving = refs
      .map((ref) => ({ ref, value: table.get(ref.channel, ref.frame)!, to: target(ref.frame) }))
      .sort((a, b) => a.ref.frame - b.ref.frame);
    if (!keepOriginals) for (const { ref } of moving) table.delete(ref.channel, ref.frame);
    const landedHere = new Set<string>();
    for (const { ref, value, to } of moving) {
      const id = keyRefId(node.id, ref.channel, to);
      if (landedHere.has(id)) result.merged++;
      else result.landed.push({ nodeId: node.id, channel: ref.channel, frame: to });
      landedHere.add(id);
      table.set(ref.channel, to, value);
      if (!keepOriginals) {
        result.moves.set(keyRefId(node.id, ref.channel, ref.frame), {
          nodeId: node.id,
          channel: ref.channel,
          frame: to,
        });
      }
    }
    tx.replaceKeys(node, table.toKeys());
  }
  return result;
}

function checkTargets(groups: ReadonlyMap<string, NodeRefs>, target: (f: number) => number): void {
  let lowest = Number.POSITIVE_INFINITY;
  let highest = Number.NEGATIVE_INFINITY;
  for (const { refs } of groups.values()) {
    for (const ref of refs) {
      const to = target(ref.frame);
      lowest = Math.min(lowest, to);
      highest = Math.max(highest, to);
    }
  }
  if (lowest < 0) refuse(`Keys cannot go before frame 0 (one would land on frame ${lowest})`);
  if (highest > SCENE_LIMITS.maxFrame) {
    refuse(`Keys cannot go past frame ${SCENE_LIMITS.maxFrame} (one would land on ${highest})`);
  }
}

function mergeWarning(merged: number): string | undefined {
  return merged === 0
    ? undefined
    : `${plural(merged, 'key')} landed on the same frame as another and merged (the later one kept)`;
}

export function moveKeys(
  tx: Transaction,
  refs: readonly KeyRef[],
  deltaFrames: number,
  options: { duplicate?: boolean } = {},
): CommandInfo {
  const groups = checkRefs(tx, refs);
  if (!Number.isInteger(deltaFrames)) {
    refuse(`Keys move by whole frames, got ${JSON.stringify(deltaFrames)}`);
  }
  const duplicate = options.duplicate === true;
  const verb = duplicate ? 'Duplicate' : 'Move';
  const target = (frame: number) => frame + deltaFrames;
  const frameZero = keepFrameZero(groups, deltaFrames !== 0, 'moved');
  const label = `${verb} ${plural(countRefs(groups), 'key')}`;
  if (deltaFrames === 0) return { label };
  checkTargets(groups, target);
  const result = retime(tx, groups, target, duplicate);
  return {
    label,
    keyMoves: result.moves,
    keys: duplicate ? result.landed : undefined,
    warning: joinWarnings(
      frameZero,
      pastEnd(
        tx,
        result.landed.map((r) => r.frame),
      ),
    ),
  };
}

/**
 * Scales the keys' frames about `pivotFrame` (fractional allowed): frame ->
 * round(pivot + (frame - pivot) * factor). A negative factor also reverses.
 */
export function scaleKeys(
  tx: Transaction,
  refs: readonly KeyRef[],
  factor: number,
  pivotFrame: number,
  label?: string,
): CommandInfo {
  const groups = checkRefs(tx, refs);
  if (!(isFiniteNumber(factor) && factor !== 0)) {
    refuse(`Scale factor must be a number other than 0, got ${JSON.stringify(factor)}`);
  }
  if (!isFiniteNumber(pivotFrame)) refuse(`Pivot frame must be a number, got ${pivotFrame}`);
  const target = (frame: number) => Math.round(pivotFrame + (frame - pivotFrame) * factor) + 0;
  const frameZero = keepFrameZero(groups, target(0) !== 0, 'moved');
  checkTargets(groups, target);
  const result = retime(tx, groups, target);
  return {
    label: label ?? `Scale ${plural(countRefs(groups), 'key')}`,
    keyMoves: result.moves,
    warning: joinWarnings(
      frameZero,
      mergeWarning(result.merged),
      pastEnd(
        tx,
        result.landed.map((r) => r.frame),
      ),
    ),
  };
}

/** Mirrors the keys in time within their own span (first <-> last); frame-0 keys stay. */
export function reverseKeys(tx: Transaction, refs: readonly KeyRef[]): CommandInfo {
  const groups = checkRefs(tx, refs);
  const frameZero = keepFrameZero(groups, true, 'moved');
  let first = Number.POSITIVE_INFINITY;
  let last = Number.NEGATIVE_INFINITY;
  for (const group of groups.values()) {
    for (const ref of group.refs) {
      first = Math.min(first, ref.frame);
      last = Math.max(last, ref.frame);
    }
  }
  // A mirror within [first, last]: one-to-one, so nothing merges or leaves the span.
  const result = retime(tx, groups, (frame) => first + last - frame);
  return {
    label: `Reverse ${plural(countRefs(groups), 'key')}`,
    keyMoves: result.moves,
    warning: frameZero,
  };
}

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

/** Copied keys: values copied, frames relative to the earliest copied key. */
export interface KeyClip {
  readonly entries: readonly {
    readonly nodeId: string;
    readonly channel: Channel;
    readonly offset: number;
    readonly value: ChannelValue;
  }[];
  /** Source node ids in document order. */
  readonly nodeIds: readonly string[];
}

function copyValue(value: ChannelValue): ChannelValue {
  return typeof value === 'number' ? value : ([...value] as ChannelValue);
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
      });
    }
  }
  const nodeIds = [...groups.keys()].sort((a, b) => order.get(a)! - order.get(b)!);
  return { entries, nodeIds };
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
      table.set(entry.channel, frame + entry.offset, copyValue(entry.value));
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
      pastEnd(
        tx,
        pasted.map((r) => r.frame),
      ),
    ),
  };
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

/** Every key of the scene but frame 0's, grouped (for the scene-wide retimes). */
function allKeys(tx: Transaction): Map<string, NodeRefs> {
  const refs = queryKeyRefs(tx.store, { fromFrame: 1 });
  return refs.length === 0 ? new Map() : checkRefs(tx, refs);
}

/** Multiplies every key's frame (about frame 0) and the end frame by `factor` > 0, rounding. */
export function scaleTime(tx: Transaction, factor: number, label?: string): CommandInfo {
  if (!(isFiniteNumber(factor) && factor > 0)) {
    refuse(`Time scale must be a number greater than 0, got ${JSON.stringify(factor)}`);
  }
  const target = (frame: number) => Math.round(frame * factor) + 0;
  const endFrame = Math.min(Math.max(1, target(tx.scene.endFrame)), SCENE_LIMITS.maxFrame);
  const groups = allKeys(tx);
  checkTargets(groups, target);
  const result = retime(tx, groups, target);
  if (endFrame !== tx.scene.endFrame) tx.setSceneFields({ endFrame });
  return {
    label: label ?? `Scale time ×${factor}`,
    keyMoves: result.moves,
    warning: mergeWarning(result.merged),
  };
}

/** A new frame rate that keeps the animation's timing: key frames and the end frame scale by new / old. */
export function setFpsKeepTiming(tx: Transaction, fps: number): CommandInfo {
  const ratio = fps / tx.scene.fps;
  const info = setFps(tx, fps);
  if (tx.edits.length === 0) return { label: info.label };
  const scaled = scaleTime(tx, ratio);
  return { label: info.label, keyMoves: scaled.keyMoves, warning: scaled.warning };
}
