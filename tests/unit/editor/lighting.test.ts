// Editor.setLighting: one undo step, refuses unknown modes with a notice.

import { describe, expect, it } from 'vitest';
import { createScene, serializeScene } from '../../../src/scene/index.ts';
import { makeEditor } from './helpers.ts';

describe('Editor.setLighting', () => {
  it('switches the scene lighting in one undo step, and back', () => {
    const { editor, events } = makeEditor({ scene: createScene() });
    expect(editor.scene.lighting ?? 'physical').toBe('physical');
    editor.setLighting('classic');
    expect(editor.scene.lighting).toBe('classic');
    expect(editor.undoLabel).toBe('Set lighting to Classic');
    expect(editor.dirty).toBe(true);
    expect(serializeScene(editor.scene)).toContain('"lighting": "classic"');
    expect(events.of('document').at(-1)).toEqual({
      reason: 'Set lighting to Classic',
      keysOnly: false,
    });
    editor.undo();
    expect(editor.scene.lighting ?? 'physical').toBe('physical');
    expect(serializeScene(editor.scene)).not.toContain('lighting');
    expect(editor.dirty).toBe(false);
    editor.redo();
    expect(editor.scene.lighting).toBe('classic');
    editor.setLighting('physical');
    expect(editor.undoLabel).toBe('Set lighting to Physical');
    expect(editor.undoDepth).toBe(2);
  });

  it('adds no step when nothing changes, and refuses unknown modes', () => {
    const { editor, events } = makeEditor({ scene: createScene() });
    editor.setLighting('physical');
    expect(editor.undoDepth).toBe(0);
    editor.setLighting('neon' as never);
    expect(editor.undoDepth).toBe(0);
    expect(events.of('notice')).toEqual([
      { level: 'warning', message: "Unknown lighting 'neon': expected 'classic' or 'physical'" },
    ]);
  });

  it('opening a legacy file turns Classic on', () => {
    const { editor } = makeEditor();
    editor.openFile('room.txt', 'name: Root\ntype: SceneNode\nchildren: []\n');
    expect(editor.scene.lighting).toBe('classic');
  });
});
