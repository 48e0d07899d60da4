import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

// The motion path's key handles: editor.setKeyTranslation (src/editor/key-translation.ts).
describe('setKeyTranslation', () => {
  it('sets the key at another frame than the current one, as one exact undo step', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    expect(editor.displayFrame).toBe(0);
    editor.setKeyTranslation('arm', 30, [1, 2, 3]);
    expect(editor.node('arm')!.keys[1].translation).toEqual([1, 2, 3]);
    expect(editor.node('arm')!.keys[1].rotation).toEqual([0, 90, 0]);
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Move Arm key 30');
    expect(editor.displayFrame).toBe(0);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(editor.node('arm')!.keys[1].translation).toEqual([1, 2, 3]);
  });

  it('previews live without history, then the final call is ONE step from the original value', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const compiledBefore = editor.compiled;
    for (let i = 1; i <= 20; i++) {
      editor.setKeyTranslation('arm', 30, [3 + i, 0, 0], { preview: true });
    }
    expect(editor.undoDepth).toBe(0);
    expect(editor.node('arm')!.keys[1].translation).toEqual([23, 0, 0]);
    // The compiled scene follows the preview (the path is drawn from it).
    expect(editor.compiled).not.toBe(compiledBefore);
    expect(events.of('document').at(-1)).toEqual({
      reason: 'Preview Move Arm key 30',
      keysOnly: true,
    });
    editor.setKeyTranslation('arm', 30, [24, 0, 0]);
    expect(editor.undoDepth).toBe(1);
    expect(editor.node('arm')!.keys[1].translation).toEqual([24, 0, 0]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    expect(editor.redoDepth).toBe(1);
  });

  it('cancelDrag, undo and any other command revert a preview', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.setKeyTranslation('arm', 30, [9, 9, 9], { preview: true });
    editor.cancelDrag();
    expect(snapshot(editor)).toBe(before);
    editor.setKeyTranslation('arm', 30, [9, 9, 9], { preview: true });
    editor.goToFrame(5);
    expect(snapshot(editor)).toBe(before);
    editor.setKeyTranslation('arm', 30, [9, 9, 9], { preview: true });
    editor.play();
    expect(snapshot(editor)).toBe(before);
    editor.stop();

    editor.renameNode('box', 'Crate');
    const renamed = snapshot(editor);
    editor.setKeyTranslation('arm', 30, [9, 9, 9], { preview: true });
    editor.undo(); // undoes the rename, after reverting the preview
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(snapshot(editor)).toBe(renamed);

    editor.setKeyTranslation('arm', 30, [9, 9, 9], { preview: true });
    editor.renameNode('box', 'Box');
    expect(editor.node('arm')!.keys[1].translation).toEqual([3, 0, 0]);
    expect(editor.undoLabel).toBe('Rename Crate');
  });

  it('refuses an unknown node, a frame without a translation key and a bad value with a notice', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.setKeyTranslation('nope', 30, [1, 2, 3]);
    editor.setKeyTranslation('arm', 12, [1, 2, 3]);
    editor.setKeyTranslation('arm', 30, [1, Number.NaN, 3]);
    editor.setKeyTranslation('arm', 30, [1, 2] as unknown as [number, number, number], {
      preview: true,
    });
    expect(events.notices()).toEqual([
      "There is no node 'nope'",
      'Arm has no translation key at frame 12',
      'A translation is three finite numbers, got [1,null,3]',
      'A translation is three finite numbers, got [1,2]',
    ]);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
  });

  it('the same value as before makes no step', () => {
    const { editor } = makeEditor();
    editor.setKeyTranslation('arm', 30, [5, 0, 0], { preview: true });
    editor.setKeyTranslation('arm', 30, [3, 0, 0]);
    expect(editor.undoDepth).toBe(0);
  });
});
