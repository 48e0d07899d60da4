// The outliner's keys (APG tree view pattern,
// https://www.w3.org/WAI/ARIA/apg/patterns/treeview/), as a pure mapping
// from a key on a focused row to what it asks for; the Outliner carries it out.

import type { TreeRow } from './drop.ts';

export type TreeKeyAction =
  /** Focus and select the row at this index (clamped by the caller); Shift extends from the anchor. */
  | { kind: 'go'; index: number }
  /** 'none': the key is the tree's (so the app's shortcuts must not see it), but it changes nothing here. */
  | { kind: 'expand' | 'collapse' | 'rename' | 'toggle-selected' | 'none' };

export interface TreeKeyContext {
  rows: readonly TreeRow[];
  /** Index of the focused row in `rows`. */
  index: number;
  /** Index of a shown row by node id. */
  indexOf(id: string): number | undefined;
  /** Rows one PageUp / PageDown moves. */
  pageRows: number;
  /** Ctrl (Cmd on a Mac) held. */
  command: boolean;
}

/** What `key` on the focused row does, or null when the tree does not handle it. */
export function treeKeyAction(key: string, c: TreeKeyContext): TreeKeyAction | null {
  const row = c.rows[c.index];
  switch (key) {
    case 'ArrowDown':
      return { kind: 'go', index: c.index + 1 };
    case 'ArrowUp':
      return { kind: 'go', index: c.index - 1 };
    case 'Home':
      return { kind: 'go', index: 0 };
    case 'End':
      return { kind: 'go', index: c.rows.length - 1 };
    case 'PageDown':
      return { kind: 'go', index: c.index + c.pageRows };
    case 'PageUp':
      return { kind: 'go', index: c.index - c.pageRows };
    case 'ArrowRight':
      // A closed parent opens; an open one moves to its first child.
      if (row.hasChildren && !row.expanded) return { kind: 'expand' };
      return row.expanded ? { kind: 'go', index: c.index + 1 } : { kind: 'none' };
    case 'ArrowLeft': {
      // An open parent closes; anything else moves to its parent row.
      if (row.expanded) return { kind: 'collapse' };
      const parent = c.indexOf(row.parentId);
      return parent === undefined ? { kind: 'none' } : { kind: 'go', index: parent };
    }
    case 'F2':
    case 'Enter':
      return { kind: 'rename' };
    case ' ':
      // Ctrl+Space toggles the row in the selection; plain Space is the app's (play).
      return c.command ? { kind: 'toggle-selected' } : null;
    default:
      return null;
  }
}
