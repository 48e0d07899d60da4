// The dope sheet (region "Dope sheet"): the timeline track (slider "Frame")
// with one row of key diamonds per Summary / node / channel, the DOM row
// headers over its left column, an "Only selected" toggle in the corner and
// a status line "N keys selected". The rows are built here (rows.ts) and
// drawn by the track (TimelineHost); presses and keys on the track go to
// KeyGestures. Every edit is one editor command (see key-gestures.ts).
//
//   ┌ [✓ Only selected] ┬ ruler 0 ─ 10 ─ 20 ───────────────────────┐
//   │ Summary           │   ◆        ◆         ◆                     │
//   │ ▾ Arm             │   ◆        ◆                               │
//   │     Translation   │   ◆        ◇ (selected)                    │
//   └───────────────────┴──────────────────────── 2 keys selected ───┘

import './dope-sheet.css';
import type { Editor, Unsubscribe } from '../../../editor/index.ts';
import { h, ROW_HEIGHT_PX } from '../../kit/index.ts';
import { HEADER_WIDTH_PX, RULER_HEIGHT_PX, Timeline, type TimelineHost } from '../timeline.ts';
import type { TrackRows } from '../timeline-draw.ts';
import { keyframeNear } from '../timeline-view.ts';
import { RowHeaders } from './headers.ts';
import { KeyGestures } from './key-gestures.ts';
import { KeyMarks } from './key-marks.ts';
import {
  allNodeLines,
  buildDopeRows,
  type DopeRow,
  type NodeLine,
  type NodeLines,
  rowKeyRefs,
} from './rows.ts';

/** How close (CSS px) a press must be to a diamond to hit it. */
const HIT_RADIUS_PX = 6;
/** Half-diagonals of the diamonds, CSS px. */
const SUMMARY_DIAMOND_PX = 5;
const ROW_DIAMOND_PX = 4;

export interface DopeSheetOptions {
  /** The outliner's visible rows (its order and expand / collapse); default every node, expanded. */
  nodeLines?: NodeLines;
}

/** A diamond under the pointer: its row and frame. */
export interface DiamondHit {
  row: DopeRow;
  frame: number;
}

export class DopeSheet implements TimelineHost {
  readonly dom: HTMLElement;
  readonly timeline: Timeline;
  readonly #editor: Editor;
  readonly #headers: RowHeaders;
  readonly #marks: KeyMarks;
  readonly #gestures: KeyGestures;
  readonly #onlySelected: HTMLInputElement;
  readonly #status: HTMLElement;
  readonly #nodeLines: NodeLines | undefined;
  readonly #offs: Unsubscribe[] = [];
  readonly #expanded = new Set<string>();
  #rows: DopeRow[] = [];
  /** Whether #rows must be rebuilt (see #invalidateRows). */
  #rowsStale = false;
  /** A message that replaces the count until the selection changes ("Copied 3 keys"). */
  #statusNote: string | null = null;

  constructor(editor: Editor, options: DopeSheetOptions = {}) {
    this.#editor = editor;
    this.#nodeLines = options.nodeLines;
    this.timeline = new Timeline(editor);
    this.#marks = new KeyMarks(editor);
    this.#headers = new RowHeaders({
      activate: (row, e) => this.#activateRow(row, e),
      setExpanded: (row, expanded) => this.setExpanded(row.nodeId, expanded),
      selectRowKeys: (row) => editor.selectKeys(this.rowRefs(row), 'replace'),
      scrolled: () => this.timeline.requestPaint(),
    });
    this.#onlySelected = h('input', 'ds-only-input', {
      type: 'checkbox',
      'aria-label': 'Only selected',
    });
    this.#onlySelected.checked = true;
    this.#onlySelected.addEventListener('change', () => this.#invalidateRows());
    const corner = h(
      'label',
      'ds-corner',
      { title: 'Show only the selected nodes’ rows (off: every node)' },
      [this.#onlySelected, h('span', '', {}, ['Only selected'])],
    );
    this.#status = h('div', 'ds-status', { role: 'status' });
    this.dom = h('section', 'ds', { 'aria-label': 'Dope sheet' }, [
      this.timeline.dom,
      corner,
      this.#headers.dom,
      this.#status,
    ]);
    this.#gestures = new KeyGestures(editor, this, this.#marks);
    this.dom.addEventListener('keydown', (e) => {
      // The track hands its keys over through keyDown (before its slider keys); the headers keep arrows.
      if (e.target === this.timeline.dom) return;
      if (this.#gestures.keyDown(e)) {
        e.preventDefault();
        e.stopPropagation();
      }
    });
    this.timeline.setHost(this);

    const repaint = () => this.timeline.requestPaint();
    this.#offs.push(
      editor.on('document', () => {
        this.#marks.documentChanged();
        this.#invalidateRows();
      }),
      editor.on('selection', () => this.#selectionChanged()),
      editor.on('keySelection', () => {
        this.#statusNote = null;
        this.#updateStatus();
        repaint();
      }),
      editor.on('keyDrag', () => this.#gestures.dragChanged()),
    );
    if (this.#nodeLines !== undefined)
      this.#offs.push(this.#nodeLines.onChange(() => this.#invalidateRows()));
    this.#rebuild();
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.#offs.length = 0;
    this.#gestures.dispose();
    this.#headers.dispose();
    this.timeline.dispose();
    this.dom.remove();
  }

  get rows(): readonly DopeRow[] {
    this.#ensureRows();
    return this.#rows;
  }

  setExpanded(nodeId: string, expanded: boolean): void {
    if (expanded === this.#expanded.has(nodeId)) return;
    if (expanded) this.#expanded.add(nodeId);
    else this.#expanded.delete(nodeId);
    this.#invalidateRows();
  }

  /** Shows `note` in the status line until the key selection changes. */
  note(note: string): void {
    this.#statusNote = note;
    this.#updateStatus();
  }

  /** Every key of `row`. */
  rowRefs(row: DopeRow) {
    return rowKeyRefs(this.#editor, row, 0, Number.POSITIVE_INFINITY);
  }

  /** The row under viewport y `clientY`, if any. */
  rowAt(clientY: number): DopeRow | undefined {
    this.#ensureRows();
    const index = this.#rowIndexAt(clientY);
    return index === undefined ? undefined : this.#rows[index];
  }

  /** The diamond nearest to the point within HIT_RADIUS_PX, if any. */
  diamondAt(clientX: number, clientY: number): DiamondHit | undefined {
    const row = this.rowAt(clientY);
    if (row === undefined) return undefined;
    const rect = this.timeline.dom.getBoundingClientRect();
    const x = clientX - rect.left;
    if (x < HEADER_WIDTH_PX) return undefined;
    const { frames } = this.#marks.marks(row);
    const best = keyframeNear(frames, this.timeline.frameScale, x, HIT_RADIUS_PX);
    return best === undefined ? undefined : { row, frame: best };
  }

  /** The keys drawn inside the viewport rectangle: the rows it touches, the frames it spans. */
  refsInBox(x0: number, y0: number, x1: number, y1: number) {
    this.#ensureRows();
    const top = Math.min(y0, y1);
    const bottom = Math.max(y0, y1);
    const n = this.#rows.length;
    const rect = this.timeline.dom.getBoundingClientRect();
    const rowAt = (clientY: number) =>
      Math.floor(
        (Math.max(0, clientY - rect.top - RULER_HEIGHT_PX) + this.#headers.scrollTop) /
          ROW_HEIGHT_PX,
      );
    const first = rowAt(top);
    const last = Math.min(n - 1, rowAt(bottom));
    const from = Math.ceil(this.timeline.frameAtClientX(Math.min(x0, x1)));
    const to = Math.floor(this.timeline.frameAtClientX(Math.max(x0, x1)));
    if (to < from || first > last) return [];
    return this.#rows
      .slice(first, last + 1)
      .flatMap((row) => rowKeyRefs(this.#editor, row, from, to));
  }

  // ---------------------------------------------------------------- TimelineHost

  trackRows(heightPx: number): TrackRows {
    this.#ensureRows();
    const scrollTop = this.#headers.scrollTop;
    const first = Math.max(0, Math.floor(scrollTop / ROW_HEIGHT_PX));
    const count = Math.ceil((heightPx - RULER_HEIGHT_PX) / ROW_HEIGHT_PX) + 1;
    const rows = this.#rows.slice(first, first + count).map((row) => {
      const marks = this.#marks.marks(row);
      return {
        frames: marks.frames,
        selected: marks.selected,
        size: row.kind === 'summary' ? SUMMARY_DIAMOND_PX : ROW_DIAMOND_PX,
        summary: row.kind === 'summary',
      };
    });
    return { rows, first, topPx: first * ROW_HEIGHT_PX - scrollTop };
  }

  press(e: PointerEvent): boolean {
    return this.#gestures.press(e);
  }

  contextMenu(e: MouseEvent): void {
    this.#gestures.contextMenu(e);
  }

  keyDown(e: KeyboardEvent): boolean {
    return this.#gestures.keyDown(e);
  }

  wheelRows(e: WheelEvent): boolean {
    return this.#headers.scrollBy(e.deltaMode === 1 ? e.deltaY * ROW_HEIGHT_PX : e.deltaY);
  }

  playheadFrame(): number | null {
    return this.#gestures.playheadFrame();
  }

  // ---------------------------------------------------------------- internals

  /** Index of the row under `clientY`, if any. */
  #rowIndexAt(clientY: number): number | undefined {
    const rect = this.timeline.dom.getBoundingClientRect();
    const y = clientY - rect.top - RULER_HEIGHT_PX;
    if (y < 0) return undefined;
    const index = Math.floor((y + this.#headers.scrollTop) / ROW_HEIGHT_PX);
    return index < this.#rows.length ? index : undefined;
  }

  #lines(): readonly NodeLine[] {
    if (this.#onlySelected.checked) return [];
    return this.#nodeLines?.lines() ?? allNodeLines(this.#editor.scene.root);
  }

  /**
   * The rows are out of date: rebuilt once, when first asked for or at the
   * end of the current task, however many changes led here (a document
   * change arrives both directly and through the outliner's rows).
   */
  #invalidateRows(): void {
    if (this.#rowsStale) return;
    this.#rowsStale = true;
    queueMicrotask(() => this.#ensureRows());
  }

  #ensureRows(): void {
    if (this.#rowsStale) this.#rebuild();
  }

  #rebuild(): void {
    this.#rowsStale = false;
    const editor = this.#editor;
    for (const id of this.#expanded) if (editor.node(id) === undefined) this.#expanded.delete(id);
    const rows = buildDopeRows(editor, this.#lines(), this.#onlySelected.checked, this.#expanded);
    // Most document changes (keys moved, a value edited) leave the rows as they were.
    if (sameRows(rows, this.#rows)) {
      this.#headers.setSelectedNodes(new Set(editor.selection));
    } else {
      this.#rows = rows;
      this.#headers.setRows(rows, new Set(editor.selection));
    }
    this.#updateStatus();
    this.timeline.requestPaint();
  }

  /** The node selection changed: it picks the rows while "Only selected" is on, else it only marks headers. */
  #selectionChanged(): void {
    if (this.#onlySelected.checked) this.#invalidateRows();
    else if (!this.#rowsStale) this.#headers.setSelectedNodes(new Set(this.#editor.selection));
  }

  #activateRow(row: DopeRow, e: MouseEvent | KeyboardEvent): void {
    if (row.kind === 'summary') return;
    const toggle = e.ctrlKey || e.metaKey || e.shiftKey;
    this.#editor.select(row.nodeId, toggle ? 'toggle' : 'replace');
  }

  #updateStatus(): void {
    const n = this.#editor.keySelection.length;
    const text = this.#statusNote ?? (n === 0 ? '' : `${n} ${n === 1 ? 'key' : 'keys'} selected`);
    if (this.#status.textContent !== text) this.#status.textContent = text;
  }
}

/** Whether two row lists show the same thing (rows are plain values). */
function sameRows(a: readonly DopeRow[], b: readonly DopeRow[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) {
    const x = a[i];
    const y = b[i];
    if (
      x.key !== y.key ||
      x.level !== y.level ||
      x.label !== y.label ||
      x.name !== y.name ||
      x.expanded !== y.expanded
    ) {
      return false;
    }
  }
  return true;
}
