// Where a dragged set of outliner rows lands, and carrying out the move.
// Kept apart from the tree widget: it is plain arithmetic over the flat row
// list plus the editor's moveNode command.

import type { Editor } from '../../editor/index.ts';

/** One visible outliner row (the flattened, expanded part of the tree). */
export interface TreeRow {
  id: string;
  parentId: string;
  /** 1 for the root's children (the root itself is not shown). */
  level: number;
  hasChildren: boolean;
  expanded: boolean;
  /** 1-based position among its siblings, and their count (aria-posinset / aria-setsize). */
  posInSet: number;
  setSize: number;
}

/**
 * A drop position: make the nodes children of `parentId`, placed `before` or
 * `after` the sibling `anchorId`, or at the end (`anchorId` null, mode 'into')
 * or at the start (mode 'first') of `parentId`'s children.
 */
export type DropTarget =
  | { mode: 'before' | 'after'; parentId: string; anchorId: string; rowIndex: number }
  | { mode: 'into' | 'first'; parentId: string; rowIndex: number };

/** Fraction of a row's height at its top and bottom that means "between rows". */
const EDGE = 0.28;

/**
 * The drop target for a pointer at `y` pixels from the top of the row list
 * (`rowHeight` per row). Below the last row: the end of the root's children.
 */
export function dropTargetAt(
  rows: readonly TreeRow[],
  y: number,
  rowHeight: number,
  rootId: string,
): DropTarget {
  const index = Math.floor(y / rowHeight);
  if (index >= rows.length || index < 0) {
    return { mode: 'into', parentId: rootId, rowIndex: rows.length };
  }
  const row = rows[index];
  const f = y / rowHeight - index;
  if (f < EDGE)
    return { mode: 'before', parentId: row.parentId, anchorId: row.id, rowIndex: index };
  if (f > 1 - EDGE) {
    // Just below an expanded parent, the next row shown is its first child:
    // dropping there means "first child", which is what the line suggests.
    if (row.hasChildren && row.expanded)
      return { mode: 'first', parentId: row.id, rowIndex: index };
    return { mode: 'after', parentId: row.parentId, anchorId: row.id, rowIndex: index };
  }
  return { mode: 'into', parentId: row.id, rowIndex: index };
}

/** True when `id` is `ancestorId` or lies below it. */
export function isInSubtree(editor: Editor, id: string, ancestorId: string): boolean {
  for (let at: string | undefined = id; at !== undefined; at = editor.parentOf(at)) {
    if (at === ancestorId) return true;
  }
  return false;
}

/** False when the drop would put a node inside itself (the core refuses those with a notice). */
export function isValidDrop(editor: Editor, ids: readonly string[], target: DropTarget): boolean {
  if (ids.some((id) => isInSubtree(editor, target.parentId, id))) return false;
  if ('anchorId' in target && ids.includes(target.anchorId)) return false;
  return true;
}

function childIndex(editor: Editor, parentId: string, id: string): number {
  return editor.node(parentId)?.children.findIndex((c) => c.id === id) ?? -1;
}

/**
 * Moves `ids` (in order) to `target`: each goes right after the previous one,
 * so a multi-selection keeps its order. Indices passed to moveNode are
 * counted after the node left its old place (the core's convention). One
 * drop is one undo step, however many nodes it moves (editor.batch).
 */
export function applyDrop(editor: Editor, ids: readonly string[], target: DropTarget): void {
  if (ids.length <= 1) {
    moveAll(editor, ids, target);
    return;
  }
  const parent = editor.node(target.parentId)?.name ?? '';
  editor.batch(`Move ${ids.length} objects into ${parent}`, () => moveAll(editor, ids, target));
}

function moveAll(editor: Editor, ids: readonly string[], target: DropTarget): void {
  const { parentId } = target;
  let previous: string | null = null;
  for (const id of ids) {
    const from = editor.parentOf(id) === parentId ? childIndex(editor, parentId, id) : -1;
    let at: number | undefined;
    if (previous !== null) {
      at = childIndex(editor, parentId, previous) + 1;
    } else if (target.mode === 'first') {
      at = 0;
    } else if (target.mode === 'before' || target.mode === 'after') {
      at = childIndex(editor, parentId, target.anchorId) + (target.mode === 'after' ? 1 : 0);
    }
    // Leaving an earlier place in the same parent shifts later indices down by one.
    if (at !== undefined && from !== -1 && from < at) at -= 1;
    if (at !== undefined && from === at) {
      previous = id;
      continue;
    }
    editor.moveNode(id, parentId, at);
    // A refused move (cycle) leaves the node where it was: stop, one notice is enough.
    if (editor.parentOf(id) !== parentId) return;
    previous = id;
  }
}
