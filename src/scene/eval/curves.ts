// Per-key curves (format v2) as evaluation reads them: which interpolations a
// channel allows, a channel's keys as plain series, and every key's
// effective Bezier handles (stored, or computed by its handle type's rule in
// src/anim handles.ts). tracks.ts builds the sampling tracks from these, and
// the graph editor draws exactly the same handles through `keyHandles`.
//
// Rules (scenes/README.md, "Evaluation formulas"):
// - `key.curves[channel]` describes the segment LEAVING the key on that
//   channel; a missing entry or interpolation is 'auto' (format v1).
// - A quaternion rotation (rotationMode absent or 'quaternion') allows auto,
//   constant, linear (= slerp) and smooth; an Euler rotation and the other
//   channels allow auto, constant, linear, catmull-rom and bezier. Anything
//   else evaluates as 'auto' (the loader warns, the editor refuses).
// - A key's handles are used by the segments on both sides of it (the in
//   handle by the one arriving, the out handle by the one leaving), whatever
//   the key's own interpolation. Stored `handles` win; without them the
//   handle type's rule computes them ('aligned' / 'free' start from the
//   auto-clamped rule). Handles exist for every channel but a quaternion
//   rotation; Euler rotation handles are in degrees.

import {
  alignHandle,
  type ComputedHandleType,
  clampHandleFrame,
  computeHandles,
} from '../../anim/index.ts';
import { allowedInterpolations, CHANNEL_COMPONENTS } from '../model/curves.ts';
import { defaultState } from '../model/model.ts';
import type { ReadonlyKey, ReadonlySceneNode } from '../model/readonly.ts';
import type {
  Channel,
  ChannelCurve,
  ComponentHandles,
  Handle,
  HandleType,
  KeyEasing,
  KeyInterpolation,
} from '../model/types.ts';

/**
 * `curve` as it may stand on `channel` of `node`: an interpolation the
 * channel does not allow removed (it would evaluate as 'auto'), and on a
 * quaternion rotation the handle type and handles too. `curve` itself when
 * it fits; undefined when nothing is left.
 */
export function fitCurve(
  node: ReadonlySceneNode,
  channel: Channel,
  curve: ChannelCurve | undefined,
): ChannelCurve | undefined {
  if (curve === undefined) return undefined;
  const allowed = allowedInterpolations(channel, node.rotationMode);
  const badInterpolation =
    curve.interpolation !== undefined && !allowed.includes(curve.interpolation);
  const noHandles =
    !channelHasHandles(node, channel) &&
    (curve.handleType !== undefined || curve.handles !== undefined);
  if (!badInterpolation && !noHandles) return curve;
  const fitted: ChannelCurve = { ...curve };
  if (badInterpolation) delete fitted.interpolation;
  if (noHandles) {
    delete fitted.handleType;
    delete fitted.handles;
  }
  return Object.keys(fitted).length === 0 ? undefined : fitted;
}

/** Whether `channel` of `node` has Bezier handles at all (every channel but a quaternion rotation). */
export function channelHasHandles(node: ReadonlySceneNode, channel: Channel): boolean {
  return channel !== 'rotation' || node.rotationMode === 'euler';
}

/** The interpolation of the segment leaving `key` on `channel`, 'auto' when absent or not allowed there. */
export function segmentInterpolation(
  node: ReadonlySceneNode,
  key: ReadonlyKey,
  channel: Channel,
): KeyInterpolation {
  const interpolation = key.curves?.[channel]?.interpolation;
  if (interpolation === undefined) return 'auto';
  return allowedInterpolations(channel, node.rotationMode).includes(interpolation)
    ? interpolation
    : 'auto';
}

const EASING_PRESET_NAMES: readonly string[] = ['ease-in', 'ease-out', 'ease-in-out'];

/** Whether `easing` is a preset name or [x1, y1, x2, y2] finite with x1, x2 in [0, 1] (else evaluation ignores it). */
export function isValidEasing(easing: unknown): easing is KeyEasing {
  if (typeof easing === 'string') return EASING_PRESET_NAMES.includes(easing);
  if (!Array.isArray(easing) || easing.length !== 4) return false;
  if (!easing.every((v) => typeof v === 'number' && Number.isFinite(v))) return false;
  return easing[0] >= 0 && easing[0] <= 1 && easing[2] >= 0 && easing[2] <= 1;
}

/** A channel's keys (those carrying it) with their frames and values (`stride` numbers per key, key-major). */
export interface ChannelSeries {
  readonly channel: Channel;
  readonly keys: readonly ReadonlyKey[];
  readonly times: Float64Array;
  readonly values: Float64Array;
  readonly stride: number;
}

/**
 * The keys of `node` that carry `channel`, as a series; rotation as the keyed
 * Euler degrees. A node without any such key (an invalid document) gets its
 * default value at frame 0, so evaluation never crashes on it.
 */
export function channelSeries(node: ReadonlySceneNode, channel: Channel): ChannelSeries {
  let keys: readonly ReadonlyKey[] = node.keys.filter((key) => key[channel] !== undefined);
  if (keys.length === 0) keys = [{ frame: 0, ...defaultState(node) }];
  const stride = CHANNEL_COMPONENTS[channel];
  const times = new Float64Array(keys.length);
  const values = new Float64Array(keys.length * stride);
  // Plain loops: this runs for every channel of every node a recompile touches.
  for (let k = 0; k < keys.length; k++) {
    const key = keys[k];
    times[k] = key.frame;
    const value = key[channel]!;
    if (typeof value === 'number') values[k] = value;
    else for (let c = 0; c < stride; c++) values[k * stride + c] = value[c];
  }
  return { channel, keys, times, values, stride };
}

/** The handle type of key k of the series (absent: 'auto-clamped'). */
export function seriesHandleType(series: ChannelSeries, k: number): HandleType {
  return series.keys[k].curves?.[series.channel]?.handleType ?? 'auto-clamped';
}

/**
 * Key k's effective handles, 4 numbers per component (in dFrame, in dValue,
 * out dFrame, out dValue) into out[0 …]: the stored ones when the key has
 * valid stored `handles` for the channel, else its handle type's rule. With
 * `clamped`, the frames are clamped into the neighbouring intervals as the
 * Bezier kernel clamps them (what evaluation uses; an end key's outer
 * handle is left as it is: no segment uses it).
 */
export function seriesHandles(
  series: ChannelSeries,
  k: number,
  out: Float64Array,
  clamped: boolean,
): Float64Array {
  const { stride, times } = series;
  const stored = storedHandles(series, k);
  const rule: ComputedHandleType =
    seriesHandleType(series, k) === 'vector' ? 'vector' : 'auto-clamped';
  for (let c = 0; c < stride; c++) {
    const o = 4 * c;
    if (stored !== undefined) {
      out[o] = stored[c].in[0];
      out[o + 1] = stored[c].in[1];
      out[o + 2] = stored[c].out[0];
      out[o + 3] = stored[c].out[1];
    } else computeHandles(times, series.values, stride, c, k, rule, out, o);
    if (clamped) {
      if (k > 0) out[o] = clampHandleFrame(out[o], times[k - 1] - times[k], 0);
      if (k < times.length - 1)
        out[o + 2] = clampHandleFrame(out[o + 2], 0, times[k + 1] - times[k]);
    }
  }
  return out;
}

/** Key k's stored handles, when present with one finite pair per component (else undefined: computed). */
function storedHandles(
  series: ChannelSeries,
  k: number,
): readonly { readonly in: readonly number[]; readonly out: readonly number[] }[] | undefined {
  const handles = series.keys[k].curves?.[series.channel]?.handles;
  if (handles === undefined || handles.length !== series.stride) return undefined;
  const finite = (h: readonly number[]) =>
    Array.isArray(h) && h.length === 2 && Number.isFinite(h[0]) && Number.isFinite(h[1]);
  return handles.every((h) => finite(h.in) && finite(h.out)) ? handles : undefined;
}

/** What the graph editor draws for one key of one channel. */
export interface KeyHandles {
  /** The key's handle type (absent in the document: 'auto-clamped'). */
  handleType: HandleType;
  /** Whether the handles are the stored ones (else computed by the type's rule). */
  stored: boolean;
  /** One per component (3, or 1 for intensity): offsets (frames, value units; Euler degrees for rotation). */
  handles: ComponentHandles[];
}

/**
 * The effective Bezier handles of `node`'s `channel` key at `frame`, per
 * component, exactly as evaluation uses them: stored or computed by the
 * handle type's rule, frames clamped into the neighbouring intervals
 * (`clamped: false`: as stored or computed, before that clamp — what an
 * edit starts from). undefined when there is no such key, or the channel has no handles (a
 * quaternion rotation). Builds the channel's series: O(keys of the node).
 */
export function keyHandles(
  node: ReadonlySceneNode,
  channel: Channel,
  frame: number,
  options: { clamped?: boolean } = {},
): KeyHandles | undefined {
  if (!channelHasHandles(node, channel)) return undefined;
  if (!node.keys.some((key) => key.frame === frame && key[channel] !== undefined)) return undefined;
  const series = channelSeries(node, channel);
  const k = series.keys.findIndex((key) => key.frame === frame);
  const numbers = seriesHandles(
    series,
    k,
    new Float64Array(4 * series.stride),
    options.clamped !== false,
  );
  const handles: ComponentHandles[] = [];
  for (let c = 0; c < series.stride; c++) {
    const o = 4 * c;
    handles.push({ in: [numbers[o], numbers[o + 1]], out: [numbers[o + 2], numbers[o + 3]] });
  }
  return {
    handleType: seriesHandleType(series, k),
    stored: storedHandles(series, k) !== undefined,
    handles,
  };
}

/**
 * Aligned handles: `handle` turned to point opposite `leader` (the one just
 * edited), keeping its own length, so both stay collinear through the key
 * (src/anim alignHandle). A zero-length leader leaves it as it is.
 */
export function alignedHandle(leader: Readonly<Handle>, handle: Readonly<Handle>): Handle {
  return alignHandle(leader, handle, [0, 0]);
}
