// View ▸ Onion skin: translucent copies of the selected node's subtree as it
// is at the previous and the next keyframe of that subtree (or N frames
// before and after the current frame), like Blender's onion skinning —
// earlier in --accent, later in --accent-2. The copies share the graph's
// geometry, are not in graph.pickables (so clicks go through them) and are
// not part of the document (so never saved or exported).
//
// Poses come from the editor's compiled scene (src/scene, the one evaluation
// engine). The copies are rebuilt when the document, the selection or the
// stopped playhead changes, and hidden while playing — never rebuilt per
// frame of playback.

import * as THREE from 'three';
import type { Editor, Unsubscribe } from '../editor/index.ts';
import { POSE_STRIDE, walkSubtree } from '../scene/index.ts';
import type { SceneGraph } from './graph.ts';
import { watchOverlayInputs, worldMatrix } from './world-pose.ts';

/** 'keys': the subtree's previous and next keyframes; a number: that many frames before and after. */
export type OnionSkinRange = 'keys' | number;

const BEFORE_COLOR = 0xf2a93b;
const AFTER_COLOR = 0x4d9de0;
const GHOST_OPACITY = 0.3;

/** The frames to ghost around `frame`: the nearest keyframe (or frame ± N) on each side that exists. */
export function onionFrames(
  keyFrames: readonly number[],
  frame: number,
  endFrame: number,
  range: OnionSkinRange,
): { before: number | null; after: number | null } {
  if (range !== 'keys') {
    return {
      before: frame - range >= 0 ? frame - range : null,
      after: frame + range <= endFrame ? frame + range : null,
    };
  }
  let before: number | null = null;
  let after: number | null = null;
  for (const k of keyFrames) {
    if (k < frame && (before === null || k > before)) before = k;
    if (k > frame && (after === null || k < after)) after = k;
  }
  return { before, after };
}

function ghostMaterial(color: number): THREE.Material {
  return new THREE.MeshLambertMaterial({
    color,
    transparent: true,
    opacity: GHOST_OPACITY,
    depthWrite: false,
  });
}

export class OnionSkin {
  /** Add to the rendered scene (not to the graph: never picked, framed or outlined). */
  readonly root = new THREE.Group();
  readonly #editor: Editor;
  readonly #graph: SceneGraph;
  readonly #before = ghostMaterial(BEFORE_COLOR);
  readonly #after = ghostMaterial(AFTER_COLOR);
  readonly #unsubscribe: Unsubscribe[];
  #on = false;
  #range: OnionSkinRange = 'keys';
  #dirty = true;
  #poses = new Float64Array(0);
  /** Rebuilds so far (the tests check that playback does not cause any). */
  rebuilds = 0;
  /** The frames ghosted now (for tests and tools). */
  frames: { before: number | null; after: number | null } = { before: null, after: null };

  constructor(editor: Editor, graph: SceneGraph) {
    this.#editor = editor;
    this.#graph = graph;
    this.root.name = 'onion-skin';
    this.root.visible = false;
    this.#unsubscribe = watchOverlayInputs(
      editor,
      () => {
        this.#dirty = true;
      },
      () => true,
    );
  }

  get on(): boolean {
    return this.#on;
  }

  set(on: boolean): void {
    this.#on = on;
    this.#dirty = true;
  }

  get range(): OnionSkinRange {
    return this.#range;
  }

  setRange(range: OnionSkinRange): void {
    if (range !== 'keys' && !(Number.isInteger(range) && range > 0)) return;
    this.#range = range;
    this.#dirty = true;
  }

  /** Rebuilds the copies if stale (call after the graph is synced); returns whether it did. */
  update(): boolean {
    if (!this.#dirty) return false;
    this.#dirty = false;
    this.rebuilds++;
    this.root.clear();
    this.frames = { before: null, after: null };
    const editor = this.#editor;
    const id = this.#on && !editor.playing ? (editor.selection.at(-1) ?? null) : null;
    const node = id === null ? undefined : editor.node(id);
    this.root.visible = node !== undefined;
    if (node === undefined) return true;
    const subtree = walkSubtree(node);
    const keyFrames = new Set<number>();
    for (const n of subtree) for (const key of n.keys) keyFrames.add(key.frame);
    this.frames = onionFrames(
      [...keyFrames],
      editor.displayFrame,
      editor.scene.endFrame,
      this.#range,
    );
    const compiled = editor.compiled;
    const indexOf = new Map(compiled.nodeIds.map((nodeId, i) => [nodeId, i]));
    const size = compiled.nodeIds.length * POSE_STRIDE;
    if (this.#poses.length < size) this.#poses = new Float64Array(size);
    for (const [frame, material] of [
      [this.frames.before, this.#before],
      [this.frames.after, this.#after],
    ] as const) {
      if (frame === null) continue;
      const poses = compiled.sample(frame, editor.scene.interpolation, this.#poses);
      for (const n of subtree) {
        const mesh = this.#graph.mesh(n.id);
        const index = indexOf.get(n.id);
        if (mesh === undefined || index === undefined) continue;
        if (!(mesh.material as THREE.Material).visible) continue; // placeholders' pick-only box
        const ghost = new THREE.Mesh(mesh.geometry, material);
        ghost.matrixAutoUpdate = false;
        worldMatrix(compiled, poses, index, ghost.matrix).multiply(mesh.matrix);
        ghost.userData.onionFrame = frame;
        this.root.add(ghost);
      }
    }
    return true;
  }

  dispose(): void {
    for (const off of this.#unsubscribe) off();
    this.root.clear();
    this.#before.dispose();
    this.#after.dispose();
  }
}
