// The graph editor (region "Graph editor"): the F-curves of the selected
// nodes — one per component, drawn from the scene's evaluation — with a
// channel list on the left (visibility, colours), axes with frame and value
// ticks, zoom / pan, Home to frame all, a Normalize toggle, and key and
// handle editing (gestures.ts) through editor commands, each gesture one
// undo step. It shares the timeline area with the dope sheet (panel.ts) and
// the dope sheet's key selection ({ nodeId, channel, frame } refs): a key
// point is selected when its ref is, so selecting "Translation X" at frame
// 12 shows Y and Z selected there too (hide curves to edit one alone).
//
//   ┌ [Normalize] [Frame all] ─────────────────────── 2 keys selected ┐
//   │ ▾ Box          │ 0     10     20     30     40                   │
//   │ ☑ ▌Translation X │  ╭──◆──╮                                      │
//   │ ☑ ▌Translation Y │ ◆╯      ╰──◆                                  │
//   └─────────────────┴─────────────────────────────────────────────────┘

import './graph-editor.css';
import type { Editor, Unsubscribe } from '../../../editor/index.ts';
import { h } from '../../kit/index.ts';
import { ChannelList } from './channels.ts';
import {
  type GraphColors,
  type GraphPaint,
  paintGraph,
  plotRect,
  readGraphColors,
} from './draw.ts';
import { drawnCurves } from './drawn.ts';
import { GraphGestures } from './gestures.ts';
import {
  openCurveMenu,
  openEasingMenu,
  openHandleTypeMenu,
  openInterpolationMenu,
} from './menus.ts';
import { GraphModel, normalizeMapping, type PlotCurve } from './model.ts';
import { curveKey, type GraphCurveId } from './samples.ts';
import { frameAllWindow, type GraphWindow, type PlotRect } from './view.ts';

/** Samples per CSS px of plot width (2 px per segment is smooth at any zoom). */
const SAMPLES_PER_PX = 0.5;

export class GraphEditor {
  readonly dom: HTMLElement;
  readonly plot: HTMLElement;
  readonly #editor: Editor;
  readonly #model: GraphModel;
  readonly #channels: ChannelList;
  readonly #canvas: HTMLCanvasElement;
  readonly #normalize: HTMLInputElement;
  readonly #status: HTMLElement;
  readonly #gestures: GraphGestures;
  readonly #hidden = new Set<string>();
  readonly #offs: Unsubscribe[] = [];
  readonly #resize: ResizeObserver;
  #window: GraphWindow = { frame0: -5, frame1: 105, value0: -2, value1: 2 };
  /** The node selection the view was last framed for: a new selection is framed at once, as Blender does on Home. */
  #framedFor: string | null = null;
  #width = 0;
  #height = 0;
  #paintHandle = 0;
  #colors: GraphColors | null = null;
  #shown = false;
  box: { x0: number; y0: number; x1: number; y1: number } | null = null;

  constructor(editor: Editor) {
    this.#editor = editor;
    this.#model = new GraphModel(editor);
    this.#channels = new ChannelList({
      isHidden: (c) => this.#hidden.has(curveKey(c)),
      setHidden: (curves, hidden) => {
        for (const c of curves) {
          if (hidden) this.#hidden.add(curveKey(c));
          else this.#hidden.delete(curveKey(c));
        }
        this.#channels.refresh();
        this.requestPaint();
      },
      selectChannel: (c, add) => this.#selectChannel(c, add),
    });
    this.#normalize = h('input', 'ap-chip-input', { type: 'checkbox', 'aria-label': 'Normalize' });
    this.#normalize.addEventListener('change', () => {
      this.frameAll();
      this.#normalize.closest('label')?.classList.toggle('ap-chip-on', this.#normalize.checked);
    });
    const normalizeChip = h(
      'label',
      'ap-chip ge-chip',
      { title: 'Show every curve scaled into −1…1 (compare shapes of different ranges)' },
      [this.#normalize, h('span', '', {}, ['Normalize'])],
    );
    const frameAll = h(
      'button',
      'ge-button',
      { type: 'button', title: 'Frame all visible curves (Home)' },
      ['Frame all'],
    );
    frameAll.addEventListener('click', () => this.frameAll());
    this.#status = h('div', 'ge-status', { role: 'status' });
    const toolbar = h('div', 'ge-toolbar', {}, [
      normalizeChip,
      frameAll,
      h('div', 'ge-spacer'),
      this.#status,
    ]);
    this.#canvas = h('canvas', 'ge-canvas', { 'aria-hidden': 'true' });
    this.plot = h(
      'div',
      'ge-plot',
      {
        tabindex: '0',
        role: 'application',
        'aria-roledescription': 'curve plot',
        'aria-label': 'Curves',
        title:
          'Click or drag a box to select keys (Shift adds); drag keys in time and value (Shift locks an axis); ' +
          'wheel zooms, Ctrl+wheel zooms values, Shift+wheel or middle-drag pans; T interpolation, E easing',
      },
      [this.#canvas],
    );
    this.dom = h(
      'section',
      'ge',
      { 'aria-label': 'Graph editor', 'data-shortcut-scope': 'graph' },
      [toolbar, h('div', 'ge-body', {}, [this.#channels.dom, this.plot])],
    );
    this.#gestures = new GraphGestures(editor, this);

    const rebuild = () => this.#rebuild();
    this.#offs.push(
      editor.on('document', () => {
        this.#model.prune();
        rebuild();
      }),
      editor.on('selection', rebuild),
      editor.on('keySelection', () => {
        this.#updateStatus();
        this.requestPaint();
      }),
      editor.on('frame', () => this.requestPaint()),
    );
    this.#resize = new ResizeObserver(() => this.#measure());
    this.#resize.observe(this.plot);
    this.#rebuild();
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.#offs.length = 0;
    this.#resize.disconnect();
    this.#gestures.dispose();
    if (this.#paintHandle !== 0) cancelAnimationFrame(this.#paintHandle);
    this.dom.remove();
  }

  /** Shown in the timeline area or not (hidden: no painting). */
  setShown(shown: boolean): void {
    this.#shown = shown;
    this.dom.hidden = !shown;
    if (shown) this.#measure();
    this.#rebuild();
  }

  get shown(): boolean {
    return this.#shown;
  }

  // ------------------------------------------------------------------ view

  get window(): GraphWindow {
    return this.#window;
  }

  setWindow(window: GraphWindow): void {
    this.#window = window;
    this.requestPaint();
  }

  get rect(): PlotRect {
    return plotRect(this.#width, this.#height);
  }

  get normalized(): boolean {
    return this.#normalize.checked;
  }

  /** Home: every visible curve over the whole animation, keys included. */
  frameAll(): void {
    const curves = this.plotCurves();
    let v0 = Number.POSITIVE_INFINITY;
    let v1 = Number.NEGATIVE_INFINITY;
    let f0 = 0;
    let f1 = this.#editor.scene.endFrame;
    for (const c of curves) {
      const lo = (c.min - c.offset) * c.scale;
      const hi = (c.max - c.offset) * c.scale;
      v0 = Math.min(v0, lo, hi);
      v1 = Math.max(v1, lo, hi);
      for (const key of c.keys) f1 = Math.max(f1, key.frame);
    }
    if (curves.length > 0) {
      // The keyed span when the keys sit well inside the timeline (Blender frames the keys).
      const frames = curves.flatMap((c) => c.keys.map((k) => k.frame));
      f0 = Math.min(...frames);
      f1 = Math.max(...frames);
    }
    this.#window = frameAllWindow(f0, f1, v0, v1);
    this.#framedFor = this.#selectionId();
    this.requestPaint();
  }

  // ------------------------------------------------------------------ curves

  /** The visible curves (hidden ones left out) with their Normalize mapping. */
  plotCurves(): PlotCurve[] {
    const normalize = this.normalized;
    return this.#model
      .curves()
      .filter((c) => !this.#hidden.has(c.id))
      .map((c) => ({ ...c, ...(normalize ? normalizeMapping(c) : { offset: 0, scale: 1 }) }));
  }

  // ------------------------------------------------------------------ menus (T, E, right-click)

  /** Where a menu opened from the keyboard goes: the last pointer position over the plot, else its middle. */
  #menuPoint(): { x: number; y: number } {
    const last = this.#gestures.lastPointer;
    if (last !== null) return last;
    const r = this.plot.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 3 };
  }

  interpolationMenu(at = this.#menuPoint()): void {
    openInterpolationMenu(this.#editor, at.x, at.y, this.plot);
  }

  easingMenu(at = this.#menuPoint()): void {
    openEasingMenu(this.#editor, at.x, at.y, this.plot);
  }

  handleTypeMenu(at = this.#menuPoint()): void {
    openHandleTypeMenu(this.#editor, at.x, at.y, this.plot);
  }

  contextMenu(x: number, y: number): void {
    openCurveMenu(this.#editor, x, y, this.plot, {
      interpolation: () => this.interpolationMenu({ x, y }),
      easing: () => this.easingMenu({ x, y }),
      handleType: () => this.handleTypeMenu({ x, y }),
      frameAll: () => this.frameAll(),
    });
  }

  deleteSelectedKeys(): void {
    const refs = this.#editor.keySelection;
    if (refs.length > 0) this.#editor.deleteKeys(refs);
  }

  // ------------------------------------------------------------------ painting

  requestPaint(): void {
    if (!this.#shown || this.#paintHandle !== 0) return;
    this.#paintHandle = requestAnimationFrame(() => {
      this.#paintHandle = 0;
      this.#paint();
    });
  }

  #selectionId(): string {
    return this.#editor.selection.join('\u0000');
  }

  #rebuild(): void {
    // Hidden, it lists nothing: its items ("Translation X") must not answer for the inspector's fields.
    this.#channels.setGroups(this.#shown ? this.#model.groups() : []);
    this.#updateStatus();
    // A new selection is framed at once; edits (a drag's previews included) keep the view.
    if (this.#shown && this.#width > 0 && this.#framedFor !== this.#selectionId()) this.frameAll();
    this.requestPaint();
  }

  #selectChannel(curve: GraphCurveId, add: boolean): void {
    const refs = this.#editor.keyRefs({ nodeIds: [curve.nodeId], channels: [curve.channel] });
    this.#editor.selectKeys(refs, add ? 'add' : 'replace');
  }

  #updateStatus(): void {
    const n = this.#editor.keySelection.length;
    const text =
      this.#editor.selection.length === 0
        ? ''
        : n === 0
          ? ''
          : `${n} ${n === 1 ? 'key' : 'keys'} selected`;
    if (this.#status.textContent !== text) this.#status.textContent = text;
  }

  #measure(): void {
    const rect = this.plot.getBoundingClientRect();
    const width = Math.floor(rect.width);
    const height = Math.floor(rect.height);
    if (width === this.#width && height === this.#height) return;
    const first = this.#width === 0;
    this.#width = width;
    this.#height = height;
    const dpr = window.devicePixelRatio || 1;
    this.#canvas.width = Math.max(1, Math.round(width * dpr));
    this.#canvas.height = Math.max(1, Math.round(height * dpr));
    this.#canvas.style.width = `${width}px`;
    this.#canvas.style.height = `${height}px`;
    if (first && width > 0) this.frameAll();
    this.requestPaint();
  }

  #paint(): void {
    if (this.#width === 0 || this.#height === 0) return;
    const ctx = this.#canvas.getContext('2d');
    if (ctx === null) return;
    this.#colors ??= readGraphColors(this.dom);
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const paint: GraphPaint = {
      width: this.#width,
      height: this.#height,
      window: this.#window,
      rect: this.rect,
      endFrame: this.#editor.scene.endFrame,
      playheadFrame: this.#editor.frame,
      curves: drawnCurves(
        this.#editor,
        this.#model,
        this.plotCurves(),
        this.#window,
        Math.max(16, this.rect.width * SAMPLES_PER_PX),
        this.#gestures.selectedHandle,
      ),
      box: this.box,
      normalized: this.normalized,
    };
    paintGraph(ctx, paint, this.#colors);
  }
}
