// Keyframe commands: keying one node's state, keying every node (Keyframe
// It), removing and moving a scene-wide keyframe. They work per node through
// Transaction.editKeys, so each undo step stores only the key lists that
// really changed.

import {
  hasKey,
  keyNode,
  moveKey,
  type NodeState,
  type SceneNode,
  unkeyNode,
} from '../../scene/index.ts';
import type { Transaction } from './edits.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import { stateChannels } from './validate.ts';

/** Label for a state edit: 'Move X' / 'Rotate X' / 'Scale X' / 'Color X' / 'Intensity X' / 'Edit X'. */
export function stateLabel(node: SceneNode, state: Partial<NodeState>): string {
  const channels = stateChannels(state);
  if (channels.length !== 1) return `Edit ${node.name}`;
  const verb = {
    translation: 'Move',
    rotation: 'Rotate',
    scale: 'Scale',
    color: 'Color',
    intensity: 'Intensity',
  }[channels[0]];
  return `${verb} ${node.name}`;
}

/** Keys `state`'s channels on one node at `frame`, merged into its key there (state checked by the caller). */
export function keyNodeState(
  tx: Transaction,
  node: SceneNode,
  frame: number,
  state: Partial<NodeState>,
): void {
  tx.editKeys(node, (scratch) => keyNode(scratch, frame, state));
}

/** Keyframe It: keys every node at `frame` with the full state `stateOf` gives it. */
export function keyEveryNode(
  tx: Transaction,
  frame: number,
  stateOf: (node: SceneNode) => NodeState,
): CommandInfo {
  for (const node of [...tx.store.nodes()]) {
    const state = stateOf(node);
    tx.editKeys(node, (scratch) => keyNode(scratch, frame, state));
  }
  return { label: `Keyframe frame ${frame}` };
}

function checkKeyFrame(tx: Transaction, frame: number, what: string): void {
  if (!Number.isInteger(frame) || frame < 0) refuse(`${what} must be a whole frame >= 0`);
  if (frame > tx.scene.endFrame)
    refuse(`${what} ${frame} is past the end frame (${tx.scene.endFrame})`);
}

export function removeKeyframeAt(tx: Transaction, frame: number): CommandInfo {
  if (frame === 0) refuse('Frame 0 cannot be removed: every node keeps its full state there');
  if (!tx.store.keyframes().includes(frame)) refuse(`Frame ${frame} is not a keyframe`);
  for (const node of [...tx.store.nodes()]) {
    if (hasKey(node, frame)) tx.editKeys(node, (scratch) => unkeyNode(scratch, frame));
  }
  return { label: `Remove keyframe ${frame}` };
}

export function moveKeyframeTo(tx: Transaction, from: number, to: number): CommandInfo {
  if (from === 0) refuse('Frame 0 cannot be moved: every node keeps its full state there');
  const keyframes = tx.store.keyframes();
  if (!keyframes.includes(from)) refuse(`Frame ${from} is not a keyframe`);
  checkKeyFrame(tx, to, 'Target frame');
  if (to !== from && keyframes.includes(to)) {
    refuse(`Frame ${to} already is a keyframe: remove it first`);
  }
  if (to !== from) {
    for (const node of [...tx.store.nodes()]) {
      if (hasKey(node, from)) tx.editKeys(node, (scratch) => moveKey(scratch, from, to));
    }
  }
  return { label: `Move keyframe ${from} to ${to}` };
}
