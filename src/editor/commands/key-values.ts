// Setting single components of keys' values at any frame: the graph editor's
// key drag in value (one curve point per component). A rotation component is
// the key's own Euler angle in degrees (what the file stores), so the
// quaternion the evaluation interpolates follows from it; intensity has one
// component (0). Other components and channels of the key stay as they were.

import { CHANNEL_COMPONENTS, type NodeState, type SceneNode } from '../../scene/index.ts';
import { CHANNEL_NAMES, isKeyRef, type KeyRef } from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import { plural } from './key-checks.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import { checkState } from './validate.ts';

/** One component of one key: `value` replaces it (Euler degrees for rotation). */
export interface KeyValueEdit extends KeyRef {
  /** 0..2 for vector channels (X Y Z, R G B), 0 for intensity. */
  readonly component: number;
  readonly value: number;
}

function isEdit(value: unknown): value is KeyValueEdit {
  if (!isKeyRef(value)) return false;
  const edit = value as unknown as Record<string, unknown>;
  return Number.isInteger(edit.component) && typeof edit.value === 'number';
}

/** 'Edit N keys' (a key is one channel of one node at one frame, however many components change). */
export function setKeyValues(tx: Transaction, edits: readonly KeyValueEdit[]): CommandInfo {
  if (!Array.isArray(edits as unknown) || edits.length === 0) {
    refuse(
      'Key value edits must be a non-empty list of { nodeId, channel, frame, component, value }',
    );
  }
  // Per node: frame -> channel -> the new channel value (built from the stored one).
  const byNode = new Map<SceneNode, Map<number, Partial<NodeState>>>();
  let keys = 0;
  for (const edit of edits) {
    if (!isEdit(edit)) {
      refuse(
        `Not a key value edit: ${JSON.stringify(edit)} (needs nodeId, channel, frame, component, value)`,
      );
    }
    const node = requireNode(tx, edit.nodeId);
    const key = node.keys.find((k) => k.frame === edit.frame);
    const stored = key?.[edit.channel];
    if (stored === undefined) {
      refuse(`${node.name} has no ${CHANNEL_NAMES[edit.channel]} key at frame ${edit.frame}`);
    }
    const count = CHANNEL_COMPONENTS[edit.channel];
    if (edit.component < 0 || edit.component >= count) {
      refuse(
        `${CHANNEL_NAMES[edit.channel]} has ${plural(count, 'component')}, got component ${edit.component}`,
      );
    }
    let frames = byNode.get(node);
    if (frames === undefined) {
      frames = new Map();
      byNode.set(node, frames);
    }
    let state = frames.get(edit.frame);
    if (state === undefined) {
      state = {};
      frames.set(edit.frame, state);
    }
    if (edit.channel === 'intensity') {
      if (state.intensity === undefined) keys++;
      state.intensity = edit.value;
    } else {
      let value = state[edit.channel];
      if (value === undefined) {
        keys++;
        value = [...(stored as readonly number[])] as [number, number, number];
        state[edit.channel] = value;
      }
      value[edit.component] = edit.value;
    }
  }
  // Validate everything before editing anything (VALUE_LIMITS, in the inspector's words).
  for (const [node, frames] of byNode) for (const state of frames.values()) checkState(node, state);
  for (const [node, frames] of byNode) {
    tx.editKeys(node, (scratch) => {
      for (const key of scratch.keys) {
        const state = frames.get(key.frame);
        if (state !== undefined) Object.assign(key, state);
      }
    });
  }
  return { label: `Edit ${plural(keys, 'key')}` };
}
