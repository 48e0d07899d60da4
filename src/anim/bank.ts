// A bank of tracks sampled together at one time: the kernel behind
// compileScene's playback (one bank per channel of the scene's nodes).
//
// Why not sampleTrack per track? Each call would re-read the track's times
// and values (three scattered arrays per channel, ~10 MB for 1000 nodes × 100
// keys). Here each track keeps, in one contiguous Float64Array shared by the
// bank, what depends only on its current region (interval.ts): the region's
// bounds, the four neighbour key values (copies), and the mode's prepared
// constants (interpolant.ts; slerp's angle and scale factors). A sample
// inside the cached region touches only that block; leaving it costs
// `seekRegion` and a refill — once per key during playback, O(1) per track
// when scrubbing tracks of 64 keys or more. Same cursor, same look-up, same
// kernels as sampleTrack on the same numbers, so both agree bit for bit.
//
// Per-interval modes (`track.modes`, modes.ts): a bank holding any such
// track resolves each region's own mode when it loads the region (the
// slot's MODE: a modes.ts code) and copies a Bezier interval's control
// points (`track.bezier`) in as its prepared constants; a bank without any
// runs the call's mode for every track, as before.

import { cubicBezierEase } from './easing.ts';
import {
  checkMode,
  interpolateSegment,
  preparedLength,
  prepareSegment,
  spacingAfter,
  spacingBefore,
} from './interpolant.ts';
import { seekRegion } from './interval.ts';
import { type IntervalMode, MODE_CODES, MODE_OF_CODE } from './modes.ts';
import type { Track } from './track.ts';
import type { InterpolationMode, NumberBuffer } from './types.ts';

// Slot layout per track: the region's bounds t0 ≤ time < t1, whether it holds
// a key (1: before the first / at or after the last key), the interval's
// easing (x1 y1 x2 y2, x1 = NaN for none), its mode (a modes.ts code, in
// banks with per-interval modes), then p0 p1 p2 p3 (stride numbers each),
// then the prepared constants.
const T0 = 0;
const T1 = 1;
const HELD = 2;
const EASE = 3;
const MODE = 7;
const P0 = 8;

/** Tracks of one stride, sampled at one time into one strided buffer. */
export class TrackBank {
  readonly #tracks: readonly Track[];
  readonly #stride: number;
  /** Largest prepared length any mode needs for this stride. */
  readonly #preparedMax: number;
  /** Numbers per track in #cache. */
  readonly #width: number;
  readonly #cache: Float64Array;
  /** Each track's cursor: its region, as `seekRegion` numbers them. */
  readonly #region: Int32Array;
  /** The mode the cached constants were prepared for. */
  #mode: InterpolationMode | undefined;
  /** Whether any track has per-interval modes (then each slot keeps its own). */
  readonly #mixed: boolean;

  /** RangeError when a track's stride is not `stride`. Keeps references to the tracks (read-only). */
  constructor(tracks: readonly Track[], stride: number) {
    for (const track of tracks) {
      if (track.stride !== stride) {
        throw new RangeError(`TrackBank: stride ${track.stride} is not ${stride}`);
      }
    }
    this.#tracks = tracks;
    this.#stride = stride;
    this.#mixed = tracks.some((track) => track.modes);
    const quaternions = (stride & 3) === 0 ? preparedLength('smooth', stride) : 0;
    const bezier = tracks.some((track) => track.bezier) ? preparedLength('bezier', stride) : 0;
    this.#preparedMax = Math.max(quaternions, bezier);
    this.#width = P0 + 4 * stride + this.#preparedMax;
    this.#cache = new Float64Array(tracks.length * this.#width);
    this.#region = new Int32Array(tracks.length);
    this.#invalidate();
  }

  /** Every track misses on its next sample (NaN bounds contain no time). */
  #invalidate(): void {
    const c = this.#cache;
    for (let base = 0; base < c.length; base += this.#width) {
      c[base + T0] = Number.NaN;
      c[base + T1] = Number.NaN;
    }
    this.#region.fill(-2);
  }

  /** Loads track j's region holding `time` into its slot (intervalChanged_). */
  #load(j: number, time: number, mode: InterpolationMode): void {
    const track = this.#tracks[j];
    const times = track.times;
    const values = track.values;
    const s = this.#stride;
    const c = this.#cache;
    const base = j * this.#width;
    const last = times.length - 1;
    const r = seekRegion(times, track.index, this.#region[j], time);
    this.#region[j] = r;
    c[base + T0] = r < 0 ? Number.NEGATIVE_INFINITY : times[r];
    c[base + T1] = r >= last ? Number.POSITIVE_INFINITY : times[r + 1];
    const p1 = base + P0 + s;
    if (r < 0 || r >= last) {
      c[base + HELD] = 1;
      copy(c, p1, values, r < 0 ? 0 : last * s, s);
      return;
    }
    c[base + HELD] = 0;
    const easing = track.easing;
    for (let k = 0; k < 4; k++) c[base + EASE + k] = easing ? easing[r * 4 + k] : Number.NaN;
    const o1 = r * s;
    const o2 = o1 + s;
    copy(c, base + P0, values, r === 0 ? o1 : o1 - s, s);
    copy(c, p1, values, o1, s);
    copy(c, p1 + s, values, o2, s);
    copy(c, p1 + 2 * s, values, r + 1 === last ? o2 : o2 + s, s);
    let own: IntervalMode = mode;
    if (this.#mixed) {
      const code = track.modes ? track.modes[r] : 0;
      if (code !== 0) own = MODE_OF_CODE[code];
      c[base + MODE] = MODE_CODES[own];
    }
    const at = p1 + 3 * s;
    if (own === 'bezier') {
      const length = preparedLength('bezier', s);
      copy(c, at, track.bezier as Float64Array, r * length, length);
      return;
    }
    const ratioIn = spacingBefore(times, r);
    const ratioOut = spacingAfter(times, r);
    prepareSegment(own, c, base + P0, p1, p1 + s, p1 + 2 * s, s, c, at, ratioIn, ratioOut);
  }

  /**
   * Writes every track's value at `time` (finite) in `mode`: track j to
   * out[offset + j·outStride …] (stride numbers). Throws as sampleTrack does
   * for a bad mode.
   */
  sampleAll(
    time: number,
    mode: InterpolationMode,
    out: NumberBuffer,
    offset: number,
    outStride: number,
  ): void {
    const s = this.#stride;
    if (mode !== this.#mode) {
      checkMode(mode, s, 'TrackBank');
      this.#mode = mode;
      this.#invalidate();
    }
    const c = this.#cache;
    const width = this.#width;
    const count = this.#tracks.length;
    const mixed = this.#mixed;
    for (let j = 0, base = 0, o = offset; j < count; j++, base += width, o += outStride) {
      if (!(time >= c[base + T0] && time < c[base + T1])) this.#load(j, time, mode);
      const t0 = c[base + T0];
      const p0 = base + P0;
      const p1 = p0 + s;
      if (c[base + HELD] === 1 || time === t0) {
        for (let k = 0; k < s; k++) out[o + k] = c[p1 + k];
        continue;
      }
      const p2 = p1 + s;
      const p3 = p2 + s;
      let t = (time - t0) / (c[base + T1] - t0);
      const x1 = c[base + EASE];
      if (!Number.isNaN(x1))
        t = cubicBezierEase(x1, c[base + EASE + 1], c[base + EASE + 2], c[base + EASE + 3], t);
      const own = mixed ? MODE_OF_CODE[c[base + MODE]] : mode;
      interpolateSegment(own, t, c, p0, p1, p2, p3, s, c, p3 + s, out, o);
    }
  }
}

/** c[to …] = values[from …], n numbers (no subarray views: this runs once per key passed). */
function copy(c: Float64Array, to: number, values: Float64Array, from: number, n: number): void {
  for (let k = 0; k < n; k++) c[to + k] = values[from + k];
}
