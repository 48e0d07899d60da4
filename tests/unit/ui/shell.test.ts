// The shell's pure parts, headless: where an outliner drop lands and how it
// is carried out, stored preferences, the window title.

import { describe, expect, it } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import {
  addNode,
  createGroup,
  createMesh,
  createScene,
  ROOT_ID,
  type SceneNode,
} from '../../../src/scene/index.ts';
import {
  applyDrop,
  dropTargetAt,
  isValidDrop,
  type TreeRow,
} from '../../../src/ui/outliner/drop.ts';
import { parseStoredPrefs } from '../../../src/ui/shell/prefs.ts';
import { documentTitle } from '../../../src/ui/shell/title.ts';

/** Root ▸ [g ▸ [a, b], c, d] with readable ids. */
function makeEditor(): Editor {
  const scene = createScene({ name: 'T' });
  const g = createGroup(scene, 'G');
  g.id = 'g';
  addNode(scene, ROOT_ID, g);
  for (const [id, parent] of [
    ['a', 'g'],
    ['b', 'g'],
    ['c', ROOT_ID],
    ['d', ROOT_ID],
  ] as const) {
    const m = createMesh(scene, 'box', id.toUpperCase());
    m.id = id;
    addNode(scene, parent, m);
  }
  return new Editor({ scene, clock: new ManualClock() });
}

function childIds(editor: Editor, id: string): string[] {
  return (editor.node(id) as SceneNode).children.map((c) => c.id);
}

const ROWS: TreeRow[] = [
  {
    id: 'g',
    parentId: ROOT_ID,
    level: 1,
    hasChildren: true,
    expanded: true,
    posInSet: 1,
    setSize: 3,
  },
  {
    id: 'a',
    parentId: 'g',
    level: 2,
    hasChildren: false,
    expanded: false,
    posInSet: 1,
    setSize: 2,
  },
  {
    id: 'b',
    parentId: 'g',
    level: 2,
    hasChildren: false,
    expanded: false,
    posInSet: 2,
    setSize: 2,
  },
  {
    id: 'c',
    parentId: ROOT_ID,
    level: 1,
    hasChildren: false,
    expanded: false,
    posInSet: 2,
    setSize: 3,
  },
];
const H = 22;

describe('dropTargetAt', () => {
  it('reads the upper and lower edges of a row as between, the middle as into', () => {
    expect(dropTargetAt(ROWS, 2 * H + 2, H, ROOT_ID)).toMatchObject({
      mode: 'before',
      anchorId: 'b',
      parentId: 'g',
    });
    expect(dropTargetAt(ROWS, 2 * H + 11, H, ROOT_ID)).toMatchObject({
      mode: 'into',
      parentId: 'b',
    });
    expect(dropTargetAt(ROWS, 2 * H + 20, H, ROOT_ID)).toMatchObject({
      mode: 'after',
      anchorId: 'b',
      parentId: 'g',
    });
  });

  it('treats just below an expanded parent as its first child', () => {
    expect(dropTargetAt(ROWS, 20, H, ROOT_ID)).toEqual({
      mode: 'first',
      parentId: 'g',
      rowIndex: 0,
    });
  });

  it('puts a drop below the last row at the end of the root', () => {
    expect(dropTargetAt(ROWS, 10 * H, H, ROOT_ID)).toEqual({
      mode: 'into',
      parentId: ROOT_ID,
      rowIndex: 4,
    });
  });
});

describe('applyDrop', () => {
  it('makes a node a child (appended) with one undo step', () => {
    const editor = makeEditor();
    applyDrop(editor, ['d'], { mode: 'into', parentId: 'a', rowIndex: 1 });
    expect(childIds(editor, 'a')).toEqual(['d']);
    editor.undo();
    expect(childIds(editor, ROOT_ID)).toEqual(['g', 'c', 'd']);
  });

  it('reorders within a parent, before or after an anchor, counting after removal', () => {
    const editor = makeEditor();
    applyDrop(editor, ['d'], { mode: 'before', parentId: ROOT_ID, anchorId: 'g', rowIndex: 0 });
    expect(childIds(editor, ROOT_ID)).toEqual(['d', 'g', 'c']);
    applyDrop(editor, ['d'], { mode: 'after', parentId: ROOT_ID, anchorId: 'c', rowIndex: 3 });
    expect(childIds(editor, ROOT_ID)).toEqual(['g', 'c', 'd']);
    applyDrop(editor, ['g'], { mode: 'after', parentId: ROOT_ID, anchorId: 'c', rowIndex: 3 });
    expect(childIds(editor, ROOT_ID)).toEqual(['c', 'g', 'd']);
  });

  it('moves several nodes as one undo step', () => {
    const editor = makeEditor();
    const steps = editor.undoDepth;
    applyDrop(editor, ['c', 'd'], { mode: 'into', parentId: 'a', rowIndex: 1 });
    expect(childIds(editor, 'a')).toEqual(['c', 'd']);
    expect(editor.undoDepth).toBe(steps + 1);
    expect(editor.undoLabel).toBe('Move 2 objects into A');
    editor.undo();
    expect(childIds(editor, ROOT_ID)).toEqual(['g', 'c', 'd']);
    expect(childIds(editor, 'a')).toEqual([]);
  });

  it('keeps the order of several nodes, and leaves a no-op drop without an undo step', () => {
    const editor = makeEditor();
    applyDrop(editor, ['c', 'd'], { mode: 'first', parentId: 'g', rowIndex: 0 });
    expect(childIds(editor, 'g')).toEqual(['c', 'd', 'a', 'b']);
    const steps = editor.undoDepth;
    applyDrop(editor, ['a'], { mode: 'after', parentId: 'g', anchorId: 'd', rowIndex: 2 });
    expect(childIds(editor, 'g')).toEqual(['c', 'd', 'a', 'b']);
    expect(editor.undoDepth).toBe(steps);
  });

  it('knows a drop into its own subtree is invalid; the core refuses it with a notice', () => {
    const editor = makeEditor();
    const target = { mode: 'into', parentId: 'a', rowIndex: 1 } as const;
    expect(isValidDrop(editor, ['g'], target)).toBe(false);
    expect(isValidDrop(editor, ['c'], target)).toBe(true);
    const notices: string[] = [];
    editor.on('notice', (n) => notices.push(n.message));
    applyDrop(editor, ['g'], target);
    expect(childIds(editor, ROOT_ID)).toEqual(['g', 'c', 'd']);
    expect(notices).toHaveLength(1);
  });
});

describe('parseStoredPrefs', () => {
  it('keeps the valid fields only', () => {
    expect(
      parseStoredPrefs(
        JSON.stringify({ autoKey: true, loop: 'yes', gizmoMode: 'rotate', gizmoSpace: 'galaxy' }),
      ),
    ).toEqual({ autoKey: true, gizmoMode: 'rotate' });
  });

  it('treats missing or broken storage as nothing saved', () => {
    expect(parseStoredPrefs(null)).toEqual({});
    expect(parseStoredPrefs('{oops')).toEqual({});
    expect(parseStoredPrefs('42')).toEqual({});
  });
});

describe('documentTitle', () => {
  it('names the scene and marks unsaved changes', () => {
    expect(documentTitle('robot-arm.json', false)).toBe('robot-arm.json — Keyframe Editor');
    expect(documentTitle('robot-arm.json', true)).toBe('• robot-arm.json — Keyframe Editor');
  });
});
