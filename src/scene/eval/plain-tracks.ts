// The common node, built fast: every key carries every channel of the node
// and none has per-key curves (what "Keyframe it" makes). Its tracks are the
// ones tracks.ts builds for any node, number for number, but made in one pass
// over the keys with one `times` array and key index shared by all of them.
//
// Incremental, given the node's previous plain build (key lists are
// replaced, never edited in place, and an edit reuses every Key object and
// value array it did not touch: src/editor/commands/key-table.ts):
// - retimed: the same number of keys, each the previous key or one holding
//   the very same value objects at another frame (a move that keeps the
//   keys' order, and its undo): the previous value arrays are shared, only
//   the times are new;
// - otherwise the numbers of every key object both lists hold are copied
//   from the previous arrays, and only new key objects are read (and their
//   quaternions computed).
// Measured in the browser on the 1000-node × 100-key bench scene after a
// move of 10 200 keys: reading every key ~60 ms a recompile, copying ~35 ms,
// the retimed path 4–12 ms.

import {
  adoptTrack,
  alignQuatHemispheres,
  buildKeyIndex,
  eulerToQuat,
  retimeTrack,
} from '../../anim/index.ts';
import type { ReadonlyKey, ReadonlySceneNode } from '../model/readonly.ts';
import type { RotationMode } from '../model/types.ts';
import type { NodeTracks } from './tracks.ts';

/** A plain build: the tracks, and the rotation keys' quaternions before hemisphere alignment. */
export interface PlainTracks {
  readonly keys: readonly ReadonlyKey[];
  readonly type: ReadonlySceneNode['type'];
  readonly rotationMode: RotationMode | undefined;
  readonly tracks: NodeTracks;
  /** eulerToQuat of each key's rotation, unaligned (alignment depends on the neighbours). */
  readonly quaternions: Float64Array;
}

/**
 * Numbers per chunk of the builds' arrays. In Chromium a typed array's own
 * backing store costs 6–30 µs (measured: 1000 `new Float64Array` take
 * 6–30 ms, 1000 views of one buffer 0.8 ms), which made a 1000-node
 * recompile mostly allocation; so the builds take views of shared chunks. A
 * chunk lives while any track built in it does: 64 KiB keeps what an edited
 * node leaves behind in a chunk small.
 */
const CHUNK = 8192;

/** Zeroed typed arrays handed out as views of shared chunks (see CHUNK). */
class Chunks<T extends Float64Array | Int32Array> {
  readonly #make: (length: number) => T;
  #chunk: T;
  #used = 0;

  constructor(make: (length: number) => T) {
    this.#make = make;
    this.#chunk = make(CHUNK);
  }

  /** `n` zeroed numbers: a view of the current chunk, or of a new one (its own buffer when n > CHUNK). */
  take(n: number): T {
    if (n > CHUNK) return this.#make(n);
    if (this.#used + n > CHUNK) {
      this.#chunk = this.#make(CHUNK);
      this.#used = 0;
    }
    const view = this.#chunk.subarray(this.#used, this.#used + n) as T;
    this.#used += n;
    return view;
  }
}

const floats = new Chunks((n) => new Float64Array(n));
/** Key index tables (src/anim buildKeyIndex). */
const ints = new Chunks((n) => new Int32Array(n));
const allocate = (n: number) => floats.take(n);
const allocateInt32 = (n: number) => ints.take(n);

const NO_KEYS: readonly ReadonlyKey[] = [];
const NO_TIMES = new Float64Array(0);
const eulerScratch = new Float64Array(3);
const quatScratch = new Float64Array(4);

/** One build's arrays (views of one allocation); null where the node has no such channel. */
interface Arrays {
  times: Float64Array;
  translation: Float64Array;
  /** Euler rotation mode only: the keyed angles. */
  angles: Float64Array | null;
  /** Unaligned (PlainTracks.quaternions). */
  quaternions: Float64Array;
  scale: Float64Array;
  color: Float64Array | null;
  intensity: Float64Array | null;
}

function allocateArrays(count: number, euler: boolean, light: boolean): Arrays {
  const per = 1 + 3 + (euler ? 3 : 0) + 4 + 3 + (light ? 4 : 0);
  const buffer = allocate(count * per);
  let at = 0;
  const take = (n: number) => {
    const view = buffer.subarray(at, at + n * count);
    at += n * count;
    return view;
  };
  return {
    times: take(1),
    translation: take(3),
    angles: euler ? take(3) : null,
    quaternions: take(4),
    scale: take(3),
    color: light ? take(3) : null,
    intensity: light ? take(1) : null,
  };
}

/**
 * The node's tracks when it is plain (see the header), else null. With
 * `previous` (an earlier plain build of a node of the same type and rotation
 * mode), its numbers are reused for the keys both share.
 *
 * The loop itself touches only the key lists and typed arrays; reading a
 * key object is readKey's job.
 */
export function plainNodeTracks(
  node: ReadonlySceneNode,
  previous: PlainTracks | null,
): PlainTracks | null {
  const keys = node.keys;
  const count = keys.length;
  if (count === 0) return null;
  const light = node.type === 'light';
  const euler = node.rotationMode === 'euler';
  const old =
    previous !== null && previous.type === node.type && previous.rotationMode === node.rotationMode
      ? previous
      : null;
  if (old !== null) {
    const retimed = retimedTracks(node, old);
    if (retimed !== null) return retimed;
  }
  const a = allocateArrays(count, euler, light);
  // Locals only in the loop: no property load whose map could change under it.
  const oldKeys = old === null ? NO_KEYS : old.keys;
  const oldTimes = old === null ? NO_TIMES : old.tracks.translation.times;
  let j = 0;
  let k = 0;
  while (k < count) {
    if (j < oldKeys.length) {
      // Skip the previous keys before this one (deleted or moved away): by
      // frame, read from the old times, not from the old key objects.
      if (oldKeys[j] !== keys[k]) {
        const frame = keys[k].frame;
        while (j < oldKeys.length && oldTimes[j] < frame) j++;
      }
      // A run of keys the previous build has too: copied, array by array.
      let n = 0;
      while (k + n < count && j + n < oldKeys.length && oldKeys[j + n] === keys[k + n]) n++;
      if (n > 0) {
        copyKeys(old!, a, j, k, n);
        j += n;
        k += n;
        continue;
      }
    }
    if (!readKey(keys[k], k, a)) return null;
    k++;
  }
  const times = a.times;
  const index = buildKeyIndex(times, allocateInt32);
  const translation = adoptTrack(times, a.translation, 3, index);
  const aligned = allocate(count * 4);
  aligned.set(a.quaternions);
  alignQuatHemispheres(aligned);
  const tracks: NodeTracks = {
    translation,
    rotation: adoptTrack(times, aligned, 4, index),
    scale: adoptTrack(times, a.scale, 3, index),
  };
  if (a.color !== null && a.intensity !== null) {
    tracks.color = adoptTrack(times, a.color, 3, index);
    tracks.intensity = adoptTrack(times, a.intensity, 1, index);
  }
  if (a.angles !== null) tracks.eulerRotation = adoptTrack(times, a.angles, 3, index);
  const quaternions = a.quaternions;
  return { keys, type: node.type, rotationMode: node.rotationMode, tracks, quaternions };
}

/**
 * The previous build at the node's new frames, when its keys are, position
 * by position, the previous keys or keys with the very same values at
 * another frame (what a retime that keeps the keys' order makes, and its
 * undo brings back): its value arrays shared, only the times new. Else null.
 */
function retimedTracks(node: ReadonlySceneNode, old: PlainTracks): PlainTracks | null {
  const keys = node.keys;
  const oldKeys = old.keys;
  const count = keys.length;
  if (oldKeys.length !== count) return null;
  const light = node.type === 'light';
  const oldTimes = old.tracks.translation.times;
  const times = allocate(count);
  for (let k = 0; k < count; k++) {
    const key = keys[k];
    const was = oldKeys[k];
    if (key === was) {
      times[k] = oldTimes[k];
    } else if (sameValues(key, was, light)) {
      times[k] = key.frame;
    } else return null;
  }
  const index = buildKeyIndex(times, allocateInt32);
  const previous = old.tracks;
  const tracks: NodeTracks = {
    translation: retimeTrack(previous.translation, times, index),
    rotation: retimeTrack(previous.rotation, times, index),
    scale: retimeTrack(previous.scale, times, index),
  };
  if (previous.color !== undefined && previous.intensity !== undefined) {
    tracks.color = retimeTrack(previous.color, times, index);
    tracks.intensity = retimeTrack(previous.intensity, times, index);
  }
  if (previous.eulerRotation !== undefined) {
    tracks.eulerRotation = retimeTrack(previous.eulerRotation, times, index);
  }
  return { ...old, keys, tracks };
}

/** Whether `key` holds exactly `was`'s values (the same objects) and no curves: `was` is a plain key. */
function sameValues(key: ReadonlyKey, was: ReadonlyKey, light: boolean): boolean {
  return (
    key.curves === undefined &&
    key.translation === was.translation &&
    key.rotation === was.rotation &&
    key.scale === was.scale &&
    (!light || (key.color === was.color && key.intensity === was.intensity))
  );
}

/** Keys j … j + n − 1 of the previous build into slots k … of `a`. */
function copyKeys(old: PlainTracks, a: Arrays, j: number, k: number, n: number): void {
  const tracks = old.tracks;
  copyRun(tracks.translation.times, a.times, j, k, n, 1);
  copyRun(tracks.translation.values, a.translation, j, k, n, 3);
  copyRun(tracks.scale.values, a.scale, j, k, n, 3);
  copyRun(old.quaternions, a.quaternions, j, k, n, 4);
  if (a.angles !== null) copyRun(tracks.eulerRotation!.values, a.angles, j, k, n, 3);
  if (a.color !== null && a.intensity !== null) {
    copyRun(tracks.color!.values, a.color, j, k, n, 3);
    copyRun(tracks.intensity!.values, a.intensity, j, k, n, 1);
  }
}

/** Key object `key` into slot k of `a`; false when it is not plain (curves, a channel missing). */
function readKey(key: ReadonlyKey, k: number, a: Arrays): boolean {
  // Named loads: a keyed `key[channel]` is megamorphic.
  if (key.curves !== undefined) return false;
  const t = key.translation;
  const r = key.rotation;
  const s = key.scale;
  if (t === undefined || r === undefined || s === undefined) return false;
  a.times[k] = key.frame;
  set3(a.translation, k, t);
  set3(a.scale, k, s);
  if (a.angles !== null) set3(a.angles, k, r);
  eulerScratch[0] = r[0];
  eulerScratch[1] = r[1];
  eulerScratch[2] = r[2];
  eulerToQuat(eulerScratch, quatScratch);
  for (let c = 0; c < 4; c++) a.quaternions[k * 4 + c] = quatScratch[c];
  if (a.color !== null && a.intensity !== null) {
    const c = key.color;
    const i = key.intensity;
    if (c === undefined || i === undefined) return false;
    set3(a.color, k, c);
    a.intensity[k] = i;
  }
  return true;
}

/** Keys j … j + n − 1 of `from` (stride numbers each) into keys k … of `to`. */
function copyRun(
  from: Float64Array,
  to: Float64Array,
  j: number,
  k: number,
  n: number,
  stride: number,
): void {
  const a = j * stride;
  const b = k * stride;
  const length = n * stride;
  for (let i = 0; i < length; i++) to[b + i] = from[a + i];
}

function set3(to: Float64Array, k: number, value: readonly number[]): void {
  to[k * 3] = value[0];
  to[k * 3 + 1] = value[1];
  to[k * 3 + 2] = value[2];
}
