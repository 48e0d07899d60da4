import { describe, expect, it } from 'vitest';
import { POSE_STRIDE } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

describe('edits on a keyframe', () => {
  it('update that keyframe of the edited node (one undoable step)', () => {
    const { editor } = makeEditor();
    editor.goToFrame(30);
    expect(editor.isKeyframe()).toBe(true);
    editor.editState('arm', { translation: [5, 0, 0] });
    const key = editor.node('arm')!.keys.find((k) => k.frame === 30)!;
    expect(key.translation).toEqual([5, 0, 0]);
    expect(key.rotation).toEqual([0, 90, 0]); // other channels kept
    expect(editor.pendingIds).toEqual([]);
    expect(editor.undoLabel).toBe('Move Arm');
  });

  it('give the node a key there (with only the edited channels) if it had none', () => {
    const { editor } = makeEditor();
    editor.goToFrame(30); // a keyframe because Arm has a key there; Box has none
    editor.editState('box', { scale: [2, 2, 2] });
    expect(editor.node('box')!.keys).toEqual([
      { frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] },
      { frame: 30, scale: [2, 2, 2] },
    ]);
    expect(editor.undoLabel).toBe('Scale Box');
  });

  it('use the given label', () => {
    const { editor } = makeEditor();
    editor.editState('box', { rotation: [0, 10, 0] }, 'Spin Box');
    expect(editor.undoLabel).toBe('Spin Box');
  });
});

describe('edits off a keyframe', () => {
  it('become pending: shown by poseOf and sampleDisplay, not in the document or history', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(10);
    const before = snapshot(editor);
    events.clear();
    editor.editState('box', { translation: [1, 2, 3], rotation: [0, 90, 0] });
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    expect(editor.dirty).toBe(false);
    expect(editor.pendingIds).toEqual(['box']);
    expect(events.of('pending')).toEqual([{ ids: ['box'] }]);
    expect(events.of('pose')).toEqual([{ ids: ['box'] }]);
    const pose = editor.poseOf('box');
    expect(pose.translation).toEqual([1, 2, 3]);
    expect(pose.rotation).toEqual([0, 90, 0]);
    expect(pose.quaternion[1]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(pose.quaternion[3]).toBeCloseTo(Math.SQRT1_2, 12);

    const buffer = editor.sampleDisplay();
    const o = editor.compiled.nodeIds.indexOf('box') * POSE_STRIDE;
    expect([...buffer.subarray(o, o + 3)]).toEqual([1, 2, 3]);
    expect(buffer[o + 4]).toBeCloseTo(Math.SQRT1_2, 12);
  });

  it('are discarded by moving to another frame', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(10);
    editor.editState('box', { translation: [1, 2, 3] });
    events.clear();
    editor.goToFrame(10); // same frame: kept
    expect(editor.pendingIds).toEqual(['box']);
    editor.goToFrame(11);
    expect(editor.pendingIds).toEqual([]);
    expect(events.of('pending')).toEqual([{ ids: [] }]);
    expect(events.of('pose')).toEqual([{ ids: 'all' }]);
    expect(editor.poseOf('box').translation).toEqual([0, 0, 0]);
  });

  it('are discarded by undo, and by playback', () => {
    const { editor } = makeEditor();
    editor.renameNode('wrist', 'W');
    editor.goToFrame(10);
    editor.editState('box', { translation: [1, 2, 3] });
    editor.undo();
    expect(editor.pendingIds).toEqual([]);
    editor.editState('box', { translation: [1, 2, 3] });
    editor.play();
    expect(editor.pendingIds).toEqual([]);
  });

  it('accumulate per node and are keyed, with every other node, by keyframeIt', () => {
    const { editor } = makeEditor();
    editor.goToFrame(10);
    const armAt10 = editor.poseOf('arm');
    editor.editState('box', { translation: [1, 2, 3] });
    editor.editState('box', { scale: [2, 2, 2] });
    const before = snapshot(editor);
    editor.keyframeIt();
    expect(editor.pendingIds).toEqual([]);
    expect(editor.undoLabel).toBe('Keyframe frame 10');
    expect(editor.keyframes()).toEqual([0, 10, 30]);
    expect(editor.node('box')!.keys[1]).toEqual({
      frame: 10,
      translation: [1, 2, 3],
      rotation: [0, 0, 0],
      scale: [2, 2, 2],
    });
    // Every node is keyed with the state it showed: Arm's interpolated pose.
    const armKey = editor.node('arm')!.keys.find((k) => k.frame === 10)!;
    expect(armKey.translation).toEqual(armAt10.translation);
    expect(editor.node('lamp')!.keys.find((k) => k.frame === 10)).toMatchObject({
      color: [1, 1, 1],
      intensity: 1,
    });
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('are keyed at once with auto-key, with the full displayed state', () => {
    const { editor } = makeEditor({ prefs: { autoKey: true } });
    editor.goToFrame(15);
    const at15 = editor.poseOf('arm');
    editor.editState('arm', { scale: [3, 3, 3] });
    expect(editor.pendingIds).toEqual([]);
    expect(editor.node('arm')!.keys[1]).toEqual({
      frame: 15,
      translation: at15.translation,
      rotation: at15.rotation,
      scale: [3, 3, 3],
    });
    expect(editor.isKeyframe()).toBe(true);
    expect(editor.undoLabel).toBe('Scale Arm');
    editor.undo();
    expect(editor.node('arm')!.keys.map((k) => k.frame)).toEqual([0, 30]);
  });

  it('of other channels join the key when the node is then keyed on a keyframe', () => {
    const { editor } = makeEditor();
    editor.goToFrame(20);
    editor.editState('box', { translation: [1, 1, 1] });
    editor.setPrefs({ autoKey: true });
    editor.editState('wrist', { scale: [2, 2, 2] }); // keys frame 20: it is now a keyframe
    expect(editor.pendingIds).toEqual(['box']);
    editor.editState('box', { scale: [4, 4, 4] });
    expect(editor.pendingIds).toEqual([]);
    expect(editor.node('box')!.keys[1]).toEqual({
      frame: 20,
      translation: [1, 1, 1],
      scale: [4, 4, 4],
    });
  });
});

describe('gizmo drags', () => {
  it('preview without history, then commit as one step', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(30);
    const before = snapshot(editor);
    editor.beginDrag('arm', 'Rotate Arm');
    for (let a = 1; a <= 10; a++) editor.previewDrag({ rotation: [0, 90 + a, 0] });
    expect(snapshot(editor)).toBe(before);
    expect(editor.poseOf('arm').rotation).toEqual([0, 100, 0]);
    expect(events.of('pose').at(-1)).toEqual({ ids: ['arm'] });
    expect(editor.undoDepth).toBe(0);
    editor.commitDrag();
    expect(editor.undoDepth).toBe(1);
    expect(editor.undoLabel).toBe('Rotate Arm');
    expect(editor.node('arm')!.keys[1].rotation).toEqual([0, 100, 0]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('cancel restores the displayed pose and records nothing', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(30);
    const pose = editor.poseOf('arm');
    editor.beginDrag('arm', 'Move Arm');
    editor.previewDrag({ translation: [9, 9, 9] });
    events.clear();
    editor.cancelDrag();
    expect(editor.poseOf('arm')).toEqual(pose);
    expect(editor.undoDepth).toBe(0);
    expect(events.of('pose')).toEqual([{ ids: ['arm'] }]);
  });

  it('off a keyframe leaves a pending edit', () => {
    const { editor } = makeEditor();
    editor.goToFrame(5);
    editor.beginDrag('box', 'Move Box');
    editor.previewDrag({ translation: [0, 1, 0] });
    expect(editor.sampleDisplay()[editor.compiled.nodeIds.indexOf('box') * POSE_STRIDE + 1]).toBe(
      1,
    );
    editor.commitDrag();
    expect(editor.undoDepth).toBe(0);
    expect(editor.pendingIds).toEqual(['box']);
    expect(editor.poseOf('box').translation).toEqual([0, 1, 0]);
  });

  it('a commit without any preview changes nothing', () => {
    const { editor } = makeEditor();
    editor.beginDrag('box', 'Move Box');
    editor.commitDrag();
    expect(editor.undoDepth).toBe(0);
  });
});

describe('state arguments', () => {
  it('are copied (a caller reusing its arrays does not change the edit) and extra fields are ignored', () => {
    const { editor } = makeEditor();
    editor.goToFrame(10);
    const t: [number, number, number] = [1, 2, 3];
    editor.editState('box', { translation: t, quaternion: [0, 0, 0, 1] } as never);
    t[0] = 99;
    expect(editor.poseOf('box').translation).toEqual([1, 2, 3]);
    editor.goToFrame(30);
    editor.beginDrag('box', 'Move Box');
    editor.previewDrag({ translation: t });
    t[1] = 99;
    editor.commitDrag();
    expect(editor.node('box')!.keys[1]).toEqual({ frame: 30, translation: [99, 2, 3] });
    editor.editState('wrist', { scale: [2, 2, 2], extra: true } as never); // on a keyframe
    expect(editor.node('wrist')!.keys[1]).toEqual({ frame: 30, scale: [2, 2, 2] });
  });
});

describe('invalid state edits', () => {
  it('give a notice and change nothing', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.editState('nope', { translation: [1, 1, 1] });
    editor.editState('box', { translation: [Number.NaN, 0, 0] });
    editor.editState('box', { color: [1, 0, 0] });
    editor.editState('box', {});
    editor.beginDrag('box', 'Move Box');
    editor.previewDrag({ scale: [1, 1] as unknown as [number, number, number] });
    editor.commitDrag();
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    expect(events.of('notice')).toHaveLength(5);
    expect(events.notices()[0]).toMatch(/no node 'nope'/);
    expect(events.notices()[2]).toMatch(/Box has no color/);
  });
});

describe('display sampling', () => {
  it('writes into the given buffer and returns it', () => {
    const { editor } = makeEditor();
    const out = new Float64Array(editor.compiled.nodeIds.length * POSE_STRIDE);
    expect(editor.sampleDisplay(out)).toBe(out);
  });

  it('matches the document once a pending edit is keyed (same quaternion convention)', () => {
    const { editor } = makeEditor();
    editor.goToFrame(12);
    editor.editState('wrist', {
      rotation: [30, -50, 70],
      translation: [1, 2, 3],
      scale: [1, 2, 3],
    });
    const shown = [...editor.sampleDisplay()];
    const pose = editor.poseOf('wrist');
    editor.keyframeIt();
    const keyed = [...editor.sampleDisplay()];
    expect(shown.length).toBe(keyed.length);
    shown.forEach((v, i) => {
      expect(v).toBeCloseTo(keyed[i], 12);
    });
    const o = editor.compiled.nodeIds.indexOf('wrist') * POSE_STRIDE;
    pose.quaternion.forEach((q, i) => {
      expect(q).toBeCloseTo(keyed[o + 3 + i], 12);
    });
  });

  it('shows pending light colour and intensity in sampleDisplayLights', () => {
    const { editor } = makeEditor();
    editor.goToFrame(3);
    editor.editState('lamp', { color: [1, 0, 0], intensity: 2 });
    const lights = editor.sampleDisplayLights();
    const o = editor.compiled.lightIds.indexOf('lamp') * 4;
    expect([...lights.subarray(o, o + 4)]).toEqual([1, 0, 0, 2]);
    expect(editor.poseOf('lamp').intensity).toBe(2);
  });
});
