// Copy / paste of single keys, keying some nodes or one channel, and the key selection.

import { describe, expect, it } from 'vitest';
import type { Editor, KeyRef } from '../../../src/editor/index.ts';
import type { Channel } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const ref = (nodeId: string, channel: Channel, frame: number): KeyRef => ({
  nodeId,
  channel,
  frame,
});

const framesOf = (editor: Editor, id: string, channel: Channel) =>
  editor
    .node(id)!
    .keys.filter((k) => k[channel] !== undefined)
    .map((k) => k.frame);

const valueAt = (editor: Editor, id: string, channel: Channel, frame: number) =>
  editor.node(id)!.keys.find((k) => k.frame === frame)?.[channel];

describe('keyNodes ("Key selected") and channel keys', () => {
  it('keys only the given nodes at the current frame with their displayed state', () => {
    const { editor } = makeEditor();
    editor.goToFrame(12);
    editor.editState('box', { translation: [1, 2, 3] }); // pending: not a keyframe
    expect(editor.pendingIds).toEqual(['box']);
    editor.keyNodes(['box', 'wrist']);
    expect(editor.undoLabel).toBe('Key 2 nodes');
    expect(valueAt(editor, 'box', 'translation', 12)).toEqual([1, 2, 3]);
    expect(framesOf(editor, 'wrist', 'scale')).toEqual([0, 12]);
    expect(framesOf(editor, 'upper', 'scale')).toEqual([0]);
    expect(editor.pendingIds).toEqual([]);
  });

  it('keys one channel (the inspector key button) and leaves other pending channels pending', () => {
    const { editor } = makeEditor();
    editor.goToFrame(12);
    editor.editState('box', { translation: [1, 2, 3] });
    editor.editState('box', { scale: [2, 2, 2] });
    editor.keyNodes(['box'], ['translation']);
    expect(editor.undoLabel).toBe('Key Box Translation');
    expect(editor.node('box')!.keys.find((k) => k.frame === 12)).toEqual({
      frame: 12,
      translation: [1, 2, 3],
    });
    expect(editor.pendingIds).toEqual(['box']);
    expect(editor.poseOf('box').scale).toEqual([2, 2, 2]);
  });

  it('keys colour only on lights; refuses unknown nodes or channels', () => {
    const { editor, events } = makeEditor();
    editor.goToFrame(6);
    editor.keyNodes(['box', 'lamp'], ['color']);
    expect(framesOf(editor, 'lamp', 'color')).toEqual([0, 6]);
    expect(editor.node('box')!.keys).toHaveLength(1);
    const depth = editor.undoDepth;
    editor.keyNodes(['box'], ['intensity']);
    editor.keyNodes([], undefined);
    editor.keyNodes(['nope']);
    editor.keyNodes(['box'], ['colour' as Channel]);
    editor.keyNodes(['box'], []);
    expect(events.of('notice')).toHaveLength(5);
    expect(editor.undoDepth).toBe(depth);
  });

  it('re-keying the same values adds no step', () => {
    const { editor } = makeEditor();
    editor.goToFrame(0);
    editor.keyNodes(['box']);
    expect(editor.undoDepth).toBe(0);
  });
});

describe('copyKeys / pasteKeys', () => {
  function withKeys() {
    const harness = makeEditor();
    const { editor } = harness;
    for (const [frame, x] of [
      [10, 1],
      [14, 2],
    ]) {
      editor.goToFrame(frame);
      editor.editState('box', { translation: [x, 0, 0] });
      editor.keyNodes(['box'], ['translation']);
    }
    harness.events.clear();
    return harness;
  }

  it('pastes at a frame keeping relative timing, onto the same node and channel', () => {
    const { editor } = withKeys();
    const before = snapshot(editor);
    expect(editor.copyKeys([ref('box', 'translation', 10), ref('box', 'translation', 14)])).toBe(2);
    expect(editor.keyClipboardSize).toBe(2);
    const pasted = editor.pasteKeys(40);
    expect(pasted).toEqual([ref('box', 'translation', 40), ref('box', 'translation', 44)]);
    expect(framesOf(editor, 'box', 'translation')).toEqual([0, 10, 14, 40, 44]);
    expect(valueAt(editor, 'box', 'translation', 44)).toEqual([2, 0, 0]);
    expect(editor.keySelection).toEqual(pasted);
    expect(editor.undoLabel).toBe('Paste 2 keys');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('pasted values are copies: editing the source later does not change them', () => {
    const { editor } = withKeys();
    editor.copyKeys([ref('box', 'translation', 10)]);
    editor.goToFrame(10);
    editor.editState('box', { translation: [9, 9, 9] });
    editor.pasteKeys(30);
    expect(valueAt(editor, 'box', 'translation', 30)).toEqual([1, 0, 0]);
  });

  it('pasting onto frame 0 replaces those keys’ values', () => {
    const { editor } = withKeys();
    editor.copyKeys([ref('box', 'translation', 14)]);
    editor.pasteKeys(0);
    expect(valueAt(editor, 'box', 'translation', 0)).toEqual([2, 0, 0]);
    expect(Object.keys(editor.node('box')!.keys[0]).sort()).toEqual([
      'frame',
      'rotation',
      'scale',
      'translation',
    ]);
  });

  it('onto other nodes: one source node goes to every target; channels a target lacks are skipped', () => {
    const { editor, events } = withKeys();
    editor.copyKeys([ref('box', 'translation', 10), ref('lamp', 'color', 0)]);
    // Two source nodes onto two targets: pairwise, in document order (lamp before box).
    editor.pasteKeys(20, ['upper', 'wrist']);
    expect(framesOf(editor, 'wrist', 'translation')).toEqual([0, 30]);
    expect(events.notices()[0]).toMatch(/1 key skipped: the target has no such channel/);
    events.clear();
    editor.copyKeys([ref('box', 'translation', 10), ref('box', 'translation', 14)]);
    editor.pasteKeys(50, ['upper', 'lamp']);
    expect(framesOf(editor, 'upper', 'translation')).toEqual([0, 50, 54]);
    expect(framesOf(editor, 'lamp', 'translation')).toEqual([0, 50, 54]);
    expect(editor.undoLabel).toBe('Paste 4 keys');
  });

  it('refuses with a notice: nothing copied, bad frame, mismatched targets, gone sources', () => {
    const { editor, events } = makeEditor();
    expect(editor.pasteKeys(5)).toEqual([]);
    editor.copyKeys([]);
    editor.copyKeys([ref('box', 'translation', 0), ref('wrist', 'translation', 0)]);
    editor.pasteKeys(-1);
    editor.pasteKeys(2.5);
    editor.pasteKeys(5, ['upper', 'lamp', 'arm']);
    editor.pasteKeys(5, ['nope']);
    expect(events.of('notice')).toHaveLength(6);
    editor.removeNodes(['box', 'wrist']);
    events.clear();
    editor.pasteKeys(5);
    expect(events.notices()[0]).toMatch(/are gone/);
  });
});

describe('key selection', () => {
  it('replace / add / toggle; unknown keys ignored; one event per change', () => {
    const { editor, events } = makeEditor();
    editor.selectKeys([ref('arm', 'rotation', 30), ref('arm', 'rotation', 31)]);
    expect(editor.keySelection).toEqual([ref('arm', 'rotation', 30)]);
    editor.selectKeys([ref('box', 'scale', 0)], 'add');
    editor.selectKeys([ref('arm', 'rotation', 30), ref('arm', 'scale', 30)], 'toggle');
    expect(editor.keySelection).toEqual([ref('box', 'scale', 0), ref('arm', 'scale', 30)]);
    expect(editor.isKeySelected('arm', 'scale', 30)).toBe(true);
    expect(editor.isKeySelected('arm', 'rotation', 30)).toBe(false);
    editor.selectKeys([ref('box', 'scale', 0), ref('arm', 'scale', 30)]); // same set
    editor.selectKeys([]);
    expect(events.of('keySelection').map((e) => e.refs.length)).toEqual([1, 2, 2, 0]);
    editor.selectKeys('x' as unknown as KeyRef[]);
    editor.selectKeys([], 'sideways' as 'add');
    expect(events.of('notice')).toHaveLength(2);
  });

  it('keyRefs lists keys by node, channel and frame range', () => {
    const { editor } = makeEditor();
    expect(editor.keyRefs({ fromFrame: 1 })).toEqual([
      ref('arm', 'translation', 30),
      ref('arm', 'rotation', 30),
      ref('arm', 'scale', 30),
    ]);
    expect(editor.keyRefs({ nodeIds: ['lamp'], channels: ['color', 'intensity'] })).toEqual([
      ref('lamp', 'color', 0),
      ref('lamp', 'intensity', 0),
    ]);
    // Six nodes (the root too) with 3 transform channels at frame 0, the lamp's 2 more, Arm's 3 at 30.
    expect(editor.keyRefs()).toHaveLength(6 * 3 + 2 + 3);
  });

  it('refs to keys a command or undo removed are dropped', () => {
    const { editor, events } = makeEditor();
    editor.selectKeys([ref('arm', 'rotation', 30), ref('box', 'scale', 0)]);
    editor.removeKeyframe(30);
    expect(editor.keySelection).toEqual([ref('box', 'scale', 0)]);
    editor.removeNodes(['box']);
    expect(editor.keySelection).toEqual([]);
    expect(events.of('keySelection').map((e) => e.refs.length)).toEqual([2, 1, 0]);
  });

  it('inside a batch the keySelection event comes once, after the document event', () => {
    const { editor, events } = makeEditor();
    editor.copyKeys([ref('arm', 'rotation', 30)]);
    events.clear();
    editor.batch('Paste twice', () => {
      editor.pasteKeys(40);
      editor.pasteKeys(50);
    });
    expect(events.log.map((e) => e.type).filter((t) => t !== 'file')).toEqual([
      'document',
      'keySelection',
      'history',
    ]);
    expect(editor.keySelection).toEqual([ref('arm', 'rotation', 50)]);
  });
});
