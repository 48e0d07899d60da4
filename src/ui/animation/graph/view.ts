// The graph editor's view transform, pure (no DOM): which frames (x) and
// values (y) the plot shows, how the wheel zooms and pans them, "frame all",
// and the value axis' tick spacing. x grows to the right, y DOWN on screen
// while values grow up (Blender's graph editor). Frames and values are
// document numbers; x and y are CSS px inside the plot rectangle.

/** The visible window: frames [frame0, frame1] across, values [value0, value1] bottom to top. */
export interface GraphWindow {
  readonly frame0: number;
  readonly frame1: number;
  readonly value0: number;
  readonly value1: number;
}

/** The plot rectangle in CSS px (inside the canvas: left gutter for value labels, ruler on top). */
export interface PlotRect {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** The fewest frames / the smallest value span a zoom may show (keeps the transform invertible). */
const MIN_FRAME_SPAN = 2;
const MIN_VALUE_SPAN = 1e-6;
/** Margin around frame-all bounds, as a fraction of the span (Blender leaves a similar border). */
const FRAME_ALL_MARGIN = 0.08;

export function frameToX(w: GraphWindow, r: PlotRect, frame: number): number {
  return r.left + ((frame - w.frame0) / (w.frame1 - w.frame0)) * r.width;
}

export function xToFrame(w: GraphWindow, r: PlotRect, x: number): number {
  return w.frame0 + ((x - r.left) / r.width) * (w.frame1 - w.frame0);
}

export function valueToY(w: GraphWindow, r: PlotRect, value: number): number {
  return r.top + ((w.value1 - value) / (w.value1 - w.value0)) * r.height;
}

export function yToValue(w: GraphWindow, r: PlotRect, y: number): number {
  return w.value1 - ((y - r.top) / r.height) * (w.value1 - w.value0);
}

/** Frames per CSS px and values per CSS px (for turning a pointer move into a document delta). */
export function unitsPerPx(w: GraphWindow, r: PlotRect): { frames: number; values: number } {
  return {
    frames: (w.frame1 - w.frame0) / Math.max(1, r.width),
    values: (w.value1 - w.value0) / Math.max(1, r.height),
  };
}

/** Zooms time (axis 'frame') or values (axis 'value') by `factor` (> 1 shows more) about a point. */
export function zoomWindow(
  w: GraphWindow,
  axis: 'frame' | 'value',
  factor: number,
  pivot: number,
): GraphWindow {
  if (axis === 'frame') {
    const span = Math.max(MIN_FRAME_SPAN, (w.frame1 - w.frame0) * factor);
    const t = (pivot - w.frame0) / (w.frame1 - w.frame0);
    return { ...w, frame0: pivot - t * span, frame1: pivot - t * span + span };
  }
  const span = Math.max(MIN_VALUE_SPAN, (w.value1 - w.value0) * factor);
  const t = (pivot - w.value0) / (w.value1 - w.value0);
  return { ...w, value0: pivot - t * span, value1: pivot - t * span + span };
}

/** Moves the window by a pointer travel of (dx, dy) CSS px: the content follows the pointer. */
export function panWindow(w: GraphWindow, r: PlotRect, dxPx: number, dyPx: number): GraphWindow {
  const per = unitsPerPx(w, r);
  const df = -dxPx * per.frames;
  const dv = dyPx * per.values;
  return {
    frame0: w.frame0 + df,
    frame1: w.frame1 + df,
    value0: w.value0 + dv,
    value1: w.value1 + dv,
  };
}

/** The window showing [frame0, frame1] × [value0, value1] with a margin; flat or empty ranges get a span. */
export function frameAllWindow(
  frame0: number,
  frame1: number,
  value0: number,
  value1: number,
): GraphWindow {
  let f0 = frame0;
  let f1 = frame1;
  if (!(f1 - f0 >= MIN_FRAME_SPAN)) {
    const mid = Number.isFinite(f0 + f1) ? (f0 + f1) / 2 : 0;
    f0 = mid - 10;
    f1 = mid + 10;
  }
  let v0 = value0;
  let v1 = value1;
  if (!Number.isFinite(v0) || !Number.isFinite(v1)) {
    v0 = -1;
    v1 = 1;
  } else if (v1 - v0 < 1e-9 * Math.max(1, Math.abs(v0))) {
    // A flat curve: show ±1 around it (or ±10 % of a large value), as Blender does.
    const half = Math.max(1, Math.abs(v0) * 0.1);
    v0 -= half;
    v1 += half;
  }
  const fm = (f1 - f0) * FRAME_ALL_MARGIN;
  const vm = (v1 - v0) * FRAME_ALL_MARGIN;
  return { frame0: f0 - fm, frame1: f1 + fm, value0: v0 - vm, value1: v1 + vm };
}

/**
 * Value-axis tick spacing: the 1-2-5 step giving labels at least `minPx`
 * apart, and a minor step a fifth (or half) of it.
 */
export function valueTickStep(valuesPerPx: number, minPx = 36): { major: number; minor: number } {
  const raw = Math.max(valuesPerPx * minPx, 1e-12);
  const power = 10 ** Math.floor(Math.log10(raw));
  const mantissa = raw / power;
  const m = mantissa <= 1 ? 1 : mantissa <= 2 ? 2 : mantissa <= 5 ? 5 : 10;
  const major = m * power;
  return { major, minor: m === 2 ? major / 4 : major / 5 };
}

/** A tick label: no more decimals than the step needs ('0.25', '-1.5', '100'). */
export function formatTick(value: number, step: number): string {
  const decimals = Math.max(0, Math.min(8, Math.ceil(-Math.log10(step) - 1e-9)));
  const text = value.toFixed(decimals);
  return text === `-${(0).toFixed(decimals)}` ? (0).toFixed(decimals) : text;
}
