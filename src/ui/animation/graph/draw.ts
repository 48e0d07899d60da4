// Painting the graph editor's plot on a canvas: the frame ruler on top, the
// value labels on the left, the grid, the scene's frame range shaded, each
// visible curve as one polyline in its component colour, its keys as
// diamonds (selected ones filled like the dope sheet's), the Bezier handles
// of selected keys, the playhead and the box-select rectangle. Everything
// here is drawn from numbers the caller computed (samples.ts, view.ts); it
// decides nothing.

import { tickSteps } from '../timeline-draw.ts';
import {
  formatTick,
  frameToX,
  type GraphWindow,
  type PlotRect,
  unitsPerPx,
  valueTickStep,
  valueToY,
} from './view.ts';

/** Height of the frame ruler, width of the value-label gutter (CSS px). */
export const RULER_HEIGHT_PX = 22;
export const GUTTER_WIDTH_PX = 52;
/** Half-diagonal of a key diamond, radius of a handle dot (CSS px). */
export const KEY_RADIUS_PX = 4.5;
export const HANDLE_RADIUS_PX = 3.5;

export interface GraphColors {
  background: string;
  outside: string;
  ruler: string;
  grid: string;
  gridMajor: string;
  zeroLine: string;
  text: string;
  textDim: string;
  playhead: string;
  keyFill: string;
  keyOutline: string;
  selected: string;
  selectedRim: string;
  handleLine: string;
}

/** The plot's colours: the app's theme variables where it has them (src/ui/kit/theme.css). */
export function readGraphColors(el: Element): GraphColors {
  const css = getComputedStyle(el);
  const v = (name: string, fallback: string): string =>
    css.getPropertyValue(name).trim() || fallback;
  return {
    background: '#1c1f25',
    outside: 'rgba(0, 0, 0, 0.22)',
    ruler: v('--panel', '#1f2229'),
    grid: 'rgba(255, 255, 255, 0.035)',
    gridMajor: 'rgba(255, 255, 255, 0.075)',
    zeroLine: 'rgba(255, 255, 255, 0.16)',
    text: v('--text', '#d7dae0'),
    textDim: v('--text-dim', '#8b919e'),
    playhead: v('--accent-2', '#4d9de0'),
    keyFill: '#e9ebef',
    keyOutline: '#121418',
    selected: v('--accent', '#f2a93b'),
    selectedRim: '#fff3dc',
    handleLine: 'rgba(233, 235, 239, 0.55)',
  };
}

/** One curve as drawn: its polyline (document frames, DISPLAY values) and its keys. */
export interface DrawnCurve {
  readonly color: string;
  readonly frames: Float64Array;
  readonly values: Float64Array;
  /** Whether one of its keys is selected (the curve is drawn a little brighter and on top). */
  readonly active: boolean;
  readonly keys: readonly DrawnKey[];
}

export interface DrawnKey {
  readonly frame: number;
  readonly value: number;
  readonly selected: boolean;
  /** Handle end points in document (frame, display value), drawn for selected Bezier keys. */
  readonly handles?: readonly { frame: number; value: number; selected: boolean }[];
}

export interface GraphPaint {
  readonly width: number;
  readonly height: number;
  readonly window: GraphWindow;
  readonly rect: PlotRect;
  readonly endFrame: number;
  readonly playheadFrame: number;
  readonly curves: readonly DrawnCurve[];
  /** Box select, CSS px inside the canvas. */
  readonly box: { x0: number; y0: number; x1: number; y1: number } | null;
  /** Value labels say this (Normalize shows −1…1). */
  readonly normalized: boolean;
}

/** The plot rectangle for a canvas of `width` × `height` CSS px. */
export function plotRect(width: number, height: number): PlotRect {
  return {
    left: GUTTER_WIDTH_PX,
    top: RULER_HEIGHT_PX,
    width: Math.max(1, width - GUTTER_WIDTH_PX),
    height: Math.max(1, height - RULER_HEIGHT_PX),
  };
}

/**
 * The polyline of one curve in CSS px: x from the frame, y from the display
 * value, through the same view transform hit-testing uses. Exported for the
 * tests: what is drawn is exactly these points.
 */
export function polylinePoints(
  w: GraphWindow,
  r: PlotRect,
  frames: Float64Array,
  values: Float64Array,
): Float64Array {
  const points = new Float64Array(frames.length * 2);
  for (let i = 0; i < frames.length; i++) {
    points[2 * i] = frameToX(w, r, frames[i]);
    points[2 * i + 1] = valueToY(w, r, values[i]);
  }
  return points;
}

function diamond(ctx: CanvasRenderingContext2D, x: number, y: number, s: number): void {
  ctx.moveTo(x, y - s);
  ctx.lineTo(x + s, y);
  ctx.lineTo(x, y + s);
  ctx.lineTo(x - s, y);
  ctx.closePath();
}

function drawGrid(ctx: CanvasRenderingContext2D, p: GraphPaint, c: GraphColors): void {
  const { window: w, rect: r } = p;
  const per = unitsPerPx(w, r);
  // Time: the dope sheet's tick spacing, so both views label the same frames.
  const { major, minor } = tickSteps(1 / per.frames);
  const firstMinor = Math.ceil(w.frame0 / minor) * minor;
  ctx.lineWidth = 1;
  for (let f = firstMinor; f <= w.frame1; f += minor) {
    const x = Math.round(frameToX(w, r, f)) + 0.5;
    const isMajor = Math.abs(f / major - Math.round(f / major)) < 1e-9;
    ctx.strokeStyle = isMajor ? c.gridMajor : c.grid;
    ctx.beginPath();
    ctx.moveTo(x, r.top);
    ctx.lineTo(x, r.top + r.height);
    ctx.stroke();
  }
  const values = valueTickStep(per.values);
  const firstValue = Math.ceil(w.value0 / values.minor) * values.minor;
  for (let v = firstValue; v <= w.value1; v += values.minor) {
    const y = Math.round(valueToY(w, r, v)) + 0.5;
    const isMajor = Math.abs(v / values.major - Math.round(v / values.major)) < 1e-6;
    ctx.strokeStyle =
      Math.abs(v) < values.minor * 1e-6 ? c.zeroLine : isMajor ? c.gridMajor : c.grid;
    ctx.beginPath();
    ctx.moveTo(r.left, y);
    ctx.lineTo(r.left + r.width, y);
    ctx.stroke();
  }
}

function drawAxes(ctx: CanvasRenderingContext2D, p: GraphPaint, c: GraphColors): void {
  const { window: w, rect: r } = p;
  const per = unitsPerPx(w, r);
  // Ruler (top) and gutter (left) backgrounds.
  ctx.fillStyle = c.ruler;
  ctx.fillRect(0, 0, p.width, r.top);
  ctx.fillRect(0, 0, r.left, p.height);
  ctx.fillStyle = c.gridMajor;
  ctx.fillRect(0, r.top - 1, p.width, 1);
  ctx.fillRect(r.left - 1, 0, 1, p.height);
  ctx.font = '10px ui-monospace, monospace';
  ctx.textBaseline = 'middle';
  // Frame labels.
  const { major, minor } = tickSteps(1 / per.frames);
  ctx.textAlign = 'center';
  ctx.fillStyle = c.textDim;
  for (let f = Math.ceil(w.frame0 / minor) * minor; f <= w.frame1; f += minor) {
    const x = Math.round(frameToX(w, r, f)) + 0.5;
    const isMajor = Math.abs(f / major - Math.round(f / major)) < 1e-9;
    ctx.fillRect(x - 0.5, r.top - (isMajor ? 7 : 4), 1, isMajor ? 6 : 3);
    if (isMajor && x > r.left + 8) ctx.fillText(String(Math.round(f)), x, r.top / 2 - 2);
  }
  // Value labels.
  const values = valueTickStep(per.values);
  ctx.textAlign = 'right';
  for (
    let v = Math.ceil(w.value0 / values.major) * values.major;
    v <= w.value1;
    v += values.major
  ) {
    const y = valueToY(w, r, v);
    if (y < r.top + 6) continue;
    ctx.fillText(formatTick(v, values.major), r.left - 6, y);
  }
}

function drawCurve(ctx: CanvasRenderingContext2D, p: GraphPaint, curve: DrawnCurve): void {
  const points = polylinePoints(p.window, p.rect, curve.frames, curve.values);
  if (points.length < 4) return;
  ctx.strokeStyle = curve.color;
  ctx.globalAlpha = curve.active ? 1 : 0.78;
  ctx.lineWidth = curve.active ? 2 : 1.5;
  ctx.beginPath();
  ctx.moveTo(points[0], points[1]);
  for (let i = 2; i < points.length; i += 2) ctx.lineTo(points[i], points[i + 1]);
  ctx.stroke();
  ctx.globalAlpha = 1;
}

function drawKeys(
  ctx: CanvasRenderingContext2D,
  p: GraphPaint,
  curve: DrawnCurve,
  c: GraphColors,
): void {
  const { window: w, rect: r } = p;
  for (const key of curve.keys) {
    if (key.frame < w.frame0 - 1 || key.frame > w.frame1 + 1) continue;
    const x = frameToX(w, r, key.frame);
    const y = valueToY(w, r, key.value);
    for (const handle of key.handles ?? []) {
      const hx = frameToX(w, r, handle.frame);
      const hy = valueToY(w, r, handle.value);
      ctx.strokeStyle = c.handleLine;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.lineTo(hx, hy);
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(hx, hy, HANDLE_RADIUS_PX, 0, Math.PI * 2);
      ctx.fillStyle = handle.selected ? c.selectedRim : curve.color;
      ctx.fill();
      ctx.strokeStyle = c.keyOutline;
      ctx.stroke();
    }
    ctx.beginPath();
    diamond(ctx, x, y, key.selected ? KEY_RADIUS_PX + 0.5 : KEY_RADIUS_PX);
    ctx.fillStyle = key.selected ? c.selected : c.keyFill;
    ctx.fill();
    ctx.lineWidth = 1;
    ctx.strokeStyle = key.selected ? c.selectedRim : c.keyOutline;
    ctx.stroke();
  }
}

/** Paints the whole plot (ctx already scaled to CSS px). */
export function paintGraph(ctx: CanvasRenderingContext2D, p: GraphPaint, c: GraphColors): void {
  const { window: w, rect: r } = p;
  ctx.fillStyle = c.background;
  ctx.fillRect(0, 0, p.width, p.height);
  // Outside the scene's frames [0, endFrame]: darker, as Blender shades outside the range.
  const x0 = Math.max(r.left, frameToX(w, r, 0));
  const x1 = Math.min(r.left + r.width, frameToX(w, r, p.endFrame));
  ctx.fillStyle = c.outside;
  if (x0 > r.left) ctx.fillRect(r.left, r.top, x0 - r.left, r.height);
  if (x1 < r.left + r.width) ctx.fillRect(x1, r.top, r.left + r.width - x1, r.height);
  drawGrid(ctx, p, c);
  ctx.save();
  ctx.beginPath();
  ctx.rect(r.left, r.top, r.width, r.height);
  ctx.clip();
  // Inactive curves first, so the selected one is on top.
  const ordered = [...p.curves].sort((a, b) => Number(a.active) - Number(b.active));
  for (const curve of ordered) drawCurve(ctx, p, curve);
  for (const curve of ordered) drawKeys(ctx, p, curve, c);
  // Playhead.
  const px = Math.round(frameToX(w, r, p.playheadFrame)) + 0.5;
  ctx.strokeStyle = c.playhead;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(px, r.top);
  ctx.lineTo(px, r.top + r.height);
  ctx.stroke();
  if (p.box !== null) {
    const bx = Math.min(p.box.x0, p.box.x1);
    const by = Math.min(p.box.y0, p.box.y1);
    ctx.fillStyle = 'rgba(77, 157, 224, 0.12)';
    ctx.strokeStyle = 'rgba(77, 157, 224, 0.8)';
    ctx.fillRect(bx, by, Math.abs(p.box.x1 - p.box.x0), Math.abs(p.box.y1 - p.box.y0));
    ctx.strokeRect(
      bx + 0.5,
      by + 0.5,
      Math.abs(p.box.x1 - p.box.x0),
      Math.abs(p.box.y1 - p.box.y0),
    );
  }
  ctx.restore();
  drawAxes(ctx, p, c);
  // The playhead's frame in the ruler, as a tag.
  if (px >= r.left && px <= r.left + r.width) {
    const label = String(Math.round(p.playheadFrame));
    ctx.font = '600 10px ui-monospace, monospace';
    const tw = ctx.measureText(label).width + 8;
    ctx.fillStyle = c.playhead;
    ctx.fillRect(px - tw / 2, 2, tw, r.top - 5);
    ctx.fillStyle = c.background;
    ctx.textAlign = 'center';
    ctx.fillText(label, px, r.top / 2 - 1);
  }
  if (p.normalized) {
    ctx.font = '10px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.fillStyle = c.textDim;
    ctx.fillText('Normalized', r.left + 6, r.top + 10);
  }
}
