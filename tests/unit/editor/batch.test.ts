// editor.batch: several commands as one undo step.

import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

describe('editor.batch', () => {
  it('records several commands as one undo step with one label', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const depth = editor.undoDepth;
    events.clear();
    const ok = editor.batch('Rename 2 nodes', () => {
      editor.renameNode('box', 'Crate');
      editor.renameNode('wrist', 'Hand');
      editor.setSceneName('Other');
    });
    expect(ok).toBe(true);
    const after = snapshot(editor);
    expect(editor.node('box')?.name).toBe('Crate');
    expect(editor.undoDepth).toBe(depth + 1);
    expect(editor.undoLabel).toBe('Rename 2 nodes');
    expect(events.of('document')).toEqual([{ reason: 'Rename 2 nodes', keysOnly: false }]);
    expect(events.of('history')).toEqual([{ undoLabel: 'Rename 2 nodes', redoLabel: null }]);

    editor.undo();
    expect(snapshot(editor)).toBe(before);
    expect(editor.redoLabel).toBe('Rename 2 nodes');
    editor.redo();
    expect(snapshot(editor)).toBe(after);
  });

  it('folds nested batches into the outer one (the outer label wins)', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    events.clear();
    editor.batch('Outer', () => {
      editor.renameNode('box', 'A');
      editor.batch('Inner', () => {
        editor.renameNode('wrist', 'B');
        expect(editor.batching).toBe(true);
      });
      editor.renameNode('lamp', 'C');
    });
    expect(editor.batching).toBe(false);
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Outer');
    expect(events.of('document')).toHaveLength(1);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('adds no step and emits no document event when nothing changed', () => {
    const { editor, events } = makeEditor();
    events.clear();
    expect(editor.batch('Nothing', () => editor.renameNode('box', 'Box'))).toBe(true);
    expect(editor.batch('Empty', () => {})).toBe(true);
    expect(editor.undoDepth).toBe(0);
    expect(events.of('document')).toEqual([]);
    expect(events.of('history')).toEqual([]);
  });

  it('goes on past a refused command, which gives its notice', () => {
    const { editor, events } = makeEditor();
    events.clear();
    editor.batch('Two renames', () => {
      editor.renameNode('box', 'Crate');
      editor.renameNode('box', '   '); // refused: empty name
      editor.renameNode('nope', 'X'); // refused: unknown id
      editor.renameNode('wrist', 'Hand');
    });
    expect(events.of('notice').map((n) => n.level)).toEqual(['warning', 'warning']);
    expect(editor.node('box')?.name).toBe('Crate');
    expect(editor.node('wrist')?.name).toBe('Hand');
    expect(editor.undoDepth).toBe(1);
  });

  it('reverts everything on an exception, reports it and returns false', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.select('box');
    events.clear();
    const ok = editor.batch('Broken', () => {
      editor.renameNode('box', 'Crate');
      editor.addNode({ type: 'group' }); // selects the new group
      throw new Error('script bug');
    });
    expect(ok).toBe(false);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    expect(events.notices()).toEqual(['Broken failed and was undone: script bug']);
    expect(events.of('document')).toEqual([]);
    // The group it selected is gone, so the selection is empty again (one event).
    expect(editor.selection).toEqual([]);
    expect(events.of('selection')).toEqual([{ ids: [] }]);
  });

  it('an exception in a nested batch reverts only that level', () => {
    const { editor } = makeEditor();
    editor.batch('Outer', () => {
      editor.renameNode('box', 'Crate');
      const inner = editor.batch('Inner', () => {
        editor.renameNode('wrist', 'Hand');
        throw new Error('inner');
      });
      expect(inner).toBe(false);
      expect(editor.node('wrist')?.name).toBe('Wrist');
    });
    expect(editor.node('box')?.name).toBe('Crate');
    expect(editor.node('wrist')?.name).toBe('Wrist');
    expect(editor.undoLabel).toBe('Outer');
    editor.undo();
    expect(editor.node('box')?.name).toBe('Box');
  });

  it('holds back selection events until the document event', () => {
    const { editor, events } = makeEditor();
    events.clear();
    let id = '';
    editor.batch('Add and rename', () => {
      id = editor.addNode({ type: 'group' });
      editor.renameNode(id, 'Rig');
      expect(editor.selection).toEqual([id]);
      expect(events.of('selection')).toEqual([]);
    });
    expect(events.log.map((e) => e.type).filter((t) => t !== 'file')).toEqual([
      'document',
      'selection',
      'history',
    ]);
    expect(editor.node(id)?.name).toBe('Rig');
    editor.undo();
    expect(editor.node(id)).toBeUndefined();
    expect(editor.selection).toEqual([]);
  });

  it('does not merge with the step before it, nor the next into it', () => {
    const { editor } = makeEditor();
    editor.renameNode('box', 'A');
    editor.batch('Batch', () => editor.renameNode('box', 'B'));
    editor.renameNode('box', 'C');
    expect(editor.undoDepth).toBe(3);
    editor.undo();
    expect(editor.undoLabel).toBe('Batch');
  });

  it('refuses undo / redo inside a batch, and bad arguments', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'A');
    events.clear();
    editor.batch('B', () => editor.undo());
    expect(editor.node('box')?.name).toBe('A');
    expect(editor.batch('', () => {})).toBe(false);
    expect(editor.batch('x', 42 as unknown as () => void)).toBe(false);
    expect(events.notices()).toHaveLength(3);
  });

  it('keyframe edits of many nodes undo exactly', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.goToFrame(10);
    editor.batch('Key two', () => {
      editor.editState('box', { translation: [1, 2, 3] });
      editor.keyframeIt();
      editor.editState('wrist', { scale: [2, 2, 2] });
    });
    expect(editor.undoDepth).toBe(1);
    const after = snapshot(editor);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(snapshot(editor)).toBe(after);
  });
});
