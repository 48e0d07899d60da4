// Every command type: do → changed; undo → the document is exactly what it
// was (deep-equal and the same JSON text, so key, child and field order too);
// redo → exactly the state after the command.

import { describe, expect, it } from 'vitest';
import type { Editor } from '../../../src/editor/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const commands: [string, (editor: Editor) => void][] = [
  ['editState on a keyframe', (e) => e.editState('wrist', { rotation: [10, 20, 30] })],
  [
    'editState with auto-key',
    (e) => {
      e.setPrefs({ autoKey: true });
      e.goToFrame(17);
      e.editState('lamp', { intensity: 3 });
    },
  ],
  [
    'drag commit',
    (e) => {
      e.beginDrag('box', 'Move Box');
      e.previewDrag({ translation: [0, 4, 0] });
      e.commitDrag();
    },
  ],
  [
    'keyframeIt',
    (e) => {
      e.goToFrame(44);
      e.editState('box', { translation: [1, 2, 3] });
      e.keyframeIt();
    },
  ],
  ['removeKeyframe', (e) => e.removeKeyframe(30)],
  ['moveKeyframe', (e) => e.moveKeyframe(30, 5)],
  ['addNode', (e) => e.addNode({ type: 'light', light: 'directional' }, 'upper')],
  ['removeNodes', (e) => e.removeNodes(['upper', 'lamp'])],
  ['renameNode', (e) => e.renameNode('lamp', 'Sun')],
  ['moveNode', (e) => e.moveNode('wrist', 'root', 1)],
  ['moveNode within a parent', (e) => e.moveNode('upper', 'arm', 1)],
  ['groupNodes', (e) => e.groupNodes(['wrist', 'box', 'lamp'])],
  ['duplicateNodes', (e) => e.duplicateNodes(['arm', 'box'])],
  ['setPrimitive', (e) => e.setPrimitive('box', { kind: 'cone', radius: 2, height: 3 })],
  ['setMaterial', (e) => e.setMaterial('wrist', { color: [1, 0, 0], shininess: 5 })],
  ['setLightParams (kind change)', (e) => e.setLightParams('lamp', { kind: 'spot', angleDeg: 20 })],
  ['setInterpolation', (e) => e.setInterpolation('catmull-rom')],
  ['setFps', (e) => e.setFps(24)],
  ['setEndFrame', (e) => e.setEndFrame(120)],
  ['setSceneName', (e) => e.setSceneName('Crane')],
  ['newScene', (e) => e.newScene()],
];

describe('undo restores the document exactly', () => {
  it.each(commands)('%s', (_name, command) => {
    const { editor } = makeEditor();
    const before = structuredClone(editor.scene);
    const beforeText = snapshot(editor);
    const depth = editor.undoDepth;
    command(editor);
    expect(editor.undoDepth).toBe(depth + 1);
    const afterText = snapshot(editor);
    expect(afterText).not.toBe(beforeText);
    editor.undo();
    expect(editor.scene).toStrictEqual(before);
    expect(snapshot(editor)).toBe(beforeText);
    editor.redo();
    expect(snapshot(editor)).toBe(afterText);
    editor.undo();
    expect(snapshot(editor)).toBe(beforeText);
  });

  it('a long mixed sequence undoes back to the start and redoes to the end', () => {
    const { editor, clock } = makeEditor();
    const start = snapshot(editor);
    for (const [, command] of commands) {
      clock.advance(5000);
      command(editor);
    }
    const end = snapshot(editor);
    const depth = editor.undoDepth;
    for (let i = 0; i < depth; i++) editor.undo();
    expect(snapshot(editor)).toBe(start);
    for (let i = 0; i < depth; i++) editor.redo();
    expect(snapshot(editor)).toBe(end);
  });
});
