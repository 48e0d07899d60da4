// Turns a node's keys into src/anim Tracks, one per channel, over the keys
// that carry that channel (times in frames). Shared by evaluateNode and
// compileScene so both interpolate exactly the same data.
//
// Rotation keys are stored as Euler degrees; their track holds unit
// quaternions [x, y, z, w] made hemisphere-continuous (each one negated if
// needed so that its dot product with the previous one is >= 0). Slerp between
// neighbours then always takes the short way, whatever the Euler winding.
// A node in Euler rotation mode also gets `eulerRotation`: the keyed angles
// themselves (degrees), interpolated per component like translation.
//
// Per-key curves (format v2, curves.ts): each key's `curves[channel]` sets
// the interval leaving it — its mode (src/anim setIntervalMode, or
// setIntervalBezier with both keys' effective handles) and its easing
// (setIntervalEasing). 'auto' sets nothing, so a v1 document builds exactly
// the tracks it always did.

import {
  adoptTrack,
  alignQuatHemispheres,
  eulerToQuat,
  setIntervalBezier,
  setIntervalEasing,
  setIntervalMode,
  type Track,
} from '../../anim/index.ts';
import type { ReadonlySceneNode } from '../model/readonly.ts';
import type { Channel } from '../model/types.ts';
import {
  type ChannelSeries,
  channelSeries,
  isValidEasing,
  segmentInterpolation,
  seriesHandles,
} from './curves.ts';
import { plainNodeTracks } from './plain-tracks.ts';

export interface NodeTracks {
  translation: Track;
  /** Quaternions (stride 4) of the rotation keys: what evaluation samples in quaternion mode. */
  rotation: Track;
  scale: Track;
  /** Lights only. */
  color?: Track;
  /** Lights only. */
  intensity?: Track;
  /** Euler rotation mode only: the keyed Euler angles (degrees, stride 3), sampled per component. */
  eulerRotation?: Track;
}

// Scratch for one Euler → quaternion conversion; copied out at once.
const quatScratch = new Float64Array(4);
const eulerScratch = new Float64Array(3);
// Scratch for a Bezier interval: both keys' handles, then the interval's (4 per component each).
const leaving = new Float64Array(12);
const arriving = new Float64Array(12);
const bezierHandles = new Float64Array(12);

/**
 * Sets the interval modes and easings the keys' curves ask for on `track`
 * (built from `series`). `quaternion`: the track holds quaternions, whose
 * 'linear' is the sampler's slerp (nothing to set).
 */
function applyCurves(
  node: ReadonlySceneNode,
  series: ChannelSeries,
  track: Track,
  quaternion: boolean,
): void {
  const keys = series.keys;
  for (let k = 0; k + 1 < keys.length; k++) {
    const curve = keys[k].curves?.[series.channel];
    if (curve === undefined) continue;
    switch (segmentInterpolation(node, keys[k], series.channel)) {
      case 'auto':
        break;
      case 'constant':
        setIntervalMode(track, k, 'constant');
        break;
      case 'linear':
        if (!quaternion) setIntervalMode(track, k, 'linear');
        break;
      case 'catmull-rom':
        setIntervalMode(track, k, 'catmull-rom');
        break;
      case 'smooth':
        setIntervalMode(track, k, 'smooth');
        break;
      case 'bezier':
        setBezier(series, track, k);
        break;
    }
    if (curve.easing !== undefined && isValidEasing(curve.easing)) {
      setIntervalEasing(track, k, curve.easing);
    }
  }
}

/** Interval k as a Bezier segment: key k's out handles and key k + 1's in handles, per component. */
function setBezier(series: ChannelSeries, track: Track, k: number): void {
  const stride = series.stride;
  seriesHandles(series, k, leaving, false);
  seriesHandles(series, k + 1, arriving, false);
  const handles = bezierHandles.subarray(0, 4 * stride);
  for (let c = 0; c < stride; c++) {
    const o = 4 * c;
    handles[o] = leaving[o + 2];
    handles[o + 1] = leaving[o + 3];
    handles[o + 2] = arriving[o];
    handles[o + 3] = arriving[o + 1];
  }
  setIntervalBezier(track, k, handles);
}

/** A per-component track (translation, scale, colour, intensity, Euler rotation) with its curves. */
function componentTrack(node: ReadonlySceneNode, channel: Channel): Track {
  const series = channelSeries(node, channel);
  // The series' arrays are fresh and not used after applyCurves: the track keeps them.
  const track = adoptTrack(series.times, series.values, series.stride);
  applyCurves(node, series, track, false);
  return track;
}

function rotationTrack(node: ReadonlySceneNode): Track {
  const series = channelSeries(node, 'rotation');
  const count = series.times.length;
  const values = new Float64Array(count * 4);
  const angles = series.values;
  for (let k = 0; k < count; k++) {
    // Through scratch arrays: no subarray view per key (1000 nodes × 100 keys a recompile).
    eulerScratch[0] = angles[k * 3];
    eulerScratch[1] = angles[k * 3 + 1];
    eulerScratch[2] = angles[k * 3 + 2];
    eulerToQuat(eulerScratch, quatScratch);
    for (let c = 0; c < 4; c++) values[k * 4 + c] = quatScratch[c];
  }
  const track = adoptTrack(series.times, alignQuatHemispheres(values), 4);
  if (node.rotationMode !== 'euler') applyCurves(node, series, track, true);
  return track;
}

/**
 * One src/anim Track per channel of `node` (colour and intensity on lights
 * only), over the keys that carry the channel; rotations as hemisphere-aligned
 * unit quaternions, plus the Euler angles in Euler rotation mode. Per-key
 * curves set their intervals' modes and easings. A snapshot of the keys:
 * rebuild after editing them. Tracks of one node may share their `times`.
 */
export function buildNodeTracks(node: ReadonlySceneNode): NodeTracks {
  const plain = plainNodeTracks(node, null);
  if (plain !== null) return plain.tracks;
  const tracks: NodeTracks = {
    translation: componentTrack(node, 'translation'),
    rotation: rotationTrack(node),
    scale: componentTrack(node, 'scale'),
  };
  if (node.type === 'light') {
    tracks.color = componentTrack(node, 'color');
    tracks.intensity = componentTrack(node, 'intensity');
  }
  if (node.rotationMode === 'euler') tracks.eulerRotation = componentTrack(node, 'rotation');
  return tracks;
}
