// Playback sampling of many Tracks with a per-track segment cache: the
// kernel behind compileScene.
//
// Why not call src/anim's sampleTrack per track? It is correct and O(1) for
// sequential playback, but each call re-reads the track's times and values
// (three scattered arrays per channel, ~10 MB for 1000 nodes × 100 keys) and
// slerp recomputes the interval's angle (4 sqrt + atan2) on every sample.
// Here each track keeps, in one contiguous Float64Array shared by the bank,
// what depends only on its current interval: the interval's bounds, the four
// Catmull-Rom / linear neighbour values, or the two quaternions with their
// angle and norms. A sample inside the cached interval touches only that
// block; leaving it costs a look-up and a refill — once per key during
// playback. The look-up tries the neighbouring region first (playback), else
// `locateKey`: the track's bucket index (src/anim builds one for tracks of 64
// keys or more), so random scrubbing costs O(1) expected per track rather
// than a binary search's O(log K) cache misses; a binary search for smaller
// tracks. (STYLE: "precompute what depends only on the interval when the
// interval changes".)
//
// Linear and Catmull-Rom use sampleTrack's formulas (src/anim/sample.ts:
// lerp v1 + (v2 − v1)·t, uniform Catmull-Rom weights, end keys duplicated).
// Slerp takes the shorter arc with the angle from Kahan's formula
//   θ/2 = atan2(‖ |b|a − |a|b ‖, ‖ |b|a + |a|b ‖)
// (W. Kahan, "How Futile are Mindless Assessments of Roundoff in
// Floating-Point Computation?", 2006, §12), accurate at every angle; only the
// t-dependent sines are evaluated per sample. Keys are copied exactly, as
// sampleTrack does. So results agree with sampleTrack — hence evaluateScene —
// to rounding (~1e-15; tests/unit/scene/compile.test.ts checks 1e-12), not
// necessarily bit for bit: src/anim is free to change its own rounding.
//
// Regions of a track with K keys: r = −1 is (−∞, times[0]) holding key 0;
// r in 0..K−2 is [times[r], times[r+1]); r = K−1 is [times[K−1], +∞) holding
// the last key — exactly `bracket`'s (and `locateKey`'s) answer for a time.

import { locateKey, type Track } from '../../anim/index.ts';
import type { Interpolation } from '../model/types.ts';

/** c[to ..] = values[from ..], n numbers (no subarray views: this runs once per key passed). */
function copy(c: Float64Array, to: number, values: Float64Array, from: number, n: number): void {
  for (let k = 0; k < n; k++) c[to + k] = values[from + k];
}

/**
 * The region of `track` holding `time`: a neighbour of `previous` when
 * playback has just crossed into it, forwards or backwards (the common case,
 * O(1)), else `locateKey` (the track's index, or a binary search).
 */
function locate(track: Track, previous: number, time: number): number {
  const times = track.times;
  const last = times.length - 1;
  const next = previous + 1;
  if (
    next >= 0 &&
    next <= last &&
    time >= times[next] &&
    (next === last || time < times[next + 1])
  ) {
    return next;
  }
  const before = previous - 1;
  if (
    before >= -1 &&
    before < last &&
    time < times[previous] &&
    (before < 0 || time >= times[before])
  ) {
    return before;
  }
  return locateKey(track, time);
}

// Cache slots shared by both banks: the region's bounds t0 ≤ time < t1 and
// whether it holds a key (1: before the first / at or after the last key).
const T0 = 0;
const T1 = 1;
const HELD = 2;

/** Vector channels (translation, scale, colour, intensity): linear or Catmull-Rom per component. */
export class VectorBank {
  readonly #tracks: readonly Track[];
  readonly #stride: number;
  /** Numbers per track in #cache: t0, t1, held, then p0, p1, p2, p3 (stride each). */
  readonly #width: number;
  readonly #cache: Float64Array;
  readonly #region: Int32Array;

  constructor(tracks: readonly Track[], stride: number) {
    for (const track of tracks) {
      if (track.stride !== stride) {
        throw new RangeError(`VectorBank: stride ${track.stride} is not ${stride}`);
      }
    }
    this.#tracks = tracks;
    this.#stride = stride;
    this.#width = 3 + 4 * stride;
    // NaN bounds: the first sample of every track misses and loads its region.
    this.#cache = new Float64Array(tracks.length * this.#width).fill(Number.NaN);
    this.#region = new Int32Array(tracks.length).fill(-2);
  }

  #load(j: number, time: number): void {
    const track = this.#tracks[j];
    const { times, values } = track;
    const s = this.#stride;
    const c = this.#cache;
    const base = j * this.#width;
    const last = times.length - 1;
    const r = locate(track, this.#region[j], time);
    this.#region[j] = r;
    c[base + T0] = r < 0 ? -Infinity : times[r];
    c[base + T1] = r >= last ? Infinity : times[r + 1];
    const p1 = base + 3 + s;
    if (r < 0 || r >= last) {
      c[base + HELD] = 1;
      copy(c, p1, values, r < 0 ? 0 : last * s, s);
      return;
    }
    c[base + HELD] = 0;
    // Catmull-Rom's outer neighbours, duplicated at the ends (sampleTrack's rule).
    const o1 = r * s;
    const o2 = o1 + s;
    const o0 = r === 0 ? o1 : o1 - s;
    const o3 = r + 1 === last ? o2 : o2 + s;
    copy(c, base + 3, values, o0, s);
    copy(c, p1, values, o1, s);
    copy(c, p1 + s, values, o2, s);
    copy(c, p1 + 2 * s, values, o3, s);
  }

  /**
   * Writes every track's value at `time` (finite): track j to
   * out[offset + j·outStride ..] (stride numbers).
   */
  sampleAll(
    time: number,
    mode: Interpolation,
    out: Float64Array,
    offset: number,
    outStride: number,
  ): void {
    const c = this.#cache;
    const s = this.#stride;
    const width = this.#width;
    const count = this.#tracks.length;
    const linear = mode === 'linear';
    for (let j = 0, base = 0, o = offset; j < count; j++, base += width, o += outStride) {
      if (!(time >= c[base + T0] && time < c[base + T1])) this.#load(j, time);
      const t0 = c[base + T0];
      const p0 = base + 3;
      const p1 = p0 + s;
      const p2 = p1 + s;
      const p3 = p2 + s;
      if (c[base + HELD] === 1 || time === t0) {
        for (let k = 0; k < s; k++) out[o + k] = c[p1 + k];
        continue;
      }
      const t = (time - t0) / (c[base + T1] - t0);
      if (linear) {
        for (let k = 0; k < s; k++) {
          const v1 = c[p1 + k];
          out[o + k] = v1 + (c[p2 + k] - v1) * t;
        }
        continue;
      }
      // Uniform Catmull-Rom weights (src/anim/catmull-rom.ts), once for all components.
      const t2 = t * t;
      const t3 = t2 * t;
      const u = 1 - t;
      const w0 = -0.5 * t * u * u;
      const w1 = 1 - 2.5 * t2 + 1.5 * t3;
      const w2 = 0.5 * (t + 4 * t2 - 3 * t3);
      const w3 = -0.5 * t2 * u;
      for (let k = 0; k < s; k++) {
        out[o + k] = w0 * c[p0 + k] + w1 * c[p1 + k] + w2 * c[p2 + k] + w3 * c[p3 + k];
      }
    }
  }
}

// Rotation cache layout per track after T0, T1, HELD: a xyzw, b xyzw (b on a's
// hemisphere), theta (rad), invSin = 1 / sin theta, |a|, |b|, a = ±b flag.
const R_A = 3;
const R_B = 7;
const R_THETA = 11;
const R_INV_SIN = 12;
const R_NA = 13;
const R_NB = 14;
const R_SAME = 15;
const R_WIDTH = 16;

/** Rotation channels: quaternion tracks (stride 4) slerped along the shorter arc. */
export class RotationBank {
  readonly #tracks: readonly Track[];
  readonly #cache: Float64Array;
  readonly #region: Int32Array;

  constructor(tracks: readonly Track[]) {
    for (const track of tracks) {
      if (track.stride !== 4) throw new RangeError(`RotationBank: stride ${track.stride} is not 4`);
    }
    this.#tracks = tracks;
    this.#cache = new Float64Array(tracks.length * R_WIDTH).fill(Number.NaN);
    this.#region = new Int32Array(tracks.length).fill(-2);
  }

  #load(j: number, time: number): void {
    const track = this.#tracks[j];
    const { times, values } = track;
    const c = this.#cache;
    const base = j * R_WIDTH;
    const last = times.length - 1;
    const r = locate(track, this.#region[j], time);
    this.#region[j] = r;
    c[base + T0] = r < 0 ? -Infinity : times[r];
    c[base + T1] = r >= last ? Infinity : times[r + 1];
    if (r < 0 || r >= last) {
      c[base + HELD] = 1;
      copy(c, base + R_A, values, r < 0 ? 0 : last * 4, 4);
      return;
    }
    c[base + HELD] = 0;
    // Everything of the slerp that does not depend on t (Kahan's angle, norms).
    const o1 = r * 4;
    const ax = values[o1];
    const ay = values[o1 + 1];
    const az = values[o1 + 2];
    const aw = values[o1 + 3];
    let bx = values[o1 + 4];
    let by = values[o1 + 5];
    let bz = values[o1 + 6];
    let bw = values[o1 + 7];
    const na2 = ax * ax + ay * ay + az * az + aw * aw;
    const nb2 = bx * bx + by * by + bz * bz + bw * bw;
    if (ax * bx + ay * by + az * bz + aw * bw < 0) {
      bx = -bx;
      by = -by;
      bz = -bz;
      bw = -bw;
    }
    const na = Math.sqrt(na2);
    const nb = Math.sqrt(nb2);
    const ux = nb * ax - na * bx;
    const uy = nb * ay - na * by;
    const uz = nb * az - na * bz;
    const uw = nb * aw - na * bw;
    const vx = nb * ax + na * bx;
    const vy = nb * ay + na * by;
    const vz = nb * az + na * bz;
    const vw = nb * aw + na * bw;
    const u2 = ux * ux + uy * uy + uz * uz + uw * uw;
    const v2 = vx * vx + vy * vy + vz * vz + vw * vw;
    c[base + R_A] = ax;
    c[base + R_A + 1] = ay;
    c[base + R_A + 2] = az;
    c[base + R_A + 3] = aw;
    c[base + R_B] = bx;
    c[base + R_B + 1] = by;
    c[base + R_B + 2] = bz;
    c[base + R_B + 3] = bw;
    c[base + R_NA] = na;
    c[base + R_NB] = nb;
    // a = ±b to within 1e-150: the result is a normalised (and u2·v2 cannot underflow).
    c[base + R_SAME] = u2 < 1e-300 ? 1 : 0;
    c[base + R_THETA] = 2 * Math.atan2(Math.sqrt(u2), Math.sqrt(v2));
    c[base + R_INV_SIN] = (u2 + v2) / (2 * Math.sqrt(u2 * v2));
  }

  /** Writes every track's unit quaternion at `time` (finite): track j to out[offset + j·outStride ..]. */
  sampleAll(time: number, out: Float64Array, offset: number, outStride: number): void {
    const c = this.#cache;
    const count = this.#tracks.length;
    for (let j = 0, base = 0, o = offset; j < count; j++, base += R_WIDTH, o += outStride) {
      if (!(time >= c[base + T0] && time < c[base + T1])) this.#load(j, time);
      const t0 = c[base + T0];
      const a = base + R_A;
      if (c[base + HELD] === 1 || time === t0) {
        out[o] = c[a];
        out[o + 1] = c[a + 1];
        out[o + 2] = c[a + 2];
        out[o + 3] = c[a + 3];
        continue;
      }
      const b = base + R_B;
      const t = (time - t0) / (c[base + T1] - t0);
      // Exact ends (t = 0, t = 1) and a = ±b scale one quaternion; otherwise the arc.
      let k: number;
      let from: number;
      if (t === 0 || (t !== 1 && c[base + R_SAME] === 1)) {
        k = 1 / c[base + R_NA];
        from = a;
      } else if (t === 1) {
        k = 1 / c[base + R_NB];
        from = b;
      } else {
        const theta = c[base + R_THETA];
        const invSin = c[base + R_INV_SIN];
        const s0 = (Math.sin((1 - t) * theta) * invSin) / c[base + R_NA];
        const s1 = (Math.sin(t * theta) * invSin) / c[base + R_NB];
        out[o] = s0 * c[a] + s1 * c[b];
        out[o + 1] = s0 * c[a + 1] + s1 * c[b + 1];
        out[o + 2] = s0 * c[a + 2] + s1 * c[b + 2];
        out[o + 3] = s0 * c[a + 3] + s1 * c[b + 3];
        continue;
      }
      out[o] = c[from] * k;
      out[o + 1] = c[from + 1] * k;
      out[o + 2] = c[from + 2] * k;
      out[o + 3] = c[from + 3] * k;
    }
  }
}
