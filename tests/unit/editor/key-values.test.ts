import { describe, expect, it } from 'vitest';
import { evaluateScene } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

// The graph editor's core: editor.setKeyValues (commands/key-values.ts) and
// editor.previewBatch / commitPreview / cancelPreview (preview-batch.ts).
describe('setKeyValues', () => {
  it('sets single components of keys at any frame, as one exact undo step', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.setKeyValues([
      { nodeId: 'arm', channel: 'translation', frame: 30, component: 1, value: 5 },
      { nodeId: 'arm', channel: 'translation', frame: 30, component: 2, value: -2 },
      { nodeId: 'lamp', channel: 'intensity', frame: 0, component: 0, value: 3 },
    ]);
    expect(editor.node('arm')!.keys[1].translation).toEqual([3, 5, -2]);
    expect(editor.node('arm')!.keys[1].rotation).toEqual([0, 90, 0]);
    expect(editor.node('lamp')!.keys[0].intensity).toBe(3);
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Edit 2 keys');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it("edits a rotation key's Euler angle and the evaluated quaternion follows", () => {
    const { editor } = makeEditor();
    editor.setKeyValues([
      { nodeId: 'arm', channel: 'rotation', frame: 30, component: 2, value: 270 },
    ]);
    expect(editor.node('arm')!.keys[1].rotation).toEqual([0, 90, 270]);
    const q = evaluateScene(editor.scene, 30).get('arm')!.quaternion;
    // Y 90° then Z 270°: q = qz(270°) · qy(90°).
    const hz = (270 * Math.PI) / 360;
    const hy = Math.PI / 4;
    const expected = [
      -Math.sin(hy) * Math.sin(hz),
      Math.sin(hy) * Math.cos(hz),
      Math.cos(hy) * Math.sin(hz),
      Math.cos(hy) * Math.cos(hz),
    ];
    const sign = Math.sign(q[3] * expected[3] + q[2] * expected[2]) || 1;
    for (let i = 0; i < 4; i++) expect(q[i] * sign).toBeCloseTo(expected[i], 12);
  });

  it('refuses bad edits with a notice and changes nothing', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const bad: unknown[] = [
      [],
      [{ nodeId: 'arm', channel: 'translation', frame: 12, component: 0, value: 1 }],
      [{ nodeId: 'arm', channel: 'translation', frame: 30, component: 3, value: 1 }],
      [{ nodeId: 'box', channel: 'color', frame: 0, component: 0, value: 1 }],
      [{ nodeId: 'arm', channel: 'scale', frame: 30, component: 0, value: 0 }],
      [{ nodeId: 'arm', channel: 'translation', frame: 30, component: 0, value: Number.NaN }],
      [{ nodeId: 'nope', channel: 'translation', frame: 0, component: 0, value: 1 }],
      [{ nodeId: 'arm', channel: 'translation', frame: 30 }],
    ];
    for (const edits of bad) editor.setKeyValues(edits as never);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    const warnings = events.of('notice').filter((n) => n.level === 'warning');
    expect(warnings).toHaveLength(bad.length);
    expect(warnings[1].message).toBe('Arm has no Translation key at frame 12');
  });
});

describe('previewBatch', () => {
  it('shows the commands live, replaces earlier previews, and commits ONE step', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const ref = { nodeId: 'arm', channel: 'translation' as const, frame: 30 };
    editor.selectKeys([ref]);
    for (let d = 1; d <= 5; d++) {
      editor.previewBatch('Move 1 key', () => {
        editor.setKeyValues([{ ...ref, component: 0, value: 3 + d }]);
        editor.moveKeys([ref], d);
      });
      // Each preview starts from the document before the gesture.
      expect(editor.node('arm')!.keys.map((k) => k.frame)).toEqual([0, 30, 30 + d]);
      expect(editor.keySelection).toEqual([{ ...ref, frame: 30 + d }]);
    }
    expect(editor.undoDepth).toBe(0);
    expect(editor.previewing).toBe('Move 1 key');
    expect(events.of('document').at(-1)).toEqual({ reason: 'Preview Move 1 key', keysOnly: true });
    expect(evaluateScene(editor.scene, 35).get('arm')!.translation).toEqual([8, 0, 0]);
    editor.commitPreview();
    expect(editor.previewing).toBeNull();
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Move 1 key');
    expect(editor.keySelection).toEqual([{ ...ref, frame: 35 }]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(editor.node('arm')!.keys.at(-1)).toMatchObject({ frame: 35, translation: [8, 0, 0] });
  });

  it('cancelPreview, undo, goToFrame and other commands revert it with its key selection', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    const ref = { nodeId: 'arm', channel: 'translation' as const, frame: 30 };
    const preview = () => editor.previewBatch('Move 1 key', () => editor.moveKeys([ref], 4));
    const reverts: (() => void)[] = [
      () => editor.cancelPreview(),
      () => editor.goToFrame(3),
      () => editor.cancelDrag(),
      () => editor.renameNode('box', 'Crate'),
    ];
    for (const revert of reverts) {
      editor.selectKeys([ref]);
      preview();
      expect(editor.keySelection).toEqual([{ ...ref, frame: 34 }]);
      revert();
      expect(editor.previewing).toBeNull();
      expect(editor.keySelection).toEqual([ref]);
      editor.commitPreview(); // nothing held: nothing happens
    }
    expect(editor.node('box')!.name).toBe('Crate');
    expect(editor.undoDepth).toBe(1);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('a preview that changes nothing holds nothing, and refuses inside a batch', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const ref = { nodeId: 'arm', channel: 'translation' as const, frame: 30 };
    editor.previewBatch('Move 1 key', () => editor.moveKeys([ref], 2));
    editor.previewBatch('Move 1 key', () => {});
    expect(snapshot(editor)).toBe(before);
    expect(events.of('document').at(-1)).toEqual({ reason: 'Cancel Move 1 key', keysOnly: true });
    editor.commitPreview();
    expect(editor.undoDepth).toBe(0);
    editor.batch('Outer', () => {
      expect(editor.previewBatch('Inner', () => editor.moveKeys([ref], 2))).toBe(false);
    });
    expect(snapshot(editor)).toBe(before);
  });
});
