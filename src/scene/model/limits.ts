// The supported range of every number a scene holds — the one place they are
// written down. The file format rejects values outside them (naming the path),
// the editor's commands refuse them with a notice, and the inspector's fields
// refuse them with the same words (README "Supported values").
//
// Why these bounds: the viewport works in 32-bit floats (about 7 significant
// digits). A translation of 1e30 — finite, so it used to pass — overflows the
// camera's framing distance and the view matrix (NaN everywhere, a blank
// viewport); 1e6 units is a million times the default box yet leaves
// float precision for millimetre detail near the origin. A scale below 1e-6
// in magnitude makes the node's matrix singular in float32 (its normals and
// the gizmo's inverse blow up), so a near-zero scale is refused; exactly 0 too.

/** A closed interval, optionally with a hole around zero (|value| >= minMagnitude). */
export interface ValueRange {
  readonly min: number;
  readonly max: number;
  /** Values with 0 < |value| < minMagnitude, and 0 itself, are refused. */
  readonly minMagnitude?: number;
  /** Whole numbers only. */
  readonly integer?: boolean;
  /** The unit for messages ('°'), if any. */
  readonly unit?: string;
}

/** Scene units (metres by convention) for positions; degrees for angles. */
export const VALUE_LIMITS = {
  /** Each translation component, scene units. */
  translation: { min: -1e6, max: 1e6 },
  /** Each Euler angle, degrees (many turns are allowed: keys may spin). */
  rotation: { min: -1e6, max: 1e6, unit: '°' },
  /** Each scale factor; negative mirrors. */
  scale: { min: -1e6, max: 1e6, minMagnitude: 1e-6 },
  /** Mesh sizes (width, radius, height, …), scene units. */
  size: { min: 1e-6, max: 1e6 },
  /** A size that may be 0 (one cylinder radius). */
  sizeOrZero: { min: 0, max: 1e6 },
  /** Light colour components (above 1 brightens). */
  lightColor: { min: 0, max: 1e6 },
  intensity: { min: 0, max: 1e6 },
  /** A light's range, scene units; 0 = infinite. */
  distance: { min: 0, max: 1e6 },
  /** Frame numbers and the end frame (at 30 fps that is over nine hours). */
  frame: { min: 0, max: 1_000_000, integer: true },
  /** Frames per second. */
  fps: { min: 1, max: 240 },
  /**
   * A Bezier handle's frame offset from its key (format v2; `in` also ≤ 0,
   * `out` ≥ 0): as long as the longest interval. Longer offsets change nothing,
   * as evaluation clamps a handle's frame into its interval.
   */
  handleFrames: { min: -1e6, max: 1e6 },
  /**
   * A Bezier handle's value offset (scene units, degrees, colour or intensity
   * units): ten times the value range, so every handle the editor's handle
   * rules compute fits, while the curve stays far inside float32's range.
   */
  handleValue: { min: -1e7, max: 1e7 },
  /**
   * y1 and y2 of a custom cubic-bezier easing (x1 and x2 are in [0, 1]). CSS
   * allows any y; a y of 1000 already overshoots the segment some 400 times.
   */
  easingY: { min: -1000, max: 1000 },
} as const satisfies Record<string, ValueRange>;

export type LimitedValue = keyof typeof VALUE_LIMITS;

/** A bound as people read it: 1000000 → '1e6', 0.000001 → '1e-6', 240 → '240'. */
export function formatLimit(value: number): string {
  const abs = Math.abs(value);
  if (abs !== 0 && (abs >= 1e5 || abs < 1e-3)) return value.toExponential().replace('e+', 'e');
  return String(value);
}

/**
 * Why `value` is outside `range`, as a sentence starting with `what`
 * ('Translation X must be between -1e6 and 1e6'), or null when it is fine.
 */
export function rangeProblem(range: ValueRange, value: number, what: string): string | null {
  const unit = range.unit ?? '';
  const lo = `${formatLimit(range.min)}${unit}`;
  const hi = `${formatLimit(range.max)}${unit}`;
  if (!Number.isFinite(value)) return `${what} must be a finite number`;
  if (range.integer === true && !Number.isInteger(value)) {
    return `${what} must be a whole number from ${lo} to ${hi}`;
  }
  if (value < range.min || value > range.max) {
    if (range.max === Number.POSITIVE_INFINITY) return `${what} must be at least ${lo}`;
    if (range.min === Number.NEGATIVE_INFINITY) return `${what} must be at most ${hi}`;
    return range.min === 0 && range.minMagnitude === undefined
      ? `${what} must be from 0 to ${hi}`
      : `${what} must be between ${lo} and ${hi}`;
  }
  const m = range.minMagnitude;
  if (m !== undefined && Math.abs(value) < m) {
    return `${what} must be at least ${formatLimit(m)} in magnitude (0 would flatten the object)`;
  }
  return null;
}
