import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

describe('removeKeyframe', () => {
  it('removes the frame from every node that has it, undoably', () => {
    const { editor } = makeEditor();
    editor.goToFrame(30);
    editor.editState('box', { translation: [1, 0, 0] });
    const before = snapshot(editor);
    editor.removeKeyframe(30);
    expect(editor.keyframes()).toEqual([0]);
    expect(editor.node('arm')!.keys.map((k) => k.frame)).toEqual([0]);
    expect(editor.node('box')!.keys.map((k) => k.frame)).toEqual([0]);
    expect(editor.undoLabel).toBe('Remove keyframe 30');
    expect(editor.isKeyframe()).toBe(false);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('refuses frame 0 and frames that are not keyframes', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.removeKeyframe(0);
    editor.removeKeyframe(12);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    expect(events.of('notice')).toEqual([
      {
        level: 'warning',
        message: 'Frame 0 cannot be removed: every node keeps its full state there',
      },
      { level: 'warning', message: 'Frame 12 is not a keyframe' },
    ]);
  });
});

describe('moveKeyframe', () => {
  it('moves the keyframe of every node, undoably', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.moveKeyframe(30, 45);
    expect(editor.keyframes()).toEqual([0, 45]);
    expect(editor.node('arm')!.keys[1]).toMatchObject({ frame: 45, translation: [3, 0, 0] });
    expect(editor.undoLabel).toBe('Move keyframe 30 to 45');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('refuses frame 0, collisions, unkeyed and out-of-range frames', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(10);
    editor.keyframeIt();
    const before = snapshot(editor);
    const depth = editor.undoDepth;
    editor.moveKeyframe(0, 5);
    editor.moveKeyframe(10, 30);
    editor.moveKeyframe(11, 12);
    editor.moveKeyframe(10, 61);
    editor.moveKeyframe(10, 2.5);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(depth);
    expect(events.notices()).toEqual([
      'Frame 0 cannot be moved: every node keeps its full state there',
      'Frame 30 already is a keyframe: remove it first',
      'Frame 11 is not a keyframe',
      'Target frame 61 is past the end frame (60)',
      'Target frame must be a whole frame >= 0',
    ]);
  });
});

describe('keyframeIt', () => {
  it('on an unchanged keyframe adds no step', () => {
    const { editor } = makeEditor();
    editor.goToFrame(30);
    editor.keyframeIt(); // fills in the nodes that lacked a key at 30
    const depth = editor.undoDepth;
    editor.keyframeIt();
    expect(editor.undoDepth).toBe(depth);
  });
});

describe('frames', () => {
  it('goToFrame rounds and clamps to [0, endFrame]; isKeyframe follows the scene-wide list', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(29.6);
    expect(editor.frame).toBe(30);
    expect(editor.isKeyframe()).toBe(true);
    expect(editor.isKeyframe(29)).toBe(false);
    editor.goToFrame(1000);
    expect(editor.frame).toBe(60);
    editor.goToFrame(-4);
    expect(editor.frame).toBe(0);
    editor.goToFrame(Number.NaN);
    expect(editor.frame).toBe(0);
    expect(events.of('frame').map((e) => e.frame)).toEqual([30, 60, 0]);
    expect(events.notices()).toEqual(['Frame must be a number, got NaN']);
  });

  it('shrinking the end frame clamps the current frame and warns about keys beyond it', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(50);
    editor.setEndFrame(20);
    expect(editor.frame).toBe(20);
    expect(editor.scene.endFrame).toBe(20);
    expect(events.of('notice').at(-1)?.message).toMatch(/after frame 20 \(up to 30\)/);
  });
});
