// The per-frame sampler for playback: THE hot path.
//
// compileScene builds every channel's Track once (src/anim createTrack,
// validated there) and hands them, in nodeIds order, to src/anim TrackBanks
// that keep each track's current interval in one contiguous block: O(1) per
// sample during playback, and when scrubbing too for tracks of 64 keys or
// more (src/anim's key index; O(log K) below). sample() runs one tight
// loop per channel bank, writing into a caller-owned Float64Array: no Map, no
// closure, no allocation once a buffer exists.
//
// The result is a SNAPSHOT of the document: it does not see later edits, so
// recompile after any change to keys or to the tree. Values are those of
// evaluateScene bit for bit (same tracks, same src/anim kernels); only the
// Euler angles, which evaluateScene adds, are absent.
//
// Nodes in Euler rotation mode: their angles are one more bank (stride 3,
// sampled with the scene's interpolation into a buffer kept here), converted
// by eulerToQuat into the pose buffer after the quaternion bank ran (which
// holds a constant placeholder for them).

import { createTrack, eulerToQuat, type Track, TrackBank } from '../../anim/index.ts';
import type { ReadonlyScene } from '../model/readonly.ts';
import { walkNodes } from '../model/tree.ts';
import type { Interpolation } from '../model/types.ts';
import type { TrackCache } from './track-cache.ts';
import { buildNodeTracks } from './tracks.ts';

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

function checkArgs(frame: number, interpolation: Interpolation): void {
  if (!Number.isFinite(frame)) throw new RangeError(`Frame must be a finite number, got ${frame}`);
  if (interpolation !== 'linear' && interpolation !== 'catmull-rom') {
    throw new TypeError(`Unknown interpolation '${String(interpolation)}'`);
  }
}

function checkBuffer(out: Float64Array, length: number, what: string): void {
  if (out.length < length) {
    throw new RangeError(`${what} buffer needs ${length} numbers, got ${out.length}`);
  }
}

/** What the quaternion bank samples for an Euler-mode node (overwritten after): one held key, no work. */
const EULER_PLACEHOLDER = createTrack([0], [0, 0, 0, 1], 4);

// Scratch for one Euler-mode node's angles and quaternion (no allocation per sample).
const eulerScratch = new Float64Array(3);
const quatScratch = new Float64Array(4);

class CompiledSceneImpl implements CompiledScene {
  readonly nodeIds: string[] = [];
  readonly parentIndices: Int32Array;
  readonly lightIds: string[] = [];
  readonly lightNodeIndices: Int32Array;
  readonly #translation: TrackBank;
  readonly #rotation: TrackBank;
  readonly #scale: TrackBank;
  readonly #color: TrackBank;
  readonly #intensity: TrackBank;
  /** Euler-mode nodes: their angle tracks' bank, their indices in nodeIds, and the sampled angles. */
  readonly #euler: TrackBank;
  readonly #eulerNodeIndices: Int32Array;
  readonly #eulerAngles: Float64Array;
  #poseBuffer: Float64Array | undefined;
  #lightBuffer: Float64Array | undefined;

  constructor(scene: ReadonlyScene, cache: TrackCache | undefined) {
    const nodes = walkNodes(scene);
    const indexById = new Map<string, number>();
    this.parentIndices = new Int32Array(nodes.length).fill(-1);
    const lightIndices: number[] = [];
    const translation: Track[] = [];
    const rotation: Track[] = [];
    const scale: Track[] = [];
    const color: Track[] = [];
    const intensity: Track[] = [];
    const euler: Track[] = [];
    const eulerIndices: number[] = [];
    nodes.forEach((node, i) => {
      indexById.set(node.id, i);
      this.nodeIds.push(node.id);
      const tracks = cache === undefined ? buildNodeTracks(node) : cache.tracks(node);
      translation.push(tracks.translation);
      if (tracks.eulerRotation !== undefined) {
        rotation.push(EULER_PLACEHOLDER);
        euler.push(tracks.eulerRotation);
        eulerIndices.push(i);
      } else rotation.push(tracks.rotation);
      scale.push(tracks.scale);
      if (tracks.color !== undefined && tracks.intensity !== undefined) {
        this.lightIds.push(node.id);
        lightIndices.push(i);
        color.push(tracks.color);
        intensity.push(tracks.intensity);
      }
    });
    this.#translation = new TrackBank(translation, 3);
    this.#rotation = new TrackBank(rotation, 4);
    this.#scale = new TrackBank(scale, 3);
    this.#color = new TrackBank(color, 3);
    this.#intensity = new TrackBank(intensity, 1);
    this.#euler = new TrackBank(euler, 3);
    this.#eulerNodeIndices = Int32Array.from(eulerIndices);
    this.#eulerAngles = new Float64Array(euler.length * 3);
    // Pre-order: a parent is indexed before its children are visited here.
    for (const node of nodes) {
      const parent = indexById.get(node.id)!;
      for (const child of node.children) this.parentIndices[indexById.get(child.id)!] = parent;
    }
    this.lightNodeIndices = Int32Array.from(lightIndices);
    cache?.keepOnly(this.nodeIds);
  }

  sample(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    checkArgs(frame, interpolation);
    const count = this.nodeIds.length;
    if (out === undefined) this.#poseBuffer ??= new Float64Array(count * POSE_STRIDE);
    const buf = out ?? this.#poseBuffer!;
    checkBuffer(buf, count * POSE_STRIDE, 'Pose');
    // Channel by channel: each bank streams through its own contiguous cache.
    this.#translation.sampleAll(frame, interpolation, buf, 0, POSE_STRIDE);
    this.#rotation.sampleAll(frame, 'slerp', buf, 3, POSE_STRIDE);
    this.#scale.sampleAll(frame, interpolation, buf, 7, POSE_STRIDE);
    if (this.#eulerNodeIndices.length > 0) this.#sampleEuler(frame, interpolation, buf);
    return buf;
  }

  /** Euler-mode nodes: their angles at `frame`, converted to quaternions into the pose buffer. */
  #sampleEuler(frame: number, interpolation: Interpolation, buf: Float64Array): void {
    const angles = this.#eulerAngles;
    const indices = this.#eulerNodeIndices;
    this.#euler.sampleAll(frame, interpolation, angles, 0, 3);
    for (let j = 0; j < indices.length; j++) {
      eulerScratch[0] = angles[3 * j];
      eulerScratch[1] = angles[3 * j + 1];
      eulerScratch[2] = angles[3 * j + 2];
      eulerToQuat(eulerScratch, quatScratch);
      const o = indices[j] * POSE_STRIDE + 3;
      for (let k = 0; k < 4; k++) buf[o + k] = quatScratch[k];
    }
  }

  sampleLights(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    checkArgs(frame, interpolation);
    const count = this.lightIds.length;
    if (out === undefined) this.#lightBuffer ??= new Float64Array(count * LIGHT_STRIDE);
    const buf = out ?? this.#lightBuffer!;
    checkBuffer(buf, count * LIGHT_STRIDE, 'Light');
    this.#color.sampleAll(frame, interpolation, buf, 0, LIGHT_STRIDE);
    this.#intensity.sampleAll(frame, interpolation, buf, 3, LIGHT_STRIDE);
    return buf;
  }
}

/**
 * Compiles `scene` into a sampler (a snapshot: recompile after edits).
 * `cache`: reuse the tracks of nodes whose key lists it has seen (TrackCache;
 * only for documents whose key lists are replaced, never edited in place).
 */
export function compileScene(scene: ReadonlyScene, cache?: TrackCache): CompiledScene {
  return new CompiledSceneImpl(scene, cache);
}
