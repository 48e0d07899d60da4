// Editor.exportLegacy: the document in the CS 4621 modeler's format, a notice
// saying what (if anything) the format dropped, and no change to the document.

import { describe, expect, it } from 'vitest';
import { importLegacyScene } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

describe('Editor.exportLegacy', () => {
  it('writes <scene name>.txt that imports back, without saving or changing anything', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'Crate');
    editor.removeNodes(['wrist']); // a sized mesh with a child would be restructured (next test)
    const before = snapshot(editor);
    const undoDepth = editor.undoDepth;
    events.clear();
    const out = editor.exportLegacy();
    expect(out.fileName).toBe('Robot Arm.txt');
    expect(out.dropped).toEqual([]);
    const again = importLegacyScene(out.text, { onWarning: () => {} });
    expect(again.root.children.map((n) => n.name)).toEqual(['Arm', 'Crate']);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(undoDepth);
    expect(editor.dirty).toBe(true);
    expect(events.of('notice')).toEqual([
      { level: 'info', message: 'Exported Robot Arm.txt for the CS 4621 modeler' },
    ]);
  });

  it('warns with the list of what was dropped', () => {
    const { editor, events } = makeEditor();
    editor.setFps(24);
    editor.addNode({ type: 'mesh', primitive: 'cone' });
    events.clear();
    const out = editor.exportLegacy();
    expect(out.dropped).toHaveLength(3); // the frame rate, the cone, the sized box with a child
    expect(out.dropped.join('\n')).toContain('a sized mesh with children became a group');
    const [notice] = events.of('notice');
    expect(notice.level).toBe('warning');
    expect(notice.message).toContain(
      'Exported Robot Arm.txt for the CS 4621 modeler; its format could not hold everything: ',
    );
    expect(notice.message).toContain('the frame rate (24 fps');
    expect(notice.message).toContain('a cone has no counterpart');
  });
});
