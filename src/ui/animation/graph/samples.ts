// What the graph editor draws, pure (no DOM): one curve per component of
// each channel, sampled from the scene's own evaluation (evaluateNode over
// the node's tracks, exactly what evaluateScene and playback compute), so the
// drawn curve IS the animation. Rotation in quaternion mode is drawn as Euler
// degrees converted from the evaluated quaternion and unwrapped — each sample
// takes the equivalent Euler triple (±360° per angle, or the flipped triple
// a+180°, 180°−b, c+180°) nearest to the one before, Blender's "compatible
// Euler" — so a spin past 180° is one continuous line. The unwrap is anchored
// at every rotation key by chaining from the first key's own numbers, so the
// curve does not depend on which frames are on screen. In Euler mode the
// evaluated angles are drawn as they are.

import { quatToEuler } from '../../../anim/index.ts';
import { CHANNEL_NAMES } from '../../../editor/index.ts';
import {
  buildNodeTracks,
  type Channel,
  evaluateNode,
  type Interpolation,
  type NodePose,
  type NodeTracks,
  nodeChannels,
  type ReadonlySceneNode,
} from '../../../scene/index.ts';

/** One drawable curve: one component of one channel of one node. */
export interface GraphCurveId {
  readonly nodeId: string;
  readonly channel: Channel;
  /** 0..2 (X Y Z / R G B); 0 for intensity. */
  readonly component: number;
}

const COMPONENT_LETTERS: Readonly<Record<Channel, readonly string[]>> = {
  translation: ['X', 'Y', 'Z'],
  rotation: ['X', 'Y', 'Z'],
  scale: ['X', 'Y', 'Z'],
  color: ['R', 'G', 'B'],
  intensity: [''],
};

/** The curve's name as the channel list says it: 'Translation X', 'Color R', 'Intensity'. */
export function curveName(channel: Channel, component: number): string {
  const letter = COMPONENT_LETTERS[channel][component];
  return letter ? `${CHANNEL_NAMES[channel]} ${letter}` : CHANNEL_NAMES[channel];
}

/** A stable string for maps and DOM ids. */
export function curveKey(c: GraphCurveId): string {
  return `${c.nodeId}\u0000${c.channel}\u0000${c.component}`;
}

/** Every component curve of a node, in channel order. */
export function nodeCurves(node: ReadonlySceneNode): GraphCurveId[] {
  return nodeChannels(node).flatMap((channel) =>
    COMPONENT_LETTERS[channel].map((_, component) => ({ nodeId: node.id, channel, component })),
  );
}

/**
 * The frames to sample from `from` to `to`: about `count` evenly spaced, plus
 * every key frame inside and the instant just before it (so a Constant
 * segment's step is drawn as a vertical edge at the key, not a slope).
 */
export function sampleFrames(
  from: number,
  to: number,
  count: number,
  keyFrames: readonly number[],
): Float64Array {
  const n = Math.max(2, Math.ceil(count));
  const frames: number[] = [];
  for (let i = 0; i <= n; i++) frames.push(from + ((to - from) * i) / n);
  // Just before a key: far below a pixel, far above rounding.
  const before = Math.max(1e-6, (to - from) * 1e-7);
  for (const f of keyFrames) {
    if (f < from || f > to) continue;
    frames.push(f);
    if (f - before > from) frames.push(f - before);
  }
  frames.sort((a, b) => a - b);
  const out: number[] = [];
  for (const f of frames) if (out.length === 0 || f > out[out.length - 1]) out.push(f);
  return Float64Array.from(out);
}

/** The frames where `node` has a key carrying `channel`, ascending. */
export function channelKeyFrames(node: ReadonlySceneNode, channel: Channel): number[] {
  const frames: number[] = [];
  for (const key of node.keys) {
    if ((key as Readonly<Record<string, unknown>>)[channel] !== undefined) frames.push(key.frame);
  }
  return frames;
}

/**
 * The Euler triple equivalent to `euler` (degrees, as quatToEuler gives it)
 * nearest to `reference`: each angle shifted by whole turns, for the triple
 * itself and for its flip (a+180°, 180°−b, c+180°), whichever is closer.
 * Writes into `out`.
 */
export function compatibleEuler(
  euler: ArrayLike<number>,
  reference: ArrayLike<number>,
  out: Float64Array,
): Float64Array {
  // Read first: `out` may be `reference`.
  const r0 = reference[0];
  const r1 = reference[1];
  const r2 = reference[2];
  let best = Number.POSITIVE_INFINITY;
  for (let flip = 0; flip < 2; flip++) {
    const a = flip ? euler[0] + 180 : euler[0];
    const b = flip ? 180 - euler[1] : euler[1];
    const c = flip ? euler[2] + 180 : euler[2];
    const a1 = a + 360 * Math.round((r0 - a) / 360);
    const b1 = b + 360 * Math.round((r1 - b) / 360);
    const c1 = c + 360 * Math.round((r2 - c) / 360);
    const distance = Math.abs(a1 - r0) + Math.abs(b1 - r1) + Math.abs(c1 - r2);
    if (distance < best) {
      best = distance;
      out[0] = a1;
      out[1] = b1;
      out[2] = c1;
    }
  }
  return out;
}

/** Sub-samples per key interval when chaining the unwrap from key to key (a slerp turns < 180° per interval). */
const ANCHOR_STEPS = 8;

/**
 * The unwrapped Euler angles at each rotation key (frame → degrees), chained
 * from the first key's own numbers through ANCHOR_STEPS samples per interval.
 */
export function rotationAnchors(
  node: ReadonlySceneNode,
  interpolation: Interpolation,
  tracks: NodeTracks,
): Map<number, Float64Array> {
  const anchors = new Map<number, Float64Array>();
  const frames = channelKeyFrames(node, 'rotation');
  if (frames.length === 0) return anchors;
  const first = node.keys.find((k) => k.frame === frames[0])?.rotation ?? [0, 0, 0];
  let previous: Float64Array = Float64Array.from(first);
  anchors.set(frames[0], previous);
  const euler = new Float64Array(3);
  for (let i = 1; i < frames.length; i++) {
    const f0 = frames[i - 1];
    const f1 = frames[i];
    for (let s = 1; s <= ANCHOR_STEPS; s++) {
      const frame = s === ANCHOR_STEPS ? f1 : f0 + ((f1 - f0) * s) / ANCHOR_STEPS;
      quatToEuler(evaluateNode(node, frame, interpolation, tracks).quaternion, euler);
      previous = compatibleEuler(euler, previous, new Float64Array(3));
    }
    anchors.set(f1, previous);
  }
  return anchors;
}

/** One node's sampled curves: values[channel][component][i] at frames[i]. */
export interface NodeSamples {
  readonly frames: Float64Array;
  readonly values: Partial<Record<Channel, Float64Array[]>>;
}

function componentValues(pose: NodePose, channel: Channel): ArrayLike<number> | undefined {
  if (channel === 'intensity') return pose.intensity === undefined ? undefined : [pose.intensity];
  return pose[channel as 'translation' | 'rotation' | 'scale' | 'color'];
}

/**
 * Samples every channel of `node` at `frames` (ascending) through the scene's
 * evaluation; rotation as unwrapped Euler degrees (see the header). `tracks`
 * and `anchors`: the node's buildNodeTracks / rotationAnchors, when the
 * caller keeps them between calls (they must match the node's keys).
 */
export function sampleNodeCurves(
  node: ReadonlySceneNode,
  interpolation: Interpolation,
  frames: Float64Array,
  tracks: NodeTracks = buildNodeTracks(node),
  anchors: Map<number, Float64Array> = rotationAnchors(node, interpolation, tracks),
): NodeSamples {
  const channels = nodeChannels(node);
  const values: Partial<Record<Channel, Float64Array[]>> = {};
  for (const channel of channels) {
    values[channel] = COMPONENT_LETTERS[channel].map(() => new Float64Array(frames.length));
  }
  const euler = new Float64Array(3);
  // The previous sample's unwrapped angles (or the anchor of the key just passed).
  const previous = new Float64Array(3);
  const eulerMode = node.rotationMode === 'euler';
  // The rotation keys, to restart the unwrap from each key's anchor.
  const rotationFrames = channelKeyFrames(node, 'rotation');
  let nextKey = 0;
  let started = false;
  for (let i = 0; i < frames.length; i++) {
    const frame = frames[i];
    const pose = evaluateNode(node, frame, interpolation, tracks);
    for (const channel of channels) {
      const out = values[channel]!;
      if (channel === 'rotation' && !eulerMode) {
        // Restart from the anchor of the last rotation key at or before this frame.
        while (nextKey < rotationFrames.length && rotationFrames[nextKey] <= frame) {
          const anchor = anchors.get(rotationFrames[nextKey]);
          if (anchor !== undefined) previous.set(anchor);
          started = true;
          nextKey++;
        }
        if (!started) {
          previous.set(anchors.get(rotationFrames[0]) ?? pose.rotation);
          started = true;
        }
        quatToEuler(pose.quaternion, euler);
        compatibleEuler(euler, previous, previous);
        out[0][i] = previous[0];
        out[1][i] = previous[1];
        out[2][i] = previous[2];
        continue;
      }
      const v = componentValues(pose, channel);
      if (v === undefined) continue;
      for (let c = 0; c < out.length; c++) out[c][i] = v[c];
    }
  }
  return { frames, values };
}
