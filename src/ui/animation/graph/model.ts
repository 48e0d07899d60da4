// What the graph editor shows, derived from the editor (no DOM): the curves
// of the selected nodes, sampled through samples.ts, with their keys, their
// value range over the whole animation (for Home and Normalize) and the
// Normalize mapping. Per-node caches (tracks, rotation anchors, the
// whole-range samples) live until the node's key list changes — key lists
// are replaced, never mutated, so identity says when.

import type { Editor } from '../../../editor/index.ts';
import { buildNodeTracks, type NodeTracks, type ReadonlySceneNode } from '../../../scene/index.ts';
import type { ChannelGroup } from './channels.ts';
import { curveColor } from './channels.ts';
import { keyHandleOffsets } from './handles.ts';
import {
  channelKeyFrames,
  curveKey,
  type GraphCurveId,
  type NodeSamples,
  nodeCurves,
  rotationAnchors,
  sampleFrames,
  sampleNodeCurves,
} from './samples.ts';

/** Samples over the whole animation per frame (for bounds and Normalize), at most this many in all. */
const FULL_SAMPLES_PER_FRAME = 4;
const MAX_FULL_SAMPLES = 4000;

export interface CurveKey {
  readonly frame: number;
  /** Document units (rotation: unwrapped Euler degrees, as drawn). */
  readonly value: number;
  /** The Bezier handles as offsets (frames, document units), when the key has them. */
  readonly handles?: {
    readonly in?: readonly [number, number];
    readonly out?: readonly [number, number];
  };
}

export interface ShownCurve extends GraphCurveId {
  readonly id: string;
  readonly color: string;
  readonly keys: readonly CurveKey[];
  /** The curve's extent over the whole animation, document units. */
  readonly min: number;
  readonly max: number;
}

/** A curve as drawn and hit-tested: with its Normalize mapping (display = (value − offset) × scale). */
export interface PlotCurve extends ShownCurve {
  readonly offset: number;
  readonly scale: number;
}

interface NodeCache {
  /** The last visible sampling (frames from, to, count), reused while nothing changed (playback repaints). */
  visible?: { from: number; to: number; count: number; samples: NodeSamples };
  keys: ReadonlySceneNode['keys'];
  interpolation: string;
  endFrame: number;
  tracks: NodeTracks;
  anchors: Map<number, Float64Array>;
  full: NodeSamples;
  curves: ShownCurve[];
}

export class GraphModel {
  readonly #editor: Editor;
  readonly #cache = new Map<string, NodeCache>();

  constructor(editor: Editor) {
    this.#editor = editor;
  }

  /** The selected nodes (document order is the outliner's; selection order here, primary last). */
  nodes(): ReadonlySceneNode[] {
    return this.#editor.selection.flatMap((id) => this.#editor.node(id) ?? []);
  }

  groups(): ChannelGroup[] {
    return this.nodes().map((node) => ({
      nodeId: node.id,
      name: node.name,
      curves: nodeCurves(node),
    }));
  }

  /** Every curve of the selected nodes (hidden ones included). */
  curves(): ShownCurve[] {
    return this.nodes().flatMap((node) => this.#node(node).curves);
  }

  /** Samples one node's curves over [frame0, frame1] at about `count` frames (plus its key frames). */
  sampleVisible(
    node: ReadonlySceneNode,
    frame0: number,
    frame1: number,
    count: number,
  ): NodeSamples {
    const cache = this.#node(node);
    const keyFrames = node.keys.map((k) => k.frame);
    const frames = sampleFrames(frame0, frame1, count, keyFrames);
    return sampleNodeCurves(
      node,
      this.#editor.scene.interpolation,
      frames,
      cache.tracks,
      cache.anchors,
    );
  }

  /** Drops caches of nodes no longer in the document (call after a document change). */
  prune(): void {
    for (const id of this.#cache.keys())
      if (this.#editor.node(id) === undefined) this.#cache.delete(id);
  }

  #node(node: ReadonlySceneNode): NodeCache {
    const scene = this.#editor.scene;
    const cached = this.#cache.get(node.id);
    if (
      cached !== undefined &&
      cached.keys === node.keys &&
      cached.interpolation === scene.interpolation &&
      cached.endFrame === scene.endFrame
    ) {
      return cached;
    }
    const tracks = buildNodeTracks(node);
    const anchors = rotationAnchors(node, scene.interpolation, tracks);
    const lastKey = node.keys[node.keys.length - 1]?.frame ?? 0;
    const span = Math.max(scene.endFrame, lastKey, 1);
    const frames = sampleFrames(
      0,
      span,
      Math.min(MAX_FULL_SAMPLES, span * FULL_SAMPLES_PER_FRAME),
      node.keys.map((k) => k.frame),
    );
    const full = sampleNodeCurves(node, scene.interpolation, frames, tracks, anchors);
    const curves = nodeCurves(node).map((curve): ShownCurve => {
      const values = full.values[curve.channel]?.[curve.component] ?? new Float64Array(0);
      let min = Number.POSITIVE_INFINITY;
      let max = Number.NEGATIVE_INFINITY;
      for (const v of values) {
        if (v < min) min = v;
        if (v > max) max = v;
      }
      const keys = channelKeyFrames(node, curve.channel).map((frame): CurveKey => {
        const value = keyValue(node, curve, frame, anchors);
        const handles = keyHandleOffsets(node, curve.channel, frame, curve.component);
        return handles === undefined ? { frame, value } : { frame, value, handles };
      });
      for (const key of keys) {
        if (key.value < min) min = key.value;
        if (key.value > max) max = key.value;
      }
      return {
        ...curve,
        id: curveKey(curve),
        color: curveColor(curve.channel, curve.component),
        keys,
        min,
        max,
      };
    });
    const entry: NodeCache = {
      keys: node.keys,
      interpolation: scene.interpolation,
      endFrame: scene.endFrame,
      tracks,
      anchors,
      full,
      curves,
    };
    this.#cache.set(node.id, entry);
    return entry;
  }
}

/** A key's value on its curve: the stored number, or for a slerped rotation its unwrapped anchor. */
function keyValue(
  node: ReadonlySceneNode,
  curve: GraphCurveId,
  frame: number,
  anchors: Map<number, Float64Array>,
): number {
  const key = node.keys.find((k) => k.frame === frame);
  if (key === undefined) return 0;
  if (curve.channel === 'intensity') return key.intensity ?? 0;
  if (curve.channel === 'rotation' && node.rotationMode !== 'euler') {
    return anchors.get(frame)?.[curve.component] ?? key.rotation?.[curve.component] ?? 0;
  }
  return key[curve.channel]?.[curve.component] ?? 0;
}

/** Normalize's mapping of one curve: display = (value − offset) × scale, into [−1, 1] (Blender's). */
export function normalizeMapping(curve: ShownCurve): { offset: number; scale: number } {
  const span = curve.max - curve.min;
  if (!(span > 1e-12)) return { offset: Number.isFinite(curve.min) ? curve.min : 0, scale: 1 };
  return { offset: (curve.max + curve.min) / 2, scale: 2 / span };
}
