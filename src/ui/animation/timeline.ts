// The frame slider: a timeline track (role="slider", name "Frame") with a
// frame ruler, the dope sheet's rows of key diamonds and the playhead. The
// rows, and every press on them, belong to the dope sheet that hosts the
// track (dope-sheet/dope-sheet.ts, through TimelineHost); the track itself
// owns the ruler, the playhead, zoom and pan.
//
// - Click or drag on the ruler goes to that frame (editor.goToFrame).
// - Keyboard (Blender's keys on the ARIA slider): Left/Right ±1, Up/Down the
//   next / previous keyframe, Shift+Left/Right and Home/End the start / end,
//   PageDown/PageUp ±10 — after the host had its say (it nudges selected keys
//   with Left/Right). Handled keys stop here so the app's own arrow shortcuts
//   do not step a second time.
// - Wheel over the ruler zooms around the pointer (over the rows: Ctrl+wheel;
//   a plain wheel there scrolls the rows), Shift+wheel (or a horizontal
//   wheel) pans; double-click the ruler to see the whole range again.
//
// The canvas is repainted (coalesced to one paint per animation frame) only
// when keys, the integer frame, the selection, the zoom, the scroll or the
// size change; during playback the playhead is a DOM element moved with a
// transform. A change of the integer frame alone only moves the current
// key's rim: the rest of the track (ruler, rows, every diamond) is kept in an
// offscreen layer and copied, since redrawing 1000 diamonds per frame is most
// of a scrub step's main-thread time on a software-rendered machine. A full
// repaint paints the track straight onto the visible canvas, and the layer is
// painted only at the first frame change after it: a canvas-to-canvas copy
// waits for the GPU process, which on an edit is busy drawing the viewport.
// A full repaint for the rows alone (a node selected, keys moved) keeps the
// ruler strip the canvas already shows and paints below it: the ruler's
// labels were most of the cost of a selection change's repaint. It keeps the
// rows at the top that draw as before too (unchangedRows: the Summary, when
// another node is selected and only selected nodes are listed), rims and
// all, so it rasterises only the rows that changed.

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import {
  beginPointerDrag,
  h,
  measureSince,
  type PointerDrag,
  type PointerDragHandlers,
  ROW_HEIGHT_PX,
} from '../kit/index.ts';
import {
  DiamondPaths,
  drawCurrentKeys,
  drawTrack,
  type FrameScale,
  frameToX,
  type KeptStrip,
  type TrackColors,
  type TrackLayout,
  type TrackRows,
  unchangedRows,
  xToFrame,
} from './timeline-draw.ts';
import {
  type FrameView,
  followFrame,
  MIN_VISIBLE_FRAMES,
  sliderKeyFrame,
  wheelView,
} from './timeline-view.ts';

export const RULER_HEIGHT_PX = ROW_HEIGHT_PX;
/** The row-name column at the left of the track (the dope sheet's row headers sit over it). */
export const HEADER_WIDTH_PX = 104;
const RULER_HEIGHT = RULER_HEIGHT_PX;
const HEADER_WIDTH = HEADER_WIDTH_PX;
/** Room right of the last frame so its diamond is not cut in half. */
const PAD_RIGHT = 12;
const PAD_LEFT = 12;
/** User Timing measure of a full repaint of the track's rows and ruler (bench/browser/dope-sheet.bench.ts). */
export const TRACK_PAINT_MEASURE = 'track-paint';

/** What the track's host (the dope sheet) provides: the rows and what happens on them. */
export interface TimelineHost {
  /** The rows in view for a track `heightPx` CSS px tall (ruler included). */
  trackRows(heightPx: number): TrackRows;
  /** A primary press on the rows (below the ruler, right of the header column); true when taken. */
  press(e: PointerEvent): boolean;
  contextMenu(e: MouseEvent): void;
  /** A key press on the focused track, before the slider's own keys; true when handled. */
  keyDown(e: KeyboardEvent): boolean;
  /** A plain vertical wheel over the rows; true when it scrolled them. */
  wheelRows(e: WheelEvent): boolean;
  /** Where the playhead is drawn while the host drags keys with it (null: the current frame). */
  playheadFrame(): number | null;
}

const NO_HOST: TimelineHost = {
  trackRows: () => ({ rows: [], first: 0, topPx: 0 }),
  press: () => false,
  contextMenu: () => {},
  keyDown: () => false,
  wheelRows: () => false,
  playheadFrame: () => null,
};

export class Timeline {
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #canvas: HTMLCanvasElement;
  readonly #playhead: HTMLElement;
  readonly #playheadLabel: HTMLElement;
  readonly #hover: HTMLElement;
  readonly #unsubscribes: Unsubscribe[] = [];
  readonly #resizeObserver: ResizeObserver;
  #width = 0;
  #height = 0;
  #view: FrameView = null;
  #colors: TrackColors | null = null;
  #paintHandle = 0;
  /** The track without the current frame's rims, in device pixels (see the header). */
  readonly #layer = document.createElement('canvas');
  /** Whether the track must be painted again: rows, zoom, size… changed (see #requestPaint). */
  #layerStale = true;
  /** The layout and scale the canvas's ruler strip was painted with (see #paint); null: nothing there. */
  #rulerShown: string | null = null;
  /** Whether the layer holds the last full repaint (it is drawn when first copied). */
  #layerDrawn = false;
  /** The rows of the last full repaint: the rims go on the same rows. */
  #layerRows: TrackRows = NO_HOST.trackRows(0);
  /** The frame whose rims the canvas shows on #layerRows (null: none or unknown). */
  #rimsAt: number | null = null;
  readonly #diamondPaths = new DiamondPaths();
  #painted = { frame: -1, endFrame: -1 };
  /** The scrub being followed. */
  #drag: PointerDrag | null = null;
  #host: TimelineHost = NO_HOST;

  constructor(editor: Editor) {
    this.#editor = editor;
    this.#canvas = h('canvas', 'tl-canvas', { 'aria-hidden': 'true' });
    this.#playheadLabel = h('span', 'tl-playhead-label');
    this.#playhead = h('div', 'tl-playhead', { 'aria-hidden': 'true' }, [this.#playheadLabel]);
    this.#hover = h('div', 'tl-hover', { 'aria-hidden': 'true' });
    this.#hover.hidden = true;
    this.dom = h(
      'div',
      'tl',
      {
        role: 'slider',
        tabindex: '0',
        'aria-label': 'Frame',
        'aria-valuemin': '0',
        'aria-orientation': 'horizontal',
      },
      [this.#canvas, this.#hover, this.#playhead],
    );

    this.dom.addEventListener('pointerdown', this.#onPointerDown);
    this.dom.addEventListener('pointermove', this.#onHoverMove);
    this.dom.addEventListener('pointerleave', () => {
      this.#hover.hidden = true;
    });
    this.dom.addEventListener('keydown', this.#onKeyDown);
    this.dom.addEventListener('wheel', this.#onWheel, { passive: false });
    this.dom.addEventListener('dblclick', this.#onDoubleClick);
    this.dom.addEventListener('contextmenu', this.#onContextMenu);

    // A lost and restored context comes back blank: the next paint paints the ruler too.
    this.#canvas.addEventListener('contextrestored', () => {
      this.#rulerShown = null;
      this.#requestPaint();
    });
    this.#resizeObserver = new ResizeObserver(() => this.#measure());
    this.#resizeObserver.observe(this.dom);

    this.#unsubscribes.push(
      editor.on('frame', () => this.update()),
      editor.on('document', () => this.update(true)),
    );
    this.update(true);
  }

  /** Hands the rows and the presses on them to `host` (the dope sheet). */
  setHost(host: TimelineHost): void {
    this.#host = host;
    this.requestPaint();
  }

  /** Repaints everything in the next animation frame (rows, selection or drag changed). */
  requestPaint(): void {
    this.#placePlayhead();
    this.#requestPaint();
  }

  /** The visible frame range and where it is drawn, CSS px from the track's left edge. */
  get frameScale(): FrameScale {
    return this.#scale();
  }

  /** The (unrounded) frame under viewport x `clientX`. */
  frameAtClientX(clientX: number): number {
    return xToFrame(this.#scale(), clientX - this.dom.getBoundingClientRect().left);
  }

  /** Re-reads the frame and range; `force` repaints the canvas even if the frame did not change. */
  update(force = false): void {
    const editor = this.#editor;
    const endFrame = editor.scene.endFrame;
    const frame = editor.displayFrame;
    this.#setAttr('aria-valuemax', String(endFrame));
    this.#setAttr('aria-valuenow', String(frame));
    this.#setAttr('aria-valuetext', `Frame ${frame}`);
    if (endFrame !== this.#painted.endFrame) this.#view = null;
    this.#followPlayhead(editor.frame);
    this.#placePlayhead();
    if (force || endFrame !== this.#painted.endFrame) this.#requestPaint();
    else if (frame !== this.#painted.frame) this.#requestPaint('current-keys');
  }

  dispose(): void {
    this.#drag?.cancel();
    for (const off of this.#unsubscribes) off();
    this.#unsubscribes.length = 0;
    this.#resizeObserver.disconnect();
    cancelAnimationFrame(this.#paintHandle);
    this.#layer.width = 0;
    this.#layer.height = 0;
    this.dom.remove();
  }

  #setAttr(name: string, value: string): void {
    if (this.dom.getAttribute(name) !== value) this.dom.setAttribute(name, value);
  }

  #scale(): FrameScale {
    const endFrame = this.#editor.scene.endFrame;
    const start = this.#view?.start ?? 0;
    const end = this.#view?.end ?? Math.max(endFrame, 1);
    return { start, end, x0: HEADER_WIDTH + PAD_LEFT, x1: Math.max(0, this.#width - PAD_RIGHT) };
  }

  #frameAtClientX(clientX: number): number {
    const frame = Math.round(this.frameAtClientX(clientX));
    return Math.min(this.#editor.scene.endFrame, Math.max(0, frame));
  }

  /** Keeps the (fractional) frame in a zoomed view. */
  #followPlayhead(frame: number): void {
    const view = followFrame(this.#view, frame, this.#editor.scene.endFrame);
    if (view === this.#view) return;
    this.#view = view;
    this.#requestPaint();
  }

  #placePlayhead(): void {
    const x = frameToX(this.#scale(), this.#host.playheadFrame() ?? this.#editor.frame);
    const visible = x >= HEADER_WIDTH && x <= this.#width;
    this.#playhead.hidden = !visible;
    this.#playhead.style.transform = `translateX(${Math.round(x)}px)`;
    const label = String(this.#editor.displayFrame);
    if (this.#playheadLabel.textContent !== label) this.#playheadLabel.textContent = label;
  }

  #measure(): void {
    const rect = this.dom.getBoundingClientRect();
    const width = Math.floor(rect.width);
    const height = Math.floor(rect.height);
    if (width === this.#width && height === this.#height) return;
    this.#width = width;
    this.#height = height;
    const dpr = window.devicePixelRatio || 1;
    // Resizing clears the canvas: the next paint paints the ruler too.
    this.#rulerShown = null;
    this.#rimsAt = null;
    this.#canvas.width = Math.max(1, Math.round(width * dpr));
    this.#canvas.height = Math.max(1, Math.round(height * dpr));
    this.#canvas.style.width = `${width}px`;
    this.#canvas.style.height = `${height}px`;
    this.#placePlayhead();
    this.#layerStale = true;
    this.#paint();
  }

  /** Paints in the next animation frame: 'all' of the track, or only the 'current-keys' rims (the frame changed). */
  #requestPaint(what: 'all' | 'current-keys' = 'all'): void {
    if (what === 'all') this.#layerStale = true;
    if (this.#paintHandle !== 0) return;
    this.#paintHandle = requestAnimationFrame(() => {
      this.#paintHandle = 0;
      this.#paint();
    });
  }

  #readColors(): TrackColors {
    const css = getComputedStyle(this.dom);
    const v = (name: string, fallback: string): string =>
      css.getPropertyValue(name).trim() || fallback;
    const accent = v('--accent', '#f2a93b');
    return {
      ruler: v('--panel', '#1f2229'),
      track: '#1a1c22',
      rowAlt: 'rgba(255,255,255,0.018)',
      grid: 'rgba(255,255,255,0.06)',
      gridMajor: v('--border', '#323743'),
      text: v('--text', '#d7dae0'),
      textDim: v('--text-dim', '#8b919e'),
      accent,
      accentDim: `color-mix(in srgb, ${accent} 65%, #1a1c22)`,
      outline: '#121418',
      selected: v('--accent-2', '#4d9de0'),
      selectedRim: '#e3f1ff',
    };
  }

  #paint(): void {
    if (this.#width === 0 || this.#height === 0) return;
    const ctx = this.#canvas.getContext('2d');
    if (ctx === null) return;
    this.#colors ??= this.#readColors();
    const dpr = window.devicePixelRatio || 1;
    const layout: TrackLayout = {
      width: this.#width,
      height: this.#height,
      rulerHeight: RULER_HEIGHT,
      rowHeight: ROW_HEIGHT_PX,
      headerWidth: HEADER_WIDTH,
    };
    const scale = this.#scale();
    const current = this.#host.playheadFrame() ?? this.#editor.displayFrame;
    // What the ruler strip shows; a repaint with the same keeps it (drawTrack's `kept`).
    const rulerKey = `${this.#width} ${this.#height} ${dpr} ${scale.start} ${scale.end} ${scale.x0} ${scale.x1}`;
    let keptRows = 0;
    if (this.#layerStale) {
      // Everything changed: paint the track here. The layer is painted only
      // when a frame change needs it (below): copying a canvas into another
      // waits for the GPU process, which here is busy drawing the viewport.
      const rows = this.#host.trackRows(this.#height);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      // Rows changed but not the ruler (a node selected, keys moved): paint
      // below it only, and below the rows at the top that are drawn as the
      // canvas shows them, rims at this frame included (the Summary, when a
      // node is selected), if the strip kept ends on a device pixel edge.
      const keepRuler = rulerKey === this.#rulerShown && Number.isInteger(RULER_HEIGHT * dpr);
      if (keepRuler && this.#rimsAt === current) {
        keptRows = unchangedRows(this.#layerRows, rows);
        const keptEnd = layout.rulerHeight + rows.topPx + keptRows * layout.rowHeight;
        if (!Number.isInteger(keptEnd * dpr)) keptRows = 0;
      }
      this.#layerRows = rows;
      this.#drawTrack(ctx, layout, scale, { ruler: keepRuler, rows: keptRows });
      this.#rulerShown = rulerKey;
      this.#layerStale = false;
      this.#layerDrawn = false;
    } else {
      const layer = this.#layer;
      if (!this.#layerDrawn) {
        if (layer.width !== this.#canvas.width) layer.width = this.#canvas.width;
        if (layer.height !== this.#canvas.height) layer.height = this.#canvas.height;
        const layerCtx = layer.getContext('2d');
        if (layerCtx === null) return;
        layerCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
        this.#drawTrack(layerCtx, layout, scale);
        this.#layerDrawn = true;
      }
      // A 1:1 copy in device pixels: the same pixels as painting the track here.
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, this.#canvas.width, this.#canvas.height);
      ctx.drawImage(layer, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      // The layer is painted whole, with the scale of the last full repaint: this one.
      this.#rulerShown = rulerKey;
    }
    drawCurrentKeys(ctx, layout, scale, this.#layerRows, current, this.#colors, keptRows);
    this.#rimsAt = current;
    this.#painted = { frame: this.#editor.displayFrame, endFrame: this.#editor.scene.endFrame };
  }

  /** The whole track but the rims, with the rows of the last full repaint (User Timing TRACK_PAINT_MEASURE). */
  #drawTrack(
    ctx: CanvasRenderingContext2D,
    layout: TrackLayout,
    scale: FrameScale,
    kept?: KeptStrip,
  ): void {
    const startedAt = performance.now();
    drawTrack(ctx, layout, scale, this.#layerRows, this.#colors!, this.#diamondPaths, kept);
    measureSince(TRACK_PAINT_MEASURE, startedAt);
  }

  readonly #onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0 || this.#drag !== null) return;
    const rect = this.dom.getBoundingClientRect();
    if (e.clientX - rect.left < HEADER_WIDTH) return;
    e.preventDefault();
    this.dom.focus({ preventScroll: true });
    if (e.clientY - rect.top >= RULER_HEIGHT && this.#host.press(e)) return;
    this.#beginScrub(e);
  };

  /** Follows a press on the track: class tl-dragging while it lasts. */
  #follow(e: PointerEvent, handlers: PointerDragHandlers, threshold: 'none' | 'x'): void {
    this.dom.classList.add('tl-dragging');
    const onEnd = handlers.onEnd;
    this.#drag = beginPointerDrag(
      e,
      {
        ...handlers,
        onEnd: (commit, dragged) => {
          this.#drag = null;
          this.dom.classList.remove('tl-dragging');
          onEnd?.(commit, dragged);
        },
      },
      { threshold, capture: this.dom },
    );
  }

  #beginScrub(e: PointerEvent): void {
    this.#editor.goToFrame(this.#frameAtClientX(e.clientX));
    this.#follow(
      e,
      {
        onMove: (ev) => {
          const frame = this.#frameAtClientX(ev.clientX);
          if (frame !== this.#editor.displayFrame || this.#editor.frame !== frame) {
            this.#editor.goToFrame(frame);
          }
        },
      },
      'none',
    );
  }

  readonly #onHoverMove = (e: PointerEvent): void => {
    const rect = this.dom.getBoundingClientRect();
    const x = e.clientX - rect.left;
    if (x < HEADER_WIDTH || this.#drag !== null) {
      this.#hover.hidden = true;
      return;
    }
    const frame = this.#frameAtClientX(e.clientX);
    this.#hover.hidden = false;
    this.#hover.style.transform = `translateX(${Math.round(frameToX(this.#scale(), frame))}px)`;
    this.#hover.dataset.frame = String(frame);
  };

  readonly #onContextMenu = (e: MouseEvent): void => this.#host.contextMenu(e);

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    if (this.#host.keyDown(e)) {
      e.preventDefault();
      e.stopPropagation();
      return;
    }
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const editor = this.#editor;
    const target = sliderKeyFrame(
      e.key,
      e.shiftKey,
      editor.displayFrame,
      editor.scene.endFrame,
      editor.keyframes(),
    );
    if (target === undefined) return;
    e.preventDefault();
    e.stopPropagation();
    editor.goToFrame(target);
  };

  readonly #onWheel = (e: WheelEvent): void => {
    const rect = this.dom.getBoundingClientRect();
    const overRows = e.clientY - rect.top >= RULER_HEIGHT;
    const vertical = !e.shiftKey && Math.abs(e.deltaY) >= Math.abs(e.deltaX);
    if (overRows && vertical && !e.ctrlKey && !e.metaKey && this.#host.wheelRows(e)) {
      e.preventDefault();
      return;
    }
    const endFrame = this.#editor.scene.endFrame;
    if (endFrame <= MIN_VISIBLE_FRAMES) return;
    e.preventDefault();
    this.#view = wheelView(this.#scale(), endFrame, {
      deltaX: e.deltaX,
      deltaY: e.deltaY,
      shiftKey: e.shiftKey,
      x: e.clientX - rect.left,
    });
    this.#placePlayhead();
    this.#requestPaint();
  };

  readonly #onDoubleClick = (e: MouseEvent): void => {
    const rect = this.dom.getBoundingClientRect();
    if (e.clientY - rect.top > RULER_HEIGHT || this.#view === null) return;
    this.#view = null;
    this.#placePlayhead();
    this.#requestPaint();
  };
}
