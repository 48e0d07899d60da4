// What the mouse and the keyboard do to keys in the dope sheet. Each edit is
// ONE editor command, so one undo step: a move, duplicate or scale is the
// core's key drag (beginKeyDrag, previewKeyDrag / previewKeyScale, then
// commitKeyDrag or cancelKeyDrag; the keys are drawn where keyDragFrame puts
// them), Delete one deleteKeys, a paste one pasteKeys.
//
//   click a diamond            select what it stands for (Shift / Ctrl: toggle)
//   drag on empty space        box select (Shift: add, Ctrl: toggle; with
//                              Shift / Ctrl a box may start on a diamond)
//   drag a diamond             move the selection in whole frames (Esc cancels)
//   Alt+drag                   scale the selection in time around the playhead
//   G / S / Shift+D            grab / scale / duplicate-and-grab, then mouse or
//                              Left / Right; Enter or click confirms, Esc or
//                              right-click cancels
//   Left / Right               nudge the selection by one frame
//   Delete, X                  delete;  Ctrl+C / Ctrl+V copy / paste at the playhead
//   Ctrl+A                     select all keys;  Alt+A, Esc: none
//   right-click a key          Delete keys, Copy, Paste, Select all keys on this frame / row
//
// The pointer sessions are kit's beginPointerDrag (its threshold, Escape);
// the grab / scale modes are modal like Blender's, listening on `document`
// only while they last.

import type { Editor, KeyRef } from '../../../editor/index.ts';
import { beginPointerDrag, h, hasCommandModifier, isTextEntry } from '../../kit/index.ts';
import { openActionMenu } from '../keyframe-menu.ts';
import { frameToX } from '../timeline-draw.ts';
import type { DiamondHit, DopeSheet } from './dope-sheet.ts';
import type { KeyMarks, KeyPreview } from './key-marks.ts';
import { rowKeyRefs } from './rows.ts';

/** The smallest scale factor a drag gives (0 would stack every key on the pivot). */
const MIN_FACTOR = 0.05;
/** Factor change per Left / Right press while scaling. */
const FACTOR_STEP = 0.1;
/** Pixels of travel per 1.0 of factor when a scale starts at the pivot itself. */
const PX_PER_FACTOR = 100;

/** A G / S / Shift+D mode: the core's key drag follows the mouse and Left / Right until confirmed. */
interface Modal {
  kind: 'grab' | 'scale';
  /** Viewport x where the pointer run started (null: the next pointer move sets it). */
  originX: number | null;
  /** The drag's offset or factor when that run started. */
  start: number;
}

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

export class KeyGestures {
  readonly #editor: Editor;
  readonly #sheet: DopeSheet;
  readonly #marks: KeyMarks;
  readonly #label: HTMLElement;
  readonly #box: HTMLElement;
  /** A G / S / Shift+D mode while it lasts. */
  #modal: Modal | null = null;
  /** The frame the playhead follows during a drag that began on a key at the current frame. */
  #followFrom: number | null = null;
  /** The nodes the copied keys came from (pasting elsewhere needs other nodes selected). */
  #copiedFrom: ReadonlySet<string> = new Set();

  constructor(editor: Editor, sheet: DopeSheet, marks: KeyMarks) {
    this.#editor = editor;
    this.#sheet = sheet;
    this.#marks = marks;
    this.#label = h('div', 'ds-drag-label', { 'aria-hidden': 'true' });
    this.#label.hidden = true;
    this.#box = h('div', 'ds-box', { 'aria-hidden': 'true' });
    this.#box.hidden = true;
    sheet.dom.append(this.#box, this.#label);
  }

  dispose(): void {
    this.#endModal(false);
  }

  playheadFrame(): number | null {
    const drag = this.#editor.keyDrag;
    return this.#followFrom === null || drag === null ? null : this.#followFrom + drag.deltaFrames;
  }

  /** The editor's key drag began, moved or ended: draw it (and end a G / S mode it ended). */
  dragChanged(): void {
    const editor = this.#editor;
    const drag = editor.keyDrag;
    if (drag === null) {
      this.#showPreview(null, '');
      if (this.#modal !== null) this.#stopModal();
      return;
    }
    const delta = drag.deltaFrames;
    const text =
      drag.mode === 'scale'
        ? `×${drag.factor.toFixed(2)}`
        : delta > 0
          ? `+${delta}`
          : delta < 0
            ? `−${-delta}`
            : '0';
    this.#showPreview(
      {
        refs: drag.refs,
        target: (f) => editor.keyDragFrame(f),
        duplicate: drag.mode === 'duplicate',
      },
      text,
    );
  }

  // ---------------------------------------------------------------- pointer

  press(e: PointerEvent): boolean {
    const editor = this.#editor;
    if (this.#modal !== null) {
      this.#endModal(true);
      return true;
    }
    const hit = this.#sheet.diamondAt(e.clientX, e.clientY);
    if (e.altKey && editor.keySelection.length > 0) {
      this.#beginPointerScale(e);
      return true;
    }
    if (hit !== undefined) this.#pressKey(e, hit);
    else this.#beginBox(e);
    return true;
  }

  #pressKey(e: PointerEvent, hit: DiamondHit): void {
    const editor = this.#editor;
    const refs = rowKeyRefs(editor, hit.row, hit.frame, hit.frame);
    // Shift / Ctrl: a click toggles the diamond, a drag draws a box (where
    // every frame has a diamond, a box must be able to start on one).
    if (e.shiftKey || hasCommandModifier(e)) {
      this.#beginBox(e, () => editor.selectKeys(refs, 'toggle'));
      return;
    }
    const wasSelected = refs.every((r) => editor.isKeySelected(r.nodeId, r.channel, r.frame));
    if (!wasSelected) editor.selectKeys(refs, 'replace');
    const follow = hit.frame === editor.displayFrame;
    // Offsets count from the press, not from where the drag threshold was passed.
    const originFrame = this.#sheet.timeline.frameAtClientX(e.clientX);
    beginPointerDrag(
      e,
      {
        onStart: () => {
          if (editor.keySelection.length === 0) return;
          this.#followFrom = follow ? hit.frame : null;
          editor.beginKeyDrag(editor.keySelection);
        },
        onMove: (ev) => {
          if (editor.keyDrag === null) return;
          editor.previewKeyDrag(this.#sheet.timeline.frameAtClientX(ev.clientX) - originFrame);
        },
        onEnd: (commit, dragged) => {
          const follow = this.#followFrom;
          this.#followFrom = null;
          if (!dragged) {
            // A plain click on a selected key narrows the selection to it.
            if (commit && wasSelected) editor.selectKeys(refs, 'replace');
            return;
          }
          const delta = editor.keyDrag?.deltaFrames ?? 0;
          if (commit) {
            editor.commitKeyDrag();
            if (follow !== null && delta !== 0 && follow !== 0) editor.goToFrame(follow + delta);
          } else {
            editor.cancelKeyDrag();
          }
          this.#sheet.timeline.requestPaint();
        },
      },
      { threshold: 'x', capture: this.#sheet.timeline.dom },
    );
  }

  /** A box select from the press `e`; a click without a drag runs `onClick` (default: select none, unless Shift / Ctrl). */
  #beginBox(e: PointerEvent, onClick?: () => void): void {
    const editor = this.#editor;
    const sheetRect = () => this.#sheet.dom.getBoundingClientRect();
    const x0 = e.clientX;
    const y0 = e.clientY;
    let x1 = x0;
    let y1 = y0;
    const place = () => {
      const r = sheetRect();
      const box = this.#box.style;
      box.left = `${Math.min(x0, x1) - r.left}px`;
      box.top = `${Math.min(y0, y1) - r.top}px`;
      box.width = `${Math.abs(x1 - x0)}px`;
      box.height = `${Math.abs(y1 - y0)}px`;
    };
    beginPointerDrag(
      e,
      {
        onStart: () => {
          this.#box.hidden = false;
          place();
        },
        onMove: (ev) => {
          x1 = ev.clientX;
          y1 = ev.clientY;
          place();
        },
        onEnd: (commit, dragged) => {
          this.#box.hidden = true;
          if (!commit) return;
          if (!dragged) {
            if (onClick !== undefined) onClick();
            else if (!e.shiftKey && !hasCommandModifier(e)) editor.selectKeys([], 'replace');
            return;
          }
          const refs = this.#sheet.refsInBox(x0, y0, x1, y1);
          const mode = e.shiftKey ? 'add' : hasCommandModifier(e) ? 'toggle' : 'replace';
          editor.selectKeys(refs, mode);
        },
      },
      { threshold: 'distance', capture: this.#sheet.timeline.dom },
    );
  }

  #beginPointerScale(e: PointerEvent): void {
    const editor = this.#editor;
    editor.beginKeyDrag(editor.keySelection, { mode: 'scale' });
    if (editor.keyDrag === null) return;
    beginPointerDrag(
      e,
      {
        onMove: (ev) => this.#scaleTo(e.clientX, 1, ev.clientX),
        onEnd: (commit, dragged) => {
          if (commit && dragged) editor.commitKeyDrag();
          else editor.cancelKeyDrag();
        },
      },
      { threshold: 'x', capture: this.#sheet.timeline.dom },
    );
  }

  contextMenu(e: MouseEvent): void {
    const editor = this.#editor;
    const row = this.#sheet.rowAt(e.clientY);
    if (row === undefined) return;
    e.preventDefault();
    if (this.#modal !== null) {
      this.#endModal(false);
      return;
    }
    const hit = this.#sheet.diamondAt(e.clientX, e.clientY);
    if (hit !== undefined) {
      const refs = rowKeyRefs(editor, hit.row, hit.frame, hit.frame);
      if (!refs.some((r) => editor.isKeySelected(r.nodeId, r.channel, r.frame))) {
        editor.selectKeys(refs, 'replace');
      }
    }
    const some = editor.keySelection.length > 0;
    const frame =
      hit?.frame ?? Math.max(0, Math.round(this.#sheet.timeline.frameAtClientX(e.clientX)));
    openActionMenu(
      hit === undefined ? row.name : `Keys at frame ${frame}`,
      [
        { label: 'Delete keys', hint: 'Del', disabled: !some, run: () => this.#delete() },
        { label: 'Copy', hint: 'Ctrl+C', disabled: !some, run: () => this.#copy() },
        {
          label: 'Paste',
          hint: 'Ctrl+V',
          disabled: editor.keyClipboardSize === 0,
          run: () => this.#paste(),
        },
        {
          label: 'Select all keys on this frame',
          disabled: false,
          run: () => editor.selectKeys(editor.keyRefs({ fromFrame: frame, toFrame: frame })),
        },
        {
          label: 'Select all keys on this row',
          disabled: false,
          run: () => editor.selectKeys(this.#sheet.rowRefs(row)),
        },
      ],
      e.clientX,
      e.clientY,
      this.#sheet.timeline.dom,
    );
  }

  // ---------------------------------------------------------------- keyboard

  /** A key press in the dope sheet; true when it was one of ours. */
  keyDown(e: KeyboardEvent): boolean {
    if (e.isComposing || isTextEntry(e.target)) return false;
    if (this.#modal !== null) return this.#modalKey(e);
    const editor = this.#editor;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    const selection = editor.keySelection;
    const some = selection.length > 0;
    if (hasCommandModifier(e) && !e.altKey && !e.shiftKey) {
      switch (key) {
        case 'a':
          editor.selectKeys(editor.keyRefs(), 'replace');
          return true;
        case 'c':
          if (!some) return false;
          this.#copy();
          return true;
        case 'v':
          this.#paste();
          return true;
        default:
          return false;
      }
    }
    if (hasCommandModifier(e)) return false;
    if (e.altKey) {
      if (key !== 'a' || e.shiftKey) return false;
      editor.selectKeys([], 'replace');
      return true;
    }
    if (e.shiftKey) {
      if (key !== 'd' || !some) return false;
      this.#startModal('grab', 'duplicate');
      return true;
    }
    switch (key) {
      case 'Escape':
        if (!some) return false;
        editor.selectKeys([], 'replace');
        return true;
      case 'g':
        if (!some) return false;
        this.#startModal('grab', 'move');
        return true;
      case 's':
        if (!some) return false;
        this.#startModal('scale', 'scale');
        return true;
      case 'Delete':
      case 'Backspace':
      case 'x':
        if (!some) return false;
        this.#delete();
        return true;
      case 'ArrowLeft':
      case 'ArrowRight':
        if (!some) return false;
        editor.moveKeys(selection, key === 'ArrowLeft' ? -1 : 1);
        return true;
      default:
        return false;
    }
  }

  #modalKey(e: KeyboardEvent): boolean {
    const modal = this.#modal!;
    switch (e.key) {
      case 'Escape':
        this.#endModal(false);
        return true;
      case 'Enter':
      case ' ':
        this.#endModal(true);
        return true;
      case 'ArrowLeft':
      case 'ArrowRight': {
        const step = e.key === 'ArrowLeft' ? -1 : 1;
        const drag = this.#editor.keyDrag;
        if (drag === null) return true;
        if (modal.kind === 'grab') this.#editor.previewKeyDrag(drag.deltaFrames + step);
        else this.#setFactor(drag.factor + step * FACTOR_STEP);
        // The keyboard moved it: the mouse goes on from here.
        modal.originX = null;
        return true;
      }
      default:
        // Other keys do nothing while grabbing or scaling (as in Blender).
        return !['Shift', 'Control', 'Alt', 'Meta'].includes(e.key);
    }
  }

  // ---------------------------------------------------------------- modal grab / scale

  #startModal(kind: Modal['kind'], mode: 'move' | 'duplicate' | 'scale'): void {
    const editor = this.#editor;
    editor.beginKeyDrag(editor.keySelection, { mode });
    if (editor.keyDrag === null) return;
    this.#modal = { kind, originX: null, start: kind === 'scale' ? 1 : 0 };
    document.addEventListener('pointermove', this.#onModalMove);
    document.addEventListener('pointerdown', this.#onModalDown, true);
    this.#sheet.dom.classList.add('ds-modal');
    // Show the mode at once (Shift+D's copies sit on the originals until moved).
    this.dragChanged();
  }

  /** Ends a G / S mode: commit or cancel the drag. */
  #endModal(commit: boolean): void {
    if (this.#modal === null) return;
    this.#stopModal();
    if (commit) this.#editor.commitKeyDrag();
    else this.#editor.cancelKeyDrag();
  }

  #stopModal(): void {
    this.#modal = null;
    document.removeEventListener('pointermove', this.#onModalMove);
    document.removeEventListener('pointerdown', this.#onModalDown, true);
    this.#sheet.dom.classList.remove('ds-modal');
  }

  readonly #onModalMove = (e: PointerEvent): void => {
    const modal = this.#modal;
    const drag = this.#editor.keyDrag;
    if (modal === null || drag === null) return;
    if (modal.originX === null) {
      modal.originX = e.clientX;
      modal.start = modal.kind === 'scale' ? drag.factor : drag.deltaFrames;
      return;
    }
    if (modal.kind === 'scale') {
      this.#scaleTo(modal.originX, modal.start, e.clientX);
      return;
    }
    const timeline = this.#sheet.timeline;
    const moved = timeline.frameAtClientX(e.clientX) - timeline.frameAtClientX(modal.originX);
    this.#editor.previewKeyDrag(modal.start + moved);
  };

  readonly #onModalDown = (e: PointerEvent): void => {
    e.preventDefault();
    e.stopPropagation();
    this.#endModal(e.button === 0);
  };

  /**
   * Scales from the pointer: `startFactor` times the ratio of the pointer's
   * distance to the pivot now and at `originX` (a start on the pivot itself
   * goes by travel instead).
   */
  #scaleTo(originX: number, startFactor: number, clientX: number): void {
    const drag = this.#editor.keyDrag;
    if (drag === null) return;
    const rect = this.#sheet.timeline.dom.getBoundingClientRect();
    const pivotX = rect.left + frameToX(this.#sheet.timeline.frameScale, drag.pivotFrame);
    const start = originX - pivotX;
    const ratio =
      Math.abs(start) < 4 ? 1 + (clientX - originX) / PX_PER_FACTOR : (clientX - pivotX) / start;
    this.#setFactor(startFactor * ratio);
  }

  /** Previews `factor` rounded to hundredths and kept away from 0. */
  #setFactor(factor: number): void {
    const rounded = Math.round(factor * 100) / 100;
    const sign = rounded < 0 ? -1 : 1;
    this.#editor.previewKeyScale(Math.abs(rounded) < MIN_FACTOR ? sign * MIN_FACTOR : rounded);
  }

  // ---------------------------------------------------------------- commands

  #delete(): void {
    this.#editor.deleteKeys(this.#editor.keySelection);
  }

  #copy(): void {
    const refs = this.#editor.keySelection;
    const n = this.#editor.copyKeys(refs);
    if (n === 0) return;
    this.#copiedFrom = new Set(refs.map((r) => r.nodeId));
    this.#sheet.note(`Copied ${plural(n, 'key')}`);
  }

  /** Pastes at the playhead: onto the copied nodes, or onto the selected nodes when other ones are selected. */
  #paste(): void {
    const editor = this.#editor;
    const root = editor.scene.root.id;
    const selected = editor.selection.filter((id) => id !== root);
    const elsewhere = selected.length > 0 && selected.some((id) => !this.#copiedFrom.has(id));
    editor.pasteKeys(editor.displayFrame, elsewhere ? selected : undefined);
  }

  // ---------------------------------------------------------------- drawing

  /** Draws `preview` (null: the keys as they are) with `text` over the moved keys' earliest new place. */
  #showPreview(preview: KeyPreview | null, text: string): void {
    this.#marks.setPreview(preview);
    const label = this.#label;
    if (preview === null || preview.refs.length === 0) {
      label.hidden = true;
    } else {
      let lowest = Number.POSITIVE_INFINITY;
      for (const ref of preview.refs) if (ref.frame !== 0) lowest = Math.min(lowest, ref.frame);
      if (!Number.isFinite(lowest)) lowest = 0;
      const x = frameToX(this.#sheet.timeline.frameScale, preview.target(lowest));
      label.hidden = false;
      label.textContent = text;
      label.style.transform = `translateX(${Math.round(x)}px) translateX(-50%)`;
    }
    this.#sheet.timeline.requestPaint();
  }
}
