// The timeline's frame arithmetic (src/ui/animation/timeline-view.ts), headless.

import { describe, expect, it } from 'vitest';
import type { FrameScale } from '../../../src/ui/animation/timeline-draw.ts';
import {
  followFrame,
  keyframeNear,
  movedFrames,
  sliderKeyFrame,
  wheelView,
} from '../../../src/ui/animation/timeline-view.ts';

// Frames 0…100 over x 100…1100: 10 px per frame.
const scale: FrameScale = { start: 0, end: 100, x0: 100, x1: 1100 };

describe('timeline view', () => {
  it('follows the playhead only in a zoomed view, paging when it runs off', () => {
    expect(followFrame(null, 500, 1000)).toBeNull();
    const view = { start: 100, end: 200 };
    expect(followFrame(view, 150, 1000)).toBe(view);
    expect(followFrame(view, 250, 1000)).toEqual({ start: 240, end: 340 });
    expect(followFrame(view, 990, 1000)).toEqual({ start: 900, end: 1000 });
  });

  it('zooms around the pointer and pans with Shift; the whole range is null', () => {
    const zoomed = wheelView(scale, 100, { deltaX: 0, deltaY: -400, shiftKey: false, x: 600 });
    expect(zoomed).not.toBeNull();
    // The frame under the pointer (50) stays at the same fraction of the span.
    const { start, end } = zoomed!;
    expect((50 - start) / (end - start)).toBeCloseTo(0.5, 9);
    expect(end - start).toBeLessThan(100);
    const panned = wheelView({ ...scale, start: 20, end: 40 }, 100, {
      deltaX: 0,
      deltaY: 500,
      shiftKey: true,
      x: 0,
    });
    expect(panned).toEqual({ start: 30, end: 50 });
    expect(wheelView(scale, 100, { deltaX: 0, deltaY: 400, shiftKey: false, x: 600 })).toBeNull();
  });

  it('finds the keyframe drawn near a point', () => {
    const frames = [0, 10, 11, 50];
    expect(keyframeNear(frames, scale, 100 + 10 * 10 + 3, 6)).toBe(10);
    expect(keyframeNear(frames, scale, 100 + 11 * 10 - 2, 6)).toBe(11);
    expect(keyframeNear(frames, scale, 100 + 30 * 10, 6)).toBeUndefined();
  });

  it('moves a key in a sorted list for drawing a drag', () => {
    expect(movedFrames([0, 10, 20, 30], { from: 10, to: 25 })).toEqual([0, 20, 25, 30]);
    expect(movedFrames([0, 10, 20], { from: 10, to: 20 })).toEqual([0, 20]);
  });

  it('maps the slider keys to frames, clamped', () => {
    const keys = [0, 10, 30];
    expect(sliderKeyFrame('ArrowRight', false, 5, 100, keys)).toBe(6);
    expect(sliderKeyFrame('ArrowLeft', false, 0, 100, keys)).toBe(0);
    expect(sliderKeyFrame('PageUp', false, 95, 100, keys)).toBe(100);
    expect(sliderKeyFrame('Home', false, 50, 100, keys)).toBe(0);
    expect(sliderKeyFrame('End', false, 50, 100, keys)).toBe(100);
    expect(sliderKeyFrame('x', false, 50, 100, keys)).toBeUndefined();
    // Blender: Up = next keyframe, Down = previous; Shift+Left/Right = start / end.
    expect(sliderKeyFrame('ArrowUp', false, 10, 100, keys)).toBe(30);
    expect(sliderKeyFrame('ArrowUp', false, 12, 100, keys)).toBe(30);
    expect(sliderKeyFrame('ArrowDown', false, 12, 100, keys)).toBe(10);
    expect(sliderKeyFrame('ArrowUp', false, 30, 100, keys)).toBe(30);
    expect(sliderKeyFrame('ArrowDown', false, 0, 100, keys)).toBe(0);
    expect(sliderKeyFrame('ArrowLeft', true, 50, 100, keys)).toBe(0);
    expect(sliderKeyFrame('ArrowRight', true, 50, 100, keys)).toBe(100);
  });
});
