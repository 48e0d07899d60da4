// The key drag (begin / preview / commit or cancel), the scene-wide retimes
// (Scale time…, frame rate with "keep timing") and a large move.

import { describe, expect, it } from 'vitest';
import type { Editor, KeyRef } from '../../../src/editor/index.ts';
import {
  addNode,
  type Channel,
  createMesh,
  createScene,
  type Key,
  ROOT_ID,
} from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const ref = (nodeId: string, channel: Channel, frame: number): KeyRef => ({
  nodeId,
  channel,
  frame,
});

const framesOf = (editor: Editor, id: string) => editor.node(id)!.keys.map((k) => k.frame);

describe('key drag', () => {
  it('previews without touching the document, then commits ONE undo step', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    const refs = editor.keyRefs({ nodeIds: ['arm'], fromFrame: 30 });
    editor.selectKeys(refs);
    events.clear();
    editor.beginKeyDrag(editor.keySelection);
    expect(editor.previewKeyDrag(4.4)).toBe(4);
    expect(editor.previewKeyDrag(6.6)).toBe(7);
    expect(editor.keyDrag).toMatchObject({ deltaFrames: 7, mode: 'move' });
    expect(editor.keyDragFrame(30)).toBe(37);
    expect(editor.keyDragFrame(0)).toBe(0);
    expect(snapshot(editor)).toBe(before);
    expect(events.of('document')).toEqual([]);
    editor.commitKeyDrag();
    expect(editor.keyDrag).toBeNull();
    expect(framesOf(editor, 'arm')).toEqual([0, 37]);
    expect(editor.undoLabel).toBe('Move 3 keys');
    expect(editor.keySelection.map((r) => r.frame)).toEqual([37, 37, 37]);
    expect(events.of('keyDrag').map((e) => e.drag?.deltaFrames ?? null)).toEqual([0, 4, 7, null]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('clamps the offset so no key goes before frame 0; frame-0 keys do not count', () => {
    const { editor } = makeEditor();
    editor.beginKeyDrag(editor.keyRefs({ nodeIds: ['arm'] }));
    expect(editor.previewKeyDrag(-100)).toBe(-30);
    editor.commitKeyDrag();
    // Landed on frame 0: replaced its values; frame 0 is still fully keyed.
    expect(framesOf(editor, 'arm')).toEqual([0]);
    expect(editor.node('arm')!.keys[0].rotation).toEqual([0, 90, 0]);
  });

  it('cancel leaves everything as it was; a commit at offset 0 adds no step', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.beginKeyDrag([ref('arm', 'scale', 30)]);
    editor.previewKeyDrag(5);
    editor.cancelKeyDrag();
    editor.beginKeyDrag([ref('arm', 'scale', 30)]);
    editor.commitKeyDrag();
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
  });

  it('duplicate: the originals stay, the copies move and become the selection', () => {
    const { editor } = makeEditor();
    editor.beginKeyDrag([ref('arm', 'rotation', 30)], { mode: 'duplicate' });
    editor.previewKeyDrag(10);
    editor.commitKeyDrag();
    expect(framesOf(editor, 'arm')).toEqual([0, 30, 40]);
    expect(editor.node('arm')!.keys[2]).toEqual({ frame: 40, rotation: [0, 90, 0] });
    expect(editor.undoLabel).toBe('Duplicate 1 key');
    expect(editor.keySelection).toEqual([ref('arm', 'rotation', 40)]);
  });

  it('duplicate copies frame-0 keys too (the originals stay), and cannot go before frame 0', () => {
    const { editor, events } = makeEditor();
    editor.beginKeyDrag([ref('box', 'scale', 0)], { mode: 'duplicate' });
    expect(editor.previewKeyDrag(-3)).toBe(0);
    expect(editor.previewKeyDrag(8)).toBe(8);
    expect(editor.keyDragFrame(0)).toBe(8);
    editor.commitKeyDrag();
    expect(editor.node('box')!.keys.map((k) => Object.keys(k).sort())).toEqual([
      ['frame', 'rotation', 'scale', 'translation'],
      ['frame', 'scale'],
    ]);
    expect(events.of('notice')).toEqual([]);
  });

  it('scale drag: previews a factor about the pivot, refuses one that leaves the range, commits one step', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.goToFrame(20);
    editor.beginKeyDrag(editor.keyRefs({ nodeIds: ['arm'] }), { mode: 'scale' });
    expect(editor.keyDrag).toMatchObject({ mode: 'scale', factor: 1, pivotFrame: 20 });
    expect(editor.previewKeyScale(2)).toBe(2);
    expect(editor.keyDragFrame(30)).toBe(40);
    expect(editor.keyDragFrame(0)).toBe(0);
    expect(editor.previewKeyScale(-1)).toBe(-1); // 30 -> 10
    expect(editor.previewKeyScale(-3)).toBe(-1); // 30 -> -10: kept at the last good factor
    expect(editor.previewKeyDrag(5)).toBe(0); // not a move drag: notice
    expect(events.of('notice')).toHaveLength(1);
    expect(snapshot(editor)).toBe(before);
    editor.commitKeyDrag();
    expect(framesOf(editor, 'arm')).toEqual([0, 10]);
    expect(editor.undoLabel).toBe('Scale 3 keys');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('refuses bad refs at begin; an undo ends the drag', () => {
    const { editor, events } = makeEditor();
    editor.beginKeyDrag([ref('arm', 'rotation', 31)]);
    expect(editor.keyDrag).toBeNull();
    expect(events.of('notice')).toHaveLength(1);
    editor.renameNode('box', 'Crate');
    editor.beginKeyDrag([ref('arm', 'rotation', 30)]);
    editor.previewKeyDrag(3);
    editor.undo();
    expect(editor.keyDrag).toBeNull();
    editor.commitKeyDrag();
    expect(framesOf(editor, 'arm')).toEqual([0, 30]);
  });
});

describe('scene-wide retimes', () => {
  it('scaleTime scales every key and the end frame about frame 0', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.scaleTime(2);
    expect(framesOf(editor, 'arm')).toEqual([0, 60]);
    expect(editor.scene.endFrame).toBe(120);
    expect(editor.undoLabel).toBe('Scale time ×2');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.scaleTime(0);
    editor.scaleTime(-1);
    expect(editor.undoDepth).toBe(0);
  });

  it('setFps keepTiming rescales key frames, the end frame and the playhead', () => {
    const { editor } = makeEditor();
    editor.goToFrame(15);
    editor.setFps(60, { keepTiming: true });
    expect(editor.scene.fps).toBe(60);
    expect(framesOf(editor, 'arm')).toEqual([0, 60]);
    expect(editor.scene.endFrame).toBe(120);
    expect(editor.frame).toBe(30);
    expect(editor.undoLabel).toBe('Set frame rate');
    editor.undo();
    expect(editor.scene.fps).toBe(30);
    expect(framesOf(editor, 'arm')).toEqual([0, 30]);
  });

  it('setFps keeping frames leaves the keys; lowering with keepTiming merges with a warning', () => {
    const { editor, events } = makeEditor();
    editor.setFps(24);
    expect(framesOf(editor, 'arm')).toEqual([0, 30]);
    editor.goToFrame(1);
    editor.keyNodes(['arm']);
    editor.goToFrame(2);
    editor.keyNodes(['arm']);
    events.clear();
    editor.setFps(8, { keepTiming: true }); // 1 -> 0.33 -> 0 (frame 0 replaced), 2 -> 1, 30 -> 10
    expect(framesOf(editor, 'arm')).toEqual([0, 1, 10]);
    editor.setFps(2, { keepTiming: true }); // 1 -> 0, 10 -> 3
    expect(framesOf(editor, 'arm')).toEqual([0, 3]);
    editor.setFps(Number.NaN, { keepTiming: true });
    expect(events.of('notice').at(-1)?.level).toBe('warning');
  });
});

describe('a large scene', () => {
  it('moves 10 000 keys of 1000 nodes × 100 keys in one undo step, and undoes exactly', () => {
    const scene = createScene({ name: 'Big', endFrame: 1000 });
    for (let n = 0; n < 1000; n++) {
      const mesh = createMesh(scene, 'box', `Box ${n}`);
      mesh.id = `n${n}`;
      const keys: Key[] = [mesh.keys[0]];
      for (let k = 1; k < 100; k++) {
        keys.push({ frame: k * 5, translation: [n, k, 0], rotation: [0, k, 0], scale: [1, 1, 1] });
      }
      mesh.keys = keys;
      addNode(scene, ROOT_ID, mesh);
    }
    const { editor } = makeEditor({ scene });
    const before = snapshot(editor);
    // The translation keys of frames 5..50 of every node: 10 per node.
    const refs = editor.keyRefs({ channels: ['translation'], fromFrame: 5, toFrame: 50 });
    expect(refs).toHaveLength(10_000);
    editor.selectKeys(refs);
    editor.moveKeys(editor.keySelection, 2);
    expect(editor.undoDepth).toBe(1);
    expect(editor.keySelection).toHaveLength(10_000);
    const node = editor.node('n7')!;
    expect(
      node.keys
        .filter((k) => k.translation !== undefined)
        .map((k) => k.frame)
        .slice(0, 12),
    ).toEqual([0, 7, 12, 17, 22, 27, 32, 37, 42, 47, 52, 55]);
    expect(node.keys.find((k) => k.frame === 52)!.translation).toEqual([7, 10, 0]);
    expect(node.keys.find((k) => k.frame === 50)).toEqual({
      frame: 50,
      rotation: [0, 10, 0],
      scale: [1, 1, 1],
    });
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });
});
