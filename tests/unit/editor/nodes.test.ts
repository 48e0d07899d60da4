import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

const childIds = (editor: ReturnType<typeof makeEditor>['editor'], id: string) =>
  editor.node(id)!.children.map((c) => c.id);

describe('addNode', () => {
  it('adds under the primary selection, selects the new node, and is one step', () => {
    const { editor } = makeEditor();
    editor.select(['box', 'upper']);
    const id = editor.addNode({ type: 'mesh', primitive: 'torus' });
    expect(editor.parentOf(id)).toBe('upper');
    expect(childIds(editor, 'upper').at(-1)).toBe(id);
    expect(editor.node(id)).toMatchObject({
      type: 'mesh',
      name: 'Torus',
      primitive: { kind: 'torus' },
    });
    expect(editor.selection).toEqual([id]);
    expect(editor.undoLabel).toBe('Add Torus');
  });

  it('adds under the root without a selection, or under the given parent', () => {
    const { editor } = makeEditor();
    const light = editor.addNode({ type: 'light', light: 'spot' });
    expect(editor.parentOf(light)).toBe('root');
    expect(editor.node(light)).toMatchObject({ type: 'light', light: { kind: 'spot' } });
    const group = editor.addNode({ type: 'group' }, 'arm');
    expect(editor.parentOf(group)).toBe('arm');
  });

  it('refuses an unknown parent or kind with a notice', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    expect(editor.addNode({ type: 'group' }, 'nope')).toBe('');
    expect(editor.addNode({ type: 'mesh', primitive: 'blob' as 'box' })).toBe('');
    expect(snapshot(editor)).toBe(before);
    expect(events.notices()).toEqual(["There is no node 'nope'", "Unknown primitive 'blob'"]);
  });
});

describe('removeNodes', () => {
  it('removes nodes with their descendants, drops them from the selection, and undoes exactly', () => {
    const { editor, events } = makeEditor();
    editor.select(['wrist', 'box']);
    const before = snapshot(editor);
    events.clear();
    editor.removeNodes(['upper', 'wrist', 'box']);
    expect(editor.node('upper')).toBeUndefined();
    expect(editor.node('wrist')).toBeUndefined();
    expect(editor.node('box')).toBeUndefined();
    expect(editor.undoLabel).toBe('Delete 2 nodes'); // wrist goes with upper
    expect(editor.selection).toEqual([]);
    expect(events.of('selection')).toEqual([{ ids: [] }]);
    expect(editor.compiled.nodeIds).toEqual(['root', 'arm', 'lamp']);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    expect(editor.compiled.nodeIds).toEqual(['root', 'arm', 'upper', 'wrist', 'lamp', 'box']);
  });

  it('never removes the root', () => {
    const { editor, events } = makeEditor();
    editor.removeNodes(['root']);
    expect(events.notices()).toEqual(['The root cannot be deleted']);
    editor.removeNodes(['root', 'box']);
    expect(editor.node('root')).toBeDefined();
    expect(editor.node('box')).toBeUndefined();
    expect(editor.undoLabel).toBe('Delete Box');
  });
});

describe('renameNode', () => {
  it('renames (trimmed) and refuses empty names', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', '  Crate ');
    expect(editor.node('box')!.name).toBe('Crate');
    editor.renameNode('box', '   ');
    editor.renameNode('root', '');
    expect(editor.node('box')!.name).toBe('Crate');
    expect(editor.node('root')!.name).toBe('Root');
    expect(events.notices()).toEqual(['A name cannot be empty', 'A name cannot be empty']);
    expect(editor.undoDepth).toBe(1);
  });
});

describe('moveNode', () => {
  it('reparents and reorders, keeping local keys', () => {
    const { editor } = makeEditor();
    const keys = structuredClone(editor.node('box')!.keys);
    editor.moveNode('box', 'upper', 0);
    expect(childIds(editor, 'upper')).toEqual(['box', 'wrist']);
    expect(editor.node('box')!.keys).toEqual(keys);
    expect(editor.undoLabel).toBe('Move Box into UpperArm');
    editor.moveNode('lamp', 'arm', 0);
    expect(childIds(editor, 'arm')).toEqual(['lamp', 'upper']);
    editor.undo();
    editor.undo();
    expect(childIds(editor, 'arm')).toEqual(['upper', 'lamp']);
    expect(childIds(editor, 'root')).toEqual(['arm', 'box']);
  });

  it('refuses cycles, the root, and unknown ids', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.moveNode('arm', 'wrist');
    editor.moveNode('arm', 'arm');
    editor.moveNode('root', 'box');
    editor.moveNode('box', 'nope');
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    expect(events.notices()).toEqual([
      'Arm cannot go inside itself or one of its own children',
      'Arm cannot go inside itself or one of its own children',
      'The root cannot be moved',
      "There is no node 'nope'",
    ]);
  });
});

describe('groupNodes', () => {
  it('puts the nodes in a new group where the first one was, selected', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    const group = editor.groupNodes(['box', 'arm']);
    expect(childIds(editor, 'root')).toEqual([group]);
    expect(childIds(editor, group)).toEqual(['arm', 'box']); // document order
    expect(editor.node(group)).toMatchObject({ type: 'group', name: 'Group' });
    expect(editor.selection).toEqual([group]);
    expect(editor.undoLabel).toBe('Group 2 nodes');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    expect(editor.selection).toEqual([]);
  });

  it('groups a node in the middle of its siblings in place', () => {
    const { editor } = makeEditor();
    editor.addNode({ type: 'group' }, 'arm');
    const group = editor.groupNodes(['lamp']);
    expect(childIds(editor, 'arm')[1]).toBe(group);
    expect(childIds(editor, group)).toEqual(['lamp']);
  });
});

describe('duplicateNodes', () => {
  it('copies subtrees with fresh ids right after the originals and selects the copies', () => {
    const { editor } = makeEditor();
    const copies = editor.duplicateNodes(['upper', 'wrist']);
    expect(copies).toHaveLength(1); // wrist comes along with upper
    const copy = editor.node(copies[0])!;
    expect(copy.id).not.toBe('upper');
    expect(copy.name).toBe('UpperArm.001');
    expect(copy.children).toHaveLength(1);
    expect(copy.children[0].name).toBe('Wrist');
    expect(copy.children[0].id).not.toBe('wrist');
    expect(copy.keys).toEqual(editor.node('upper')!.keys);
    expect(childIds(editor, 'arm')).toEqual(['upper', copies[0], 'lamp']);
    expect(editor.selection).toEqual(copies);
    expect(editor.undoLabel).toBe('Duplicate UpperArm');
    editor.undo();
    expect(editor.node(copies[0])).toBeUndefined();
    editor.redo();
    expect(editor.node(copies[0])!.children[0].name).toBe('Wrist');
  });

  it('names copies like Blender: the lowest free .NNN among the siblings, from the base name', () => {
    const { editor } = makeEditor();
    const [first] = editor.duplicateNodes(['upper']);
    const [second] = editor.duplicateNodes(['upper']);
    expect(editor.node(first)!.name).toBe('UpperArm.001');
    expect(editor.node(second)!.name).toBe('UpperArm.002');
    // A copy of a copy continues the numbering instead of stacking suffixes.
    const [third] = editor.duplicateNodes([first]);
    expect(editor.node(third)!.name).toBe('UpperArm.003');
    // A freed number is reused, as in Blender.
    editor.removeNodes([first]);
    const [fourth] = editor.duplicateNodes([second]);
    expect(editor.node(fourth)!.name).toBe('UpperArm.001');
  });

  it('counts only siblings: the same name under another parent does not bump the number', () => {
    const { editor } = makeEditor();
    const [copy] = editor.duplicateNodes(['wrist']);
    expect(editor.node(copy)!.name).toBe('Wrist.001');
    const [other] = editor.duplicateNodes(['box']);
    expect(editor.node(other)!.name).toBe(`${editor.node('box')!.name}.001`);
  });

  it('duplicating several siblings at once gives each a distinct name', () => {
    const { editor } = makeEditor();
    const copies = editor.duplicateNodes(['upper', 'lamp']);
    const names = copies.map((id) => editor.node(id)!.name);
    expect(names).toEqual(['UpperArm.001', `${editor.node('lamp')!.name}.001`]);
  });
});

describe('selection', () => {
  it('replaces, adds (primary last) and toggles, ignoring unknown ids', () => {
    const { editor, events } = makeEditor();
    editor.select('box');
    editor.select(['wrist', 'nope'], 'add');
    expect(editor.selection).toEqual(['box', 'wrist']);
    editor.select('box', 'add');
    expect(editor.selection).toEqual(['wrist', 'box']);
    editor.select(['wrist', 'lamp'], 'toggle');
    expect(editor.selection).toEqual(['box', 'lamp']);
    editor.select(['box', 'lamp'], 'replace'); // unchanged: no event
    editor.select(null);
    expect(editor.selection).toEqual([]);
    expect(events.of('selection')).toHaveLength(5);
  });

  it('drops ids that an undo removes', () => {
    const { editor, events } = makeEditor();
    const id = editor.addNode({ type: 'group' });
    expect(editor.selection).toEqual([id]);
    events.clear();
    editor.undo();
    expect(editor.selection).toEqual([]);
    expect(events.of('selection')).toEqual([{ ids: [] }]);
  });
});
