import { describe, expect, it } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import { addNode, createMesh, createScene } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

describe('undo / redo stacks', () => {
  it('starts empty, labels each step, and walks both ways', () => {
    const { editor } = makeEditor();
    expect(editor.undoLabel).toBeNull();
    expect(editor.redoLabel).toBeNull();
    const s0 = snapshot(editor);
    editor.renameNode('box', 'Crate');
    const s1 = snapshot(editor);
    editor.goToFrame(30);
    editor.editState('upper', { translation: [1, 2, 3] });
    const s2 = snapshot(editor);
    expect(editor.undoLabel).toBe('Move UpperArm');
    expect(editor.undoDepth).toBe(2);

    editor.undo();
    expect(snapshot(editor)).toBe(s1);
    expect(editor.undoLabel).toBe('Rename Box');
    expect(editor.redoLabel).toBe('Move UpperArm');
    editor.undo();
    expect(snapshot(editor)).toBe(s0);
    expect(editor.undoLabel).toBeNull();
    expect(editor.redoLabel).toBe('Rename Box');
    editor.undo(); // nothing left: no change, no throw
    expect(snapshot(editor)).toBe(s0);

    editor.redo();
    editor.redo();
    expect(snapshot(editor)).toBe(s2);
    expect(editor.redoLabel).toBeNull();
  });

  it('clears the redo stack on a new command', () => {
    const { editor } = makeEditor();
    editor.renameNode('box', 'A');
    editor.renameNode('wrist', 'B');
    editor.undo();
    expect(editor.redoLabel).toBe('Rename Wrist');
    editor.setSceneName('Other');
    expect(editor.redoLabel).toBeNull();
    expect(editor.redoDepth).toBe(0);
    editor.redo();
    expect(editor.node('wrist')?.name).toBe('Wrist');
  });

  it('emits document and history events on do, undo and redo', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'Crate');
    editor.undo();
    editor.redo();
    expect(events.of('document').map((e) => e.reason)).toEqual([
      'Rename Box',
      'Undo Rename Box',
      'Redo Rename Box',
    ]);
    expect(events.of('history').at(-1)).toEqual({ undoLabel: 'Rename Box', redoLabel: null });
  });

  it('leaves no step for a command that changes nothing', () => {
    const { editor } = makeEditor();
    editor.renameNode('box', 'Box');
    editor.setFps(30);
    editor.setInterpolation('linear');
    expect(editor.undoDepth).toBe(0);
    expect(editor.dirty).toBe(false);
  });
});

describe('merging a run of edits', () => {
  it('merges edits of the same field of the same node within 1 s of each other', () => {
    const { editor, clock } = makeEditor();
    editor.goToFrame(30);
    const before = snapshot(editor);
    editor.editState('arm', { translation: [1, 0, 0] });
    clock.advance(600);
    editor.editState('arm', { translation: [2, 0, 0] });
    clock.advance(600); // 1.2 s after the first, 0.6 s after the previous: still one run
    editor.editState('arm', { translation: [3, 5, 0] });
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Move Arm');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(editor.poseOf('arm').translation).toEqual([3, 5, 0]);
  });

  it('does not merge past the window, across fields, or across nodes', () => {
    const { editor, clock } = makeEditor();
    editor.goToFrame(30);
    editor.editState('arm', { translation: [1, 0, 0] });
    clock.advance(1001);
    editor.editState('arm', { translation: [2, 0, 0] });
    expect(editor.undoDepth).toBe(2);
    editor.editState('arm', { rotation: [0, 45, 0] });
    expect(editor.undoDepth).toBe(3);
    expect(editor.undoLabel).toBe('Rotate Arm');
    editor.editState('upper', { rotation: [0, 45, 0] });
    expect(editor.undoDepth).toBe(4);
    editor.undo();
    editor.undo();
    expect(editor.poseOf('arm').translation).toEqual([2, 0, 0]);
    editor.undo();
    expect(editor.poseOf('arm').translation).toEqual([1, 0, 0]);
  });

  it('merges typing into a name field, and not into the step before a save', () => {
    const { editor, clock } = makeEditor();
    editor.renameNode('box', 'C');
    clock.advance(100);
    editor.renameNode('box', 'Cr');
    clock.advance(100);
    editor.renameNode('box', 'Cra');
    expect(editor.undoDepth).toBe(1);
    editor.save();
    clock.advance(100);
    editor.renameNode('box', 'Crat');
    expect(editor.undoDepth).toBe(2);
    editor.undo();
    expect(editor.node('box')?.name).toBe('Cra');
    expect(editor.dirty).toBe(false);
  });

  it('never merges two drags', () => {
    const { editor } = makeEditor();
    editor.goToFrame(30);
    for (const x of [1, 2]) {
      editor.beginDrag('arm', 'Move Arm');
      editor.previewDrag({ translation: [x, 0, 0] });
      editor.commitDrag();
    }
    expect(editor.undoDepth).toBe(2);
  });
});

describe('history size', () => {
  it('keeps 1000 steps and drops the oldest beyond', () => {
    const { editor, clock } = makeEditor();
    for (let i = 0; i < 1100; i++) {
      clock.advance(2000); // beyond the merge window: one step each
      editor.renameNode('box', `Box ${i}`);
    }
    expect(editor.undoDepth).toBe(1000);
    while (editor.undoLabel !== null) editor.undo();
    // The 100 oldest steps are gone: the earliest reachable state is after step 99.
    expect(editor.node('box')?.name).toBe('Box 99');
    expect(editor.dirty).toBe(true);
  });

  it('keeps 600 state edits of a 1000-node scene and undoes them all exactly', () => {
    const scene = createScene({ endFrame: 10 });
    for (let i = 0; i < 1000; i++) addNode(scene, 'root', createMesh(scene, 'box', `B${i}`));
    const clock = new ManualClock();
    const editor = new Editor({ scene, clock });
    const ids = editor.compiled.nodeIds.slice(1);
    const before = snapshot(editor);
    for (let i = 0; i < 600; i++) {
      clock.advance(2000);
      editor.editState(ids[i], { translation: [i + 1, 0, 0] }); // frame 0 is a keyframe
    }
    expect(editor.undoDepth).toBe(600);
    for (let i = 0; i < 600; i++) editor.undo();
    expect(snapshot(editor)).toBe(before);
  });
});

describe('dirty tracking', () => {
  it('is clean at start, dirty after a change, clean again when undone to the saved point', () => {
    const { editor, events } = makeEditor();
    expect(editor.dirty).toBe(false);
    editor.renameNode('box', 'A');
    expect(editor.dirty).toBe(true);
    editor.undo();
    expect(editor.dirty).toBe(false);
    editor.redo();
    const saved = editor.save();
    expect(saved.fileName).toBe('Robot Arm.json');
    expect(editor.dirty).toBe(false);
    editor.renameNode('wrist', 'B');
    expect(editor.dirty).toBe(true);
    editor.undo();
    expect(editor.dirty).toBe(false);
    editor.undo(); // before the save point
    expect(editor.dirty).toBe(true);
    expect(events.of('file').map((f) => f.dirty)).toEqual([
      true,
      false,
      true,
      false,
      true,
      false,
      true,
    ]);
  });

  it('stays dirty when the saved state is no longer reachable', () => {
    const { editor } = makeEditor();
    editor.renameNode('box', 'A');
    editor.save();
    editor.undo();
    editor.renameNode('box', 'B'); // the saved step was on the redo stack: gone
    expect(editor.dirty).toBe(true);
    editor.undo();
    expect(editor.dirty).toBe(true);
  });
});
