// The per-key curve commands: setKeyInterpolation, setRotationMode,
// setKeyHandles — what they store, one undo step each, notices for bad input.

import { describe, expect, it } from 'vitest';
import type { KeyRef } from '../../../src/editor/index.ts';
import { type Channel, keyHandles } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const ref = (nodeId: string, channel: Channel, frame: number): KeyRef => ({
  nodeId,
  channel,
  frame,
});

/** Arm keyed at 0, 30 (helpers) and 60 with translation x 0, 3, 0: one undo step so far. */
function keyed() {
  const harness = makeEditor();
  harness.editor.goToFrame(60);
  harness.editor.editState('arm', { translation: [0, 0, 0] });
  harness.editor.keyNodes(['arm']);
  harness.editor.goToFrame(0);
  harness.events.clear();
  return harness;
}

const curveOf = (h: ReturnType<typeof keyed>, channel: Channel, frame: number) =>
  h.editor.node('arm')!.keys.find((k) => k.frame === frame)?.curves?.[channel];

describe('setKeyInterpolation', () => {
  it('stores the leaving segment settings on the key, one undo step, and undo restores exactly', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    h.editor.setKeyInterpolation([ref('arm', 'translation', 0), ref('arm', 'scale', 30)], {
      interpolation: 'constant',
      easing: 'ease-in',
    });
    expect(curveOf(h, 'translation', 0)).toEqual({ interpolation: 'constant', easing: 'ease-in' });
    expect(curveOf(h, 'scale', 30)).toEqual({ interpolation: 'constant', easing: 'ease-in' });
    expect(curveOf(h, 'rotation', 0)).toBeUndefined();
    expect(h.editor.undoLabel).toBe('Set 2 keys to Constant, Ease in');
    expect(h.editor.undoDepth).toBe(2);
    h.editor.undo();
    expect(snapshot(h.editor)).toBe(before);
    h.editor.redo();
    expect(curveOf(h, 'translation', 0)).toEqual({ interpolation: 'constant', easing: 'ease-in' });
  });

  it("'auto' and easing null remove the fields (a key back to v1 has no curves at all)", () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const refs = [ref('arm', 'translation', 30)];
    h.editor.setKeyInterpolation(refs, { interpolation: 'linear', easing: [0.1, 0.2, 0.3, 1.4] });
    expect(curveOf(h, 'translation', 30)).toEqual({
      interpolation: 'linear',
      easing: [0.1, 0.2, 0.3, 1.4],
    });
    h.editor.setKeyInterpolation(refs, { interpolation: 'auto', easing: null });
    expect(snapshot(h.editor)).toBe(before);
  });

  it('refuses bad input with a notice and changes nothing', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const refs = [ref('arm', 'translation', 0)];
    const bad: unknown[] = [
      {},
      { interpolation: 'cubic' },
      { easing: 'ease' },
      { easing: [1.5, 0, 0.5, 1] },
      { easing: [0.5, 0, 0.5] },
      { easing: [0.5, Number.NaN, 0.5, 1] },
      { easing: [0.5, 1001, 0.5, 1] },
      { handleType: 'auto' },
      null,
    ];
    for (const patch of bad) h.editor.setKeyInterpolation(refs, patch as never);
    h.editor.setKeyInterpolation([ref('arm', 'translation', 7)], { interpolation: 'linear' });
    h.editor.setKeyInterpolation([ref('nobody', 'translation', 0)], { interpolation: 'linear' });
    expect(h.events.of('notice')).toHaveLength(bad.length + 2);
    expect(h.events.of('notice').every((n) => n.level === 'warning')).toBe(true);
    expect(snapshot(h.editor)).toBe(before);
    expect(h.editor.undoDepth).toBe(1);
  });

  it('refuses modes the channel does not allow, and skips such keys among others with a warning', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 0)], { interpolation: 'bezier' });
    h.editor.setKeyInterpolation([ref('arm', 'translation', 0)], { interpolation: 'smooth' });
    expect(h.events.notices()).toEqual([
      expect.stringContaining('Bezier on a rotation needs Euler rotation mode'),
      expect.stringContaining('Smooth is for rotations only'),
    ]);
    expect(snapshot(h.editor)).toBe(before);
    h.events.clear();
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 0), ref('arm', 'translation', 0)], {
      interpolation: 'bezier',
    });
    expect(curveOf(h, 'translation', 0)).toEqual({ interpolation: 'bezier' });
    expect(curveOf(h, 'rotation', 0)).toBeUndefined();
    expect(h.editor.undoLabel).toBe('Set 1 key to Bezier');
    expect(h.events.notices()).toEqual([expect.stringContaining('1 key skipped')]);
  });

  it("'smooth' on a quaternion rotation is allowed", () => {
    const h = keyed();
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 0)], { interpolation: 'smooth' });
    expect(curveOf(h, 'rotation', 0)).toEqual({ interpolation: 'smooth' });
  });

  it('aligned / free freeze the handles shown now; auto-clamped / vector drop stored handles', () => {
    const h = keyed();
    const shown = keyHandles(h.editor.node('arm')!, 'translation', 30)!;
    h.editor.setKeyInterpolation([ref('arm', 'translation', 30)], { handleType: 'free' });
    expect(curveOf(h, 'translation', 30)).toEqual({
      handleType: 'free',
      handles: shown.handles,
    });
    h.editor.setKeyInterpolation([ref('arm', 'translation', 30)], { handleType: 'vector' });
    expect(curveOf(h, 'translation', 30)).toEqual({ handleType: 'vector' });
    h.editor.setKeyInterpolation([ref('arm', 'translation', 30)], { handleType: 'auto-clamped' });
    expect(curveOf(h, 'translation', 30)).toBeUndefined();
  });
});

describe('setRotationMode', () => {
  it('sets and clears node.rotationMode, one undo step, keeping the keyed angles', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const rotations = h.editor.node('arm')!.keys.map((k) => k.rotation);
    h.editor.setRotationMode('arm', 'euler');
    expect(h.editor.node('arm')!.rotationMode).toBe('euler');
    expect(h.editor.node('arm')!.keys.map((k) => k.rotation)).toEqual(rotations);
    expect(h.editor.undoLabel).toBe('Set Arm rotation to Euler');
    h.editor.setRotationMode('arm', 'quaternion');
    expect('rotationMode' in h.editor.node('arm')!).toBe(false);
    expect(snapshot(h.editor)).toBe(before);
    h.editor.undo();
    h.editor.undo();
    expect(snapshot(h.editor)).toBe(before);
  });

  it('turns modes the new mode does not allow into Auto, with a warning', () => {
    const h = keyed();
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 0)], {
      interpolation: 'smooth',
      easing: 'ease-out',
    });
    h.editor.setRotationMode('arm', 'euler');
    expect(curveOf(h, 'rotation', 0)).toEqual({ easing: 'ease-out' });
    expect(h.events.notices().at(-1)).toBe(
      'Arm: 1 Smooth key became Auto (Euler rotation has no Smooth)',
    );
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 30)], {
      interpolation: 'bezier',
      handleType: 'free',
    });
    expect(curveOf(h, 'rotation', 30)?.handles).toHaveLength(3);
    h.editor.setRotationMode('arm', 'quaternion');
    expect(curveOf(h, 'rotation', 30)).toBeUndefined();
    expect(h.events.notices().at(-1)).toContain('1 Bezier key became Auto');
  });

  it('refuses an unknown mode or node; the same mode adds no step', () => {
    const h = keyed();
    h.editor.setRotationMode('arm', 'quaternion');
    h.editor.setRotationMode('arm', 'xyz' as never);
    h.editor.setRotationMode('nobody', 'euler');
    expect(h.editor.undoDepth).toBe(1);
    expect(h.events.notices()).toHaveLength(2);
  });
});

describe('setKeyHandles', () => {
  it('turns an auto-clamped key aligned: the other handle follows, collinear, keeping its length', () => {
    const h = keyed();
    const r = ref('arm', 'translation', 30);
    const shown = keyHandles(h.editor.node('arm')!, 'translation', 30)!;
    // Frame 30 is an extremum of x (0, 3, 0): auto-clamped handles are flat, 10 frames long.
    expect(shown.handles[0]).toEqual({ in: [-10, 0], out: [10, 0] });
    h.editor.setKeyHandles(r, 0, { out: [5, 5] });
    const curve = curveOf(h, 'translation', 30)!;
    expect(curve.handleType).toBe('aligned');
    const [x, y] = curve.handles![0].in;
    expect(x).toBeCloseTo(-10 / Math.SQRT2, 12);
    expect(y).toBeCloseTo(-10 / Math.SQRT2, 12);
    expect(curve.handles![0].out).toEqual([5, 5]);
    expect(curve.handles![1]).toEqual(shown.handles[1]);
    expect(h.editor.undoLabel).toBe('Edit Arm Translation X handles at frame 30');
  });

  it('free handles move alone', () => {
    const h = keyed();
    const r = ref('arm', 'translation', 30);
    h.editor.setKeyInterpolation([r], { handleType: 'free' });
    h.editor.setKeyHandles(r, 2, { in: [-3, 1] });
    const curve = curveOf(h, 'translation', 30)!;
    expect(curve.handles![2]).toEqual({ in: [-3, 1], out: [10, 0] });
  });

  it('a drag (a stream of calls on one handle) is one undo step', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const r = ref('arm', 'translation', 30);
    for (let i = 1; i <= 5; i++) {
      h.editor.setKeyHandles(r, 0, { out: [i, i] });
      h.clock.advance(16);
    }
    expect(h.editor.undoDepth).toBe(2);
    h.editor.undo();
    expect(snapshot(h.editor)).toBe(before);
  });

  it('previews a handle drag live, then commits ONE step from before the first preview', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const r = ref('arm', 'translation', 30);
    for (let i = 1; i <= 4; i++) {
      h.editor.setKeyHandles(r, 0, { out: [i, i] }, { preview: true });
      h.clock.advance(2000); // slow drag: a preview never makes a step, however long it takes
      expect(curveOf(h, 'translation', 30)?.handles?.[0].out).toEqual([i, i]);
    }
    expect(h.editor.undoDepth).toBe(1);
    expect(h.events.of('document').at(-1)?.reason).toBe(
      'Preview Edit Arm Translation X handles at frame 30',
    );
    h.editor.setKeyHandles(r, 0, { out: [5, 5] });
    expect(h.editor.undoDepth).toBe(2);
    expect(curveOf(h, 'translation', 30)?.handles?.[0].out).toEqual([5, 5]);
    h.editor.undo();
    expect(snapshot(h.editor)).toBe(before);
  });

  it('a preview is reverted by any other command (and by cancelDrag)', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    h.editor.setKeyHandles(ref('arm', 'translation', 30), 1, { in: [-2, 3] }, { preview: true });
    h.editor.cancelDrag();
    expect(snapshot(h.editor)).toBe(before);
    h.editor.setKeyHandles(ref('arm', 'translation', 30), 1, { in: [-2, 3] }, { preview: true });
    h.editor.setKeyInterpolation([ref('arm', 'scale', 30)], { interpolation: 'constant' });
    expect(curveOf(h, 'translation', 30)).toBeUndefined();
    expect(h.editor.undoDepth).toBe(2);
  });

  it('refuses bad input with a notice', () => {
    const h = keyed();
    const before = snapshot(h.editor);
    const r = ref('arm', 'translation', 30);
    h.editor.setKeyHandles(r, 3, { out: [1, 1] });
    h.editor.setKeyHandles(r, 0, {});
    h.editor.setKeyHandles(r, 0, { in: [1, 0] });
    h.editor.setKeyHandles(r, 0, { out: [-1, 0] });
    h.editor.setKeyHandles(r, 0, { out: [1, Number.POSITIVE_INFINITY] });
    h.editor.setKeyHandles(r, 0, { out: [1, 2e7] });
    h.editor.setKeyHandles(ref('arm', 'rotation', 30), 0, { out: [1, 1] });
    h.editor.setKeyHandles(ref('arm', 'translation', 31), 0, { out: [1, 1] });
    h.editor.setKeyHandles(null as never, 0, { out: [1, 1] });
    h.editor.setKeyHandles(ref('nobody', 'translation', 30), 0, { out: [1, 1] });
    expect(h.events.notices()).toHaveLength(10);
    expect(h.events.notices()[6]).toContain('quaternion mode');
    expect(snapshot(h.editor)).toBe(before);
  });

  it('Euler rotation keys have handles, in degrees', () => {
    const h = keyed();
    h.editor.setRotationMode('arm', 'euler');
    h.editor.setKeyHandles(ref('arm', 'rotation', 30), 1, { in: [-2, -20] });
    expect(curveOf(h, 'rotation', 30)?.handles?.[1].in).toEqual([-2, -20]);
  });
});

describe('curves travel with their keys', () => {
  /** Arm's translation keys at 0, 30, 60 get distinct curves: 30 Bezier + free handles, 0 Constant eased. */
  function curved() {
    const h = keyed();
    h.editor.setKeyInterpolation([ref('arm', 'translation', 0)], {
      interpolation: 'constant',
      easing: [0.1, 0.2, 0.3, 0.4],
    });
    h.editor.setKeyInterpolation([ref('arm', 'translation', 30)], {
      interpolation: 'bezier',
      handleType: 'free',
    });
    h.editor.setKeyHandles(ref('arm', 'translation', 30), 0, { in: [-4, 1], out: [6, 2] });
    h.events.clear();
    return h;
  }

  it('move and duplicate carry the curve; the source frame has none left', () => {
    const h = curved();
    const curve = curveOf(h, 'translation', 30);
    h.editor.moveKeys([ref('arm', 'translation', 30)], 5);
    expect(curveOf(h, 'translation', 35)).toEqual(curve);
    expect(curveOf(h, 'translation', 30)).toBeUndefined();
    h.editor.beginKeyDrag([ref('arm', 'translation', 35)], { mode: 'duplicate' });
    h.editor.previewKeyDrag(10);
    h.editor.commitKeyDrag();
    expect(curveOf(h, 'translation', 45)).toEqual(curve);
    expect(curveOf(h, 'translation', 35)).toEqual(curve);
  });

  it('a key landing on another replaces its curve too (the moved one wins)', () => {
    const h = curved();
    h.editor.moveKeys([ref('arm', 'translation', 30)], 30);
    // Frame 60's key is replaced by the old 30, curve included.
    expect(curveOf(h, 'translation', 60)).toMatchObject({
      interpolation: 'bezier',
      handleType: 'free',
    });
    expect(curveOf(h, 'translation', 30)).toBeUndefined();
    h.editor.undo();
    expect(curveOf(h, 'translation', 60)).toBeUndefined();
    expect(curveOf(h, 'translation', 30)).toMatchObject({ interpolation: 'bezier' });
  });

  it('copy / paste carries curves (copies, not shared objects)', () => {
    const h = curved();
    h.editor.copyKeys([ref('arm', 'translation', 30)]);
    h.editor.pasteKeys(45);
    expect(curveOf(h, 'translation', 45)).toEqual(curveOf(h, 'translation', 30));
    expect(curveOf(h, 'translation', 45)).not.toBe(curveOf(h, 'translation', 30));
  });

  it('pasting a rotation curve onto a quaternion rotation drops what it cannot have, with a warning', () => {
    const h = keyed();
    h.editor.setRotationMode('arm', 'euler');
    h.editor.setKeyInterpolation([ref('arm', 'rotation', 30)], {
      interpolation: 'bezier',
      easing: 'ease-in',
    });
    h.editor.copyKeys([ref('arm', 'rotation', 30)]);
    h.editor.pasteKeys(30, ['box']);
    const boxKey = h.editor.node('box')!.keys.find((k) => k.frame === 30)!;
    expect(boxKey.curves?.rotation).toEqual({ easing: 'ease-in' });
    expect(h.events.notices().at(-1)).toContain('1 pasted key lost an interpolation');
  });

  it('scaling stretches stored handles in time; values and segment settings stay', () => {
    const h = curved();
    h.editor.scaleKeys([ref('arm', 'translation', 30), ref('arm', 'translation', 60)], 2, 0);
    const curve = curveOf(h, 'translation', 60)!;
    expect(curve.interpolation).toBe('bezier');
    expect(curve.handles![0]).toEqual({ in: [-8, 1], out: [12, 2] });
  });

  it('reverse mirrors handles and hands each segment to the key that now leads it', () => {
    const h = curved();
    h.editor.setKeyInterpolation([ref('arm', 'translation', 60)], { interpolation: 'linear' });
    h.editor.reverseKeys([
      ref('arm', 'translation', 0),
      ref('arm', 'translation', 30),
      ref('arm', 'translation', 60),
    ]);
    // Frame 0 keeps its place (frame-0 rule): only 30 and 60 swap.
    expect(h.events.notices()).toEqual([expect.stringContaining('stayed at frame 0')]);
    // Old 30 (Bezier, free handles in [-4, 1] out [6, 2]) is now at 60: its handles mirrored; it leads
    // the segment after the span, which was old 60's (Linear).
    expect(curveOf(h, 'translation', 60)).toEqual({
      interpolation: 'linear',
      handleType: 'free',
      handles: [{ in: [-6, 2], out: [4, 1] }, ...curveOf(h, 'translation', 60)!.handles!.slice(1)],
    });
    // Old 60 is now at 30 and leads the old 30 → 60 segment (Bezier), mirrored.
    expect(curveOf(h, 'translation', 30)).toEqual({ interpolation: 'bezier' });
  });

  it('reversing eased keys mirrors the easing (ease-in becomes ease-out)', () => {
    const h = keyed();
    h.editor.setKeyInterpolation([ref('arm', 'scale', 30)], { easing: 'ease-in' });
    h.editor.setKeyInterpolation([ref('arm', 'translation', 30)], { easing: [0.1, 0.2, 0.3, 0.4] });
    h.editor.goToFrame(45);
    h.editor.keyNodes(['arm']);
    h.editor.reverseKeys([
      ref('arm', 'scale', 30),
      ref('arm', 'scale', 45),
      ref('arm', 'translation', 30),
      ref('arm', 'translation', 45),
    ]);
    // The segment 30 → 45 now plays backwards: it leaves frame 30 (old 45's value), eased the mirror way.
    expect(curveOf(h, 'scale', 30)).toEqual({ easing: 'ease-out' });
    expect(curveOf(h, 'translation', 30)?.easing).toEqual([0.7, 0.6, 0.9, 0.8]);
    expect(curveOf(h, 'scale', 45)).toBeUndefined();
  });

  it('keying over a key keeps its curve; deleting or unkeying a channel drops it', () => {
    const h = curved();
    h.editor.goToFrame(30);
    h.editor.editState('arm', { translation: [9, 9, 9] });
    expect(curveOf(h, 'translation', 30)).toMatchObject({ interpolation: 'bezier' });
    h.editor.keyNodes(['arm']);
    expect(curveOf(h, 'translation', 30)).toMatchObject({ interpolation: 'bezier' });
    h.editor.deleteKeys([ref('arm', 'translation', 30)]);
    expect(h.editor.node('arm')!.keys.find((k) => k.frame === 30)?.curves).toBeUndefined();
  });
});
