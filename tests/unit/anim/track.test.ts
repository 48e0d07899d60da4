import { describe, expect, it } from 'vitest';
import {
  adoptTrack,
  createTrack,
  retimeTrack,
  sampleTrack,
  setIntervalMode,
} from '../../../src/anim/index.ts';

describe('createTrack', () => {
  it('copies array-likes into Float64Arrays and sets up the sampling caches', () => {
    const times = [0, 1.5, 4];
    const values = [1, 2, 3, 4, 5, 6];
    const track = createTrack(times, values, 2);
    expect(track.times).toBeInstanceOf(Float64Array);
    expect(track.values).toBeInstanceOf(Float64Array);
    expect(Array.from(track.times)).toEqual(times);
    expect(Array.from(track.values)).toEqual(values);
    expect(track.stride).toBe(2);
    expect(track.cursor).toBe(0);
    expect(track.intervalCache).toBeNull();
    // A copy: later edits of the inputs do not reach the track.
    times[1] = 99;
    values[0] = 99;
    expect(track.times[1]).toBe(1.5);
    expect(track.values[0]).toBe(1);
  });

  it('accepts typed arrays and a single key', () => {
    const track = createTrack(new Float32Array([3]), new Float32Array([0.5]), 1);
    expect(Array.from(track.values)).toEqual([0.5]);
  });

  it('rejects an empty track', () => {
    expect(() => createTrack([], [], 1)).toThrow(RangeError);
    expect(() => createTrack([], [], 1)).toThrow(/at least one key/);
  });

  it('rejects unsorted and duplicate times, naming the index', () => {
    expect(() => createTrack([0, 2, 1], [0, 0, 0], 1)).toThrow(RangeError);
    expect(() => createTrack([0, 2, 1], [0, 0, 0], 1)).toThrow(
      /times\[2\] = 1 is before times\[1\] = 2/,
    );
    expect(() => createTrack([0, 1, 1], [0, 0, 0], 1)).toThrow(
      /times\[2\] = 1 duplicates times\[1\]/,
    );
  });

  it('rejects a values length that does not match times.length · stride', () => {
    expect(() => createTrack([0, 1], [0, 0, 0], 2)).toThrow(RangeError);
    expect(() => createTrack([0, 1], [0, 0, 0], 2)).toThrow(/values.length is 3, expected .* = 4/);
  });

  it('rejects a stride that is not an integer >= 1', () => {
    for (const stride of [0, -1, 1.5, Number.NaN, Number.POSITIVE_INFINITY]) {
      expect(() => createTrack([0], [0], stride)).toThrow(RangeError);
    }
    expect(() => createTrack([0], [0], 0)).toThrow(/stride/);
    expect(() => createTrack([0], [0], '1' as unknown as number)).toThrow(/stride/);
  });

  it('rejects non-finite times and values, naming the index', () => {
    expect(() => createTrack([0, Number.NaN], [0, 0], 1)).toThrow(RangeError);
    expect(() => createTrack([0, Number.NaN], [0, 0], 1)).toThrow(/times\[1\] is NaN/);
    expect(() => createTrack([Number.NEGATIVE_INFINITY, 0], [0, 0], 1)).toThrow(/times\[0\]/);
    expect(() => createTrack([0, 1], [0, 0, 0, Number.POSITIVE_INFINITY], 2)).toThrow(RangeError);
    expect(() => createTrack([0, 1], [0, 0, 0, Number.POSITIVE_INFINITY], 2)).toThrow(
      /values\[3\] \(key 1, component 1\) is Infinity/,
    );
  });

  it('rejects entries that are not numbers and arguments that are not array-like', () => {
    expect(() => createTrack([0, '1'] as unknown as number[], [0, 0], 1)).toThrow(TypeError);
    expect(() => createTrack([0, '1'] as unknown as number[], [0, 0], 1)).toThrow(/times\[1\]/);
    expect(() => createTrack([0], [null] as unknown as number[], 1)).toThrow(/values\[0\]/);
    expect(() => createTrack(5 as unknown as number[], [0], 1)).toThrow(TypeError);
    expect(() => createTrack([0], undefined as unknown as number[], 1)).toThrow(TypeError);
  });
});

describe('adoptTrack', () => {
  it('keeps the arrays it is given (no copy) and validates them as createTrack does', () => {
    const times = new Float64Array([0, 2, 5]);
    const values = new Float64Array([1, 2, 3]);
    const track = adoptTrack(times, values, 1);
    expect(track.times).toBe(times);
    expect(track.values).toBe(values);
    expect(sampleTrack(track, 1, 'linear', [0])).toEqual([1.5]);
    expect(() => adoptTrack(new Float64Array([0, 2, 2]), values, 1)).toThrow(
      /times\[2\] = 2 duplicates/,
    );
    expect(() => adoptTrack(times, new Float64Array([1, Number.NaN, 3]), 1)).toThrow(
      /values\[1\] \(key 1, component 0\) is NaN/,
    );
    expect(() => adoptTrack(times, new Float64Array(4), 1)).toThrow(/values.length is 4/);
  });

  it('uses a key index it is handed for the same times', () => {
    const times = new Float64Array(Array.from({ length: 80 }, (_, i) => i * i));
    const first = adoptTrack(times, new Float64Array(80), 1);
    expect(first.index).not.toBeNull();
    const second = adoptTrack(times, new Float64Array(80).fill(2), 1, first.index);
    expect(second.index).toBe(first.index);
    expect(sampleTrack(second, 3000.5, 'linear', [0])).toEqual([2]);
  });
});

describe('retimeTrack', () => {
  it('shares the values at new times', () => {
    const track = createTrack([0, 10, 20], [0, 0, 10, 10, 20, 20], 2);
    const moved = retimeTrack(track, new Float64Array([0, 12, 20]));
    expect(moved.values).toBe(track.values);
    expect(sampleTrack(moved, 6, 'linear', [0, 0])).toEqual([5, 5]);
    // The original is untouched.
    expect(sampleTrack(track, 6, 'linear', [0, 0])).toEqual([6, 6]);
  });

  it('refuses times of another count or order, and tracks with per-interval data', () => {
    const track = createTrack([0, 10, 20], [0, 1, 2], 1);
    expect(() => retimeTrack(track, new Float64Array([0, 10]))).toThrow(
      /2 times for a track of 3 keys/,
    );
    expect(() => retimeTrack(track, new Float64Array([0, 30, 20]))).toThrow(/is before/);
    setIntervalMode(track, 0, 'constant');
    expect(() => retimeTrack(track, new Float64Array([0, 11, 20]))).toThrow(/per-interval/);
  });
});
