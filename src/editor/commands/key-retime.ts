// Moving single keys in time: by an offset (move, duplicate), by a factor
// about a pivot (scale, reverse) and scene-wide (Scale time…, a frame rate
// that keeps timing). One core, retime(): clear the sources, then land the
// keys in the order of their old frames, so on a collision the later wins.
//
// Curves (format v2) travel with their keys (src/scene retimeCurves): stored
// handles stretch in time with the keys (Blender scales handles with the
// keys it transforms), and a mirror in time (reverse, a negative scale)
// mirrors each key's handles and hands each segment's interpolation and
// easing to the key that now leads it.

import { type ChannelCurve, retimeCurves, SCENE_LIMITS } from '../../scene/index.ts';
import { type KeyRef, KeyRefMap, queryKeyRefs } from '../key-refs.ts';
import type { Transaction } from './edits.ts';
import {
  checkRefs,
  countRefs,
  joinWarnings,
  keepFrameZero,
  type NodeRefs,
  pastEnd,
  plural,
} from './key-checks.ts';
import { NodeKeyTable } from './key-table.ts';
import { setFps } from './props.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import { isFiniteNumber } from './validate.ts';

interface RetimeResult {
  /** Old place -> new place, for every moved key. */
  moves: KeyRefMap<KeyRef>;
  /** Where the keys landed (the copies, when duplicating). */
  landed: KeyRef[];
  /** Retimed keys that landed on the same frame as another retimed key (and lost to it). */
  merged: number;
}

/**
 * Moves every ref to `target(ref.frame)` (a whole frame >= 0, checked by the
 * caller). The sources are cleared first (unless `keepOriginals`: duplicate),
 * then the keys land in order of their old frame, so the later one wins.
 * `factor`: how time is scaled (1 for a move; negative mirrors), for the
 * curves.
 */
function retime(
  tx: Transaction,
  groups: ReadonlyMap<string, NodeRefs>,
  target: (frame: number) => number,
  factor: number,
  keepOriginals = false,
): RetimeResult {
  const result: RetimeResult = { moves: new KeyRefMap(), landed: [], merged: 0 };
  for (const { node, refs } of groups.values()) {
    if (refs.length === 0) continue;
    const table = new NodeKeyTable(node);
    const sorted = refs
      .map((ref) => ({
        ref,
        value: table.get(ref.channel, ref.frame)!,
        curve: table.curve(ref.channel, ref.frame),
        to: target(ref.frame),
      }))
      .sort((a, b) => a.ref.frame - b.ref.frame);
    const moving = retimedCurves(sorted, factor);
    if (!keepOriginals) for (const { ref } of moving) table.delete(ref.channel, ref.frame);
    // Per channel, the frames landed on so far (numbers: no id strings in this loop).
    const landedHere = new Map<string, Set<number>>();
    for (const { ref, value, curve, to } of moving) {
      let frames = landedHere.get(ref.channel);
      if (frames === undefined) {
        frames = new Set();
        landedHere.set(ref.channel, frames);
      }
      const landed: KeyRef = { nodeId: node.id, channel: ref.channel, frame: to };
      if (frames.has(to)) result.merged++;
      else result.landed.push(landed);
      frames.add(to);
      table.set(ref.channel, to, value, curve ?? null);
      if (!keepOriginals) result.moves.set(node.id, ref.channel, ref.frame, landed);
    }
    tx.replaceKeys(node, table.toKeys());
  }
  return result;
}

/** The moving keys (sorted by old frame) with their curves retimed by `factor`, channel by channel. */
function retimedCurves<T extends { ref: KeyRef; curve: ChannelCurve | undefined }>(
  sorted: readonly T[],
  factor: number,
): T[] {
  if (factor === 1) return [...sorted];
  const byChannel = new Map<string, T[]>();
  for (const entry of sorted) {
    const list = byChannel.get(entry.ref.channel) ?? [];
    list.push(entry);
    byChannel.set(entry.ref.channel, list);
  }
  const out = new Map<T, ChannelCurve | undefined>();
  for (const list of byChannel.values()) {
    const curves = retimeCurves(
      list.map((e) => e.curve),
      factor,
    );
    list.forEach((e, i) => {
      out.set(e, curves[i]);
    });
  }
  return sorted.map((e) => ({ ...e, curve: out.get(e) }));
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
  // Duplicating copies frame-0 keys elsewhere and leaves them: nothing to keep.
  const frameZero = keepFrameZero(groups, deltaFrames !== 0 && !duplicate, 'moved');
  const label = `${verb} ${plural(countRefs(groups), 'key')}`;
  if (deltaFrames === 0) return { label };
  checkTargets(groups, target);
  const result = retime(tx, groups, target, 1, duplicate);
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

/** Where scaling puts a key: round(pivot + (frame - pivot) * factor), a whole frame (never -0). */
export function scaledFrame(frame: number, factor: number, pivotFrame: number): number {
  return Math.round(pivotFrame + (frame - pivotFrame) * factor) + 0;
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
  const target = (frame: number) => scaledFrame(frame, factor, pivotFrame);
  const frameZero = keepFrameZero(groups, target(0) !== 0, 'moved');
  checkTargets(groups, target);
  const result = retime(tx, groups, target, factor);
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
  const result = retime(tx, groups, (frame) => first + last - frame, -1);
  return {
    label: `Reverse ${plural(countRefs(groups), 'key')}`,
    keyMoves: result.moves,
    warning: frameZero,
  };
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
  const target = (frame: number) => scaledFrame(frame, factor, 0);
  const endFrame = Math.min(Math.max(1, target(tx.scene.endFrame)), SCENE_LIMITS.maxFrame);
  const groups = allKeys(tx);
  checkTargets(groups, target);
  const result = retime(tx, groups, target, factor);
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
