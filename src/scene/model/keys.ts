// Keyframe operations, in place. Scene-wide ones act on every node at once
// (the original editor's model: one keyframe list for the whole scene); the
// per-node ones serve finer editing. Every node keeps a frame-0 key carrying
// all its channels, so frame 0 can be neither removed nor moved, and no
// channel can be unkeyed there. Frames are integers >= 0 (RangeError
// otherwise); an operation that cannot apply throws before changing anything.

import { stateAt } from '../eval/evaluate.ts';
import { assertFrame, copyChannel, searchKeys } from './frames.ts';
import { nodeChannels } from './model.ts';
import type { ReadonlyScene, ReadonlySceneNode } from './readonly.ts';
import { walkNodes } from './tree.ts';
import type { Channel, Key, NodeState, Scene, SceneNode } from './types.ts';

const FRAME_ZERO_REMOVE = 'Frame 0 cannot be removed: every node keeps its full state there';
const FRAME_ZERO_MOVE = 'Frame 0 cannot be moved: every node keeps its full state there';

/** Sorted union of every node's key frames; always contains 0. */
export function keyframeList(scene: ReadonlyScene): number[] {
  const frames = new Set<number>([0]);
  for (const node of walkNodes(scene)) for (const key of node.keys) frames.add(key.frame);
  return [...frames].sort((a, b) => a - b);
}

function checkValue(channel: Channel, value: unknown): void {
  const finite = (v: unknown) => typeof v === 'number' && Number.isFinite(v);
  const ok =
    channel === 'intensity'
      ? finite(value)
      : Array.isArray(value) && value.length === 3 && value.every(finite);
  if (!ok) {
    const shape = channel === 'intensity' ? 'a finite number' : 'three finite numbers';
    throw new TypeError(`Channel '${channel}' needs ${shape}, got ${JSON.stringify(value)}`);
  }
}

/** Inserts `key` at its sorted place, replacing a key at the same frame. */
function putKey(node: SceneNode, key: Key): void {
  const i = searchKeys(node.keys, key.frame);
  if (i >= 0) node.keys[i] = key;
  else node.keys.splice(~i, 0, key);
}

/**
 * Keys EVERY node at `frame` with a snapshot of all its channels, replacing
 * any key there. A node's state comes from `states` (by id: the current,
 * possibly edited values) or else is its evaluated state at `frame` with the
 * scene's interpolation. Channels missing from a given state are evaluated too.
 */
export function keyAll(scene: Scene, frame: number, states?: ReadonlyMap<string, NodeState>): void {
  frame = assertFrame(frame);
  const nodes = walkNodes(scene);
  // Validate and snapshot everything first, so a bad state leaves the scene untouched.
  const newKeys = nodes.map((node) => {
    const given = states?.get(node.id);
    const evaluated = stateAt(node, frame, scene.interpolation);
    const key: Key = { frame };
    // Keying over a key keeps its curves (format v2), as Blender keeps a re-keyed key's interpolation.
    const old = node.keys[searchKeys(node.keys, frame)];
    if (old?.curves !== undefined) key.curves = structuredClone(old.curves);
    for (const channel of nodeChannels(node)) {
      const value = given?.[channel];
      if (value !== undefined) checkValue(channel, value);
      copyChannel(
        value !== undefined ? { frame, [channel]: value } : { frame, ...evaluated },
        key,
        channel,
      );
    }
    return key;
  });
  nodes.forEach((node, i) => {
    putKey(node, newKeys[i]);
  });
}

/**
 * Removes the key at `frame` from every node that has one; returns the
 * removed keys by node id (for undo). Frame 0 throws a RangeError.
 */
export function removeKeyframe(scene: Scene, frame: number): Map<string, Key> {
  frame = assertFrame(frame);
  if (frame === 0) throw new RangeError(`${FRAME_ZERO_REMOVE}.`);
  const removed = new Map<string, Key>();
  for (const node of walkNodes(scene)) {
    const i = searchKeys(node.keys, frame);
    if (i >= 0) removed.set(node.id, node.keys.splice(i, 1)[0]);
  }
  return removed;
}

/**
 * Moves keyframe `from` to `to` in every node. Throws if `from` is 0 or not a
 * keyframe, or `to` already is one (0 always is): keys are never merged silently.
 */
export function moveKeyframe(scene: Scene, from: number, to: number): void {
  from = assertFrame(from, 'Source frame');
  to = assertFrame(to, 'Target frame');
  if (from === 0) throw new RangeError(`${FRAME_ZERO_MOVE}.`);
  if (from === to) return;
  const nodes = walkNodes(scene);
  let found = false;
  for (const node of nodes) {
    if (searchKeys(node.keys, to) >= 0) {
      throw new Error(`Cannot move keyframe ${from} to ${to}: frame ${to} is already a keyframe`);
    }
    if (searchKeys(node.keys, from) >= 0) found = true;
  }
  if (!found) throw new Error(`There is no keyframe at frame ${from}`);
  for (const node of nodes) {
    const i = searchKeys(node.keys, from);
    if (i < 0) continue;
    const [key] = node.keys.splice(i, 1);
    key.frame = to;
    putKey(node, key);
  }
}

/**
 * Keys one node at `frame` with the given channels, merged into its key there
 * if it has one. Throws on a channel the node does not have (e.g. colour on a
 * mesh), an invalid value, or no channel at all.
 */
export function keyNode(node: SceneNode, frame: number, state: Partial<NodeState>): void {
  frame = assertFrame(frame);
  const allowed = nodeChannels(node);
  const given = (Object.keys(state) as Channel[]).filter((c) => state[c] !== undefined);
  if (given.length === 0) throw new Error(`keyNode on '${node.id}' needs at least one channel`);
  for (const channel of given) {
    if (!allowed.includes(channel)) {
      throw new Error(`Node '${node.id}' (${node.type}) has no channel '${channel}'`);
    }
    checkValue(channel, state[channel]);
  }
  const i = searchKeys(node.keys, frame);
  const key: Key = i >= 0 ? node.keys[i] : { frame };
  for (const channel of given) copyChannel(state as Key, key, channel);
  if (i < 0) node.keys.splice(~i, 0, key);
}

/**
 * Removes node's key at `frame`, or only its `channel` (the key goes when its
 * last channel does). Returns whether anything was removed. Frame 0 throws.
 */
export function unkeyNode(node: SceneNode, frame: number, channel?: Channel): boolean {
  frame = assertFrame(frame);
  if (frame === 0) throw new RangeError(`${FRAME_ZERO_REMOVE}.`);
  const i = searchKeys(node.keys, frame);
  if (i < 0) return false;
  const key = node.keys[i];
  if (channel === undefined) {
    node.keys.splice(i, 1);
    return true;
  }
  if (key[channel] === undefined) return false;
  delete key[channel];
  // Its curve (format v2) goes with it.
  if (key.curves?.[channel] !== undefined) {
    delete key.curves[channel];
    if (Object.keys(key.curves).length === 0) delete key.curves;
  }
  if (!nodeChannels(node).some((c) => key[c] !== undefined)) node.keys.splice(i, 1);
  return true;
}

/** Moves one node's key from `from` to `to`. Throws if `from` is 0 or unkeyed, or `to` is keyed. */
export function moveKey(node: SceneNode, from: number, to: number): void {
  from = assertFrame(from, 'Source frame');
  to = assertFrame(to, 'Target frame');
  if (from === 0) throw new RangeError(`${FRAME_ZERO_MOVE}.`);
  if (from === to) return;
  const i = searchKeys(node.keys, from);
  if (i < 0) throw new Error(`Node '${node.id}' has no key at frame ${from}`);
  if (searchKeys(node.keys, to) >= 0) {
    throw new Error(`Cannot move key of '${node.id}' to ${to}: it already has a key there`);
  }
  const [key] = node.keys.splice(i, 1);
  key.frame = to;
  putKey(node, key);
}

/** Whether the node has a key at `frame` (carrying `channel`, if given). False for non-integer frames. */
export function hasKey(node: ReadonlySceneNode, frame: number, channel?: Channel): boolean {
  if (!Number.isInteger(frame)) return false;
  const i = searchKeys(node.keys, frame);
  if (i < 0) return false;
  return channel === undefined || node.keys[i][channel] !== undefined;
}
