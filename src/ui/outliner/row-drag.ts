// Dragging outliner rows to reparent or reorder them: a press on a row that
// moves past the kit's drag threshold carries the row (or the selection it is
// part of) with a ghost label; a line or a box shows where it would land
// (red when the core would refuse it); near the tree's top or bottom edge
// the tree scrolls. Release drops, Escape cancels. Where a drop lands is
// drop.ts; carrying it out is the Outliner's (one undo step).

import type { Editor } from '../../editor/index.ts';
import { beginPointerDrag, h, type PointerDrag, ROW_HEIGHT_PX } from '../kit/index.ts';
import { type DropTarget, dropTargetAt, isValidDrop, type TreeRow } from './drop.ts';
import { INDENT_PX } from './tree-rows.ts';

export interface RowDragHost {
  readonly editor: Editor;
  /** The role="tree" scroll container. */
  readonly tree: HTMLElement;
  /** The rows shown now. */
  rows(): readonly TreeRow[];
  /** The nodes a drag starting on `id` carries. */
  draggedIds(id: string): string[];
  /** Released over `target` after dragging `ids`. */
  drop(ids: string[], target: DropTarget): void;
}

export class RowDrag {
  /** The label following the pointer; the Outliner puts it in its panel. */
  readonly ghost: HTMLElement;
  /** The drop line / box; the Outliner puts it first in the row spacer. */
  readonly indicator: HTMLElement;
  readonly #host: RowDragHost;
  #session: PointerDrag | null = null;

  constructor(host: RowDragHost) {
    this.#host = host;
    this.indicator = h('div', 'ke-tree-drop', { 'aria-hidden': 'true' });
    this.ghost = h('div', 'ke-tree-ghost', { 'aria-hidden': 'true' });
  }

  /** Follows a press on the row of `id`; `onClick` runs when it is released without dragging. */
  begin(press: PointerEvent, id: string, onClick: () => void): void {
    const host = this.#host;
    const { editor, tree } = host;
    let ids: string[] = [];
    let target: DropTarget | null = null;
    this.#session = beginPointerDrag(press, {
      onStart: () => {
        ids = host.draggedIds(id);
        tree.classList.add('is-dragging');
        this.ghost.textContent = ids.length === 1 ? editor.node(id)!.name : `${ids.length} objects`;
        this.ghost.classList.add('is-visible');
      },
      onMove: (e) => {
        e.preventDefault();
        this.ghost.style.transform = `translate(${e.clientX + 12}px, ${e.clientY + 8}px)`;
        const r = tree.getBoundingClientRect();
        // Near the top or bottom edge: scroll, so long trees can be crossed in one drag.
        if (e.clientY < r.top + ROW_HEIGHT_PX) tree.scrollTop -= ROW_HEIGHT_PX / 2;
        else if (e.clientY > r.bottom - ROW_HEIGHT_PX) tree.scrollTop += ROW_HEIGHT_PX / 2;
        const y = e.clientY - r.top + tree.scrollTop;
        const rows = host.rows();
        target = dropTargetAt(rows, y, ROW_HEIGHT_PX, editor.scene.root.id);
        this.#showIndicator(rows, target, isValidDrop(editor, ids, target));
      },
      onEnd: (commit, dragged) => {
        this.#session = null;
        tree.classList.remove('is-dragging');
        this.ghost.classList.remove('is-visible');
        this.indicator.className = 'ke-tree-drop';
        if (!commit) return;
        if (!dragged) onClick();
        // Invalid drops (into itself) go to the core anyway: it refuses them with a notice.
        else if (target !== null) host.drop(ids, target);
      },
    });
  }

  /** Ends a press or drag in progress without effect. */
  cancel(): void {
    this.#session?.cancel();
  }

  #showIndicator(rows: readonly TreeRow[], target: DropTarget, valid: boolean): void {
    const el = this.indicator;
    const row = rows[target.rowIndex];
    const level = row?.level ?? 1;
    el.className = `ke-tree-drop is-visible${valid ? '' : ' is-invalid'}`;
    let top: number;
    let indent: number;
    switch (target.mode) {
      case 'before':
        top = target.rowIndex * ROW_HEIGHT_PX;
        indent = (level - 1) * INDENT_PX;
        el.classList.add('is-line');
        break;
      case 'after':
        top = (target.rowIndex + 1) * ROW_HEIGHT_PX;
        indent = (level - 1) * INDENT_PX;
        el.classList.add('is-line');
        break;
      case 'first':
        top = (target.rowIndex + 1) * ROW_HEIGHT_PX;
        indent = level * INDENT_PX;
        el.classList.add('is-line');
        break;
      case 'into':
        if (row === undefined) {
          top = rows.length * ROW_HEIGHT_PX;
          indent = 0;
          el.classList.add('is-line');
        } else {
          top = target.rowIndex * ROW_HEIGHT_PX;
          indent = (level - 1) * INDENT_PX;
          el.classList.add('is-box');
        }
        break;
    }
    el.style.transform = `translateY(${top}px)`;
    el.style.setProperty('--indent', `${indent}px`);
  }
}
