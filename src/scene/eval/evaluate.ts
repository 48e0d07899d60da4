// Evaluating the document at any real frame: the pose of each node.
//
// Each channel interpolates over the keys that carry it (frames as times):
// translation, scale, colour and intensity linearly or by Catmull-Rom (end
// keys duplicated for missing neighbours), rotation by quaternion slerp in
// both modes (the original modeler's rule) — unless a key's curve (format v2,
// curves.ts) sets the segment leaving it otherwise. A node in Euler rotation
// mode interpolates its three keyed angles per component like translation
// and converts them to q = qz·qy·qx at every frame. Before a channel's first
// key it holds the first value, after its last key the last one.
//
// This path builds the node's tracks on every call unless the caller passes
// the ones it keeps (buildNodeTracks; the editor caches them per node until
// the document changes): fine for the inspector, a key snapshot or a test;
// playback uses compileScene, which builds them once.

import {
  eulerToQuat,
  type InterpolationMode,
  quatToEuler,
  sampleTrack,
  type Track,
} from '../../anim/index.ts';
import { searchKeys } from '../model/frames.ts';
import type { ReadonlyScene, ReadonlySceneNode } from '../model/readonly.ts';
import { walkNodes } from '../model/tree.ts';
import type { Interpolation, NodePose, NodeState, Quat, Vec3 } from '../model/types.ts';
import { segmentInterpolation } from './curves.ts';
import { buildNodeTracks, type NodeTracks } from './tracks.ts';

// One sample of any channel lands here before being copied into plain arrays.
const scratch = new Float64Array(4);

function sampleToArray(track: Track, frame: number, mode: InterpolationMode): number[] {
  sampleTrack(track, frame, mode, scratch, 0);
  return Array.from(scratch.subarray(0, track.stride));
}

/**
 * The Euler angles to report for `frame`: the user's own numbers (e.g. 200°,
 * not the equivalent -160°) wherever the rotation equals a key's value — on a
 * key that carries rotation, or held before the first / after the last such
 * key — otherwise undefined (the caller converts the slerped quaternion).
 */
function keyedEuler(node: ReadonlySceneNode, frame: number): Vec3 | undefined {
  // The first and last keys that carry rotation, searched from either end:
  // O(1) in the usual case (frame 0 carries every channel), not O(K).
  const keys = node.keys;
  let firstIndex = 0;
  while (firstIndex < keys.length && keys[firstIndex].rotation === undefined) firstIndex++;
  if (firstIndex === keys.length) return undefined;
  let lastIndex = keys.length - 1;
  while (keys[lastIndex].rotation === undefined) lastIndex--;
  const first = keys[firstIndex];
  const last = keys[lastIndex];
  if (frame <= first.frame) return [...first.rotation!];
  if (frame >= last.frame) return [...last.rotation!];
  const found = searchKeys(node.keys, Math.floor(frame));
  if (found >= 0 && frame === keys[found].frame && keys[found].rotation !== undefined) {
    return [...keys[found].rotation!];
  }
  // Between keys: a Constant segment holds the rotation key before it, as the user typed it.
  let before = found >= 0 ? found : ~found - 1;
  while (keys[before].rotation === undefined) before--;
  const held = segmentInterpolation(node, keys[before], 'rotation') === 'constant';
  return held ? [...keys[before].rotation!] : undefined;
}

function assertFiniteFrame(frame: number): void {
  if (!Number.isFinite(frame)) throw new RangeError(`Frame must be a finite number, got ${frame}`);
}

/**
 * The pose of one node at `frame` (any finite real number), in its parent's
 * space. `tracks`: the node's `buildNodeTracks(node)`, for callers that keep
 * them between calls; they must have been built from the node's current keys.
 */
export function evaluateNode(
  node: ReadonlySceneNode,
  frame: number,
  interpolation: Interpolation,
  tracks: NodeTracks = buildNodeTracks(node),
): NodePose {
  assertFiniteFrame(frame);
  let quaternion: Quat;
  let rotation: Vec3;
  if (tracks.eulerRotation !== undefined) {
    // Euler mode: the interpolated angles are the rotation, exactly as compileScene converts them.
    rotation = sampleToArray(tracks.eulerRotation, frame, interpolation) as Vec3;
    quaternion = Array.from(eulerToQuat(rotation, scratch)).slice(0, 4) as Quat;
  } else {
    quaternion = sampleToArray(tracks.rotation, frame, 'slerp') as Quat;
    rotation = keyedEuler(node, frame) ?? (Array.from(quatToEuler(quaternion)).slice(0, 3) as Vec3);
  }
  const pose: NodePose = {
    translation: sampleToArray(tracks.translation, frame, interpolation) as Vec3,
    rotation,
    quaternion,
    scale: sampleToArray(tracks.scale, frame, interpolation) as Vec3,
  };
  if (tracks.color !== undefined && tracks.intensity !== undefined) {
    pose.color = sampleToArray(tracks.color, frame, interpolation) as Vec3;
    pose.intensity = sampleToArray(tracks.intensity, frame, interpolation)[0];
  }
  return pose;
}

/** Every node's pose at `frame`, by id, in walkNodes order; interpolation defaults to the scene's. */
export function evaluateScene(
  scene: ReadonlyScene,
  frame: number,
  interpolation: Interpolation = scene.interpolation,
): Map<string, NodePose> {
  const poses = new Map<string, NodePose>();
  for (const node of walkNodes(scene)) poses.set(node.id, evaluateNode(node, frame, interpolation));
  return poses;
}

/** A node's full state at `frame` (every channel, rotation as Euler degrees): what keyAll snapshots. */
export function stateAt(
  node: ReadonlySceneNode,
  frame: number,
  interpolation: Interpolation,
): NodeState {
  const pose = evaluateNode(node, frame, interpolation);
  const state: NodeState = {
    translation: pose.translation,
    rotation: pose.rotation,
    scale: pose.scale,
  };
  if (pose.color !== undefined) state.color = pose.color;
  if (pose.intensity !== undefined) state.intensity = pose.intensity;
  return state;
}
