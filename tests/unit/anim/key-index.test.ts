import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createTrack,
  type InterpolationMode,
  locateKey,
  sampleTrack,
  type Track,
} from '../../../src/anim/index.ts';

const MODES: InterpolationMode[] = ['linear', 'catmull-rom', 'slerp'];

/** Index of the last key ≤ t, or −1: a linear scan, sharing nothing with src/anim. */
function linearScan(times: ArrayLike<number>, t: number): number {
  let found = -1;
  for (let i = 0; i < times.length; i++) if (times[i] <= t) found = i;
  return found;
}

/** The next double above / below x (finite, non-zero x). */
function nextUp(x: number): number {
  const f = new Float64Array([x]);
  const b = new BigInt64Array(f.buffer);
  b[0] += x > 0 ? 1n : -1n;
  return f[0];
}
function nextDown(x: number): number {
  return -nextUp(-x);
}

/** Deterministic generator, so failures reproduce. */
function seeded(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 15), z | 1);
    z ^= z + Math.imul(z ^ (z >>> 7), z | 61);
    return ((z ^ (z >>> 14)) >>> 0) / 2 ** 32;
  };
}

/**
 * Strictly increasing times with irregular gaps: mostly 0.1–10 frames, with
 * clusters of keys a millionth of a frame apart and a few gaps of 10 000
 * frames, so that some buckets are empty and some crowded.
 */
function irregularTimes(keyCount: number, seed: number): Float64Array {
  const random = seeded(seed);
  const times = new Float64Array(keyCount);
  let t = -500 + random() * 10;
  for (let i = 0; i < keyCount; i++) {
    times[i] = t;
    const r = random();
    const gap = r < 0.1 ? 1e-6 * (1 + random()) : r < 0.102 ? 1e4 : 0.1 + random() * 10;
    t += gap;
  }
  return times;
}

function valuesFor(keyCount: number, stride: number, seed: number): Float64Array {
  const random = seeded(seed);
  const values = new Float64Array(keyCount * stride);
  for (let j = 0; j < values.length; j++) values[j] = random() * 2 - 1;
  return values;
}

/** Times at, just around and between the keys, outside the range, and the odd ones. */
function probeTimes(times: Float64Array, seed: number): number[] {
  const random = seeded(seed);
  const first = times[0];
  const last = times[times.length - 1];
  const probes = [
    Number.NaN,
    Number.NEGATIVE_INFINITY,
    Number.POSITIVE_INFINITY,
    -1e300,
    1e300,
    first - 1,
    nextDown(first),
    first,
    nextUp(first),
    nextDown(last),
    last,
    nextUp(last),
    last + 1,
  ];
  for (let i = 0; i < times.length; i += 1 + Math.floor(random() * 3)) {
    probes.push(times[i], nextDown(times[i]), nextUp(times[i]));
  }
  for (let n = 0; n < 3000; n++) probes.push(first + random() * (last - first));
  return probes;
}

/** Equal entry by entry as numbers (+0 and −0 told apart, NaN equal to NaN): Object.is. */
function sameBits(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/** The same track without an index (and without caches): what sampleTrack did before indices. */
function bare(track: Track): Track {
  return { times: track.times, values: track.values, stride: track.stride };
}

describe('createTrack: key index', () => {
  it('is built for 64 keys or more and is null below', () => {
    const small = createTrack(irregularTimes(63, 1), valuesFor(63, 1, 1), 1);
    expect(small.index).toBeNull();
    const large = createTrack(irregularTimes(64, 1), valuesFor(64, 1, 1), 1);
    expect(large.index).not.toBeNull();
  });

  it('keeps a table of K + 1 entries for irregular keys and none for evenly spaced ones', () => {
    const irregular = createTrack(irregularTimes(500, 2), new Float64Array(500), 1);
    expect(irregular.index?.start).toBeInstanceOf(Int32Array);
    expect(irregular.index?.start?.length).toBe(501);
    for (const [first, step] of [
      [0, 1],
      [0, 3],
      [-12.5, 0.1],
      [1e6, 1 / 3],
    ]) {
      const times = Float64Array.from({ length: 1000 }, (_, i) => first + i * step);
      const track = createTrack(times, new Float64Array(1000), 1);
      expect(track.index).not.toBeNull();
      expect(track.index?.start).toBeNull();
    }
  });

  it('brackets every time: its interval is between the start keys of its bucket and the next', () => {
    // The documented layout, checked directly: the samplers' fallback would
    // otherwise hide a wrong table behind correct (but slower) results.
    for (const times of [
      irregularTimes(3000, 20),
      Float64Array.from({ length: 3000 }, (_, i) => i),
      Float64Array.from({ length: 3000 }, (_, i) => 7 + i * 0.1),
    ]) {
      const track = createTrack(times, new Float64Array(times.length), 1);
      const index = track.index!;
      const buckets = times.length;
      const startOf = (b: number) => (index.start === null ? Math.max(b - 1, 0) : index.start[b]);
      if (index.start !== null) expect(index.start.length).toBe(buckets + 1);
      expect(startOf(0)).toBe(0);
      expect(startOf(buckets)).toBe(times.length - 1);
      for (const t of probeTimes(times, 21)) {
        if (!(t >= times[0] && t < times[times.length - 1])) continue;
        const x = (t - index.origin) * index.scale + 0.5;
        const b = x < buckets ? Math.floor(x) : buckets - 1;
        const i = linearScan(times, t);
        expect(startOf(b)).toBeLessThanOrEqual(i);
        expect(i).toBeLessThanOrEqual(startOf(b + 1));
      }
    }
  });

  it('is null when the span is too short or too long to cut into K buckets', () => {
    // 64 subnormal times: (K − 1) / span overflows to Infinity.
    const tiny = Float64Array.from({ length: 64 }, (_, i) => i * 5e-324);
    const tinyTrack = createTrack(tiny, new Float64Array(64), 1);
    expect(tinyTrack.index).toBeNull();
    // times[last] − times[0] overflows to Infinity: (K − 1) / span is 0.
    const huge = Float64Array.from({ length: 64 }, (_, i) => (i - 31.5) * 5.3e306);
    const hugeTrack = createTrack(huge, new Float64Array(64), 1);
    expect(hugeTrack.index).toBeNull();
    for (const track of [tinyTrack, hugeTrack]) {
      for (const t of probeTimes(track.times, 3)) {
        expect(locateKey(track, t)).toBe(linearScan(track.times, t));
      }
    }
  });
});

describe('locateKey', () => {
  it('equals a linear scan on large irregular tracks: keys, neighbours, ends, NaN, ±Infinity', () => {
    for (const [keyCount, seed] of [
      [64, 1],
      [1000, 2],
      [5000, 3],
    ]) {
      const track = createTrack(irregularTimes(keyCount, seed), new Float64Array(keyCount), 1);
      expect(track.index).not.toBeNull();
      for (const t of probeTimes(track.times, seed + 10)) {
        expect(locateKey(track, t)).toBe(linearScan(track.times, t));
      }
    }
  });

  it('equals a linear scan on evenly spaced keys (a key per frame) at fractional frames', () => {
    const keyCount = 5000;
    const track = createTrack(
      Float64Array.from({ length: keyCount }, (_, i) => i),
      new Float64Array(keyCount),
      1,
    );
    for (const t of probeTimes(track.times, 7)) {
      expect(locateKey(track, t)).toBe(linearScan(track.times, t));
    }
  });

  it('equals a linear scan on small tracks (no index) and on hand-built tracks', () => {
    const small = createTrack([0, 1.5, 2, 10], [0, 0, 0, 0], 1);
    for (const t of [Number.NaN, -1, 0, 1, 1.5, 1.75, 10, 11, Number.POSITIVE_INFINITY]) {
      expect(locateKey(small, t)).toBe(linearScan(small.times, t));
      expect(locateKey(bare(small), t)).toBe(linearScan(small.times, t));
    }
    const empty: Track = { times: new Float64Array(0), values: new Float64Array(0), stride: 1 };
    expect(locateKey(empty, 0)).toBe(-1);
  });

  it('agrees with a linear scan for any sorted times of 64–300 keys', () => {
    const timesArb = fc
      .array(fc.double({ min: -1e4, max: 1e4, noNaN: true }), { minLength: 64, maxLength: 300 })
      .map((a) => Float64Array.from(new Set(a)).sort())
      .filter((a) => a.length >= 64);
    fc.assert(
      fc.property(
        timesArb,
        fc.array(fc.double({ min: -1.1e4, max: 1.1e4 }), { maxLength: 50 }),
        (times, extra) => {
          const track = createTrack(times, new Float64Array(times.length), 1);
          for (const t of [...times, ...extra]) {
            expect(locateKey(track, t)).toBe(linearScan(times, t));
          }
        },
      ),
      { numRuns: 200 },
    );
  });

  it('reads the track only: the cursor is left alone', () => {
    const track = createTrack(irregularTimes(200, 4), new Float64Array(200), 1);
    track.cursor = 17;
    locateKey(track, track.times[150] + 0.01);
    expect(track.cursor).toBe(17);
  });

  it('stays exact with an index that no longer matches the times', () => {
    const track = createTrack(irregularTimes(500, 5), new Float64Array(500), 1);
    // Another set of times on the same track object, and then the old ones edited in place.
    track.times = irregularTimes(300, 6);
    for (const t of probeTimes(track.times, 8)) {
      expect(locateKey(track, t)).toBe(linearScan(track.times, t));
    }
    track.times = irregularTimes(500, 9).map((t) => t * 3 + 1000);
    for (const t of probeTimes(track.times, 10)) {
      expect(locateKey(track, t)).toBe(linearScan(track.times, t));
    }
  });
});

describe('sampleTrack with a key index', () => {
  it('random access equals the same track without an index, bit for bit, in every mode', () => {
    const keyCount = 10_000;
    const times = irregularTimes(keyCount, 11);
    const values = valuesFor(keyCount, 4, 12);
    const indexed = createTrack(times, values, 4);
    const reference = bare(indexed);
    const a = new Float64Array(4);
    const b = new Float64Array(4);
    for (const mode of MODES) {
      const mismatches: number[] = [];
      for (const t of probeTimes(times, 13)) {
        sampleTrack(indexed, t, mode, a);
        sampleTrack(reference, t, mode, b);
        if (!sameBits(a, b)) mismatches.push(t);
      }
      expect(mismatches).toEqual([]);
    }
  });

  it('random access equals a linear-scan linear interpolation, and key values at keys', () => {
    const keyCount = 3000;
    const times = irregularTimes(keyCount, 14);
    const values = valuesFor(keyCount, 3, 15);
    const track = createTrack(times, values, 3);
    const out = new Float64Array(3);
    for (const time of probeTimes(times, 16)) {
      sampleTrack(track, time, 'linear', out);
      const i = linearScan(times, time);
      const expected: number[] = [];
      for (let k = 0; k < 3; k++) {
        if (i < 0) expected.push(values[k]);
        else if (i === keyCount - 1 || times[i] === time) expected.push(values[i * 3 + k]);
        else {
          const v1 = values[i * 3 + k];
          const u = (time - times[i]) / (times[i + 1] - times[i]);
          expected.push(v1 + (values[i * 3 + 3 + k] - v1) * u);
        }
      }
      expect(Array.from(out)).toEqual(expected);
    }
  });

  it('playback forwards, backwards and in jumps equals the same track without an index', () => {
    const keyCount = 400;
    const times = irregularTimes(keyCount, 17);
    const values = valuesFor(keyCount, 4, 18);
    const track = createTrack(times, values, 4);
    const first = times[0];
    const last = times[keyCount - 1];
    const sequence: number[] = [];
    for (let t = first - 1; t < last + 1; t += 0.7) sequence.push(t);
    for (let t = last + 1; t > first - 1; t -= 1.9) sequence.push(t);
    const random = seeded(19);
    for (let n = 0; n < 500; n++) sequence.push(first + random() * (last - first));
    const out = new Float64Array(4);
    const fresh = new Float64Array(4);
    for (const mode of MODES) {
      const reference = bare(track);
      const mismatches: number[] = [];
      for (const t of sequence) {
        sampleTrack(track, t, mode, out);
        sampleTrack(reference, t, mode, fresh);
        if (!sameBits(out, fresh)) mismatches.push(t);
      }
      expect(mismatches).toEqual([]);
    }
  });
});
