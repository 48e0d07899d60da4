import { describe, expect, it } from 'vitest';
import { eulerToQuat } from '../../../src/anim/index.ts';
import {
  addNode,
  createMesh,
  createScene,
  evaluateNode,
  keyNode,
  POSE_STRIDE,
  type ReadonlyScene,
  type Scene,
} from '../../../src/scene/index.ts';
import { makeEditor } from './helpers.ts';

/** A scene with one box keyed 300 times at irregular frames (its tracks get a key index). */
function manyKeys(): Scene {
  const scene = createScene({ endFrame: 1500, interpolation: 'catmull-rom' });
  const box = createMesh(scene, 'box', 'Box');
  box.id = 'box';
  addNode(scene, 'root', box);
  for (let k = 1, frame = 3; k < 300; k++, frame += 1 + (k % 7)) {
    keyNode(box, frame, {
      translation: [k, Math.sin(k), -k],
      rotation: [k * 7, k * 3, 200 - k],
      scale: [1 + (k % 3), 1, 2],
    });
  }
  return scene;
}

/** What poseOf must show without overlays: a fresh evaluation of the current document. */
function fresh(scene: ReadonlyScene, id: string, frame: number) {
  const node = scene.root.children.find((n) => n.id === id) ?? scene.root;
  return evaluateNode(node, frame, scene.interpolation);
}

describe('poseOf', () => {
  it('equals a fresh evaluateNode frame after frame on a node with many keys', () => {
    const { editor } = makeEditor({ scene: manyKeys() });
    for (const frame of [0, 1, 2, 3, 500, 17, 18, 1200, 1499, 640, 641, 2]) {
      editor.goToFrame(frame);
      expect(editor.poseOf('box')).toEqual(fresh(editor.scene, 'box', frame));
      expect(editor.poseOf('box')).toEqual(fresh(editor.scene, 'box', frame)); // cached
    }
  });

  it('follows every document change: edits, undo, redo, keyframe moves and New', () => {
    const { editor } = makeEditor();
    const check = (frame: number) => {
      editor.goToFrame(frame);
      const arm = editor.node('arm');
      if (arm === undefined) return;
      expect(editor.poseOf('arm')).toEqual(evaluateNode(arm, frame, editor.scene.interpolation));
    };
    check(15);
    const before = editor.poseOf('arm');
    editor.goToFrame(30);
    editor.editState('arm', { translation: [9, 0, 0], rotation: [0, 10, 0] });
    check(15);
    expect(editor.poseOf('arm').translation).not.toEqual(before.translation);
    editor.undo();
    check(15);
    expect(editor.poseOf('arm')).toEqual(before);
    editor.redo();
    check(15);
    editor.moveKeyframe(30, 40);
    check(15);
    check(35);
    editor.removeKeyframe(40);
    check(15);
    editor.newScene();
    expect(editor.node('arm')).toBeUndefined();
    expect(() => editor.poseOf('arm')).toThrow(RangeError);
    editor.undo();
    check(15);
  });

  it('shows a pending rotation as eulerToQuat of it, in poseOf and in sampleDisplay', () => {
    const { editor } = makeEditor();
    editor.goToFrame(12); // not a keyframe: the edit stays pending
    const rotation: [number, number, number] = [270, 45, 180];
    editor.editState('box', { rotation });
    expect(editor.pendingIds).toEqual(['box']);
    const expected = Array.from(eulerToQuat(rotation));
    expect(editor.poseOf('box').rotation).toEqual(rotation);
    expect(editor.poseOf('box').quaternion).toEqual(expected);
    const buffer = editor.sampleDisplay(
      new Float64Array(editor.compiled.nodeIds.length * POSE_STRIDE),
    );
    const o = editor.compiled.nodeIds.indexOf('box') * POSE_STRIDE;
    expect(Array.from(buffer.subarray(o + 3, o + 7))).toEqual(expected);
  });
});
