// The per-frame sampler for playback: THE hot path.
//
// compileScene builds every channel's Track once (src/anim; each track keeps
// its own cursor, so sequential playback finds its interval in O(1) and a
// scrub in O(log K)) and keeps them in flat arrays indexed like nodeIds.
// sample() is one tight loop over those arrays writing into a caller-owned
// Float64Array: no Map, no closure, no allocation once a buffer exists.
//
// The result is a SNAPSHOT of the document: it does not see later edits, so
// recompile after any change to keys or to the tree. Values are exactly
// those of evaluateScene (same tracks, same sampling); only the Euler angles,
// which evaluateScene adds, are absent.

import { sampleTrack, type Track } from '../anim/index.ts';
import { buildNodeTracks } from './tracks.ts';
import { walkNodes } from './tree.ts';
import type { Interpolation, Scene } from './types.ts';

/** Numbers per node in sample()'s buffer: tx ty tz, qx qy qz qw, sx sy sz. */
export const POSE_STRIDE = 10;
/** Numbers per light in sampleLights()'s buffer: r g b intensity. */
export const LIGHT_STRIDE = 4;

export interface CompiledScene {
  /** Node ids, depth-first pre-order, root first (walkNodes order); node i is at offset i × POSE_STRIDE. */
  readonly nodeIds: readonly string[];
  /** Index in nodeIds of each node's parent; -1 for the root. A parent always comes before its children. */
  readonly parentIndices: Int32Array;
  /** The light nodes' ids, in nodeIds order; light j is at offset j × LIGHT_STRIDE in sampleLights(). */
  readonly lightIds: readonly string[];
  /** Index in nodeIds of each light. */
  readonly lightNodeIndices: Int32Array;
  /**
   * Writes every node's local pose at `frame` — translation, unit quaternion
   * [x, y, z, w], scale — into `out` (length >= nodeIds.length × POSE_STRIDE)
   * and returns it. Without `out`, an internal buffer allocated on first use
   * is reused and overwritten by the next such call.
   */
  sample(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array;
  /** Writes every light's colour and intensity at `frame`, like sample(). */
  sampleLights(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array;
}

function checkFrame(frame: number): void {
  if (!Number.isFinite(frame)) throw new RangeError(`Frame must be a finite number, got ${frame}`);
}

function checkBuffer(out: Float64Array, length: number, what: string): void {
  if (out.length < length) {
    throw new RangeError(`${what} buffer needs ${length} numbers, got ${out.length}`);
  }
}

class CompiledSceneImpl implements CompiledScene {
  readonly nodeIds: string[] = [];
  readonly parentIndices: Int32Array;
  readonly lightIds: string[] = [];
  readonly lightNodeIndices: Int32Array;
  readonly #translation: Track[] = [];
  readonly #rotation: Track[] = [];
  readonly #scale: Track[] = [];
  readonly #color: Track[] = [];
  readonly #intensity: Track[] = [];
  #poseBuffer: Float64Array | undefined;
  #lightBuffer: Float64Array | undefined;

  constructor(scene: Scene) {
    const nodes = walkNodes(scene);
    const indexById = new Map<string, number>();
    this.parentIndices = new Int32Array(nodes.length).fill(-1);
    const lightIndices: number[] = [];
    nodes.forEach((node, i) => {
      indexById.set(node.id, i);
      this.nodeIds.push(node.id);
      const tracks = buildNodeTracks(node);
      this.#translation.push(tracks.translation);
      this.#rotation.push(tracks.rotation);
      this.#scale.push(tracks.scale);
      if (tracks.color !== undefined && tracks.intensity !== undefined) {
        this.lightIds.push(node.id);
        lightIndices.push(i);
        this.#color.push(tracks.color);
        this.#intensity.push(tracks.intensity);
      }
    });
    // Pre-order: a parent is indexed before its children are visited here.
    for (const node of nodes) {
      const parent = indexById.get(node.id)!;
      for (const child of node.children) this.parentIndices[indexById.get(child.id)!] = parent;
    }
    this.lightNodeIndices = Int32Array.from(lightIndices);
  }

  sample(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    checkFrame(frame);
    const count = this.nodeIds.length;
    if (out === undefined) this.#poseBuffer ??= new Float64Array(count * POSE_STRIDE);
    const buf = out ?? this.#poseBuffer!;
    checkBuffer(buf, count * POSE_STRIDE, 'Pose');
    const translation = this.#translation;
    const rotation = this.#rotation;
    const scale = this.#scale;
    for (let i = 0, o = 0; i < count; i++, o += POSE_STRIDE) {
      sampleTrack(translation[i], frame, interpolation, buf, o);
      sampleTrack(rotation[i], frame, 'slerp', buf, o + 3);
      sampleTrack(scale[i], frame, interpolation, buf, o + 7);
    }
    return buf;
  }

  sampleLights(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    checkFrame(frame);
    const count = this.lightIds.length;
    if (out === undefined) this.#lightBuffer ??= new Float64Array(count * LIGHT_STRIDE);
    const buf = out ?? this.#lightBuffer!;
    checkBuffer(buf, count * LIGHT_STRIDE, 'Light');
    const color = this.#color;
    const intensity = this.#intensity;
    for (let j = 0, o = 0; j < count; j++, o += LIGHT_STRIDE) {
      sampleTrack(color[j], frame, interpolation, buf, o);
      sampleTrack(intensity[j], frame, interpolation, buf, o + 3);
    }
    return buf;
  }
}

/** Compiles `scene` into a sampler (a snapshot: recompile after edits). */
export function compileScene(scene: Scene): CompiledScene {
  return new CompiledSceneImpl(scene);
}
