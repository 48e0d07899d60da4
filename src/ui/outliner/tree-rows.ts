// The outliner's rows: the visible part of the scene tree flattened into a
// list (rebuilt on document changes — cheap, O(nodes)), and one row element
// per visible node. Rows are flat siblings with aria-level / -setsize /
// -posinset (APG's pattern for trees that don't nest their DOM).

import type { ReadonlySceneNode } from '../../scene/index.ts';
import { h, icon, nodeIcon } from '../kit/index.ts';
import type { TreeRow } from './drop.ts';

/** Indentation per tree level, CSS px. */
export const INDENT_PX = 14;

/** The rows shown for `root`'s subtree: children of collapsed nodes are left out. */
export function flattenTree(root: ReadonlySceneNode, collapsed: ReadonlySet<string>): TreeRow[] {
  const rows: TreeRow[] = [];
  const visit = (parent: ReadonlySceneNode, level: number) => {
    const { children } = parent;
    for (let i = 0; i < children.length; i++) {
      const node = children[i];
      const hasChildren = node.children.length > 0;
      const expanded = hasChildren && !collapsed.has(node.id);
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
  visit(root, 1);
  return rows;
}

/** The number of nodes below `root` (the root not counted). */
export function countNodes(root: ReadonlySceneNode): number {
  let n = 0;
  const visit = (node: ReadonlySceneNode) => {
    n += node.children.length;
    for (const c of node.children) visit(c);
  };
  visit(root);
  return n;
}

/** A new, empty treeitem for node `id`: caret, icon, name and the "edited, not keyed" dot. */
export function createRowElement(id: string): HTMLElement {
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

/** How a row looks besides its node: selection, pending edits, roving tabindex. */
export interface RowState {
  selected: boolean;
  primary: boolean;
  pending: boolean;
  tabbable: boolean;
}

/** What each rendered row element shows, so that an unchanged row costs one string comparison. */
const shown = new WeakMap<HTMLElement, string>();

/** Brings a row element up to date; writes only what changed. */
export function updateRowElement(
  el: HTMLElement,
  row: TreeRow,
  node: ReadonlySceneNode,
  state: RowState,
): void {
  const tabIndex = state.tabbable ? 0 : -1;
  if (el.tabIndex !== tabIndex) el.tabIndex = tabIndex;
  const iconName = nodeIcon(node);
  const signature = [
    row.level,
    row.posInSet,
    row.setSize,
    row.hasChildren ? row.expanded : '-',
    state.selected,
    state.primary,
    state.pending,
    iconName,
    node.name,
  ].join('|');
  if (shown.get(el) === signature) return;
  shown.set(el, signature);
  el.style.setProperty('--indent', `${(row.level - 1) * INDENT_PX}px`);
  setAttr(el, 'aria-level', String(row.level));
  setAttr(el, 'aria-posinset', String(row.posInSet));
  setAttr(el, 'aria-setsize', String(row.setSize));
  setAttr(el, 'aria-expanded', row.hasChildren ? String(row.expanded) : null);
  setAttr(el, 'aria-selected', String(state.selected));
  // The accessible name is exactly the node's name (the icon is aria-hidden).
  setAttr(el, 'aria-label', node.name);
  el.classList.toggle('is-primary', state.primary);
  el.classList.toggle('is-pending', state.pending);
  setAttr(el, 'aria-description', state.pending ? 'edited, not keyed' : null);
  const [, iconSlot, name] = el.children as unknown as HTMLElement[];
  if (iconSlot.dataset.icon !== iconName) {
    iconSlot.dataset.icon = iconName;
    iconSlot.replaceChildren(icon(iconName, 14));
  }
  iconSlot.dataset.type = node.type;
  if (name.textContent !== node.name) name.textContent = node.name;
}

function setAttr(el: HTMLElement, name: string, value: string | null): void {
  if (value === null) {
    if (el.hasAttribute(name)) el.removeAttribute(name);
  } else if (el.getAttribute(name) !== value) {
    el.setAttribute(name, value);
  }
}
