// The outliner: the scene hierarchy as an ARIA tree ("Scene"). Select
// (Ctrl/Shift for multi), expand/collapse, rename in place (double-click or
// F2, rename.ts), drag to reparent or reorder (row-drag.ts, drop.ts),
// keyboard navigation (keyboard.ts).
//
// Virtualised (kit/virtual-rows.ts): the visible part of the tree is
// flattened into a row list (tree-rows.ts) and only the rows inside the
// scroll viewport, plus the focused / renaming row, exist in the DOM.

import './outliner.css';
import type { Editor, Unsubscribe } from '../../editor/index.ts';
import type { ReadonlySceneNode } from '../../scene/index.ts';
import { h, hasCommandModifier, VirtualRows } from '../kit/index.ts';
import { applyDrop, type DropTarget, type TreeRow } from './drop.ts';
import { treeKeyAction } from './keyboard.ts';
import { InlineRename } from './rename.ts';
import { RowDrag } from './row-drag.ts';
import { countNodes, createRowElement, flattenTree, updateRowElement } from './tree-rows.ts';

export class Outliner {
  readonly dom: HTMLElement;
  /** The role="tree" scroll container. */
  readonly tree: HTMLElement;
  readonly #editor: Editor;
  readonly #spacer: HTMLElement;
  readonly #empty: HTMLElement;
  readonly #count: HTMLElement;
  readonly #list: VirtualRows<string>;
  readonly #drag: RowDrag;
  readonly #rename: InlineRename;
  #rows: TreeRow[] = [];
  readonly #indexOf = new Map<string, number>();
  readonly #collapsed = new Set<string>();
  #selected = new Set<string>();
  #pending = new Set<string>();
  /** The row with tabindex=0 (roving tabindex). */
  #focusId: string | null = null;
  /** Selection events seen: lets a keyboard move tell whether its selection change revealed the row. */
  #selectionsSeen = 0;
  /** Where Shift-click / Shift-arrow ranges start. */
  #anchorId: string | null = null;
  readonly #offs: Unsubscribe[] = [];
  readonly #rowListeners = new Set<() => void>();

  constructor(editor: Editor) {
    this.#editor = editor;
    this.dom = h('section', 'ke-outliner', { 'aria-label': 'Outliner' });
    this.#count = h('span', 'ke-outliner-count', { 'aria-live': 'off' });
    const header = h('div', 'ke-panel-header', {}, [
      h('h2', 'ke-panel-title', {}, ['Outliner']),
      this.#count,
    ]);
    this.tree = h('div', 'ke-tree', {
      role: 'tree',
      'aria-label': 'Scene',
      'aria-multiselectable': 'true',
    });
    this.#spacer = h('div', 'ke-tree-spacer');
    this.#empty = h('p', 'ke-tree-empty', {}, ['Empty scene. Use Add to create objects.']);
    this.#drag = new RowDrag({
      editor,
      tree: this.tree,
      rows: () => this.#rows,
      draggedIds: (id) => this.#draggedIds(id),
      drop: (ids, target) => this.#drop(ids, target),
    });
    this.#rename = new InlineRename(editor, (id) =>
      this.#list.element(id)?.focus({ preventScroll: true }),
    );
    this.#spacer.append(this.#drag.indicator);
    this.tree.append(this.#spacer, this.#empty);
    this.dom.append(header, this.tree, this.#drag.ghost);
    this.#list = new VirtualRows(
      this.tree,
      this.#spacer,
      {
        count: () => this.#rows.length,
        key: (i) => this.#rows[i].id,
        create: (i) => createRowElement(this.#rows[i].id),
        recycle: (el, i) => {
          el.dataset.id = this.#rows[i].id;
        },
        update: (el, i) => this.#updateRow(el, this.#rows[i]),
        pinned: () => [
          this.#indexOfOrUndefined(this.#focusId),
          this.#indexOfOrUndefined(this.#rename.id),
        ],
      },
      { after: this.#drag.indicator },
    );

    this.tree.addEventListener('pointerdown', this.#onPointerDown);
    this.tree.addEventListener('dblclick', this.#onDoubleClick);
    this.tree.addEventListener('keydown', this.#onKeyDown);
    this.tree.addEventListener('focusin', (e) => {
      const id = (e.target as HTMLElement).dataset?.id;
      if (id !== undefined) this.#setFocusId(id);
    });

    this.#offs.push(
      // Key edits leave the tree as it is: redraw the visible rows, no re-flatten.
      editor.on('document', (e) => (e.keysOnly ? this.#render() : this.update())),
      editor.on('selection', () => this.#onSelection()),
      editor.on('pending', () => {
        this.#pending = new Set(editor.pendingIds);
        this.#render();
      }),
    );
    this.#selected = new Set(editor.selection);
    this.#pending = new Set(editor.pendingIds);
    this.update();
  }

  /** Re-reads the document and redraws the visible rows. */
  update(): void {
    this.#flatten();
    if (this.#focusId !== null && !this.#indexOf.has(this.#focusId)) this.#focusId = null;
    const renaming = this.#rename.id;
    if (renaming !== undefined && !this.#indexOf.has(renaming)) this.#rename.end(false);
    const count = countNodes(this.#editor.scene.root);
    this.#count.textContent = count === 0 ? '' : count === 1 ? '1 object' : `${count} objects`;
    this.#list.setCount();
    this.#empty.hidden = this.#editor.scene.root.children.length > 0;
    this.#render();
  }

  /** The visible rows in order (id, depth 1 = under the root): for panels that follow the tree's expand / collapse (the dope sheet). */
  visibleRows(): readonly { readonly id: string; readonly level: number }[] {
    return this.#rows;
  }

  /** Calls `listener` after the visible rows were rebuilt; returns the unsubscriber. */
  onRowsChange(listener: () => void): Unsubscribe {
    this.#rowListeners.add(listener);
    return () => this.#rowListeners.delete(listener);
  }

  /** Puts the row of `id` (default: the primary selection) into rename mode. */
  startRename(id: string | undefined = this.#editor.selection.at(-1)): void {
    if (id === undefined || this.#editor.node(id) === undefined) return;
    if (id === this.#editor.scene.root.id) return;
    this.#rename.end(false);
    this.#reveal(id);
    const row = this.#list.element(id);
    if (row !== undefined) this.#rename.start(id, row);
  }

  /** Moves keyboard focus to the tree (the focused or primary row). */
  focus(): void {
    const id = this.#focusId ?? this.#editor.selection.at(-1) ?? this.#rows[0]?.id;
    if (id === undefined) return;
    this.#reveal(id);
    this.#setFocusId(id);
    this.#list.element(id)?.focus({ preventScroll: true });
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.#list.dispose();
    this.#drag.cancel();
    this.dom.remove();
  }

  // ---- model ----

  #flatten(): void {
    this.#rows = flattenTree(this.#editor.scene.root, this.#collapsed);
    this.#indexOf.clear();
    for (let i = 0; i < this.#rows.length; i++) this.#indexOf.set(this.#rows[i].id, i);
    for (const listener of this.#rowListeners) listener();
  }

  #setExpanded(id: string, expanded: boolean): void {
    if (expanded === !this.#collapsed.has(id)) return;
    if (expanded) this.#collapsed.delete(id);
    else this.#collapsed.add(id);
    this.update();
  }

  /** Expands the ancestors of `id` and scrolls its row into view. */
  #reveal(id: string): void {
    let changed = false;
    for (let p = this.#editor.parentOf(id); p !== undefined; p = this.#editor.parentOf(p)) {
      if (this.#collapsed.delete(p)) changed = true;
    }
    if (changed) this.update();
    const index = this.#indexOf.get(id);
    if (index === undefined) return;
    this.#render(index);
  }

  // ---- rendering ----

  #render(reveal?: number): void {
    this.#list.render(reveal);
  }

  #indexOfOrUndefined(id: string | null | undefined): number | undefined {
    return id == null ? undefined : this.#indexOf.get(id);
  }

  #updateRow(el: HTMLElement, row: TreeRow): void {
    const selected = this.#selected.has(row.id);
    updateRowElement(el, row, this.#editor.node(row.id)!, {
      selected,
      primary: selected && this.#editor.selection.at(-1) === row.id,
      pending: this.#pending.has(row.id),
      tabbable: row.id === (this.#focusId ?? this.#rows[0]?.id),
    });
  }

  #setFocusId(id: string): void {
    if (this.#focusId === id) return;
    // Roving tabindex (#updateRow): only the row that had it and the one that gets it change.
    const previous = this.#focusId ?? this.#rows[0]?.id;
    this.#focusId = id;
    const old = previous === undefined ? undefined : this.#list.element(previous);
    if (old !== undefined && old.tabIndex !== -1) old.tabIndex = -1;
    const el = this.#list.element(id);
    if (el !== undefined && el.tabIndex !== 0) el.tabIndex = 0;
  }

  #onSelection(): void {
    this.#selectionsSeen++;
    this.#selected = new Set(this.#editor.selection);
    const primary = this.#editor.selection.at(-1);
    if (primary !== undefined) {
      this.#setFocusId(primary);
      this.#reveal(primary);
    } else {
      this.#render();
    }
  }

  // ---- selection by pointer ----

  #rowFromEvent(e: Event): { el: HTMLElement; id: string } | null {
    const el = (e.target as HTMLElement).closest<HTMLElement>('.ke-tree-row');
    const id = el?.dataset.id;
    return el && id !== undefined ? { el, id } : null;
  }

  #selectFromClick(id: string, e: MouseEvent): void {
    if (e.shiftKey && this.#anchorId !== null && this.#indexOf.has(this.#anchorId)) {
      this.#selectRange(this.#anchorId, id, hasCommandModifier(e));
      return;
    }
    this.#anchorId = id;
    this.#editor.select(id, hasCommandModifier(e) ? 'toggle' : 'replace');
  }

  /** Selects the visible rows from `from` to `to`, `to` becoming the primary. */
  #selectRange(from: string, to: string, add: boolean): void {
    const a = this.#indexOf.get(from)!;
    const b = this.#indexOf.get(to)!;
    const step = a <= b ? 1 : -1;
    const ids: string[] = [];
    for (let i = a; i !== b + step; i += step) ids.push(this.#rows[i].id);
    this.#editor.select(ids, add ? 'add' : 'replace');
  }

  readonly #onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0) return;
    const hit = this.#rowFromEvent(e);
    if (hit === null) {
      // A press on the empty area below the rows clears the selection.
      if (e.target === this.tree || e.target === this.#spacer || e.target === this.#empty) {
        this.#editor.select(null);
      }
      return;
    }
    const { el, id } = hit;
    if ((e.target as HTMLElement).closest('.ke-tree-toggle')) {
      e.preventDefault();
      const row = this.#rows[this.#indexOf.get(id)!];
      if (row.hasChildren) this.#setExpanded(id, !row.expanded);
      this.#setFocusId(id);
      this.#list.element(id)?.focus();
      return;
    }
    el.focus();
    // A plain press on a selected row keeps the selection (it may start a
    // drag of all of it) and reduces it to this row only on a click.
    const plain = !e.shiftKey && !hasCommandModifier(e);
    const selectOnRelease = plain && this.#selected.has(id);
    if (!selectOnRelease) this.#selectFromClick(id, e);
    this.#drag.begin(e, id, () => {
      if (!selectOnRelease) return;
      this.#anchorId = id;
      this.#editor.select(id, 'replace');
    });
  };

  /** The nodes a drag from `id` moves: the selection (in tree order, without nodes whose ancestor is also moved) if `id` is in it, else just `id`. */
  #draggedIds(id: string): string[] {
    if (!this.#selected.has(id)) return [id];
    const chosen = this.#selected;
    const ids: string[] = [];
    const visit = (node: ReadonlySceneNode) => {
      for (const c of node.children) {
        if (chosen.has(c.id)) ids.push(c.id);
        else visit(c);
      }
    };
    visit(this.#editor.scene.root);
    return ids;
  }

  #drop(ids: string[], target: DropTarget): void {
    if (target.mode === 'into' || target.mode === 'first') {
      // Dropped into a parent: open it, so the moved rows stay in sight.
      this.#collapsed.delete(target.parentId);
    }
    applyDrop(this.#editor, ids, target);
    this.#editor.select(ids, 'replace');
  }

  // ---- rename ----

  readonly #onDoubleClick = (e: MouseEvent): void => {
    const hit = this.#rowFromEvent(e);
    if (hit === null || (e.target as HTMLElement).closest('.ke-tree-toggle, .ke-tree-rename'))
      return;
    this.startRename(hit.id);
  };

  // ---- keyboard ----

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    if (!(e.target instanceof HTMLElement) || !e.target.classList.contains('ke-tree-row')) return;
    const id = e.target.dataset.id!;
    const index = this.#indexOf.get(id);
    if (index === undefined) return;
    const action = treeKeyAction(e.key, {
      rows: this.#rows,
      index,
      indexOf: (rowId) => this.#indexOf.get(rowId),
      pageRows: this.#list.pageRows(),
      command: hasCommandModifier(e),
    });
    if (action === null) return;
    switch (action.kind) {
      case 'go':
        this.#go(action.index, e.shiftKey);
        break;
      case 'expand':
      case 'collapse':
        this.#setExpanded(id, action.kind === 'expand');
        break;
      case 'rename':
        this.startRename(id);
        break;
      case 'toggle-selected':
        this.#editor.select(id, 'toggle');
        break;
      case 'none':
        break;
    }
    // Handled here: the app's global shortcuts skip prevented events.
    e.preventDefault();
    e.stopPropagation();
  };

  /** Keyboard move to row `to` (clamped): selects it (Shift: the range from the anchor) and focuses it. */
  #go(to: number, extend: boolean): void {
    const next = this.#rows[Math.max(0, Math.min(this.#rows.length - 1, to))];
    if (next === undefined) return;
    // Focus first, before anything changes: focus() brings the page's style
    // (and, once rows were added, its layout) up to date, which costs nothing
    // only while nothing is dirty; after the selection change it would style
    // what the other panels rebuilt for it, in the middle of this key press.
    // A row not rendered yet (a jump with End or PageDown) is focused once
    // revealed. The list scrolls to the row in the next frame, so focus must
    // not scroll. (focusin sets the roving tabindex.)
    const el = this.#list.element(next.id);
    el?.focus({ preventScroll: true });
    this.#setFocusId(next.id);
    if (el === undefined) {
      this.#reveal(next.id);
      this.#list.element(next.id)?.focus({ preventScroll: true });
    }
    const seen = this.#selectionsSeen;
    if (extend && this.#anchorId !== null && this.#indexOf.has(this.#anchorId)) {
      this.#selectRange(this.#anchorId, next.id, false);
    } else {
      this.#anchorId = next.id;
      this.#editor.select(next.id, 'replace');
    }
    // The selection change reveals its primary row (#onSelection); without one, reveal here.
    if (this.#selectionsSeen === seen) this.#reveal(next.id);
  }
}
