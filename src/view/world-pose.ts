// World matrices at any frame, straight from the compiled scene's local poses
// (src/scene compileScene: the one evaluation engine). Used by the motion path
// and the onion skin, which need frames other than the displayed one, so the
// three.js graph (which holds only the displayed pose) cannot answer them.
//
// A node's world matrix is the product of the local matrices T · R · S of its
// ancestors, root first, then its own (graph.ts builds the same hierarchy).

import * as THREE from 'three';
import type { Editor, Unsubscribe } from '../editor/index.ts';
import { type CompiledScene, POSE_STRIDE } from '../scene/index.ts';

const scratchPosition = new THREE.Vector3();
const scratchQuaternion = new THREE.Quaternion();
const scratchScale = new THREE.Vector3();
const scratchLocal = new THREE.Matrix4();
/** Ancestor indices, node first; reused so that a path of 1000 frames does not allocate per frame. */
const chain: number[] = [];

/** The local matrix T · R · S of node `index` in a compiled pose buffer. */
export function localMatrix(poses: Float64Array, index: number, out: THREE.Matrix4): THREE.Matrix4 {
  const o = index * POSE_STRIDE;
  scratchPosition.set(poses[o], poses[o + 1], poses[o + 2]);
  scratchQuaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
  scratchScale.set(poses[o + 7], poses[o + 8], poses[o + 9]);
  return out.compose(scratchPosition, scratchQuaternion, scratchScale);
}

/**
 * The world matrix of node `index` (compiled.nodeIds order) for a pose buffer
 * from compiled.sample(); with `parentOnly`, that of its parent (identity for
 * the root) — the space its translation keys live in.
 */
export function worldMatrix(
  compiled: CompiledScene,
  poses: Float64Array,
  index: number,
  out: THREE.Matrix4,
  parentOnly = false,
): THREE.Matrix4 {
  chain.length = 0;
  for (let i = parentOnly ? compiled.parentIndices[index] : index; i >= 0; ) {
    chain.push(i);
    i = compiled.parentIndices[i];
  }
  out.identity();
  for (let c = chain.length - 1; c >= 0; c--)
    out.multiply(localMatrix(poses, chain[c], scratchLocal));
  return out;
}

/**
 * Calls `stale` whenever an overlay drawn from the document (motion path,
 * onion skin) may be out of date: the document or the selection changed,
 * playback started or stopped, or — when `followsFrame()` — the STOPPED
 * playhead moved. Never per frame of playback.
 */
export function watchOverlayInputs(
  editor: Editor,
  stale: () => void,
  followsFrame: () => boolean,
): Unsubscribe[] {
  return [
    editor.on('document', stale),
    editor.on('selection', stale),
    editor.on('playback', stale),
    editor.on('frame', () => {
      if (followsFrame() && !editor.playing) stale();
    }),
  ];
}
