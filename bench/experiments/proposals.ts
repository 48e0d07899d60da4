// Sizing experiments for the optimisations proposed in bench/README.md; NOT
// part of `npm run bench`. Run: `npx tsx bench/experiments/proposals.ts`.
//
// Each prototype is a bench-local, stripped-down sampler (stride fixed, no
// argument checks, times inside the track's range only) written next to a
// CONTROL that has exactly the same surrounding code and today's algorithm,
// so the ratio prototype ÷ control isolates the proposed change. The real
// sampleTrack and three.js are measured alongside for orientation. Values are
// checked against sampleTrack before anything is timed.
//
// A. Random access at large K: replace the pure binary search by
//    (1) one interpolation probe (free for evenly spaced keys, e.g. a key on
//        every frame) with a binary-search fallback, or
//    (2) a bucket index built once per track (Int32Array, one entry per key):
//        O(1) expected for any spacing.
// B. Slerp: keep what depends only on the interval (the angle θ and two
//    scale factors: atan2 + 3 sqrt) for the last interval (keyed by its
//    index, not by comparing the 8 key values as sampleTrack's slerpCache
//    does), or for every interval (3 numbers per key, computed once on load),
//    against recomputing it on every sample.
// C. Catmull-Rom: sampleTrack's generic entry (mode dispatch, any stride,
//    any NumberBuffer) against a mode- and stride-specialised sampler with
//    the same cursor logic and the same arithmetic.

import {
  type Interpolant,
  InterpolateLinear,
  InterpolateSmooth,
  QuaternionKeyframeTrack,
  VectorKeyframeTrack,
} from 'three';
import { bracket, createTrack, sampleTrack, type Track } from '../../src/anim/index.ts';
import { quatTrackData, randomTimes, seededRandom, vec3TrackData } from '../data.ts';
import { fmt, fmtRange, formatTable, type Iteration, measurePair } from '../harness.ts';

const N = 1000;
const OPTIONS = { work: N, rounds: 8, timeMs: 80, minIterations: 20, warmupMs: 60 } as const;
const sink = { value: 0 };

// ---------------------------------------------------------------- A. random access

/** Keys at irregular integer frames (gaps 1–10), the same values as vec3TrackData. */
function irregular(keyCount: number): { times: Float64Array; values: Float64Array } {
  const data = vec3TrackData(keyCount, 11);
  const random = seededRandom(5);
  let frame = 0;
  for (let i = 0; i < keyCount; i++) {
    data.times[i] = frame;
    frame += 1 + Math.floor(random() * 10);
  }
  return data;
}

/** Interval index i with times[i] ≤ t < times[i + 1], for times[0] ≤ t < times[last]. */
type Locate = (times: Float64Array, t: number) => number;

const locateBinary: Locate = (times, t) => bracket(times, t);

/** One interpolation probe, its neighbours, else the binary search of today. */
const locateGuess: Locate = (times, t) => {
  const last = times.length - 1;
  const t0 = times[0];
  let g = (((t - t0) / (times[last] - t0)) * last) | 0;
  if (g >= last) g = last - 1;
  if (times[g] <= t) {
    if (t < times[g + 1]) return g;
    if (g + 2 <= last && t < times[g + 2]) return g + 1;
  } else if (g > 0 && times[g - 1] <= t) return g - 1;
  return bracket(times, t);
};

/** Bucket index: bucketStart[b] = interval holding the start of bucket b (K buckets). */
function bucketLocate(times: Float64Array): Locate {
  const last = times.length - 1;
  const t0 = times[0];
  const buckets = last;
  const width = (times[last] - t0) / buckets;
  const inv = 1 / width;
  const start = new Int32Array(buckets + 1);
  for (let b = 0; b <= buckets; b++) start[b] = Math.min(last - 1, bracket(times, t0 + b * width));
  return (ts, t) => {
    let b = ((t - t0) * inv) | 0;
    if (b >= buckets) b = buckets - 1;
    let i = start[b];
    while (i > 0 && ts[i] > t) i--; // rounding of the bucket bounds
    if (start[b + 1] - i > 8) return bracket(ts, t); // a crowded bucket: fall back
    while (i + 1 < last && ts[i + 1] <= t) i++;
    return i;
  };
}

/** The stripped-down linear stride-3 sampler the three locators share. */
function linearRandom(track: Track, locate: Locate, times: Float64Array): Iteration {
  const { times: ts, values } = track;
  const out = new Float64Array(3);
  const mask = times.length - 1;
  let next = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < N; n++) {
      const t = times[next];
      next = (next + 1) & mask;
      const i = locate(ts, t);
      const t0 = ts[i];
      const u = (t - t0) / (ts[i + 1] - t0);
      const o = i * 3;
      for (let k = 0; k < 3; k++) {
        const v1 = values[o + k];
        out[k] = v1 + (values[o + 3 + k] - v1) * u;
      }
      acc += out[0] + out[1] + out[2];
    }
    sink.value += acc;
  };
}

function sampleTrackRandom(track: Track, times: Float64Array): Iteration {
  const out = new Float64Array(3);
  const mask = times.length - 1;
  let next = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < N; n++) {
      const r = sampleTrack(track, times[next], 'linear', out);
      next = (next + 1) & mask;
      acc += r[0] + r[1] + r[2];
    }
    sink.value += acc;
  };
}

function checkLocate(name: string, locate: Locate, times: Float64Array, probes: Float64Array) {
  for (const t of probes) {
    if (locate(times, t) !== bracket(times, t)) throw new Error(`${name} disagrees at t = ${t}`);
  }
}

function randomAccess(): void {
  console.log('\n## A. Random access (vec3 linear, random times): locating the interval\n');
  const rows: string[][] = [];
  for (const spacing of ['even', 'irregular'] as const) {
    const small = spacing === 'even' ? vec3TrackData(10, 11) : irregular(10);
    const large = spacing === 'even' ? vec3TrackData(100_000, 11) : irregular(100_000);
    const variants: [string, (times: Float64Array) => Locate][] = [
      ['binary search (control, today)', () => locateBinary],
      ['interpolation probe + binary', () => locateGuess],
      ['bucket index', bucketLocate],
    ];
    const smallTrack = createTrack(small.times, small.values, 3);
    const largeTrack = createTrack(large.times, large.values, 3);
    const smallTimes = randomTimes(1 << 16, small.times[small.times.length - 1], 21);
    const largeTimes = randomTimes(1 << 16, large.times[large.times.length - 1], 22);
    const st = measurePair(
      sampleTrackRandom(largeTrack, largeTimes),
      sampleTrackRandom(smallTrack, smallTimes),
      { ...OPTIONS, clock: 'wall' },
    );
    rows.push([
      spacing,
      'sampleTrack (reference)',
      fmt(st.threeNs),
      fmt(st.oursNs),
      fmt(st.ratio),
      fmtRange(st),
    ]);
    for (const [name, make] of variants) {
      const ls = make(small.times);
      const ll = make(large.times);
      checkLocate(name, ls, small.times, smallTimes);
      checkLocate(name, ll, large.times, largeTimes);
      const r = measurePair(
        linearRandom(largeTrack, ll, largeTimes),
        linearRandom(smallTrack, ls, smallTimes),
        { ...OPTIONS, clock: 'wall' },
      );
      rows.push([spacing, name, fmt(r.threeNs), fmt(r.oursNs), fmt(r.ratio), fmtRange(r)]);
    }
  }
  console.log(
    formatTable(
      [
        'key spacing',
        'locator',
        'K=10 ns/sample',
        'K=100,000 ns/sample',
        'K=100k ÷ K=10',
        'rounds range',
      ],
      rows,
    ),
  );
}

// ---------------------------------------------------------------- B. slerp

/** Numbers kept per interval: θ (rad), c0 = |b| / |a∧b|, c1 = ±|a| / |a∧b| (see src/anim/slerp.ts). */
const PREP = 3;

/** The interval-only part of slerp for keys i, i + 1 of `v` (stride 4) into prep[at ..]. */
function prepare(v: Float64Array, i: number, prep: Float64Array, at: number): void {
  const o = i * 4;
  const ax = v[o];
  const ay = v[o + 1];
  const az = v[o + 2];
  const aw = v[o + 3];
  const bx = v[o + 4];
  const by = v[o + 5];
  const bz = v[o + 6];
  const bw = v[o + 7];
  const dot = ax * bx + ay * by + az * bz + aw * bw;
  const wxy = ax * by - ay * bx;
  const wxz = ax * bz - az * bx;
  const wxw = ax * bw - aw * bx;
  const wyz = ay * bz - az * by;
  const wyw = ay * bw - aw * by;
  const wzw = az * bw - aw * bz;
  const wedge = Math.sqrt(wxy * wxy + wxz * wxz + wxw * wxw + wyz * wyz + wyw * wyw + wzw * wzw);
  const na = Math.sqrt(ax * ax + ay * ay + az * az + aw * aw);
  const nb = Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
  const sign = dot < 0 ? -1 : 1;
  if (wedge === 0) {
    prep[at] = 0;
    prep[at + 1] = 1 / na;
    prep[at + 2] = 0;
    return;
  }
  prep[at] = Math.atan2(wedge, Math.abs(dot));
  prep[at + 1] = nb / wedge;
  prep[at + 2] = (sign * na) / wedge;
}

/** The t-dependent part: out = s0·a + s1·b. (θ = 0 stores c0 = 1/|a|, c1 = 0: â.) */
function apply(
  v: Float64Array,
  i: number,
  prep: Float64Array,
  at: number,
  u: number,
  out: Float64Array,
) {
  const theta = prep[at];
  const s0 = theta === 0 ? prep[at + 1] : Math.sin((1 - u) * theta) * prep[at + 1];
  const s1 = theta === 0 ? 0 : Math.sin(u * theta) * prep[at + 2];
  const o = i * 4;
  out[0] = s0 * v[o] + s1 * v[o + 4];
  out[1] = s0 * v[o + 1] + s1 * v[o + 5];
  out[2] = s0 * v[o + 2] + s1 * v[o + 6];
  out[3] = s0 * v[o + 3] + s1 * v[o + 7];
}

type SlerpVariant =
  | 'every sample (control, today)'
  | 'last interval cached'
  | 'all intervals on load';

/** A stripped-down slerp sampler with a cursor (like sampleTrack) and one of three preparation policies. */
function slerpSampler(track: Track, variant: SlerpVariant): (t: number, out: Float64Array) => void {
  const { times, values } = track;
  const last = times.length - 1;
  const all = new Float64Array(variant === 'all intervals on load' ? last * PREP : 0);
  for (let i = 0; i < all.length / PREP; i++) prepare(values, i, all, i * PREP);
  const one = new Float64Array(PREP);
  let cursor = 0;
  let prepared = -1;
  return (t, out) => {
    let i = cursor;
    if (!(times[i] <= t && t < times[i + 1])) {
      i = i + 1 < last && times[i + 1] <= t && t < times[i + 2] ? i + 1 : bracket(times, t);
      cursor = i;
    }
    const t0 = times[i];
    const u = (t - t0) / (times[i + 1] - t0);
    if (variant === 'all intervals on load') {
      apply(values, i, all, i * PREP, u, out);
      return;
    }
    if (variant === 'every sample (control, today)' || prepared !== i) {
      prepare(values, i, one, 0);
      prepared = i;
    }
    apply(values, i, one, 0, u, out);
  };
}

function loop(
  sample: (t: number) => ArrayLike<number>,
  access: 'sequential' | 'random',
  end: number,
  times: Float64Array,
): Iteration {
  const mask = times.length - 1;
  let next = 0;
  let t = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < N; n++) {
      if (access === 'sequential') {
        t += 0.3;
        if (t >= end) t -= end;
      } else {
        t = times[next];
        next = (next + 1) & mask;
      }
      const r = sample(t);
      acc += r[0] + r[1] + r[2] + r[3];
    }
    sink.value += acc;
  };
}

function slerpExperiment(): void {
  console.log('\n## B. Slerp: when to compute the interval-only part (θ, scale factors)\n');
  const variants: SlerpVariant[] = [
    'every sample (control, today)',
    'last interval cached',
    'all intervals on load',
  ];
  const rows: string[][] = [];
  for (const keyCount of [10, 1000]) {
    const data = quatTrackData(keyCount, 7);
    const end = keyCount - 1;
    const times = randomTimes(1 << 16, end, 31);
    // Agreement with sampleTrack, on the times the random loop uses.
    const reference = createTrack(data.times, data.values, 4);
    const want = new Float64Array(4);
    const got = new Float64Array(4);
    for (const variant of variants) {
      const s = slerpSampler(createTrack(data.times, data.values, 4), variant);
      let worst = 0;
      for (let j = 0; j < 5000; j++) {
        sampleTrack(reference, times[j], 'slerp', want);
        s(times[j], got);
        for (let k = 0; k < 4; k++) worst = Math.max(worst, Math.abs(want[k] - got[k]));
      }
      if (worst > 1e-14) throw new Error(`${variant}: differs from sampleTrack by ${worst}`);
    }
    for (const access of ['sequential', 'random'] as const) {
      const threeTrack = new QuaternionKeyframeTrack(
        '.quaternion',
        data.times,
        data.values,
        InterpolateLinear,
      );
      const interpolant = (
        threeTrack as unknown as { createInterpolant(): Interpolant }
      ).createInterpolant();
      const ours = createTrack(data.times, data.values, 4);
      const oursOut = new Float64Array(4);
      const three = loop((t) => interpolant.evaluate(t), access, end, times);
      const today = measurePair(
        loop((t) => sampleTrack(ours, t, 'slerp', oursOut), access, end, times),
        three,
        {
          ...OPTIONS,
          clock: 'wall',
        },
      );
      rows.push([
        String(keyCount),
        access,
        'sampleTrack (reference)',
        fmt(today.oursNs),
        fmt(today.threeNs),
        fmt(today.ratio),
        fmtRange(today),
      ]);
      for (const variant of variants) {
        const s = slerpSampler(createTrack(data.times, data.values, 4), variant);
        const out = new Float64Array(4);
        const r = measurePair(
          loop(
            (t) => {
              s(t, out);
              return out;
            },
            access,
            end,
            times,
          ),
          three,
          { ...OPTIONS, clock: 'wall' },
        );
        rows.push([
          String(keyCount),
          access,
          variant,
          fmt(r.oursNs),
          fmt(r.threeNs),
          fmt(r.ratio),
          fmtRange(r),
        ]);
      }
    }
  }
  console.log(
    formatTable(
      [
        'K',
        'access',
        'variant',
        'variant ns/sample',
        'three.js ns/sample',
        'variant ÷ three',
        'rounds range',
      ],
      rows,
    ),
  );
}

// ---------------------------------------------------------------- C. Catmull-Rom

/** Catmull-Rom weights and cursor exactly as sampleTrack; `unrolled` fixes stride 3. */
function catmullRomSampler(
  track: Track,
  unrolled: boolean,
): (t: number, out: Float64Array) => void {
  const { times, values, stride } = track;
  const last = times.length - 1;
  let cursor = 0;
  return (t, out) => {
    let i = cursor;
    if (!(times[i] <= t && t < times[i + 1])) {
      i = i + 1 < last && times[i + 1] <= t && t < times[i + 2] ? i + 1 : bracket(times, t);
      cursor = i;
    }
    const t0 = times[i];
    const u = (t - t0) / (times[i + 1] - t0);
    const u2 = u * u;
    const u3 = u2 * u;
    const v = 1 - u;
    const w0 = -0.5 * u * v * v;
    const w1 = 1 - 2.5 * u2 + 1.5 * u3;
    const w2 = 0.5 * (u + 4 * u2 - 3 * u3);
    const w3 = -0.5 * u2 * v;
    const o1 = i * stride;
    const o2 = o1 + stride;
    const o0 = i === 0 ? o1 : o1 - stride;
    const o3 = i + 1 === last ? o2 : o2 + stride;
    if (unrolled) {
      out[0] = w0 * values[o0] + w1 * values[o1] + w2 * values[o2] + w3 * values[o3];
      out[1] =
        w0 * values[o0 + 1] + w1 * values[o1 + 1] + w2 * values[o2 + 1] + w3 * values[o3 + 1];
      out[2] =
        w0 * values[o0 + 2] + w1 * values[o1 + 2] + w2 * values[o2 + 2] + w3 * values[o3 + 2];
      return;
    }
    for (let k = 0; k < stride; k++) {
      out[k] =
        w0 * values[o0 + k] + w1 * values[o1 + k] + w2 * values[o2 + k] + w3 * values[o3 + k];
    }
  };
}

function catmullRomExperiment(): void {
  console.log('\n## C. Catmull-Rom (vec3): generic sampleTrack entry vs a specialised sampler\n');
  const rows: string[][] = [];
  for (const keyCount of [10, 1000]) {
    const data = vec3TrackData(keyCount, 11);
    const end = keyCount - 1;
    const times = randomTimes(1 << 16, end, 41);
    const reference = createTrack(data.times, data.values, 3);
    const want = new Float64Array(3);
    const got = new Float64Array(3);
    for (const unrolled of [false, true]) {
      const s = catmullRomSampler(createTrack(data.times, data.values, 3), unrolled);
      for (let j = 0; j < 5000; j++) {
        sampleTrack(reference, times[j], 'catmull-rom', want);
        s(times[j], got);
        for (let k = 0; k < 3; k++) {
          if (want[k] !== got[k])
            throw new Error(`catmull-rom prototype differs at t = ${times[j]}`);
        }
      }
    }
    for (const access of ['sequential', 'random'] as const) {
      const threeTrack = new VectorKeyframeTrack(
        '.position',
        data.times,
        data.values,
        InterpolateSmooth,
      );
      const interpolant = (
        threeTrack as unknown as { createInterpolant(): Interpolant }
      ).createInterpolant();
      const three = loop3((t) => interpolant.evaluate(t), access, end, times);
      const ours = createTrack(data.times, data.values, 3);
      const oursOut = new Float64Array(3);
      const variants: [string, Iteration][] = [
        [
          'sampleTrack (today)',
          loop3((t) => sampleTrack(ours, t, 'catmull-rom', oursOut), access, end, times),
        ],
      ];
      for (const unrolled of [false, true]) {
        const s = catmullRomSampler(createTrack(data.times, data.values, 3), unrolled);
        const out = new Float64Array(3);
        variants.push([
          unrolled ? 'specialised, stride 3 unrolled' : 'specialised, stride loop',
          loop3(
            (t) => {
              s(t, out);
              return out;
            },
            access,
            end,
            times,
          ),
        ]);
      }
      for (const [name, iteration] of variants) {
        const r = measurePair(iteration, three, { ...OPTIONS, clock: 'wall' });
        rows.push([
          String(keyCount),
          access,
          name,
          fmt(r.oursNs),
          fmt(r.threeNs),
          fmt(r.ratio),
          fmtRange(r),
        ]);
      }
    }
  }
  console.log(
    formatTable(
      [
        'K',
        'access',
        'variant',
        'variant ns/sample',
        'three.js ns/sample',
        'variant ÷ three',
        'rounds range',
      ],
      rows,
    ),
  );
}

function loop3(
  sample: (t: number) => ArrayLike<number>,
  access: 'sequential' | 'random',
  end: number,
  times: Float64Array,
): Iteration {
  const mask = times.length - 1;
  let next = 0;
  let t = 0;
  return () => {
    let acc = 0;
    for (let n = 0; n < N; n++) {
      if (access === 'sequential') {
        t += 0.3;
        if (t >= end) t -= end;
      } else {
        t = times[next];
        next = (next + 1) & mask;
      }
      const r = sample(t);
      acc += r[0] + r[1] + r[2];
    }
    sink.value += acc;
  };
}

randomAccess();
slerpExperiment();
catmullRomExperiment();
console.log(`\n(sink ${sink.value.toExponential(3)})`);
