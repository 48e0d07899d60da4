// Per-key curve commands (format v2, issue 11): a key's interpolation,
// easing and handle type, a node's rotation mode, and one key's Bezier
// handles. They write `key.curves[channel]` (the segment LEAVING the key)
// and `node.rotationMode`; evaluation reads them (src/scene eval/curves.ts).
// Key objects are replaced, never mutated (undo keeps the old list).
//
// Rules, as Blender has them where the issue is silent:
// - An interpolation the channel does not allow (Smooth on a vector channel,
//   Catmull-Rom / Bezier on a quaternion rotation, Smooth on an Euler one)
//   skips that key with a warning; the command is refused when it would
//   skip every key.
// - Handle type auto-clamped / vector: the handles are computed, so stored
//   ones are dropped; aligned / free: the handles the key shows now are
//   stored (the curve does not jump), aligned ones made collinear.
// - Editing a handle of an auto-clamped or vector key makes it 'aligned'
//   (Blender); on an aligned key the other handle of that component turns
//   to stay collinear (keeping its length); a free key's do not.

import {
  alignedHandle,
  allowedInterpolations,
  CHANNEL_COMPONENTS,
  type Channel,
  type ChannelCurve,
  type ComponentHandles,
  channelHasHandles,
  fitCurve,
  HANDLE_TYPES,
  type Handle,
  type HandleType,
  isValidEasing,
  KEY_INTERPOLATIONS,
  type Key,
  type KeyEasing,
  type KeyInterpolation,
  keyHandles,
  type RotationMode,
  type SceneNode,
  VALUE_LIMITS,
} from '../../scene/index.ts';
import { CHANNEL_NAMES, type KeyRef } from '../key-refs.ts';
import type { KeyListEdit } from '../key-translation.ts';
import type { Transaction } from './edits.ts';
import { checkRefs, countRefs, plural } from './key-checks.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';

/** What setKeyInterpolation changes; absent fields stay as they are (easing null: none). */
export interface KeyCurvePatch {
  interpolation?: KeyInterpolation;
  easing?: KeyEasing | null;
  handleType?: HandleType;
}

/** One component's new handles for setKeyHandles (offsets from the key: in dFrame ≤ 0, out dFrame ≥ 0). */
export interface HandlePatch {
  in?: Handle;
  out?: Handle;
}

/** Menu and message names. */
export const INTERPOLATION_NAMES: Readonly<Record<KeyInterpolation, string>> = {
  auto: 'Auto',
  constant: 'Constant',
  linear: 'Linear',
  'catmull-rom': 'Catmull-Rom',
  bezier: 'Bezier',
  smooth: 'Smooth',
};
export const EASING_NAMES: Readonly<Record<'ease-in' | 'ease-out' | 'ease-in-out', string>> = {
  'ease-in': 'Ease in',
  'ease-out': 'Ease out',
  'ease-in-out': 'Ease in-out',
};
export const HANDLE_TYPE_NAMES: Readonly<Record<HandleType, string>> = {
  'auto-clamped': 'Auto clamped',
  aligned: 'Aligned',
  free: 'Free',
  vector: 'Vector',
};

/** Component names per channel, for labels ('Translation X', 'Color G'). */
const COMPONENT_NAMES: Readonly<Record<Channel, readonly string[]>> = {
  translation: ['X', 'Y', 'Z'],
  rotation: ['X', 'Y', 'Z'],
  scale: ['X', 'Y', 'Z'],
  color: ['R', 'G', 'B'],
  intensity: [''],
};

function checkEasing(easing: unknown): void {
  if (easing !== null && !isValidEasing(easing)) {
    refuse(
      `Easing must be 'ease-in', 'ease-out', 'ease-in-out', [x1, y1, x2, y2] with x1 and x2 in 0..1, or null; got ${JSON.stringify(easing)}`,
    );
  }
  if (Array.isArray(easing)) {
    // The file format's bound on y (a y of 1000 already overshoots some 400 times).
    const { min, max } = VALUE_LIMITS.easingY;
    const [, y1, , y2] = easing as number[];
    if (y1 < min || y1 > max || y2 < min || y2 > max) {
      refuse(`Easing y1 and y2 must be between ${min} and ${max}, got ${y1} and ${y2}`);
    }
  }
}

function checkPatch(patch: KeyCurvePatch): void {
  if (typeof patch !== 'object' || patch === null) {
    refuse('Give { interpolation?, easing?, handleType? } to set');
  }
  const { interpolation, easing, handleType } = patch;
  if (interpolation === undefined && easing === undefined && handleType === undefined) {
    refuse('Give an interpolation, an easing or a handle type to set');
  }
  if (interpolation !== undefined && !KEY_INTERPOLATIONS.includes(interpolation)) {
    refuse(
      `Unknown interpolation ${JSON.stringify(interpolation)} (one of ${KEY_INTERPOLATIONS.join(', ')})`,
    );
  }
  if (easing !== undefined) checkEasing(easing);
  if (handleType !== undefined && !HANDLE_TYPES.includes(handleType)) {
    refuse(`Unknown handle type ${JSON.stringify(handleType)} (one of ${HANDLE_TYPES.join(', ')})`);
  }
}

function patchLabel(patch: KeyCurvePatch): string {
  const parts: string[] = [];
  if (patch.interpolation !== undefined) parts.push(INTERPOLATION_NAMES[patch.interpolation]);
  if (patch.easing !== undefined) {
    const easing = patch.easing;
    parts.push(
      easing === null
        ? 'No easing'
        : typeof easing === 'string'
          ? EASING_NAMES[easing]
          : 'Custom easing',
    );
  }
  if (patch.handleType !== undefined) parts.push(`${HANDLE_TYPE_NAMES[patch.handleType]} handles`);
  return parts.join(', ');
}

/** Why `channel` of `node` cannot take `patch`, or undefined when it can. */
function unfit(node: SceneNode, channel: Channel, patch: KeyCurvePatch): string | undefined {
  const { interpolation, handleType } = patch;
  const allowed = allowedInterpolations(channel, node.rotationMode);
  if (interpolation !== undefined && !allowed.includes(interpolation)) {
    if (interpolation === 'smooth') {
      return channel === 'rotation'
        ? 'Smooth needs quaternion rotation (the node is in Euler mode)'
        : 'Smooth is for rotations only';
    }
    return `${INTERPOLATION_NAMES[interpolation]} on a rotation needs Euler rotation mode (quaternion rotations allow ${allowed.map((i) => INTERPOLATION_NAMES[i]).join(', ')})`;
  }
  if (handleType !== undefined && !channelHasHandles(node, channel)) {
    return 'a quaternion rotation has no Bezier handles (switch the node to Euler rotation)';
  }
  return undefined;
}

/** `curve` with its empty fields dropped; undefined when nothing is left. */
function compact(curve: ChannelCurve): ChannelCurve | undefined {
  const out: ChannelCurve = {};
  if (curve.interpolation !== undefined && curve.interpolation !== 'auto') {
    out.interpolation = curve.interpolation;
  }
  if (curve.easing !== undefined) out.easing = curve.easing;
  if (curve.handleType !== undefined && curve.handleType !== 'auto-clamped') {
    out.handleType = curve.handleType;
  }
  if (curve.handles !== undefined) out.handles = curve.handles;
  return Object.keys(out).length === 0 ? undefined : out;
}

/** A copy of `key` with `curve` (compacted) as its channel's entry; `key` itself when nothing changes. */
function withCurve(key: Key, channel: Channel, curve: ChannelCurve): Key {
  const next = compact(curve);
  const old = key.curves?.[channel];
  if (JSON.stringify(next) === JSON.stringify(old)) return key;
  const curves = { ...key.curves };
  if (next === undefined) delete curves[channel];
  else curves[channel] = next;
  const copy: Key = { ...key };
  if (Object.keys(curves).length === 0) delete copy.curves;
  else copy.curves = curves;
  return copy;
}

function copyHandles(handles: readonly ComponentHandles[]): ComponentHandles[] {
  return handles.map((h) => ({ in: [h.in[0], h.in[1]], out: [h.out[0], h.out[1]] }));
}

/** The curve a key gets for `patch` (its handles frozen or dropped as the header says). */
function patchedCurve(
  node: SceneNode,
  key: Key,
  channel: Channel,
  patch: KeyCurvePatch,
): ChannelCurve {
  const curve: ChannelCurve = { ...key.curves?.[channel] };
  if (patch.interpolation !== undefined) curve.interpolation = patch.interpolation;
  if (patch.easing !== undefined) {
    if (patch.easing === null) delete curve.easing;
    else curve.easing = typeof patch.easing === 'string' ? patch.easing : [...patch.easing];
  }
  const type = patch.handleType;
  if (type !== undefined) {
    if (type === 'auto-clamped' || type === 'vector') delete curve.handles;
    else {
      const shown = keyHandles(node, channel, key.frame, { clamped: false });
      const handles = copyHandles(shown?.handles ?? []);
      if (type === 'aligned') for (const h of handles) h.in = alignedHandle(h.out, h.in);
      curve.handles = handles;
    }
    curve.handleType = type;
  }
  return curve;
}

/** setKeyInterpolation: the keys' interpolation, easing and / or handle type, one undo step. */
export function setKeyInterpolation(
  tx: Transaction,
  refs: readonly KeyRef[],
  patch: KeyCurvePatch,
): CommandInfo {
  const groups = checkRefs(tx, refs);
  checkPatch(patch);
  const skipped = new Map<string, number>();
  let changed = 0;
  for (const { node, refs: nodeRefs } of groups.values()) {
    const keys = [...node.keys];
    for (const ref of nodeRefs) {
      const reason = unfit(node, ref.channel, patch);
      if (reason !== undefined) {
        skipped.set(reason, (skipped.get(reason) ?? 0) + 1);
        continue;
      }
      const i = keys.findIndex((key) => key.frame === ref.frame);
      const next = withCurve(keys[i], ref.channel, patchedCurve(node, keys[i], ref.channel, patch));
      keys[i] = next;
      changed++;
    }
    tx.replaceKeys(node, keys);
  }
  const total = countRefs(groups);
  const reasons = [...skipped].map(([reason, n]) => `${plural(n, 'key')} skipped: ${reason}`);
  if (changed === 0 && skipped.size > 0) refuse(reasons.join('. '));
  return {
    label: `Set ${plural(total - sum(skipped), 'key')} to ${patchLabel(patch)}`,
    warning: reasons.length > 0 ? reasons.join('. ') : undefined,
  };
}

function sum(counts: ReadonlyMap<string, number>): number {
  let n = 0;
  for (const c of counts.values()) n += c;
  return n;
}

const ROTATION_MODES: readonly RotationMode[] = ['quaternion', 'euler'];
const MODE_NAMES: Readonly<Record<RotationMode, string>> = {
  quaternion: 'Quaternion',
  euler: 'Euler',
};

/**
 * setRotationMode: the keys keep their Euler angles (only how they are
 * interpolated changes). Rotation key interpolations the new mode does not
 * allow become Auto (Smooth going to Euler; Catmull-Rom and Bezier going to
 * quaternion, which also drops the rotation keys' handle types and handles);
 * a warning says how many.
 */
export function setRotationMode(tx: Transaction, nodeId: string, mode: RotationMode): CommandInfo {
  const node = requireNode(tx, nodeId);
  if (!ROTATION_MODES.includes(mode)) {
    refuse(`Rotation mode must be 'quaternion' or 'euler', got ${JSON.stringify(mode)}`);
  }
  const label = `Set ${node.name} rotation to ${MODE_NAMES[mode]}`;
  if ((node.rotationMode ?? 'quaternion') === mode) return { label };
  // The node as it will be: fitCurve drops what its rotation mode does not allow.
  const after = { ...node, rotationMode: mode };
  const reset = new Map<KeyInterpolation, number>();
  const keys = node.keys.map((key) => {
    const curve = key.curves?.rotation;
    if (curve === undefined) return key;
    const next = fitCurve(after, 'rotation', curve);
    const interpolation = curve.interpolation;
    if (interpolation !== undefined && next?.interpolation !== interpolation) {
      reset.set(interpolation, (reset.get(interpolation) ?? 0) + 1);
    }
    return withCurve(key, 'rotation', next ?? {});
  });
  tx.setNodeFields(node, { rotationMode: mode === 'quaternion' ? undefined : mode });
  tx.replaceKeys(node, keys);
  const lost = [...reset].map(([i, n]) => `${plural(n, `${INTERPOLATION_NAMES[i]} key`)}`);
  return {
    label,
    warning:
      lost.length === 0
        ? undefined
        : `${node.name}: ${lost.join(' and ')} became Auto (${MODE_NAMES[mode]} rotation has no ${[...reset.keys()].map((i) => INTERPOLATION_NAMES[i]).join(' or ')})`,
  };
}

function checkHandle(handle: unknown, side: 'in' | 'out'): asserts handle is Handle {
  const pair = handle as unknown[];
  const ok =
    Array.isArray(handle) &&
    handle.length === 2 &&
    pair.every((v) => typeof v === 'number' && Number.isFinite(v));
  if (!ok)
    refuse(
      `The ${side} handle must be [frames, value], two finite numbers; got ${JSON.stringify(handle)}`,
    );
  const [frames, value] = pair as number[];
  if (side === 'in' ? frames > 0 : frames < 0) {
    refuse(
      `The ${side} handle must point ${side === 'in' ? 'back (frames ≤ 0)' : 'forward (frames ≥ 0)'}, got ${frames}`,
    );
  }
  const { handleFrames, handleValue } = VALUE_LIMITS;
  if (
    frames < handleFrames.min ||
    frames > handleFrames.max ||
    value < handleValue.min ||
    value > handleValue.max
  ) {
    refuse(
      `A handle reaches at most ${handleFrames.max} frames and ±${handleValue.max} in value, got [${frames}, ${value}]`,
    );
  }
}

/**
 * setKeyHandles as a key-list edit (key-translation.ts previews or commits
 * it): one component's handles of `ref`'s key, computed from `keys` (the
 * node's list before any preview). An auto-clamped or vector key becomes
 * aligned.
 */
export function keyHandlesEdit(
  node: SceneNode,
  keys: readonly Key[],
  ref: KeyRef,
  component: number,
  patch: HandlePatch,
): KeyListEdit {
  const channel = ref.channel;
  const i = keys.findIndex((key) => key.frame === ref.frame);
  if (i < 0 || keys[i][channel] === undefined) {
    refuse(`${node.name} has no ${CHANNEL_NAMES[channel]} key at frame ${ref.frame}`);
  }
  if (!channelHasHandles(node, channel)) {
    refuse(
      `${node.name}'s rotation is in quaternion mode: its keys have no Bezier handles (switch it to Euler rotation)`,
    );
  }
  const components = CHANNEL_COMPONENTS[channel];
  if (!(Number.isInteger(component) && component >= 0 && component < components)) {
    refuse(
      `${CHANNEL_NAMES[channel]} has components 0 to ${components - 1}, got ${JSON.stringify(component)}`,
    );
  }
  if (
    typeof patch !== 'object' ||
    patch === null ||
    (patch.in === undefined && patch.out === undefined)
  ) {
    refuse(
      'Give an in handle, an out handle or both: { in?: [frames, value], out?: [frames, value] }',
    );
  }
  if (patch.in !== undefined) checkHandle(patch.in, 'in');
  if (patch.out !== undefined) checkHandle(patch.out, 'out');
  const shown = keyHandles({ ...node, keys }, channel, ref.frame, { clamped: false })!;
  const type: HandleType =
    shown.handleType === 'auto-clamped' || shown.handleType === 'vector'
      ? 'aligned'
      : shown.handleType;
  const handles = copyHandles(shown.handles);
  const h = handles[component];
  if (patch.in !== undefined) h.in = [patch.in[0] + 0, patch.in[1] + 0];
  if (patch.out !== undefined) h.out = [patch.out[0] + 0, patch.out[1] + 0];
  if (type === 'aligned') {
    // The handle given alone leads; given both, the out handle does.
    if (patch.out !== undefined) h.in = alignedHandle(h.out, h.in);
    else h.out = alignedHandle(h.in, h.out);
  }
  const key = keys[i];
  const next = withCurve(key, channel, { ...key.curves?.[channel], handleType: type, handles });
  const part = COMPONENT_NAMES[channel][component];
  const what = `${CHANNEL_NAMES[channel]}${part === '' ? '' : ` ${part}`}`;
  return {
    keys: keys.map((k, j) => (j === i ? next : k)),
    label: `Edit ${node.name} ${what} handles at frame ${ref.frame}`,
    // Calls without preview on the same handle in quick succession merge into one undo step.
    mergeKey: `handles\u0000${node.id}\u0000${channel}\u0000${ref.frame}\u0000${component}`,
  };
}
