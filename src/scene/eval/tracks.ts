// Turns a node's keys into src/anim Tracks, one per channel, over the keys
// that carry that channel (times in frames). Shared by evaluateNode and
// compileScene so both interpolate exactly the same data.
//
// Rotation keys are stored as Euler degrees; their track holds unit
// quaternions [x, y, z, w] made hemisphere-continuous (each one negated if
// needed so that its dot product with the previous one is >= 0). Slerp between
// neighbours then always takes the short way, whatever the Euler winding.

import { alignQuatHemispheres, createTrack, eulerToQuat, type Track } from '../../anim/index.ts';
import { defaultState } from '../model/model.ts';
import type { ReadonlyKey, ReadonlySceneNode } from '../model/readonly.ts';
import type { Channel } from '../model/types.ts';

export interface NodeTracks {
  translation: Track;
  rotation: Track;
  scale: Track;
  /** Lights only. */
  color?: Track;
  /** Lights only. */
  intensity?: Track;
}

// Scratch for one Euler → quaternion conversion; copied out at once.
const quatScratch = new Float64Array(4);

function keysWith(node: ReadonlySceneNode, channel: Channel): readonly ReadonlyKey[] {
  const carrying = node.keys.filter((key) => key[channel] !== undefined);
  // A document without a key for the channel is invalid, but evaluation
  // should not crash on it: hold the node's default value.
  return carrying.length > 0 ? carrying : [{ frame: 0, ...defaultState(node) }];
}

function vectorTrack(node: ReadonlySceneNode, channel: 'translation' | 'scale' | 'color'): Track {
  const keys = keysWith(node, channel);
  const times = new Float64Array(keys.length);
  const values = new Float64Array(keys.length * 3);
  keys.forEach((key, k) => {
    times[k] = key.frame;
    values.set(key[channel]!, k * 3);
  });
  return createTrack(times, values, 3);
}

function intensityTrack(node: ReadonlySceneNode): Track {
  const keys = keysWith(node, 'intensity');
  const times = new Float64Array(keys.length);
  const values = new Float64Array(keys.length);
  keys.forEach((key, k) => {
    times[k] = key.frame;
    values[k] = key.intensity!;
  });
  return createTrack(times, values, 1);
}

function rotationTrack(node: ReadonlySceneNode): Track {
  const keys = keysWith(node, 'rotation');
  const times = new Float64Array(keys.length);
  const values = new Float64Array(keys.length * 4);
  keys.forEach((key, k) => {
    times[k] = key.frame;
    values.set(eulerToQuat(key.rotation!, quatScratch), k * 4);
  });
  return createTrack(times, alignQuatHemispheres(values), 4);
}

/**
 * One src/anim Track per channel of `node` (colour and intensity on lights
 * only), over the keys that carry the channel; rotations as hemisphere-aligned
 * unit quaternions. A snapshot of the keys: rebuild after editing them.
 */
export function buildNodeTracks(node: ReadonlySceneNode): NodeTracks {
  const tracks: NodeTracks = {
    translation: vectorTrack(node, 'translation'),
    rotation: rotationTrack(node),
    scale: vectorTrack(node, 'scale'),
  };
  if (node.type === 'light') {
    tracks.color = vectorTrack(node, 'color');
    tracks.intensity = intensityTrack(node);
  }
  return tracks;
}
