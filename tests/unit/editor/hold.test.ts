import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

describe('holdEdits (document edits wait, e.g. during an export)', () => {
  it('refuses every kind of document change with a notice naming the reason, and lets viewing go on', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'Crate');
    const before = snapshot(editor);
    const release = editor.holdEdits('Exporting video');
    expect(editor.editsHeld).toBe('Exporting video');
    events.clear();

    editor.renameNode('box', 'Other');
    editor.editState('box', { translation: [1, 2, 3] });
    editor.beginDrag('box', 'Move Box');
    editor.previewDrag({ translation: [5, 5, 5] });
    editor.commitDrag();
    editor.keyframeIt();
    editor.undo();
    editor.redo();
    editor.newScene();
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoLabel).toBe('Rename Box');
    expect(events.of('document')).toEqual([]);
    const notices = events.notices();
    expect(notices.length).toBeGreaterThanOrEqual(7);
    for (const message of notices) {
      expect(message).toBe('Exporting video: document edits wait until it ends (or cancel it)');
    }

    // Viewing is not an edit.
    editor.select('wrist');
    editor.goToFrame(15);
    expect(editor.selection).toEqual(['wrist']);
    expect(editor.displayFrame).toBe(15);

    release();
    release(); // harmless
    expect(editor.editsHeld).toBeNull();
    editor.renameNode('box', 'Other');
    expect(editor.node('box')?.name).toBe('Other');
  });

  it('nests: edits go through only when every hold is released', () => {
    const { editor } = makeEditor();
    const outer = editor.holdEdits('Exporting video');
    const inner = editor.holdEdits('Exporting PNG sequence');
    expect(editor.editsHeld).toBe('Exporting PNG sequence');
    inner();
    expect(editor.editsHeld).toBe('Exporting video');
    editor.renameNode('box', 'Other');
    expect(editor.node('box')?.name).toBe('Box');
    outer();
    editor.renameNode('box', 'Other');
    expect(editor.node('box')?.name).toBe('Other');
  });
});
