import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createTrack,
  eulerToQuat,
  type InterpolationMode,
  sampleTrack,
  slerpFlat,
  type Track,
  TrackBank,
} from '../../../src/anim/index.ts';

/** Random tracks of one stride: 1–30 keys at strictly increasing (uneven) frames. */
function trackArb(stride: number, quaternions: boolean) {
  return fc
    .array(fc.double({ min: -50, max: 50, noNaN: true }), { minLength: 1, maxLength: 30 })
    .map((ts) => [...new Set(ts)].sort((a, b) => a - b))
    .chain((times) =>
      fc
        .array(
          fc.double({ min: quaternions ? -1 : -1e3, max: quaternions ? 1 : 1e3, noNaN: true }),
          {
            minLength: times.length * stride,
            maxLength: times.length * stride,
          },
        )
        .map((values) => {
          // Quaternions must be non-zero: nudge w away from 0.
          if (quaternions) for (let j = 3; j < values.length; j += 4) values[j] += 2;
          return createTrack(times, values, stride);
        }),
    );
}

const timeArb = fc.oneof(
  fc.double({ min: -60, max: 60, noNaN: true }),
  fc.integer({ min: -60, max: 60 }),
);

/** sampleTrack on a fresh copy of each track: the reference the bank must equal bit for bit. */
function reference(tracks: Track[], time: number, mode: InterpolationMode, stride: number) {
  const out: number[] = [];
  for (const track of tracks) {
    const copy = createTrack(track.times, track.values, stride);
    out.push(...sampleTrack(copy, time, mode, new Float64Array(stride)));
  }
  return out;
}

/** The bank's output for track j read back from a strided buffer. */
function unpack(
  buffer: Float64Array,
  count: number,
  offset: number,
  outStride: number,
  stride: number,
) {
  const out: number[] = [];
  for (let j = 0; j < count; j++) {
    for (let k = 0; k < stride; k++) out.push(buffer[offset + j * outStride + k]);
  }
  return out;
}

const CASES: { stride: number; modes: InterpolationMode[] }[] = [
  { stride: 1, modes: ['linear', 'catmull-rom'] },
  { stride: 3, modes: ['linear', 'catmull-rom'] },
  { stride: 4, modes: ['linear', 'catmull-rom', 'slerp', 'smooth', 'constant'] },
  { stride: 8, modes: ['slerp', 'smooth'] },
];

describe('TrackBank', () => {
  for (const { stride, modes } of CASES) {
    it(`equals sampleTrack bit for bit, playing and scrubbing, modes mixed (stride ${stride})`, () => {
      fc.assert(
        fc.property(
          fc.array(trackArb(stride, modes.includes('slerp') || modes.includes('smooth')), {
            minLength: 1,
            maxLength: 6,
          }),
          fc.array(fc.tuple(timeArb, fc.constantFrom(...modes)), { minLength: 1, maxLength: 25 }),
          (tracks, samples) => {
            const bank = new TrackBank(tracks, stride);
            const outStride = stride + 2;
            const buffer = new Float64Array(1 + tracks.length * outStride);
            for (const [time, mode] of samples) {
              bank.sampleAll(time, mode, buffer, 1, outStride);
              expect(unpack(buffer, tracks.length, 1, outStride, stride)).toEqual(
                reference(tracks, time, mode, stride),
              );
            }
          },
        ),
        { numRuns: 60 },
      );
    });
  }

  it('follows playback through every key, forwards and backwards', () => {
    const times = Array.from({ length: 80 }, (_, i) => i * 1.5);
    const values: number[] = [];
    for (let i = 0; i < times.length; i++) values.push(...eulerToQuat([i * 37, i * 11, -i * 5]));
    const tracks = [createTrack(times, values, 4)];
    const bank = new TrackBank(tracks, 4);
    const out = new Float64Array(4);
    for (let time = -2; time < 125; time += 0.4) {
      bank.sampleAll(time, 'slerp', out, 0, 4);
      expect([...out]).toEqual(reference(tracks, time, 'slerp', 4));
    }
    for (let time = 125; time > -2; time -= 0.7) {
      bank.sampleAll(time, 'slerp', out, 0, 4);
      expect([...out]).toEqual(reference(tracks, time, 'slerp', 4));
    }
  });

  it('slerps a = −b to a and keeps exact keys at t = 0 and t = 1 (no hemisphere alignment)', () => {
    const a = [0.5, -0.5, 0.5, 0.5];
    const minusA = a.map((v) => -v);
    const track = createTrack([0, 10], [...a, ...minusA], 4);
    const bank = new TrackBank([track], 4);
    const out = new Float64Array(4);
    for (const time of [0, 2.5, 5, 9.999]) {
      bank.sampleAll(time, 'slerp', out, 0, 4);
      expect([...out]).toEqual(a);
    }
    bank.sampleAll(10, 'slerp', out, 0, 4);
    expect([...out]).toEqual(minusA);
    // 180° apart as rotations (4-D angle 90°): halfway is the normalised sum.
    const b = [0.5, 0.5, -0.5, 0.5];
    const quarter = new TrackBank([createTrack([0, 1], [...a, ...b], 4)], 4);
    quarter.sampleAll(0.5, 'slerp', out, 0, 4);
    expect([...out]).toEqual([...slerpFlat(new Float64Array(4), 0, a, 0, b, 0, 0.5)]);
    expect(Math.hypot(...out)).toBeCloseTo(1, 15);
  });

  it('writes only its tracks’ slots of the caller’s buffer', () => {
    const tracks = [createTrack([0, 1], [0, 0, 0, 1, 2, 3], 3), createTrack([0], [5, 6, 7], 3)];
    const bank = new TrackBank(tracks, 3);
    const buffer = new Float64Array(10).fill(-1);
    bank.sampleAll(0.5, 'linear', buffer, 2, 4);
    expect([...buffer]).toEqual([-1, -1, 0.5, 1, 1.5, -1, 5, 6, 7, -1]);
  });

  it('rejects tracks of another stride and bad modes', () => {
    const track = createTrack([0, 1], [0, 0, 0, 1, 2, 3], 3);
    expect(() => new TrackBank([track], 4)).toThrow(RangeError);
    const bank = new TrackBank([track], 3);
    expect(() => bank.sampleAll(0.5, 'slerp', new Float64Array(3), 0, 3)).toThrow(RangeError);
    expect(() =>
      bank.sampleAll(0.5, 'cubic' as InterpolationMode, new Float64Array(3), 0, 3),
    ).toThrow(TypeError);
  });
});
