// Single-key editing: move, scale, reverse, delete, with the frame-0 rule,
// merges on collision and exact undo.

import { describe, expect, it } from 'vitest';
import type { KeyRef } from '../../../src/editor/index.ts';
import type { Channel, ReadonlyKey } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const ref = (nodeId: string, channel: Channel, frame: number): KeyRef => ({
  nodeId,
  channel,
  frame,
});

/** Arm keyed (all channels) at 0, 10, 20, 30; Box's translation at 0, 5, 15. */
function keyedEditor() {
  const harness = makeEditor();
  const { editor } = harness;
  for (const frame of [10, 20]) {
    editor.goToFrame(frame);
    editor.keyNodes(['arm']);
  }
  editor.goToFrame(5);
  editor.editState('box', { translation: [5, 0, 0] });
  editor.keyNodes(['box'], ['translation']);
  editor.goToFrame(15);
  editor.editState('box', { translation: [15, 0, 0] });
  editor.keyNodes(['box'], ['translation']);
  editor.goToFrame(0);
  harness.events.clear();
  return harness;
}

function framesOf(editor: ReturnType<typeof makeEditor>['editor'], id: string, channel: Channel) {
  return editor
    .node(id)!
    .keys.filter((k) => k[channel] !== undefined)
    .map((k) => k.frame);
}

function keyAt(
  editor: ReturnType<typeof makeEditor>['editor'],
  id: string,
  frame: number,
): ReadonlyKey {
  return editor.node(id)!.keys.find((k) => k.frame === frame)!;
}

describe('moveKeys', () => {
  it('moves one channel key out of a key and into another frame, as one undo step', () => {
    const { editor, events } = keyedEditor();
    const before = snapshot(editor);
    const value = keyAt(editor, 'arm', 10).rotation;
    editor.moveKeys([ref('arm', 'rotation', 10)], 3);
    expect(framesOf(editor, 'arm', 'rotation')).toEqual([0, 13, 20, 30]);
    expect(framesOf(editor, 'arm', 'translation')).toEqual([0, 10, 20, 30]);
    expect(keyAt(editor, 'arm', 13)).toEqual({ frame: 13, rotation: value });
    expect(editor.undoLabel).toBe('Move 1 key');
    expect(events.of('document')).toEqual([{ reason: 'Move 1 key', keysOnly: true }]);
    const after = snapshot(editor);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.redo();
    expect(snapshot(editor)).toBe(after);
  });

  it('replaces keys of the same channel where it lands; undo brings both back exactly', () => {
    const { editor, events } = keyedEditor();
    const before = snapshot(editor);
    const moved = keyAt(editor, 'box', 5).translation;
    editor.moveKeys([ref('box', 'translation', 5)], 10);
    expect(framesOf(editor, 'box', 'translation')).toEqual([0, 15]);
    expect(keyAt(editor, 'box', 15).translation).toEqual(moved);
    expect(events.of('notice')).toEqual([]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('keeps frame-0 keys where they are: alone refused, with others a warning', () => {
    const { editor, events } = keyedEditor();
    const before = snapshot(editor);
    const depth = editor.undoDepth;
    editor.moveKeys([ref('arm', 'translation', 0)], 5);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(depth);
    expect(events.notices()).toEqual([
      'Frame-0 keys cannot be moved: every node keeps its full state at frame 0',
    ]);
    events.clear();
    editor.moveKeys([ref('arm', 'translation', 0), ref('arm', 'translation', 10)], 2);
    expect(framesOf(editor, 'arm', 'translation')).toEqual([0, 12, 20, 30]);
    expect(events.notices()[0]).toMatch(/1 frame-0 key stayed at frame 0/);
  });

  it('may land on frame 0, replacing its value (frame 0 stays fully keyed)', () => {
    const { editor } = keyedEditor();
    const value = keyAt(editor, 'box', 5).translation;
    editor.moveKeys([ref('box', 'translation', 5)], -5);
    expect(keyAt(editor, 'box', 0).translation).toEqual(value);
    expect(Object.keys(keyAt(editor, 'box', 0)).sort()).toEqual([
      'frame',
      'rotation',
      'scale',
      'translation',
    ]);
  });

  it('refuses bad input with a notice and never throws', () => {
    const { editor, events } = keyedEditor();
    const before = snapshot(editor);
    const depth = editor.undoDepth;
    const bad: [string, () => void][] = [
      ['before 0', () => editor.moveKeys([ref('box', 'translation', 5)], -6)],
      ['fraction', () => editor.moveKeys([ref('box', 'translation', 5)], 1.5)],
      ['missing key', () => editor.moveKeys([ref('box', 'translation', 6)], 1)],
      ['unknown node', () => editor.moveKeys([ref('nope', 'translation', 5)], 1)],
      ['no channel', () => editor.moveKeys([ref('box', 'color', 0)], 1)],
      ['not a ref', () => editor.moveKeys([{ nodeId: 'box' } as unknown as KeyRef], 1)],
      ['not a list', () => editor.moveKeys('box' as unknown as KeyRef[], 1)],
      ['empty', () => editor.moveKeys([], 1)],
      ['past the format', () => editor.moveKeys([ref('box', 'translation', 5)], 2_000_000)],
    ];
    for (const [what, run] of bad) {
      events.clear();
      expect(run, what).not.toThrow();
      expect(
        events.of('notice').map((n) => n.level),
        what,
      ).toEqual(['warning']);
    }
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(depth);
  });

  it('says so when keys go past the end frame (and keeps them)', () => {
    const { editor, events } = keyedEditor();
    editor.moveKeys([ref('box', 'translation', 15)], 50);
    expect(framesOf(editor, 'box', 'translation')).toEqual([0, 5, 65]);
    expect(events.notices()[0]).toMatch(/past the end frame \(60\)/);
  });

  it('the key selection follows the moved keys', () => {
    const { editor, events } = keyedEditor();
    const refs = [ref('arm', 'rotation', 10), ref('box', 'translation', 5)];
    editor.selectKeys(refs);
    events.clear();
    editor.moveKeys(editor.keySelection, 2);
    expect(editor.keySelection).toEqual([ref('arm', 'rotation', 12), ref('box', 'translation', 7)]);
    expect(events.of('keySelection')).toHaveLength(1);
    // Undo: the refs name no key any more, so they are dropped.
    editor.undo();
    expect(editor.keySelection).toEqual([]);
  });
});

describe('scaleKeys and reverseKeys', () => {
  it('scales about a pivot, rounding to whole frames', () => {
    const { editor } = keyedEditor();
    editor.scaleKeys(editor.keyRefs({ nodeIds: ['arm'], fromFrame: 1 }), 0.5, 10);
    expect(framesOf(editor, 'arm', 'scale')).toEqual([0, 10, 15, 20]);
    expect(editor.undoLabel).toBe('Scale 9 keys');
  });

  it('merges keys landing on the same frame with a warning; the later one wins; undo is exact', () => {
    const { editor, events } = keyedEditor();
    const before = snapshot(editor);
    const at20 = keyAt(editor, 'arm', 20).translation;
    // 10 -> 3, 20 -> 6, 30 -> 9 at 0.3; at 0.1: 10 -> 1, 20 -> 2, 30 -> 3; at 0.05: 1, 1, 2 (rounded).
    editor.scaleKeys(
      [ref('arm', 'translation', 10), ref('arm', 'translation', 20), ref('arm', 'translation', 30)],
      0.05,
      0,
    );
    expect(framesOf(editor, 'arm', 'translation')).toEqual([0, 1, 2]);
    expect(keyAt(editor, 'arm', 1).translation).toEqual(at20);
    expect(events.notices()).toEqual([
      '1 key landed on the same frame as another and merged (the later one kept)',
    ]);
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('a negative factor reverses; reverseKeys mirrors within the span and keeps frame 0', () => {
    const { editor, events } = keyedEditor();
    const v5 = keyAt(editor, 'box', 5).translation;
    const v15 = keyAt(editor, 'box', 15).translation;
    editor.reverseKeys(editor.keyRefs({ nodeIds: ['box'], channels: ['translation'] }));
    expect(framesOf(editor, 'box', 'translation')).toEqual([0, 5, 15]);
    expect(keyAt(editor, 'box', 5).translation).toEqual(v15);
    expect(keyAt(editor, 'box', 15).translation).toEqual(v5);
    expect(editor.undoLabel).toBe('Reverse 2 keys');
    expect(events.notices()[0]).toMatch(/stayed at frame 0/);
  });

  it('refuses a zero or non-finite factor and keys scaled before frame 0', () => {
    const { editor, events } = keyedEditor();
    const refs = [ref('box', 'translation', 5)];
    const depth = editor.undoDepth;
    editor.scaleKeys(refs, 0, 0);
    editor.scaleKeys(refs, Number.NaN, 0);
    editor.scaleKeys(refs, 2, Number.POSITIVE_INFINITY);
    editor.scaleKeys(refs, 3, 10); // 10 + (5 - 10) * 3 = -5
    expect(events.of('notice')).toHaveLength(4);
    expect(editor.undoDepth).toBe(depth);
  });
});

describe('deleteKeys and unkeyChannel', () => {
  it('deletes channel keys; a key goes when its last channel does', () => {
    const { editor } = keyedEditor();
    const before = snapshot(editor);
    editor.deleteKeys([ref('arm', 'translation', 10), ref('arm', 'rotation', 10)]);
    expect(keyAt(editor, 'arm', 10)).toEqual({ frame: 10, scale: expect.any(Array) });
    editor.deleteKeys([ref('arm', 'scale', 10)]);
    expect(keyAt(editor, 'arm', 10)).toBeUndefined();
    editor.undo();
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });

  it('never deletes frame-0 keys', () => {
    const { editor, events } = keyedEditor();
    const depth = editor.undoDepth;
    editor.deleteKeys([ref('box', 'translation', 0)]);
    expect(editor.undoDepth).toBe(depth);
    expect(events.notices()[0]).toMatch(/cannot be deleted/);
    editor.deleteKeys(editor.keyRefs({ nodeIds: ['box'] }));
    expect(framesOf(editor, 'box', 'translation')).toEqual([0]);
    expect(editor.undoLabel).toBe('Delete 2 keys');
  });

  it('unkeyChannel removes one channel at one frame', () => {
    const { editor, events } = keyedEditor();
    editor.unkeyChannel('arm', 'scale', 20);
    expect(framesOf(editor, 'arm', 'scale')).toEqual([0, 10, 30]);
    expect(editor.undoLabel).toBe('Unkey Arm Scale');
    editor.unkeyChannel('arm', 'scale', 20);
    editor.unkeyChannel('arm', 'scale', 0);
    editor.unkeyChannel('arm', 'colour' as Channel, 10);
    expect(events.of('notice')).toHaveLength(3);
  });
});

describe('keyRefs frame ranges', () => {
  it('lists exactly the keys inside an inclusive range, wherever it starts and ends', () => {
    const { editor } = keyedEditor();
    const frames = (query: Parameters<typeof editor.keyRefs>[0]) =>
      editor.keyRefs(query).map((r) => `${r.nodeId}.${r.channel}@${r.frame}`);
    // Arm: all channels at 0, 10, 20, 30; Box: translation at 0, 5, 15 (others at 0).
    expect(frames({ fromFrame: 5, toFrame: 15, channels: ['translation'] })).toEqual([
      'arm.translation@10',
      'box.translation@5',
      'box.translation@15',
    ]);
    // A start between keys, a fractional one, and a start past the last key.
    expect(frames({ nodeIds: ['arm'], fromFrame: 11, channels: ['scale'] })).toEqual([
      'arm.scale@20',
      'arm.scale@30',
    ]);
    expect(
      frames({ nodeIds: ['arm'], fromFrame: 9.5, toFrame: 10.5, channels: ['rotation'] }),
    ).toEqual(['arm.rotation@10']);
    expect(frames({ fromFrame: 31 })).toEqual([]);
    expect(frames({ fromFrame: 20, toFrame: 10 })).toEqual([]);
    // The same as filtering every key by hand.
    const all = editor.keyRefs();
    expect(editor.keyRefs({ fromFrame: 4, toFrame: 20 })).toEqual(
      all.filter((r) => r.frame >= 4 && r.frame <= 20),
    );
  });
});

describe("the document event's keysOnly", () => {
  it('is true when only key lists changed (key commands, their undo and redo), false otherwise', () => {
    const { editor, events } = makeEditor();
    let seen = 0;
    // The last document event's keysOnly; fails when the step emitted none.
    const keysOnly = () => {
      const all = events.of('document');
      expect(all.length).toBeGreaterThan(seen);
      seen = all.length;
      return all.at(-1)?.keysOnly;
    };
    editor.moveKeys(editor.keyRefs({ nodeIds: ['arm'], fromFrame: 30, toFrame: 30 }), 2);
    expect(keysOnly()).toBe(true);
    editor.undo();
    expect(keysOnly()).toBe(true);
    editor.redo();
    expect(keysOnly()).toBe(true);
    editor.goToFrame(15);
    editor.keyframeIt();
    expect(keysOnly()).toBe(true);
    editor.renameNode('box', 'Crate');
    expect(keysOnly()).toBe(false);
    editor.undo();
    expect(keysOnly()).toBe(false);
    editor.addNode({ type: 'group' });
    expect(keysOnly()).toBe(false);
    editor.setInterpolation(editor.scene.interpolation === 'linear' ? 'catmull-rom' : 'linear');
    expect(keysOnly()).toBe(false);
    // A batch with a key edit and a rename is not keys only.
    editor.batch('Both', () => {
      editor.deleteKeys(editor.keyRefs({ nodeIds: ['arm'], fromFrame: 32, toFrame: 32 }));
      editor.renameNode('box', 'Crate');
    });
    expect(keysOnly()).toBe(false);
    editor.setRotationMode('arm', 'euler');
    expect(keysOnly()).toBe(false);
  });
});
