// The outliner: the scene hierarchy as an ARIA tree ("Scene"). Select
// (Ctrl/Shift for multi), expand/collapse, rename in place (double-click or
// F2), drag to reparent or reorder, keyboard navigation.
//
// Virtualised: the visible part of the tree is flattened into a row list
// (rebuilt on document changes — cheap, O(nodes)), and only the rows inside
// the scroll viewport (plus the focused / renaming row) exist in the DOM,
// each ROW_HEIGHT_PX px tall in an absolutely positioned spacer. So a
// 1000-node scene costs a few dozen elements, and scrolling only moves rows.
// Rows are flat siblings with aria-level/-setsize/-posinset (APG's pattern
// for trees that don't nest their DOM).

import './outliner.css';
import type { Editor, Unsubscribe } from '../../editor/index.ts';
import type { SceneNode } from '../../scene/index.ts';
import { h, hasCommandModifier, icon, nodeIcon, ROW_HEIGHT_PX } from '../kit/index.ts';
import { applyDrop, type DropTarget, dropTargetAt, isValidDrop, type TreeRow } from './drop.ts';

/** Extra rows rendered above and below the viewport, so fast scrolling shows no gaps. */
const OVERSCAN = 8;
/** Indentation per tree level, px. */
const INDENT = 14;
/** Pointer travel (px) before a press on a row becomes a drag. */
const DRAG_THRESHOLD = 4;

interface PressState {
  id: string;
  pointerId: number;
  x: number;
  y: number;
  /** Plain press on an already selected row: reduce the selection to it on release, unless it became a drag. */
  selectOnRelease: boolean;
  dragging: { ids: string[]; target: DropTarget | null } | null;
}

export class Outliner {
  readonly dom: HTMLElement;
  /** The role="tree" scroll container. */
  readonly tree: HTMLElement;
  readonly #editor: Editor;
  readonly #spacer: HTMLElement;
  readonly #empty: HTMLElement;
  readonly #count: HTMLElement;
  readonly #indicator: HTMLElement;
  readonly #ghost: HTMLElement;
  #rows: TreeRow[] = [];
  readonly #indexOf = new Map<string, number>();
  readonly #collapsed = new Set<string>();
  readonly #rendered = new Map<string, HTMLElement>();
  #selected = new Set<string>();
  #pending = new Set<string>();
  /** The row with tabindex=0 (roving tabindex). */
  #focusId: string | null = null;
  /** Where Shift-click / Shift-arrow ranges start. */
  #anchorId: string | null = null;
  #renaming: { id: string; row: HTMLElement; input: HTMLInputElement } | null = null;
  #press: PressState | null = null;
  readonly #offs: Unsubscribe[] = [];
  readonly #resize: ResizeObserver;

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
    this.#indicator = h('div', 'ke-tree-drop', { 'aria-hidden': 'true' });
    this.#empty = h('p', 'ke-tree-empty', {}, ['Empty scene. Use Add to create objects.']);
    this.#ghost = h('div', 'ke-tree-ghost', { 'aria-hidden': 'true' });
    this.#spacer.append(this.#indicator);
    this.tree.append(this.#spacer, this.#empty);
    this.dom.append(header, this.tree, this.#ghost);

    this.tree.addEventListener('scroll', () => this.#render(), { passive: true });
    this.tree.addEventListener('pointerdown', this.#onPointerDown);
    this.tree.addEventListener('dblclick', this.#onDoubleClick);
    this.tree.addEventListener('keydown', this.#onKeyDown);
    this.tree.addEventListener('focusin', (e) => {
      const id = (e.target as HTMLElement).dataset?.id;
      if (id !== undefined) this.#setFocusId(id);
    });
    this.#resize = new ResizeObserver(() => this.#render());
    this.#resize.observe(this.tree);

    this.#offs.push(
      editor.on('document', () => this.update()),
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
    if (this.#renaming !== null && !this.#indexOf.has(this.#renaming.id)) this.#endRename(false);
    const n = this.#rows.length;
    const count = this.#nodeCount();
    this.#count.textContent = count === 0 ? '' : count === 1 ? '1 object' : `${count} objects`;
    this.#spacer.style.height = `${n * ROW_HEIGHT_PX}px`;
    this.#empty.hidden = this.#editor.scene.root.children.length > 0;
    this.#render();
  }

  /** Puts the row of `id` (default: the primary selection) into rename mode. */
  startRename(id: string | undefined = this.#editor.selection.at(-1)): void {
    if (id === undefined || this.#editor.node(id) === undefined) return;
    if (id === this.#editor.scene.root.id) return;
    this.#endRename(false);
    this.#reveal(id);
    const row = this.#rendered.get(id);
    if (row === undefined) return;
    const name = row.querySelector<HTMLElement>('.ke-tree-name')!;
    const input = h('input', 'ke-tree-rename', {
      type: 'text',
      'aria-label': 'Rename',
      spellcheck: 'false',
      autocomplete: 'off',
    });
    input.value = this.#editor.node(id)!.name;
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.#endRename(true);
      else if (e.key === 'Escape') this.#endRename(false);
      else return;
      e.preventDefault();
      e.stopPropagation();
    });
    input.addEventListener('blur', () => this.#endRename(true));
    // Presses inside the field edit text; they must not start a row drag.
    input.addEventListener('pointerdown', (e) => e.stopPropagation());
    name.hidden = true;
    name.after(input);
    this.#renaming = { id, row, input };
    input.focus();
    input.select();
  }

  /** Moves keyboard focus to the tree (the focused or primary row). */
  focus(): void {
    const id = this.#focusId ?? this.#editor.selection.at(-1) ?? this.#rows[0]?.id;
    if (id === undefined) return;
    this.#reveal(id);
    this.#setFocusId(id);
    this.#rendered.get(id)?.focus();
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.#resize.disconnect();
    this.#endPress();
    this.dom.remove();
  }

  // ---- model ----

  #nodeCount(): number {
    let n = 0;
    const visit = (node: SceneNode) => {
      n += node.children.length;
      for (const c of node.children) visit(c);
    };
    visit(this.#editor.scene.root);
    return n;
  }

  #flatten(): void {
    const rows: TreeRow[] = [];
    const visit = (parent: SceneNode, level: number) => {
      const { children } = parent;
      for (let i = 0; i < children.length; i++) {
        const node = children[i];
        const hasChildren = node.children.length > 0;
        const expanded = hasChildren && !this.#collapsed.has(node.id);
        rows.push({
          id: node.id,
          parentId: parent.id,
          level,
          hasChildren,
          expanded,
          posInSet: i + 1,
          setSize: children.length,
        });
        if (expanded) visit(node, level + 1);
      }
    };
    visit(this.#editor.scene.root, 1);
    this.#rows = rows;
    this.#indexOf.clear();
    for (let i = 0; i < rows.length; i++) this.#indexOf.set(rows[i].id, i);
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
    const top = index * ROW_HEIGHT_PX;
    const view = this.tree.clientHeight;
    if (top < this.tree.scrollTop) this.tree.scrollTop = top;
    else if (top + ROW_HEIGHT_PX > this.tree.scrollTop + view)
      this.tree.scrollTop = top + ROW_HEIGHT_PX - view;
    this.#render();
  }

  // ---- rendering ----

  #render(): void {
    const top = this.tree.scrollTop;
    // Before the first layout clientHeight is 0: render a screenful anyway.
    const height = this.tree.clientHeight || 800;
    const first = Math.max(0, Math.floor(top / ROW_HEIGHT_PX) - OVERSCAN);
    const last = Math.min(
      this.#rows.length - 1,
      Math.ceil((top + height) / ROW_HEIGHT_PX) + OVERSCAN,
    );
    const wanted: number[] = [];
    const pinned = [this.#focusId, this.#renaming?.id];
    for (const id of pinned) {
      const i = id == null ? undefined : this.#indexOf.get(id);
      if (i !== undefined && (i < first || i > last)) wanted.push(i);
    }
    for (let i = first; i <= last; i++) wanted.push(i);
    wanted.sort((a, b) => a - b);

    const active = document.activeElement;
    const keep = new Set<string>();
    let previous: Element = this.#indicator;
    for (const i of wanted) {
      const row = this.#rows[i];
      keep.add(row.id);
      let el = this.#rendered.get(row.id);
      if (el === undefined) {
        el = this.#createRow(row.id);
        this.#rendered.set(row.id, el);
      }
      this.#updateRow(el, row, i);
      // DOM order follows tree order (screen readers read it); move only when out of place.
      if (previous.nextElementSibling !== el) previous.after(el);
      previous = el;
    }
    for (const [id, el] of this.#rendered) {
      if (!keep.has(id)) {
        el.remove();
        this.#rendered.delete(id);
      }
    }
    // Moving an element in the DOM drops its focus: give it back.
    if (active instanceof HTMLElement && active !== document.activeElement && active.isConnected) {
      active.focus({ preventScroll: true });
    }
  }

  #createRow(id: string): HTMLElement {
    const el = h('div', 'ke-tree-row', { role: 'treeitem', 'data-id': id, tabindex: -1 });
    const toggle = h('span', 'ke-tree-toggle', { 'aria-hidden': 'true' });
    toggle.append(icon('caret', 10));
    el.append(
      toggle,
      h('span', 'ke-tree-icon', { 'aria-hidden': 'true' }),
      h('span', 'ke-tree-name'),
      h('span', 'ke-tree-pending', { 'aria-hidden': 'true', title: 'Edited, not keyed' }),
    );
    return el;
  }

  #updateRow(el: HTMLElement, row: TreeRow, index: number): void {
    const node = this.#editor.node(row.id)!;
    el.style.transform = `translateY(${index * ROW_HEIGHT_PX}px)`;
    el.style.setProperty('--indent', `${(row.level - 1) * INDENT}px`);
    setAttr(el, 'aria-level', String(row.level));
    setAttr(el, 'aria-posinset', String(row.posInSet));
    setAttr(el, 'aria-setsize', String(row.setSize));
    setAttr(el, 'aria-expanded', row.hasChildren ? String(row.expanded) : null);
    const selected = this.#selected.has(row.id);
    setAttr(el, 'aria-selected', String(selected));
    // The accessible name is exactly the node's name (the icon is aria-hidden).
    setAttr(el, 'aria-label', node.name);
    el.classList.toggle('is-primary', selected && this.#editor.selection.at(-1) === row.id);
    el.classList.toggle('is-pending', this.#pending.has(row.id));
    setAttr(el, 'aria-description', this.#pending.has(row.id) ? 'edited, not keyed' : null);
    el.tabIndex = row.id === (this.#focusId ?? this.#rows[0]?.id) ? 0 : -1;
    const [, iconSlot, name] = el.children as unknown as HTMLElement[];
    const iconName = nodeIcon(node);
    if (iconSlot.dataset.icon !== iconName) {
      iconSlot.dataset.icon = iconName;
      iconSlot.replaceChildren(icon(iconName, 14));
    }
    iconSlot.dataset.type = node.type;
    if (name.textContent !== node.name) name.textContent = node.name;
  }

  #setFocusId(id: string): void {
    if (this.#focusId === id) return;
    this.#focusId = id;
    for (const [rid, el] of this.#rendered) el.tabIndex = rid === id ? 0 : -1;
  }

  #onSelection(): void {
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
      this.#rendered.get(id)?.focus();
      return;
    }
    el.focus();
    const plain = !e.shiftKey && !hasCommandModifier(e);
    const selectOnRelease = plain && this.#selected.has(id);
    if (!selectOnRelease) this.#selectFromClick(id, e);
    this.#press = {
      id,
      pointerId: e.pointerId,
      x: e.clientX,
      y: e.clientY,
      selectOnRelease,
      dragging: null,
    };
    document.addEventListener('pointermove', this.#onPointerMove);
    document.addEventListener('pointerup', this.#onPointerUp);
    document.addEventListener('pointercancel', this.#onPointerCancel);
    document.addEventListener('keydown', this.#onDragKey, true);
  };

  readonly #onPointerMove = (e: PointerEvent): void => {
    const press = this.#press;
    if (press === null || e.pointerId !== press.pointerId) return;
    if (press.dragging === null) {
      if (Math.hypot(e.clientX - press.x, e.clientY - press.y) < DRAG_THRESHOLD) return;
      press.dragging = { ids: this.#draggedIds(press.id), target: null };
      this.tree.classList.add('is-dragging');
      const n = press.dragging.ids.length;
      this.#ghost.textContent = n === 1 ? this.#editor.node(press.id)!.name : `${n} objects`;
      this.#ghost.classList.add('is-visible');
    }
    e.preventDefault();
    this.#ghost.style.transform = `translate(${e.clientX + 12}px, ${e.clientY + 8}px)`;
    const r = this.tree.getBoundingClientRect();
    // Near the top or bottom edge: scroll, so long trees can be crossed in one drag.
    if (e.clientY < r.top + ROW_HEIGHT_PX) this.tree.scrollTop -= ROW_HEIGHT_PX / 2;
    else if (e.clientY > r.bottom - ROW_HEIGHT_PX) this.tree.scrollTop += ROW_HEIGHT_PX / 2;
    const y = e.clientY - r.top + this.tree.scrollTop;
    const target = dropTargetAt(this.#rows, y, ROW_HEIGHT_PX, this.#editor.scene.root.id);
    press.dragging.target = target;
    this.#showDropIndicator(target, isValidDrop(this.#editor, press.dragging.ids, target));
  };

  readonly #onPointerUp = (e: PointerEvent): void => {
    const press = this.#press;
    if (press === null || e.pointerId !== press.pointerId) return;
    const dragging = press.dragging;
    this.#endPress();
    if (dragging === null) {
      if (press.selectOnRelease) {
        this.#anchorId = press.id;
        this.#editor.select(press.id, 'replace');
      }
      return;
    }
    const target = dragging.target;
    if (target === null) return;
    if (target.mode === 'into' || target.mode === 'first') {
      // Dropped into a parent: open it, so the moved rows stay in sight.
      this.#collapsed.delete(target.parentId);
    }
    // Invalid drops (into itself) go to the core anyway: it refuses them with a notice.
    applyDrop(this.#editor, dragging.ids, target);
    this.#editor.select(dragging.ids, 'replace');
  };

  readonly #onPointerCancel = (): void => this.#endPress();

  /** Escape during a drag cancels it. */
  readonly #onDragKey = (e: KeyboardEvent): void => {
    if (e.key !== 'Escape' || this.#press?.dragging == null) return;
    e.preventDefault();
    e.stopPropagation();
    this.#endPress();
  };

  #endPress(): void {
    this.#press = null;
    document.removeEventListener('pointermove', this.#onPointerMove);
    document.removeEventListener('pointerup', this.#onPointerUp);
    document.removeEventListener('pointercancel', this.#onPointerCancel);
    document.removeEventListener('keydown', this.#onDragKey, true);
    this.tree.classList.remove('is-dragging');
    this.#ghost.classList.remove('is-visible');
    this.#indicator.className = 'ke-tree-drop';
  }

  /** The nodes a drag from `id` moves: the selection (in tree order, without nodes whose ancestor is also moved) if `id` is in it, else just `id`. */
  #draggedIds(id: string): string[] {
    if (!this.#selected.has(id)) return [id];
    const chosen = this.#selected;
    const ids: string[] = [];
    const visit = (node: SceneNode) => {
      for (const c of node.children) {
        if (chosen.has(c.id)) ids.push(c.id);
        else visit(c);
      }
    };
    visit(this.#editor.scene.root);
    return ids;
  }

  #showDropIndicator(target: DropTarget, valid: boolean): void {
    const el = this.#indicator;
    const row = this.#rows[target.rowIndex];
    const level = row?.level ?? 1;
    el.className = `ke-tree-drop is-visible${valid ? '' : ' is-invalid'}`;
    let top: number;
    let indent: number;
    switch (target.mode) {
      case 'before':
        top = target.rowIndex * ROW_HEIGHT_PX;
        indent = (level - 1) * INDENT;
        el.classList.add('is-line');
        break;
      case 'after':
        top = (target.rowIndex + 1) * ROW_HEIGHT_PX;
        indent = (level - 1) * INDENT;
        el.classList.add('is-line');
        break;
      case 'first':
        top = (target.rowIndex + 1) * ROW_HEIGHT_PX;
        indent = level * INDENT;
        el.classList.add('is-line');
        break;
      case 'into':
        if (row === undefined) {
          top = this.#rows.length * ROW_HEIGHT_PX;
          indent = 0;
          el.classList.add('is-line');
        } else {
          top = target.rowIndex * ROW_HEIGHT_PX;
          indent = (level - 1) * INDENT;
          el.classList.add('is-box');
        }
        break;
    }
    el.style.transform = `translateY(${top}px)`;
    el.style.setProperty('--indent', `${indent}px`);
  }

  // ---- rename ----

  readonly #onDoubleClick = (e: MouseEvent): void => {
    const hit = this.#rowFromEvent(e);
    if (hit === null || (e.target as HTMLElement).closest('.ke-tree-toggle, .ke-tree-rename'))
      return;
    this.startRename(hit.id);
  };

  #endRename(commit: boolean): void {
    const renaming = this.#renaming;
    if (renaming === null) return;
    this.#renaming = null;
    const { id, row, input } = renaming;
    const value = input.value.trim();
    const hadFocus = document.activeElement === input;
    input.remove();
    const name = row.querySelector<HTMLElement>('.ke-tree-name');
    if (name) name.hidden = false;
    const node = this.#editor.node(id);
    // Only a real change is a command; an empty name goes to the core, which refuses it with a notice.
    if (commit && node !== undefined && value !== node.name) this.#editor.renameNode(id, value);
    if (hadFocus) this.#rendered.get(id)?.focus();
  }

  // ---- keyboard ----

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    if (!(e.target instanceof HTMLElement) || !e.target.classList.contains('ke-tree-row')) return;
    const id = e.target.dataset.id!;
    const index = this.#indexOf.get(id);
    if (index === undefined) return;
    const row = this.#rows[index];
    const go = (to: number) => {
      const next = this.#rows[Math.max(0, Math.min(this.#rows.length - 1, to))];
      if (next === undefined) return;
      if (e.shiftKey && this.#anchorId !== null && this.#indexOf.has(this.#anchorId)) {
        this.#selectRange(this.#anchorId, next.id, false);
      } else {
        this.#anchorId = next.id;
        this.#editor.select(next.id, 'replace');
      }
      this.#setFocusId(next.id);
      this.#reveal(next.id);
      this.#rendered.get(next.id)?.focus();
    };
    switch (e.key) {
      case 'ArrowDown':
        go(index + 1);
        break;
      case 'ArrowUp':
        go(index - 1);
        break;
      case 'Home':
        go(0);
        break;
      case 'End':
        go(this.#rows.length - 1);
        break;
      case 'PageDown':
        go(index + Math.max(1, Math.floor(this.tree.clientHeight / ROW_HEIGHT_PX) - 1));
        break;
      case 'PageUp':
        go(index - Math.max(1, Math.floor(this.tree.clientHeight / ROW_HEIGHT_PX) - 1));
        break;
      case 'ArrowRight':
        if (row.hasChildren && !row.expanded) this.#setExpanded(id, true);
        else if (row.expanded) go(index + 1);
        break;
      case 'ArrowLeft':
        if (row.expanded) this.#setExpanded(id, false);
        else if (this.#indexOf.has(row.parentId)) go(this.#indexOf.get(row.parentId)!);
        break;
      case 'F2':
      case 'Enter':
        this.startRename(id);
        break;
      case ' ':
        if (!hasCommandModifier(e)) return;
        this.#editor.select(id, 'toggle');
        break;
      default:
        return;
    }
    // Handled here: the app's global shortcuts skip prevented events.
    e.preventDefault();
    e.stopPropagation();
  };
}

function setAttr(el: HTMLElement, name: string, value: string | null): void {
  if (value === null) {
    if (el.hasAttribute(name)) el.removeAttribute(name);
  } else if (el.getAttribute(name) !== value) {
    el.setAttribute(name, value);
  }
}
