// The 'bezier' kernel: per component, a cubic Bezier in (frame, value) space
// between two keys (Blender's F-curve segments). For the interval from key i
// (frame f1, value v1) to key j = i + 1 (f2, v2), h = f2 − f1, with the out
// handle (dx1, dy1) of key i and the in handle (dx2, dy2) of key j (offsets,
// handles.ts):
//   P0 = (f1, v1), P1 = (f1 + clamp(dx1, 0, h), v1 + dy1),
//   P2 = (f2 + clamp(dx2, −h, 0), v2 + dy2), P3 = (f2, v2).
// Clamping the handles' frames into the interval keeps x(s) monotone, so time
// never runs backwards (x1, x2 ∈ [0, 1] below, as CSS requires of its
// cubic-bezier). At progress u = (frame − f1)/h the value is y(s) for the s
// with x(s) = u: in normalised x, x(s) = 3(1−s)²s·x1 + 3(1−s)s²·x2 + s³
// with x1 = clamp(dx1, 0, h)/h and x2 = 1 + clamp(dx2, −h, 0)/h, solved by
// easing.ts's `solveBezierParameter` (the easing's own solve), then
//   y(s) = (1−s)³·v1 + 3(1−s)²s·(v1 + dy1) + 3(1−s)s²·(v2 + dy2) + s³·v2.
// u outside [0, 1] (an overshooting easing before it) is clamped: a Bezier
// segment never extrapolates.
//
// The per-interval constants are data, not derived from the key values: 4
// per component, x1, y1 = v1 + dy1, x2, y2 = v2 + dy2, stored on the track
// (`track.bezier`, set by `setIntervalBezier`); the samplers hand them to the
// kernel as its prepared constants.

import { solveBezierParameter } from './easing.ts';
import { MODE_CODES, setIntervalModeCode } from './modes.ts';
import type { Track } from './track.ts';
import type { NumberBuffer } from './types.ts';

/** Prepared numbers per component of a Bezier interval: x1, y1, x2, y2. */
export const BEZIER_PER_COMPONENT = 4;

/** A handle's frame offset clamped into [min, max] (the interval it reaches into). */
export function clampHandleFrame(dFrame: number, min: number, max: number): number {
  return Math.min(Math.max(dFrame, min), max);
}

/**
 * interpolate_ for 'bezier': out[o + k] for k < n at progress t, from key
 * values src[o1 + k] → src[o2 + k] and prepared[at + 4k …] (x1, y1, x2, y2).
 * Components with the same x1, x2 (all auto-clamped ones) share one solve.
 */
export function bezierSegment(
  out: NumberBuffer,
  o: number,
  src: ArrayLike<number>,
  o1: number,
  o2: number,
  n: number,
  prepared: ArrayLike<number>,
  at: number,
  t: number,
): void {
  let lastX1 = Number.NaN;
  let lastX2 = Number.NaN;
  let s = 0;
  for (let k = 0, p = at; k < n; k++, p += BEZIER_PER_COMPONENT) {
    const x1 = prepared[p];
    const x2 = prepared[p + 2];
    if (x1 !== lastX1 || x2 !== lastX2) {
      s = solveBezierParameter(x1, x2, t);
      lastX1 = x1;
      lastX2 = x2;
    }
    const u = 1 - s;
    const b1 = 3 * u * u * s;
    const b2 = 3 * u * s * s;
    out[o + k] =
      u * u * u * src[o1 + k] +
      b1 * prepared[p + 1] +
      b2 * prepared[p + 3] +
      s * s * s * src[o2 + k];
  }
}

/**
 * Makes interval `interval` of `track` (key `interval` → the next) a Bezier
 * segment with, per component k, handles[4k …] = out dFrame, out dValue of
 * the first key, in dFrame, in dValue of the second (offsets; frames clamped
 * into the interval here). Allocates `track.bezier` and `track.modes` on
 * first use. RangeError for an interval that does not exist, a handles
 * array of the wrong length or a non-finite number. Build a TrackBank after
 * setting it (a bank reads it when it enters an interval).
 */
export function setIntervalBezier(
  track: Track,
  interval: number,
  handles: ArrayLike<number>,
): void {
  const intervals = track.times.length - 1;
  if (!(Number.isInteger(interval) && interval >= 0 && interval < intervals)) {
    throw new RangeError(
      `setIntervalBezier: no key interval ${interval} (the track has ${intervals})`,
    );
  }
  const stride = track.stride;
  if (handles.length !== stride * 4) {
    throw new RangeError(
      `setIntervalBezier: needs 4 numbers per component (${stride * 4}), got ${handles.length}`,
    );
  }
  for (let j = 0; j < handles.length; j++) {
    if (!Number.isFinite(handles[j])) {
      throw new RangeError(`setIntervalBezier: handles[${j}] is ${handles[j]}`);
    }
  }
  track.bezier ??= new Float64Array(intervals * stride * BEZIER_PER_COMPONENT);
  const h = track.times[interval + 1] - track.times[interval];
  const values = track.values;
  const o1 = interval * stride;
  const o2 = o1 + stride;
  for (let k = 0, p = interval * stride * BEZIER_PER_COMPONENT; k < stride; k++, p += 4) {
    const j = 4 * k;
    track.bezier[p] = clampHandleFrame(handles[j], 0, h) / h;
    track.bezier[p + 1] = values[o1 + k] + handles[j + 1];
    track.bezier[p + 2] = 1 + clampHandleFrame(handles[j + 2], -h, 0) / h;
    track.bezier[p + 3] = values[o2 + k] + handles[j + 3];
  }
  setIntervalModeCode(track, interval, MODE_CODES.bezier);
}
