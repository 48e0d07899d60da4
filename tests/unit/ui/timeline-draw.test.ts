// The dope sheet's key diamonds as paths, and which rows a repaint keeps (src/ui/animation/timeline-draw.ts), headless.

import { describe, expect, it } from 'vitest';
import {
  diamondsAreaPath,
  diamondsPath,
  unchangedRows,
} from '../../../src/ui/animation/timeline-draw.ts';

type Point = [number, number];

/** Records the contours a path function traces (only what the diamond paths use). */
function contours(trace: (path: CanvasPath) => void): Point[][] {
  const out: Point[][] = [];
  const path = {
    moveTo: (x: number, y: number) => void out.push([[x, y]]),
    lineTo: (x: number, y: number) => void out[out.length - 1].push([x, y]),
    closePath: () => {},
  } as unknown as CanvasPath;
  trace(path);
  return out;
}

/** Non-zero winding number of `p` against closed polygons. */
function winding(polygons: Point[][], [px, py]: Point): number {
  let w = 0;
  for (const poly of polygons) {
    for (let i = 0; i < poly.length; i++) {
      const [x0, y0] = poly[i];
      const [x1, y1] = poly[(i + 1) % poly.length];
      const cross = (x1 - x0) * (py - y0) - (px - x0) * (y1 - y0);
      if (y0 <= py && y1 > py && cross > 0) w++;
      else if (y0 > py && y1 <= py && cross < 0) w--;
    }
  }
  return w;
}

describe('key diamonds', () => {
  it('fills overlapping diamonds as one outline per run, with a valley halfway between keys', () => {
    const area = contours((p) => diamondsAreaPath(p, [10.5, 14.5, 40.5], 0, 5));
    // 10.5 and 14.5 overlap (4 px < a 10 px diagonal); 40.5 stands alone.
    expect(area).toHaveLength(2);
    expect(area[0]).toEqual([
      [5.5, 0],
      [10.5, -5],
      [12.5, -3],
      [14.5, -5],
      [19.5, 0],
      [14.5, 5],
      [12.5, 3],
      [10.5, 5],
    ]);
    expect(area[1]).toEqual([
      [35.5, 0],
      [40.5, -5],
      [45.5, 0],
      [40.5, 5],
    ]);
    // Diamonds that only touch (a full diagonal apart) stay apart.
    expect(contours((p) => diamondsAreaPath(p, [0.5, 10.5], 0, 5))).toHaveLength(2);
  });

  it('covers exactly the points the separate diamonds cover', () => {
    // Dense, sparse and uneven spacing, as a Summary row of many nodes' keys has.
    const xs = [3.5, 4.5, 5.5, 7.5, 8.5, 12.5, 24.5, 25.5, 33.5, 35.5, 48.5];
    const r = 5;
    const cy = 11.5;
    const area = contours((p) => diamondsAreaPath(p, xs, cy, r));
    const diamonds = contours((p) => diamondsPath(p, xs, cy, r));
    let inside = 0;
    for (let y = 0; y <= 24; y += 0.25) {
      for (let x = -4; x <= 56; x += 0.25) {
        // Sample off the edges, where inside or out is a matter of rounding.
        const p: Point = [x + 0.0625, y + 0.0625];
        const covered = winding(diamonds, p) !== 0;
        expect(winding(area, p) !== 0, `at ${p}`).toBe(covered);
        if (covered) inside++;
      }
    }
    expect(inside).toBeGreaterThan(1000);
    // One contour for the run 3.5 … 12.5, one for 24.5 … 35.5, one for 48.5.
    expect(area).toHaveLength(3);
  });
});

describe('rows a repaint keeps', () => {
  const summary = { frames: [0, 10, 20], size: 5, summary: true };
  const arm = { frames: [10], size: 4, summary: false };
  const crate = { frames: [0, 20], size: 4, summary: false };

  it('counts the rows at the top that draw as before, by the same objects in the same place', () => {
    const before = { rows: [summary, arm], first: 0, topPx: 0 };
    expect(unchangedRows(before, { rows: [summary, crate], first: 0, topPx: 0 })).toBe(1);
    expect(unchangedRows(before, { rows: [summary, arm, crate], first: 0, topPx: 0 })).toBe(2);
    expect(unchangedRows(before, { rows: [summary], first: 0, topPx: 0 })).toBe(1);
    expect(unchangedRows(before, { rows: [summary, arm], first: 0, topPx: 0 })).toBe(2);
  });

  it('keeps nothing once the rows moved or a row draws otherwise', () => {
    const before = { rows: [summary, arm], first: 0, topPx: 0 };
    expect(unchangedRows(before, { rows: [summary, arm], first: 0, topPx: -3 })).toBe(0);
    expect(unchangedRows(before, { rows: [arm], first: 1, topPx: 0 })).toBe(0);
    // Equal frames in a new array: the row was rebuilt, it is painted again.
    expect(
      unchangedRows(before, { rows: [{ ...summary, frames: [0, 10, 20] }], first: 0, topPx: 0 }),
    ).toBe(0);
    expect(
      unchangedRows(before, {
        rows: [{ ...summary, selected: new Set([10]) }],
        first: 0,
        topPx: 0,
      }),
    ).toBe(0);
    expect(unchangedRows(before, { rows: [{ ...summary, size: 6 }], first: 0, topPx: 0 })).toBe(0);
  });
});
