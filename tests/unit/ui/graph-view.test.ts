import { describe, expect, it } from 'vitest';
import { parseCubicBezier } from '../../../src/ui/animation/graph/menus.ts';
import {
  formatTick,
  frameAllWindow,
  frameToX,
  type GraphWindow,
  panWindow,
  valueTickStep,
  valueToY,
  xToFrame,
  yToValue,
  zoomWindow,
} from '../../../src/ui/animation/graph/view.ts';

// The graph editor's view transform (view.ts) and the custom easing parser (menus.ts).
const rect = { left: 50, top: 20, width: 800, height: 200 };
const w: GraphWindow = { frame0: 0, frame1: 40, value0: -1, value1: 3 };

describe('graph view', () => {
  it('maps frames and values to px and back; values grow upwards', () => {
    expect(frameToX(w, rect, 0)).toBe(50);
    expect(frameToX(w, rect, 40)).toBe(850);
    expect(valueToY(w, rect, 3)).toBe(20);
    expect(valueToY(w, rect, -1)).toBe(220);
    expect(xToFrame(w, rect, frameToX(w, rect, 13.25))).toBeCloseTo(13.25, 12);
    expect(yToValue(w, rect, valueToY(w, rect, 0.7))).toBeCloseTo(0.7, 12);
  });

  it('zooms about the pivot, which stays where it was drawn', () => {
    const zoomed = zoomWindow(w, 'frame', 0.5, 10);
    expect(zoomed.frame1 - zoomed.frame0).toBeCloseTo(20, 12);
    expect(frameToX(zoomed, rect, 10)).toBeCloseTo(frameToX(w, rect, 10), 9);
    expect(zoomed.value0).toBe(w.value0);
    const values = zoomWindow(w, 'value', 2, 1);
    expect(values.value1 - values.value0).toBeCloseTo(8, 12);
    expect(valueToY(values, rect, 1)).toBeCloseTo(valueToY(w, rect, 1), 9);
  });

  it('pans so the content follows the pointer', () => {
    const panned = panWindow(w, rect, 100, -50);
    // What was under x = 150 is now under x = 250; what was under y = 100 is under y = 50.
    expect(frameToX(panned, rect, xToFrame(w, rect, 150))).toBeCloseTo(250, 9);
    expect(valueToY(panned, rect, yToValue(w, rect, 100))).toBeCloseTo(50, 9);
  });

  it('frames all with a margin, and gives flat or empty ranges a span', () => {
    const all = frameAllWindow(0, 40, -2, 2);
    expect(all.frame0).toBeLessThan(0);
    expect(all.frame1).toBeGreaterThan(40);
    expect(all.value0).toBeLessThan(-2);
    expect(all.value1).toBeGreaterThan(2);
    const flat = frameAllWindow(10, 10, 5, 5);
    expect(flat.frame1 - flat.frame0).toBeGreaterThan(2);
    expect(flat.value0).toBeLessThan(5);
    expect(flat.value1).toBeGreaterThan(5);
    const none = frameAllWindow(0, 40, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY);
    expect([none.value0 < -1, none.value1 > 1]).toEqual([true, true]);
  });

  it('picks 1-2-5 value ticks at least the given px apart and labels them without noise', () => {
    expect(valueTickStep(0.01).major).toBe(0.5);
    expect(valueTickStep(1).major).toBe(50);
    expect(valueTickStep(0.001, 36).major).toBeCloseTo(0.05, 15);
    expect(formatTick(0.1 + 0.2, 0.1)).toBe('0.3');
    expect(formatTick(-0, 1)).toBe('0');
    expect(formatTick(-1e-17, 0.05)).toBe('0.00');
    expect(formatTick(250, 50)).toBe('250');
  });

  it('reads a custom easing as cubic-bezier(...) or four numbers', () => {
    expect(parseCubicBezier('cubic-bezier(0.25, 0.1, 0.25, 1)')).toEqual([0.25, 0.1, 0.25, 1]);
    expect(parseCubicBezier('0.4 0 0.2 1')).toEqual([0.4, 0, 0.2, 1]);
    expect(parseCubicBezier('cubic-bezier(1, 2)')).toBeNull();
    expect(parseCubicBezier('ease')).toBeNull();
  });
});
