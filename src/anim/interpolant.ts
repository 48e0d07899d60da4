// The interpolation kernels of src/anim and their ONE dispatch, after three.js's
// Interpolant / CubicInterpolant (src/math/Interpolant.js): a sampler finds
// the interval (interval.ts), calls `prepareSegment` when the interval changed
// (three.js's intervalChanged_: whatever depends only on the two keys and
// their neighbours) and `interpolateSegment` for every sample (three.js's
// interpolate_: only what depends on t). Both switch on the mode, once.
//
// A segment is described by offsets into one Float64Array `src` of key
// values: o1 and o2 are the keys at t = 0 and t = 1, o0 and o3 their outer
// neighbours (duplicated end keys: o0 = o1 on the first interval, o3 = o2 on
// the last), `stride` numbers each. sampleTrack passes the track's own
// `values`; TrackBank passes copies it keeps next to each other. The
// prepared constants live at `prepared[at …]`, `preparedLength(mode, stride)`
// numbers.
//
// Per mode (t ∈ (0, 1) is the segment's progress; the samplers copy the key
// itself at t = 0):
//   linear:      v1 + (v2 − v1)·t per component (constant stretches stay exact)
//   catmull-rom: uniform Catmull-Rom per component (catmull-rom.ts)
//   slerp:       slerpPrepare / slerpApply (slerp.ts) on each group of 4
//                (x, y, z, w) of the stride: shorter arc, unit result
//   smooth:      SQUAD (squad.ts) on each group of 4: C¹ through the keys
//   constant:    v1 (the key leaving the segment holds until the next key)
//   bezier:      per component, a cubic Bezier in (frame, value) space
//                (bezier.ts); its constants are the track's handle data for
//                the interval, which the samplers place at prepared[at …]
// An interval's easing (easing.ts) remaps t before any of them, and an
// interval's own mode (modes.ts, `track.modes`) replaces the sampler's.
// A new mode is one more kernel and one more case in each switch below.

import { BEZIER_PER_COMPONENT, bezierSegment } from './bezier.ts';
import { catmullRomSegment } from './catmull-rom.ts';
import type { IntervalMode } from './modes.ts';
import { SLERP_PREPARED_LENGTH, slerpApply, slerpPrepare } from './slerp.ts';
import { SQUAD_PREPARED_LENGTH, squadApply, squadPrepare } from './squad.ts';
import type { InterpolationMode, NumberBuffer } from './types.ts';

/**
 * Throws TypeError for a mode that is not an InterpolationMode and RangeError
 * for 'slerp' on a stride that is not a positive multiple of 4. `who` names
 * the caller in the message. Run once per call, before any sampling.
 */
export function checkMode(mode: InterpolationMode, stride: number, who: string): void {
  if (mode === 'slerp' || mode === 'smooth') {
    if ((stride & 3) !== 0 || stride === 0) {
      throw new RangeError(
        `${who}: '${mode}' needs a stride that is a multiple of 4, got ${stride}`,
      );
    }
  } else if (mode !== 'linear' && mode !== 'catmull-rom' && mode !== 'constant') {
    throw new TypeError(
      `${who}: unknown interpolation mode '${String(mode)}' (expected 'linear', 'catmull-rom', 'slerp', 'smooth' or 'constant')`,
    );
  }
}

/**
 * Numbers `prepareSegment` writes for a segment of `stride` numbers in
 * `mode`; throws as `checkMode` does for a bad mode or stride (cheaply enough
 * to run once per sample).
 */
export function preparedLength(mode: IntervalMode, stride: number): number {
  if (mode === 'linear' || mode === 'catmull-rom' || mode === 'constant') return 0;
  if (mode === 'bezier') return stride * BEZIER_PER_COMPONENT;
  if ((stride & 3) === 0 && stride !== 0) {
    if (mode === 'slerp') return (stride >> 2) * SLERP_PREPARED_LENGTH;
    if (mode === 'smooth') return (stride >> 2) * SQUAD_PREPARED_LENGTH;
  }
  checkMode(mode as InterpolationMode, stride, 'sampleTrack');
  return 0; // not reached: checkMode threw
}

/**
 * SQUAD's spacing ratio before interval i of `times` (squad.ts):
 * (f2 − f1)/(f1 − f0), 1 on the first interval (its end key is duplicated).
 */
export function spacingBefore(times: Float64Array, i: number): number {
  return i === 0 ? 1 : (times[i + 1] - times[i]) / (times[i] - times[i - 1]);
}

/** The same after interval i: (f2 − f1)/(f3 − f2), 1 on the last interval. */
export function spacingAfter(times: Float64Array, i: number): number {
  return i + 2 === times.length ? 1 : (times[i + 1] - times[i]) / (times[i + 2] - times[i + 1]);
}

/**
 * intervalChanged_: writes the segment's t-independent constants to
 * prepared[at …] (nothing for the per-component modes; 'bezier' constants
 * are data the sampler copies there). `ratioIn` / `ratioOut`: the spacing
 * ratios 'smooth' needs (spacingBefore / spacingAfter).
 */
export function prepareSegment(
  mode: IntervalMode,
  src: Float64Array,
  o0: number,
  o1: number,
  o2: number,
  o3: number,
  stride: number,
  prepared: Float64Array,
  at: number,
  ratioIn: number,
  ratioOut: number,
): void {
  switch (mode) {
    case 'slerp':
      for (let k = 0, p = at; k < stride; k += 4, p += SLERP_PREPARED_LENGTH) {
        slerpPrepare(prepared, p, src, o1 + k, src, o2 + k);
      }
      return;
    case 'smooth':
      for (let k = 0, p = at; k < stride; k += 4, p += SQUAD_PREPARED_LENGTH) {
        squadPrepare(prepared, p, src, o0 + k, o1 + k, o2 + k, o3 + k, ratioIn, ratioOut);
      }
      return;
    case 'linear':
    case 'catmull-rom':
    case 'constant':
    case 'bezier':
      return;
  }
}

/**
 * interpolate_: the value at progress t of the segment, written to
 * out[o … o + stride − 1], with the constants `prepareSegment` wrote for it.
 */
export function interpolateSegment(
  mode: IntervalMode,
  t: number,
  src: Float64Array,
  o0: number,
  o1: number,
  o2: number,
  o3: number,
  stride: number,
  prepared: Float64Array,
  at: number,
  out: NumberBuffer,
  o: number,
): void {
  switch (mode) {
    case 'linear':
      lerpSegment(out, o, src, o1, o2, stride, t);
      return;
    case 'catmull-rom':
      catmullRomSegment(out, o, src, o0, o1, o2, o3, stride, t);
      return;
    case 'slerp':
      slerpSegments(out, o, src, o1, o2, stride, prepared, at, t);
      return;
    case 'smooth':
      for (let k = 0, p = at; k < stride; k += 4, p += SQUAD_PREPARED_LENGTH) {
        squadApply(out, o + k, prepared, p, src, o1 + k, o2 + k, t);
      }
      return;
    case 'constant':
      for (let k = 0; k < stride; k++) out[o + k] = src[o1 + k];
      return;
    case 'bezier':
      bezierSegment(out, o, src, o1, o2, stride, prepared, at, t);
      return;
  }
}

/**
 * Slerp kernel: slerpApply on each group of 4 of the stride, with the
 * constants `prepareSegment` wrote at prepared[at …] (3 per group).
 */
function slerpSegments(
  out: NumberBuffer,
  o: number,
  src: Float64Array,
  o1: number,
  o2: number,
  stride: number,
  prepared: Float64Array,
  at: number,
  t: number,
): void {
  for (let k = 0, p = at; k < stride; k += 4, p += SLERP_PREPARED_LENGTH) {
    slerpApply(out, o + k, prepared, p, src, o1 + k, src, o2 + k, t);
  }
}

/** Linear kernel: out[o + k] = lerp of src[o1 + k] → src[o2 + k] at t, for k < n. */
export function lerpSegment(
  out: NumberBuffer,
  o: number,
  src: Float64Array,
  o1: number,
  o2: number,
  n: number,
  t: number,
): void {
  for (let k = 0; k < n; k++) {
    const v1 = src[o1 + k];
    out[o + k] = v1 + (src[o2 + k] - v1) * t;
  }
}
