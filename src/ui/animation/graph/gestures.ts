// The graph editor's pointer gestures on the plot: click / Shift+click /
// box-select keys; drag selected keys in time (whole frames) and value
// (Shift locks the axis the pointer moved less along); drag a Bezier handle;
// press the ruler to scrub; middle-drag pans; the wheel zooms time about the
// pointer, Ctrl+wheel zooms values, Shift+wheel pans. Each drag is one
// previewBatch (the document shows it live) committed as ONE undo step, or
// reverted on Escape.

import type { Editor, KeyRef } from '../../../editor/index.ts';
import { beginPointerDrag } from '../../kit/index.ts';
import { HANDLE_RADIUS_PX, KEY_RADIUS_PX } from './draw.ts';
import type { GraphEditor } from './graph-editor.ts';
import { setHandleOffset } from './handles.ts';
import { KeyDragSession } from './key-drag-session.ts';
import type { PlotCurve } from './model.ts';
import { frameToX, panWindow, valueToY, xToFrame, yToValue, zoomWindow } from './view.ts';

/** How close (CSS px) a press must be to a key or handle to hit it. */
const HIT_PX = 7;
/** The wheel's zoom per pixel of deltaY (the dope sheet's rate). */
const WHEEL_ZOOM_PER_PX = 0.0015;

export interface HandleHit {
  readonly curve: string;
  readonly frame: number;
  readonly side: 'in' | 'out';
}

interface KeyHit {
  readonly curve: PlotCurve;
  readonly frame: number;
}

function refOf(curve: PlotCurve, frame: number): KeyRef {
  return { nodeId: curve.nodeId, channel: curve.channel, frame };
}

export class GraphGestures {
  readonly #editor: Editor;
  readonly #graph: GraphEditor;
  readonly #offs: (() => void)[] = [];
  /** The last pointer position over the plot (viewport px), where T / E open their menus. */
  lastPointer: { x: number; y: number } | null = null;
  /** The handle last pressed, drawn highlighted. */
  selectedHandle: HandleHit | null = null;

  constructor(editor: Editor, graph: GraphEditor) {
    this.#editor = editor;
    this.#graph = graph;
    const plot = graph.plot;
    const on = <K extends keyof HTMLElementEventMap>(
      type: K,
      fn: (e: HTMLElementEventMap[K]) => void,
      options?: AddEventListenerOptions,
    ) => {
      plot.addEventListener(type, fn as EventListener, options);
      this.#offs.push(() => plot.removeEventListener(type, fn as EventListener, options));
    };
    on('pointerdown', (e) => this.#press(e));
    on('pointermove', (e) => {
      this.lastPointer = { x: e.clientX, y: e.clientY };
    });
    on('pointerleave', () => {
      this.lastPointer = null;
    });
    on('wheel', (e) => this.#wheel(e), { passive: false });
    on('contextmenu', (e) => {
      e.preventDefault();
      const hit = this.#keyAt(e.clientX, e.clientY);
      if (hit !== undefined && !this.#isSelected(hit)) {
        this.#editor.selectKeys([refOf(hit.curve, hit.frame)], 'replace');
      }
      this.#graph.contextMenu(e.clientX, e.clientY);
    });
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.#offs.length = 0;
  }

  // ---------------------------------------------------------------- hit testing

  #local(clientX: number, clientY: number): { x: number; y: number } {
    const r = this.#graph.plot.getBoundingClientRect();
    return { x: clientX - r.left, y: clientY - r.top };
  }

  #isSelected(hit: KeyHit): boolean {
    return this.#editor.isKeySelected(hit.curve.nodeId, hit.curve.channel, hit.frame);
  }

  /** The key point nearest to the pointer within HIT_PX, if any. */
  #keyAt(clientX: number, clientY: number): KeyHit | undefined {
    const { x, y } = this.#local(clientX, clientY);
    const w = this.#graph.window;
    const r = this.#graph.rect;
    let best: KeyHit | undefined;
    let bestD = HIT_PX + KEY_RADIUS_PX / 2;
    for (const curve of this.#graph.plotCurves()) {
      for (const key of curve.keys) {
        const kx = frameToX(w, r, key.frame);
        const ky = valueToY(w, r, (key.value - curve.offset) * curve.scale);
        const d = Math.hypot(kx - x, ky - y);
        if (d < bestD) {
          bestD = d;
          best = { curve, frame: key.frame };
        }
      }
    }
    return best;
  }

  /** A handle end of a selected key within HIT_PX, if any (handles are drawn for selected keys only). */
  #handleAt(
    clientX: number,
    clientY: number,
  ): { curve: PlotCurve; frame: number; side: 'in' | 'out' } | undefined {
    const { x, y } = this.#local(clientX, clientY);
    const w = this.#graph.window;
    const r = this.#graph.rect;
    for (const curve of this.#graph.plotCurves()) {
      for (const key of curve.keys) {
        if (
          key.handles === undefined ||
          !this.#editor.isKeySelected(curve.nodeId, curve.channel, key.frame)
        ) {
          continue;
        }
        for (const side of ['in', 'out'] as const) {
          const offset = key.handles[side];
          if (offset === undefined) continue;
          const hx = frameToX(w, r, key.frame + offset[0]);
          const hy = valueToY(w, r, (key.value + offset[1] - curve.offset) * curve.scale);
          if (Math.hypot(hx - x, hy - y) <= HIT_PX + HANDLE_RADIUS_PX / 2) {
            return { curve, frame: key.frame, side };
          }
        }
      }
    }
    return undefined;
  }

  // ---------------------------------------------------------------- presses

  #press(e: PointerEvent): void {
    const plot = this.#graph.plot;
    if (e.button === 1) {
      e.preventDefault();
      this.#pan(e);
      return;
    }
    if (e.button !== 0) return;
    plot.focus({ preventScroll: true });
    const { x, y } = this.#local(e.clientX, e.clientY);
    const r = this.#graph.rect;
    if (y < r.top) {
      this.#scrub(e);
      return;
    }
    if (x < r.left) return;
    const handle = this.#handleAt(e.clientX, e.clientY);
    if (handle !== undefined) {
      this.#dragHandle(e, handle);
      return;
    }
    const hit = this.#keyAt(e.clientX, e.clientY);
    if (hit !== undefined) {
      this.#pressKey(e, hit);
      return;
    }
    this.#boxSelect(e);
  }

  #scrub(e: PointerEvent): void {
    const go = (clientX: number) => {
      const { x } = this.#local(clientX, 0);
      this.#editor.goToFrame(Math.round(xToFrame(this.#graph.window, this.#graph.rect, x)));
    };
    go(e.clientX);
    beginPointerDrag(
      e,
      { onMove: (m) => go(m.clientX) },
      { threshold: 'none', capture: this.#graph.plot },
    );
  }

  #pan(e: PointerEvent): void {
    let last = { x: e.clientX, y: e.clientY };
    beginPointerDrag(
      e,
      {
        onMove: (m) => {
          this.#graph.setWindow(
            panWindow(this.#graph.window, this.#graph.rect, m.clientX - last.x, m.clientY - last.y),
          );
          last = { x: m.clientX, y: m.clientY };
        },
      },
      { threshold: 'none', capture: this.#graph.plot },
    );
  }

  #wheel(e: WheelEvent): void {
    e.preventDefault();
    const graph = this.#graph;
    const w = graph.window;
    const r = graph.rect;
    const { x, y } = this.#local(e.clientX, e.clientY);
    const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    const dx = e.deltaMode === 1 ? e.deltaX * 16 : e.deltaX;
    if (e.shiftKey || Math.abs(dx) > Math.abs(dy)) {
      graph.setWindow(panWindow(w, r, -(e.shiftKey ? dy : dx), 0));
      return;
    }
    const factor = Math.exp(dy * WHEEL_ZOOM_PER_PX);
    if (e.ctrlKey || e.metaKey) graph.setWindow(zoomWindow(w, 'value', factor, yToValue(w, r, y)));
    else graph.setWindow(zoomWindow(w, 'frame', factor, xToFrame(w, r, x)));
  }

  /** Press on a key: select it (Shift: add), then a drag moves the selection; a click settles the selection. */
  #pressKey(e: PointerEvent, hit: KeyHit): void {
    const editor = this.#editor;
    const ref = refOf(hit.curve, hit.frame);
    const wasSelected = this.#isSelected(hit);
    if (!wasSelected) editor.selectKeys([ref], e.shiftKey ? 'add' : 'replace');
    const shift = e.shiftKey;
    const start = { x: e.clientX, y: e.clientY };
    let drag: KeyDragSession | null = null;
    beginPointerDrag(
      e,
      {
        onStart: () => {
          drag = new KeyDragSession(editor, this.#graph);
        },
        onMove: (m) => drag?.move(m.clientX - start.x, m.clientY - start.y, m.shiftKey),
        onEnd: (commit, dragged) => {
          if (dragged) {
            if (commit) editor.commitPreview();
            else editor.cancelPreview();
            return;
          }
          if (!commit || !wasSelected) return;
          // A click on a selected key: Shift unselects it, else it becomes the only one.
          editor.selectKeys([ref], shift ? 'toggle' : 'replace');
        },
      },
      { capture: this.#graph.plot },
    );
  }

  #dragHandle(e: PointerEvent, hit: { curve: PlotCurve; frame: number; side: 'in' | 'out' }): void {
    const editor = this.#editor;
    const graph = this.#graph;
    const { curve, frame, side } = hit;
    this.selectedHandle = { curve: curve.id, frame, side };
    graph.requestPaint();
    const key = curve.keys.find((k) => k.frame === frame);
    if (key === undefined) return;
    beginPointerDrag(
      e,
      {
        onMove: (m) => {
          const { x, y } = this.#local(m.clientX, m.clientY);
          const w = graph.window;
          const r = graph.rect;
          let dFrame = xToFrame(w, r, x) - frame;
          // An in-handle points back in time, an out-handle forward (V2.md).
          dFrame = side === 'in' ? Math.min(0, dFrame) : Math.max(0, dFrame);
          const dValue = yToValue(w, r, y) / curve.scale + curve.offset - key.value;
          editor.previewBatch(`Drag ${side === 'in' ? 'in' : 'out'}-handle`, () =>
            setHandleOffset(editor, refOf(curve, frame), curve.component, side, [dFrame, dValue]),
          );
        },
        onEnd: (commit) => {
          if (commit) editor.commitPreview();
          else editor.cancelPreview();
        },
      },
      { capture: graph.plot },
    );
  }

  #boxSelect(e: PointerEvent): void {
    const editor = this.#editor;
    const graph = this.#graph;
    const start = this.#local(e.clientX, e.clientY);
    const shift = e.shiftKey;
    beginPointerDrag(
      e,
      {
        onMove: (m) => {
          const p = this.#local(m.clientX, m.clientY);
          graph.box = { x0: start.x, y0: start.y, x1: p.x, y1: p.y };
          graph.requestPaint();
        },
        onEnd: (commit, dragged) => {
          const box = graph.box;
          graph.box = null;
          graph.requestPaint();
          if (!commit) return;
          if (!dragged || box === null) {
            if (!shift) editor.selectKeys([], 'replace');
            return;
          }
          editor.selectKeys(this.#refsInBox(box), shift ? 'add' : 'replace');
        },
      },
      { capture: graph.plot },
    );
  }

  #refsInBox(box: { x0: number; y0: number; x1: number; y1: number }): KeyRef[] {
    const w = this.#graph.window;
    const r = this.#graph.rect;
    const [xa, xb] = [Math.min(box.x0, box.x1), Math.max(box.x0, box.x1)];
    const [ya, yb] = [Math.min(box.y0, box.y1), Math.max(box.y0, box.y1)];
    const refs: KeyRef[] = [];
    for (const curve of this.#graph.plotCurves()) {
      for (const key of curve.keys) {
        const x = frameToX(w, r, key.frame);
        const y = valueToY(w, r, (key.value - curve.offset) * curve.scale);
        if (x >= xa && x <= xb && y >= ya && y <= yb) refs.push(refOf(curve, key.frame));
      }
    }
    return refs;
  }
}
