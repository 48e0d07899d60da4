// The frame slider: a timeline track (role="slider", name "Frame") with a
// frame ruler, a diamond at every keyframe, rows for the selected nodes and
// the playhead.
//
// - Click or drag on the track goes to that frame (editor.goToFrame).
// - Drag a summary diamond to move that keyframe (editor.moveKeyframe on
//   release, one undo step); right-click a diamond for its menu.
// - Keyboard (Blender's keys on the ARIA slider): Left/Right ±1, Up/Down the
//   next / previous keyframe, Shift+Left/Right and Home/End the start / end,
//   PageDown/PageUp ±10. Handled keys stop here so the app's own arrow
//   shortcuts do not step a second time.
// - Wheel zooms around the pointer, Shift+wheel (or a horizontal wheel) pans;
//   double-click the ruler to see the whole range again.
//
// The canvas is repainted (coalesced to one paint per animation frame) only
// when keys, the integer frame, the selection, the zoom or the size change;
// during playback the playhead is a DOM element moved with a transform. A
// change of the integer frame alone only moves the current key's rim: the
// rest of the track (ruler, rows, every diamond) is kept in an offscreen
// layer and copied, since redrawing 1000 diamonds per frame is most of a
// scrub step's main-thread time on a software-rendered machine.

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import {
  beginPointerDrag,
  h,
  type PointerDrag,
  type PointerDragHandlers,
  ROW_HEIGHT_PX,
} from '../kit/index.ts';
import { openKeyframeMenu } from './keyframe-menu.ts';
import {
  drawCurrentKeys,
  drawTrack,
  type FrameScale,
  frameToX,
  type TrackColors,
  type TrackLayout,
  type TrackRow,
  xToFrame,
} from './timeline-draw.ts';
import {
  type FrameView,
  followFrame,
  keyframeNear,
  MIN_VISIBLE_FRAMES,
  movedFrames,
  sliderKeyFrame,
  wheelView,
} from './timeline-view.ts';

const RULER_HEIGHT = ROW_HEIGHT_PX;
const HEADER_WIDTH = 104;
/** Room right of the last frame so its diamond is not cut in half. */
const PAD_RIGHT = 12;
const PAD_LEFT = 12;
/** How close (CSS px) a press must be to a diamond to grab it. */
const HIT_RADIUS = 6;
/** Rows of selected nodes shown under the summary (more would not fit the panel). */
const MAX_NODE_ROWS = 6;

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
  /** What of the layer must be painted again: false = nothing (see #requestPaint). */
  #layerStale: false | 'all' | 'node-rows' = 'all';
  /** The rows the layer was drawn with: the rims go on the same rows. */
  #layerRows: TrackRow[] = [];
  #painted = { frame: -1, endFrame: -1 };
  /** A keyframe being dragged: its original frame and where it would land. */
  #keyDrag: { from: number; to: number } | null = null;
  /** The press on the track being followed (a scrub or a key drag). */
  #drag: PointerDrag | null = null;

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

    this.#resizeObserver = new ResizeObserver(() => this.#measure());
    this.#resizeObserver.observe(this.dom);

    // A selection change leaves the summary row (all of the scene's keys) as
    // it is: only the selected nodes' rows are painted again.
    const repaint = (): void => this.#requestPaint('node-rows');
    this.#unsubscribes.push(
      editor.on('frame', () => this.update()),
      editor.on('document', () => this.update(true)),
      editor.on('selection', repaint),
    );
    this.update(true);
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
    const rect = this.dom.getBoundingClientRect();
    const frame = Math.round(xToFrame(this.#scale(), clientX - rect.left));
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
    const x = frameToX(this.#scale(), this.#keyDrag?.to ?? this.#editor.frame);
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
    this.#canvas.width = Math.max(1, Math.round(width * dpr));
    this.#canvas.height = Math.max(1, Math.round(height * dpr));
    this.#canvas.style.width = `${width}px`;
    this.#canvas.style.height = `${height}px`;
    this.#placePlayhead();
    this.#layerStale = 'all';
    this.#paint();
  }

  /**
   * Paints in the next animation frame: 'all' of the track, its 'node-rows'
   * (the selection changed), or only the 'current-keys' rims (the frame changed).
   */
  #requestPaint(what: 'all' | 'node-rows' | 'current-keys' = 'all'): void {
    if (what === 'all' || (what === 'node-rows' && this.#layerStale === false)) {
      this.#layerStale = what;
    }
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
    };
  }

  #rows(): TrackRow[] {
    const editor = this.#editor;
    const frames = editor.keyframes();
    const summary: TrackRow = {
      label: 'Summary',
      frames: this.#keyDrag ? movedFrames(frames, this.#keyDrag) : frames,
      size: 5,
      summary: true,
    };
    const rows = [summary];
    const room = Math.floor((this.#height - RULER_HEIGHT) / ROW_HEIGHT_PX) - 1;
    const ids = editor.selection.slice(-Math.min(MAX_NODE_ROWS, Math.max(0, room)));
    for (const id of ids.reverse()) {
      const node = editor.node(id);
      if (node === undefined) continue;
      rows.push({
        label: node.name,
        frames: node.keys.map((k) => k.frame),
        size: 4,
        summary: false,
      });
    }
    return rows;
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
    const layer = this.#layer;
    if (this.#layerStale !== false) {
      if (layer.width !== this.#canvas.width || layer.height !== this.#canvas.height) {
        // Resizing clears the layer: all of it must be painted.
        layer.width = this.#canvas.width;
        layer.height = this.#canvas.height;
        this.#layerStale = 'all';
      }
      const layerCtx = layer.getContext('2d');
      if (layerCtx === null) return;
      layerCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
      this.#layerRows = this.#rows();
      const fromRow = this.#layerStale === 'node-rows' ? 1 : 0;
      drawTrack(layerCtx, layout, scale, this.#layerRows, this.#colors, fromRow);
      this.#layerStale = false;
    }
    // A 1:1 copy in device pixels: the same pixels as painting the track here.
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.#canvas.width, this.#canvas.height);
    ctx.drawImage(layer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const current = this.#keyDrag?.to ?? this.#editor.displayFrame;
    drawCurrentKeys(ctx, layout, scale, this.#layerRows, current, this.#colors);
    this.#painted = { frame: this.#editor.displayFrame, endFrame: this.#editor.scene.endFrame };
  }

  /** The keyframe whose summary diamond is under the point, if any. */
  #keyAt(clientX: number, clientY: number): number | undefined {
    const rect = this.dom.getBoundingClientRect();
    const y = clientY - rect.top;
    if (y < RULER_HEIGHT || y > RULER_HEIGHT + ROW_HEIGHT_PX) return undefined;
    return keyframeNear(this.#editor.keyframes(), this.#scale(), clientX - rect.left, HIT_RADIUS);
  }

  readonly #onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0 || this.#drag !== null) return;
    const rect = this.dom.getBoundingClientRect();
    if (e.clientX - rect.left < HEADER_WIDTH) return;
    e.preventDefault();
    this.dom.focus({ preventScroll: true });
    const key = this.#keyAt(e.clientX, e.clientY);
    if (key !== undefined && key !== 0) this.#beginKeyDrag(e, key);
    else this.#beginScrub(e);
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

  #beginKeyDrag(e: PointerEvent, from: number): void {
    this.#follow(
      e,
      {
        onMove: (ev) => {
          // Frame 0 is the base key: nothing may land there.
          const to = Math.max(1, this.#frameAtClientX(ev.clientX));
          if (this.#keyDrag?.to === to) return;
          this.#keyDrag = { from, to };
          this.dom.classList.add('tl-moving-key');
          this.#placePlayhead();
          this.#requestPaint();
        },
        onEnd: (commit, moved) => {
          const drag = this.#keyDrag;
          this.#keyDrag = null;
          this.dom.classList.remove('tl-moving-key');
          if (!moved) {
            // A click on a diamond goes to its frame.
            if (commit) this.#editor.goToFrame(from);
          } else if (commit && drag !== null && drag.to !== drag.from) {
            this.#editor.moveKeyframe(drag.from, drag.to);
            this.#editor.goToFrame(drag.to);
          }
          this.#placePlayhead();
          this.#requestPaint();
        },
      },
      'x',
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
    this.dom.classList.toggle('tl-over-key', this.#keyAt(e.clientX, e.clientY) !== undefined);
  };

  readonly #onContextMenu = (e: MouseEvent): void => {
    const key = this.#keyAt(e.clientX, e.clientY);
    if (key === undefined) return;
    e.preventDefault();
    openKeyframeMenu(this.#editor, key, e.clientX, e.clientY, this.dom);
  };

  readonly #onKeyDown = (e: KeyboardEvent): void => {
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
    const endFrame = this.#editor.scene.endFrame;
    if (endFrame <= MIN_VISIBLE_FRAMES) return;
    e.preventDefault();
    const rect = this.dom.getBoundingClientRect();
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
