// What the mouse and the keyboard do to keys in the dope sheet. Each edit is
// ONE editor command, so one undo step: a drag is the core's key drag
// (beginKeyDrag / previewKeyDrag / commitKeyDrag, whole frames), a scale is
// one scaleKeys at the end, Delete one deleteKeys, a paste one pasteKeys.
//
//   click a diamond            select what it stands for (Shift / Ctrl: toggle)
//   drag on empty space        box select (Shift: add, Ctrl: toggle)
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

import { type Editor, type KeyRef, scaledKeyFrame } from '../../../editor/index.ts';
import { beginPointerDrag, h, hasCommandModifier, isTextEntry } from '../../kit/index.ts';
import { openActionMenu } from '../keyframe-menu.ts';
import { frameToX } from '../timeline-draw.ts';
import type { DiamondHit, DopeSheet } from './dope-sheet.ts';
import type { KeyMarks } from './key-marks.ts';
import { rowKeyRefs } from './rows.ts';

/** The smallest scale factor a drag gives (0 would stack every key on the pivot). */
const MIN_FACTOR = 0.05;
/** Factor change per Left / Right press while scaling. */
const FACTOR_STEP = 0.1;
/** Pixels of travel per 1.0 of factor when a scale starts at the pivot itself. */
const PX_PER_FACTOR = 100;

interface Scaling {
  kind: 'scale';
  refs: readonly KeyRef[];
  pivot: number;
  /** Viewport x where the scale started (null: the first pointer move sets it). */
  originX: number | null;
  factor: number;
}

interface Grabbing {
  kind: 'grab';
  /** Viewport x where the grab started (null: the first pointer move sets it). */
  originX: number | null;
}

type Modal = Scaling | Grabbing;

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

export class KeyGestures {
  readonly #editor: Editor;
  readonly #sheet: DopeSheet;
  readonly #marks: KeyMarks;
  readonly #label: HTMLElement;
  readonly #box: HTMLElement;
  /** A G / S / Shift+D mode, or a mouse scale (Alt+drag) while it lasts. */
  #modal: Modal | null = null;
  #pointerScale: Scaling | null = null;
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

  /** The editor's key drag began, moved or ended: preview it. */
  dragChanged(): void {
    const drag = this.#editor.keyDrag;
    if (drag === null) {
      if (this.#scaling() === null) this.#showPreview(null, '');
      if (this.#modal?.kind === 'grab') this.#stopModal();
      return;
    }
    const delta = drag.deltaFrames;
    this.#showPreview(
      delta === 0 && !drag.duplicate
        ? null
        : {
            refs: drag.refs,
            // Frame-0 keys stay where they are (the core keeps them there).
            target: (frame) => (frame === 0 ? 0 : frame + delta),
            duplicate: drag.duplicate,
          },
      delta > 0 ? `+${delta}` : delta < 0 ? `−${-delta}` : '0',
      drag.refs,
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
    const additive = e.shiftKey || hasCommandModifier(e);
    const wasSelected = refs.every((r) => editor.isKeySelected(r.nodeId, r.channel, r.frame));
    if (additive) editor.selectKeys(refs, 'toggle');
    else if (!wasSelected) editor.selectKeys(refs, 'replace');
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
            if (commit && !additive && wasSelected) editor.selectKeys(refs, 'replace');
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

  #beginBox(e: PointerEvent): void {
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
            if (!e.shiftKey && !hasCommandModifier(e)) editor.selectKeys([], 'replace');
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
    const scaling = this.#newScaling(e.clientX);
    this.#pointerScale = scaling;
    beginPointerDrag(
      e,
      {
        onMove: (ev) => this.#scaleTo(scaling, ev.clientX),
        onEnd: (commit, dragged) => {
          this.#pointerScale = null;
          this.#finishScale(scaling, commit && dragged);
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
      editor.beginKeyDrag(selection, { duplicate: true });
      this.#startModal({ kind: 'grab', originX: null });
      return true;
    }
    switch (key) {
      case 'Escape':
        if (!some) return false;
        editor.selectKeys([], 'replace');
        return true;
      case 'g':
        if (!some) return false;
        editor.beginKeyDrag(selection);
        this.#startModal({ kind: 'grab', originX: null });
        return true;
      case 's':
        if (!some) return false;
        this.#startModal(this.#newScaling(null));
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
        if (modal.kind === 'grab') {
          const drag = this.#editor.keyDrag;
          if (drag !== null) this.#editor.previewKeyDrag(drag.deltaFrames + step);
          // The keyboard moved it: the mouse starts again from where it is.
          modal.originX = null;
        } else {
          this.#setFactor(modal, Math.round((modal.factor + step * FACTOR_STEP) * 100) / 100);
          modal.originX = null;
        }
        return true;
      }
      default:
        // Other keys do nothing while grabbing or scaling (as in Blender).
        return !['Shift', 'Control', 'Alt', 'Meta'].includes(e.key);
    }
  }

  // ---------------------------------------------------------------- modal grab / scale

  #startModal(modal: Modal): void {
    this.#modal = modal;
    document.addEventListener('pointermove', this.#onModalMove);
    document.addEventListener('pointerdown', this.#onModalDown, true);
    this.#sheet.dom.classList.add('ds-modal');
    if (modal.kind === 'scale') this.#setFactor(modal, 1);
  }

  /** Ends a G / S mode: commit or cancel. */
  #endModal(commit: boolean): void {
    const modal = this.#modal;
    if (modal === null) return;
    this.#stopModal();
    if (modal.kind === 'grab') {
      if (commit) this.#editor.commitKeyDrag();
      else this.#editor.cancelKeyDrag();
    } else {
      this.#finishScale(modal, commit);
    }
  }

  #stopModal(): void {
    this.#modal = null;
    document.removeEventListener('pointermove', this.#onModalMove);
    document.removeEventListener('pointerdown', this.#onModalDown, true);
    this.#sheet.dom.classList.remove('ds-modal');
  }

  readonly #onModalMove = (e: PointerEvent): void => {
    const modal = this.#modal;
    if (modal === null) return;
    if (modal.kind === 'scale') {
      if (modal.originX === null) {
        modal.originX = e.clientX;
        // Keep a factor set with the arrow keys: continue from it.
        this.#scaleStart = modal.factor;
        return;
      }
      this.#scaleTo(modal, e.clientX);
      return;
    }
    const drag = this.#editor.keyDrag;
    if (drag === null) return;
    if (modal.originX === null) {
      modal.originX = e.clientX;
      this.#grabStart = drag.deltaFrames;
      return;
    }
    const timeline = this.#sheet.timeline;
    const moved = timeline.frameAtClientX(e.clientX) - timeline.frameAtClientX(modal.originX);
    this.#editor.previewKeyDrag(this.#grabStart + moved);
  };

  /** The offsets the current pointer run of a modal started from. */
  #grabStart = 0;
  #scaleStart = 1;

  readonly #onModalDown = (e: PointerEvent): void => {
    e.preventDefault();
    e.stopPropagation();
    this.#endModal(e.button === 0);
  };

  // ---------------------------------------------------------------- scaling

  #scaling(): Scaling | null {
    return this.#pointerScale ?? (this.#modal?.kind === 'scale' ? this.#modal : null);
  }

  #newScaling(originX: number | null): Scaling {
    this.#scaleStart = 1;
    return {
      kind: 'scale',
      refs: this.#editor.keySelection,
      pivot: this.#editor.displayFrame,
      originX,
      factor: 1,
    };
  }

  /** Sets the factor from the pointer: the ratio of its distance to the playhead now and at the start. */
  #scaleTo(scaling: Scaling, clientX: number): void {
    if (scaling.originX === null) return;
    const rect = this.#sheet.timeline.dom.getBoundingClientRect();
    const pivotX = rect.left + frameToX(this.#sheet.timeline.frameScale, scaling.pivot);
    const start = scaling.originX - pivotX;
    const ratio =
      Math.abs(start) < 4
        ? 1 + (clientX - scaling.originX) / PX_PER_FACTOR
        : (clientX - pivotX) / start;
    this.#setFactor(scaling, Math.round(this.#scaleStart * ratio * 100) / 100);
  }

  #setFactor(scaling: Scaling, factor: number): void {
    const sign = factor < 0 ? -1 : 1;
    scaling.factor = Math.abs(factor) < MIN_FACTOR ? sign * MIN_FACTOR : factor;
    const { pivot } = scaling;
    const f = scaling.factor;
    this.#showPreview(
      {
        refs: scaling.refs,
        // Frame-0 keys stay where they are (the core keeps them there).
        target: (frame) => (frame === 0 ? 0 : scaledKeyFrame(frame, f, pivot)),
        duplicate: false,
      },
      `×${f.toFixed(2)}`,
      scaling.refs,
    );
  }

  #finishScale(scaling: Scaling, commit: boolean): void {
    this.#showPreview(null, '');
    if (commit && scaling.factor !== 1) {
      this.#editor.scaleKeys(scaling.refs, scaling.factor, scaling.pivot);
    }
    this.#sheet.timeline.requestPaint();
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

  /** Draws `preview` (null: the keys as they are) with `text` at the moved keys' earliest new place. */
  #showPreview(
    preview: Parameters<KeyMarks['setPreview']>[0],
    text: string,
    refs: readonly KeyRef[] = [],
  ): void {
    this.#marks.setPreview(preview);
    const label = this.#label;
    if (preview === null || refs.length === 0) {
      label.hidden = true;
    } else {
      let lowest = Number.POSITIVE_INFINITY;
      for (const ref of refs) if (ref.frame !== 0) lowest = Math.min(lowest, ref.frame);
      if (!Number.isFinite(lowest)) lowest = 0;
      const x = frameToX(this.#sheet.timeline.frameScale, preview.target(lowest));
      label.hidden = false;
      label.textContent = text;
      label.style.transform = `translateX(${Math.round(x)}px) translateX(-50%)`;
    }
    this.#sheet.timeline.requestPaint();
  }
}
