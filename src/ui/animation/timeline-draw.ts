// Painting the timeline track on a canvas: the frame ruler and the dope
// sheet's rows (Summary, nodes, channels: their names are DOM row headers
// drawn over the header column, dope-sheet/headers.ts) with a diamond at
// every key. All the diamonds of a row are one path (two when some are
// selected), filled once and outlined once, so 1000 keyframes cost two
// draw calls rather than 1000 DOM nodes. The fill traces the area the
// diamonds cover, not each diamond (diamondsAreaPath): the same pixels, but
// far fewer edges for a software rasteriser where keys crowd. The paths are
// kept (DiamondPaths) while a row's frames, selection and the frame scale
// stay the same, so a repaint for another reason (a node selected, rows
// scrolled) replays them instead of tracing 1000 diamonds again.

/** The ruler's labels; as the canvas reads it back (ctx.font), so an unchanged font is not set again. */
const RULER_FONT = '10px ui-monospace, monospace';

/**
 * Widths of ruler labels in RULER_FONT, CSS px. measureText makes the
 * browser bring the page's style and layout up to date first, in the middle
 * of the frame; the labels are a few dozen frame numbers.
 */
const labelWidths = new Map<string, number>();

function labelWidth(ctx: CanvasRenderingContext2D, label: string): number {
  let width = labelWidths.get(label);
  if (width === undefined) {
    width = ctx.measureText(label).width;
    labelWidths.set(label, width);
  }
  return width;
}

/** Horizontal mapping between frames and CSS pixels for the visible frame range. */
export interface FrameScale {
  /** First / last visible frame (may be fractional when zoomed). */
  start: number;
  end: number;
  /** CSS pixels where `start` and `end` are drawn. */
  x0: number;
  x1: number;
}

export function frameToX(s: FrameScale, frame: number): number {
  const span = s.end - s.start;
  return span <= 0 ? s.x0 : s.x0 + ((frame - s.start) / span) * (s.x1 - s.x0);
}

export function xToFrame(s: FrameScale, x: number): number {
  const width = s.x1 - s.x0;
  return width <= 0 ? s.start : s.start + ((x - s.x0) / width) * (s.end - s.start);
}

/** Spacing of labelled and unlabelled ticks: labels at least ~64 px apart, minor ticks at least ~7 px. */
export function tickSteps(pxPerFrame: number): { major: number; minor: number } {
  const nice = [1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000, 10000, 20000, 50000];
  const major = nice.find((n) => n * pxPerFrame >= 64) ?? nice[nice.length - 1];
  const divisions = [10, 5, 4, 2, 1];
  let minor = major;
  for (const d of divisions) {
    const m = major / d;
    if (Number.isInteger(m) && m * pxPerFrame >= 7) {
      minor = m;
      break;
    }
  }
  return { major, minor };
}

export interface TrackColors {
  ruler: string;
  track: string;
  rowAlt: string;
  grid: string;
  gridMajor: string;
  text: string;
  textDim: string;
  accent: string;
  accentDim: string;
  outline: string;
  /** Fill and rim of selected keys. */
  selected: string;
  selectedRim: string;
}

export interface TrackRow {
  frames: readonly number[];
  /** Frames whose diamond is drawn selected. */
  selected?: ReadonlySet<number>;
  /** Half-diagonal of the diamonds in CSS px. */
  size: number;
  summary: boolean;
}

/** The rows in view: `rows[0]` is row number `first` of the list, its top `topPx` CSS px below the ruler. */
export interface TrackRows {
  rows: readonly TrackRow[];
  first: number;
  topPx: number;
}

export interface TrackLayout {
  width: number;
  height: number;
  rulerHeight: number;
  rowHeight: number;
  /** Left column with the row names. */
  headerWidth: number;
}

/** Index of the first entry of sorted `frames` that is >= `frame`. */
export function lowerBound(frames: readonly number[], frame: number): number {
  let lo = 0;
  let hi = frames.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (frames[mid] < frame) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** The x of each visible diamond of `frames` (half-diagonal r), left to right; keys closer than half a pixel share one. */
function diamondXs(
  scale: FrameScale,
  frames: readonly number[],
  r: number,
  include?: (frame: number) => boolean,
): number[] {
  // Only the visible ones; a diamond within r of the edge still shows partly.
  const first = lowerBound(frames, scale.start - 1);
  const xs: number[] = [];
  let lastX = Number.NEGATIVE_INFINITY;
  for (let i = first; i < frames.length; i++) {
    const x = Math.round(frameToX(scale, frames[i])) + 0.5;
    if (x - r > scale.x1 + r) break;
    if (include !== undefined && !include(frames[i])) continue;
    if (x - lastX < 0.5) continue;
    lastX = x;
    xs.push(x);
  }
  return xs;
}

/** Traces a diamond (half-diagonal r) at each of `xs`, centred on height `cy`, into `path` (a Path2D or a context's current path). */
export function diamondsPath(path: CanvasPath, xs: readonly number[], cy: number, r: number): void {
  for (const x of xs) {
    path.moveTo(x, cy - r);
    path.lineTo(x + r, cy);
    path.lineTo(x, cy + r);
    path.lineTo(x - r, cy);
    path.closePath();
  }
}

/**
 * Traces the area the diamonds of diamondsPath cover, as one outline per run
 * of overlapping diamonds: the same region, but a scanline crosses two edges
 * of a run (a few more at its teeth) instead of two per diamond. Filling
 * overlapping diamonds costs the rasteriser in proportion to their edges:
 * the Summary of a scene keyed on every frame stacks ~10 diamonds on each
 * pixel, and filling it was most of a software-rastered repaint.
 */
export function diamondsAreaPath(
  path: CanvasPath,
  xs: readonly number[],
  cy: number,
  r: number,
): void {
  let start = 0;
  while (start < xs.length) {
    // A run: each diamond overlaps the next (closer than a full diagonal).
    let end = start + 1;
    while (end < xs.length && xs[end] - xs[end - 1] < 2 * r) end++;
    // The top edge left to right: peaks at the keys, valleys halfway between.
    path.moveTo(xs[start] - r, cy);
    path.lineTo(xs[start], cy - r);
    for (let i = start + 1; i < end; i++) {
      const half = (xs[i] - xs[i - 1]) / 2;
      path.lineTo(xs[i - 1] + half, cy - r + half);
      path.lineTo(xs[i], cy - r);
    }
    // The bottom edge right to left.
    path.lineTo(xs[end - 1] + r, cy);
    path.lineTo(xs[end - 1], cy + r);
    for (let i = end - 1; i > start; i--) {
      const half = (xs[i] - xs[i - 1]) / 2;
      path.lineTo(xs[i] - half, cy + r - half);
      path.lineTo(xs[i - 1], cy + r);
    }
    path.closePath();
    start = end;
  }
}

/** One kind of a row's diamonds traced at height 0: the area to fill and the outlines to stroke. */
interface DiamondsPaths {
  readonly area: Path2D;
  readonly outlines: Path2D;
}

function diamondsPaths(xs: readonly number[], r: number): DiamondsPaths {
  const area = new Path2D();
  diamondsAreaPath(area, xs, 0, r);
  const outlines = new Path2D();
  diamondsPath(outlines, xs, 0, r);
  return { area, outlines };
}

/** A row's diamonds: the unselected ones, and the selected ones (null: none). */
interface RowPaths {
  readonly plain: DiamondsPaths;
  readonly picked: DiamondsPaths | null;
}

interface RowPathsEntry extends RowPaths {
  readonly start: number;
  readonly end: number;
  readonly x0: number;
  readonly x1: number;
  readonly size: number;
  readonly selected: ReadonlySet<number> | undefined;
}

/**
 * The diamond paths of the rows last drawn, per frames array: reused while
 * the row hands over the same frames and selection objects (the editor's
 * keyframe list, the dope sheet's selection index) at the same scale and
 * size. Drawing data only; a new frames array simply traces anew.
 */
export class DiamondPaths {
  #entries = new WeakMap<readonly number[], RowPathsEntry>();

  of(scale: FrameScale, row: TrackRow): RowPaths {
    const { frames, selected, size } = row;
    const entry = this.#entries.get(frames);
    if (
      entry !== undefined &&
      entry.selected === selected &&
      entry.size === size &&
      entry.start === scale.start &&
      entry.end === scale.end &&
      entry.x0 === scale.x0 &&
      entry.x1 === scale.x1
    ) {
      return entry;
    }
    const some = selected !== undefined && selected.size > 0;
    const plain = diamondsPaths(
      diamondXs(scale, frames, size, some ? (f) => !selected.has(f) : undefined),
      size,
    );
    const picked = some
      ? diamondsPaths(
          diamondXs(scale, frames, size + 0.5, (f) => selected.has(f)),
          size + 0.5,
        )
      : null;
    const { start, end, x0, x1 } = scale;
    this.#entries.set(frames, { plain, picked, selected, size, start, end, x0, x1 });
    return { plain, picked };
  }
}

/**
 * What a repaint leaves as the canvas shows it: the ruler strip (y <
 * rulerHeight) if `ruler`, and then the first `rows` rows in view too. Only
 * for a canvas painted with the same layout and scale (and those rows, with
 * their rims at the same frame), when the kept strip ends on a device pixel
 * edge.
 */
export interface KeptStrip {
  ruler: boolean;
  rows: number;
}

const NOTHING_KEPT: KeptStrip = { ruler: false, rows: 0 };

/**
 * How many rows at the top of `after` draw exactly as those of `before` (the
 * rows a canvas shows): the same place in the list and on the canvas, the
 * same frames and selection objects, size and kind. A selection change with
 * only the selected nodes listed keeps the Summary row; with every node
 * listed, it keeps them all.
 */
export function unchangedRows(before: TrackRows, after: TrackRows): number {
  if (before.first !== after.first || before.topPx !== after.topPx) return 0;
  const n = Math.min(before.rows.length, after.rows.length);
  let same = 0;
  while (same < n) {
    const a = before.rows[same];
    const b = after.rows[same];
    if (
      a.frames !== b.frames ||
      a.selected !== b.selected ||
      a.size !== b.size ||
      a.summary !== b.summary
    ) {
      break;
    }
    same++;
  }
  return same;
}

/**
 * Paints the whole track but the current frame's rims (drawCurrentKeys), or
 * only what is below the strip `kept` leaves: the ruler's labels are most of
 * a paint's cost, and a Summary of 1000 keys most of the rest.
 */
export function drawTrack(
  ctx: CanvasRenderingContext2D,
  layout: TrackLayout,
  scale: FrameScale,
  view: TrackRows,
  c: TrackColors,
  paths: DiamondPaths = new DiamondPaths(),
  kept: KeptStrip = NOTHING_KEPT,
): void {
  const { width, height, rulerHeight, rowHeight, headerWidth } = layout;
  const { rows } = view;
  const rowTop = (r: number): number => rulerHeight + view.topPx + r * rowHeight;
  /** Whether this paint paints the ruler strip too. */
  const paintRuler = !kept.ruler;
  /** Where the rows' part of this paint starts: below the ruler strip and the rows kept. */
  const rowsTop = Math.max(rulerHeight, rowTop(kept.rows));
  /** Where this paint starts: the top, or where the rows' part does. */
  const top = paintRuler ? 0 : rowsTop;
  if (top >= height) return;
  ctx.clearRect(0, top, width, height - top);
  ctx.fillStyle = c.track;
  ctx.fillRect(0, top, width, height - top);
  if (paintRuler) {
    ctx.fillStyle = c.ruler;
    ctx.fillRect(0, 0, width, rulerHeight);
  }

  // Alternate row shading.
  ctx.save();
  ctx.beginPath();
  ctx.rect(0, rowsTop, width, height - rowsTop);
  ctx.clip();
  for (let r = kept.rows; r < rows.length; r++) {
    const y = rowTop(r);
    if (y >= height) break;
    if ((view.first + r) % 2 === 1) {
      ctx.fillStyle = c.rowAlt;
      ctx.fillRect(0, y, width, rowHeight);
    }
  }
  ctx.restore();

  // Grid and ruler ticks.
  const pxPerFrame = (scale.x1 - scale.x0) / Math.max(1e-9, scale.end - scale.start);
  const { major, minor } = tickSteps(pxPerFrame);
  const firstTick = Math.max(0, Math.ceil(scale.start / minor) * minor);
  ctx.lineWidth = 1;
  // Set only when it differs: setting it makes the browser bring the page's
  // style and layout up to date first, in the middle of the frame.
  if (paintRuler && ctx.font !== RULER_FONT) ctx.font = RULER_FONT;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  const minorPath = new Path2D();
  const majorPath = new Path2D();
  const gridPath = new Path2D();
  for (let f = firstTick; f <= scale.end + 1e-9; f += minor) {
    const x = Math.round(frameToX(scale, f)) + 0.5;
    if (x < headerWidth) continue;
    const isMajor = Math.abs(f / major - Math.round(f / major)) < 1e-9;
    if (isMajor) {
      gridPath.moveTo(x, rowsTop);
      gridPath.lineTo(x, height);
      if (!paintRuler) continue;
      majorPath.moveTo(x, rulerHeight - 8);
      majorPath.lineTo(x, rulerHeight);
      const label = String(Math.round(f));
      // A label that would run off the right edge is left out rather than cut.
      if (x + 3 + labelWidth(ctx, label) <= width) {
        ctx.fillStyle = c.textDim;
        ctx.fillText(label, x + 3, rulerHeight / 2 - 2);
      }
    } else if (paintRuler) {
      minorPath.moveTo(x, rulerHeight - 4);
      minorPath.lineTo(x, rulerHeight);
    }
  }
  ctx.strokeStyle = c.grid;
  if (paintRuler) ctx.stroke(minorPath);
  ctx.stroke(gridPath);
  if (paintRuler) {
    ctx.strokeStyle = c.gridMajor;
    ctx.stroke(majorPath);
    ctx.fillStyle = c.gridMajor;
    ctx.fillRect(0, rulerHeight - 1, width, 1);
  }

  // Keyframe rows.
  ctx.save();
  ctx.beginPath();
  ctx.rect(headerWidth, rowsTop, width - headerWidth, height - rowsTop);
  ctx.clip();
  for (let r = kept.rows; r < rows.length; r++) {
    const row = rows[r];
    const cy = Math.round(rowTop(r) + rowHeight / 2) + 0.5;
    if (cy > height + row.size) break;
    if (cy < rulerHeight - row.size) continue;
    const { plain, picked } = paths.of(scale, row);
    ctx.translate(0, cy);
    ctx.fillStyle = row.summary ? c.accent : c.accentDim;
    ctx.fill(plain.area);
    ctx.strokeStyle = c.outline;
    ctx.stroke(plain.outlines);
    if (picked !== null) {
      ctx.fillStyle = c.selected;
      ctx.fill(picked.area);
      ctx.strokeStyle = c.selectedRim;
      ctx.stroke(picked.outlines);
    }
    ctx.translate(0, -cy);
  }
  ctx.restore();

  // The header column's background: the row names are DOM row headers on top.
  if (headerWidth > 0) {
    ctx.fillStyle = c.ruler;
    ctx.fillRect(0, rowsTop, headerWidth, height - rowsTop);
    ctx.fillStyle = c.gridMajor;
    ctx.fillRect(headerWidth - 1, top, 1, height - top);
  }
}

/**
 * Rims the keys at frame `current` (a light outline, like a selected key), on
 * top of a drawTrack painting with the same layout, scale and rows, but for
 * the first `keptRows` (those it kept, rims and all). Apart from
 * drawTrack so that a frame change repaints only these (see Timeline).
 */
export function drawCurrentKeys(
  ctx: CanvasRenderingContext2D,
  layout: TrackLayout,
  scale: FrameScale,
  view: TrackRows,
  current: number,
  c: TrackColors,
  keptRows = 0,
): void {
  const { width, height, rulerHeight, rowHeight, headerWidth } = layout;
  const { rows } = view;
  ctx.save();
  ctx.beginPath();
  ctx.rect(headerWidth, rulerHeight, width - headerWidth, height - rulerHeight);
  ctx.clip();
  ctx.strokeStyle = c.text;
  ctx.lineWidth = 1.5;
  // Rows a drawTrack kept still show their rims: a second stroke would darken their edges.
  for (let r = keptRows; r < rows.length; r++) {
    const row = rows[r];
    const cy = Math.round(rulerHeight + view.topPx + r * rowHeight + rowHeight / 2) + 0.5;
    if (cy > height + row.size) break;
    const i = lowerBound(row.frames, current);
    if (row.frames[i] !== current) continue;
    ctx.beginPath();
    diamondsPath(ctx, diamondXs(scale, [current], row.size + 1), cy, row.size + 1);
    ctx.stroke();
  }
  ctx.restore();
}
