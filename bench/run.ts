// `npm run bench`: our interpolation and scene sampler against three.js's
// animation system, side by side in one run on identical data. Prints ratios
// (ours ÷ three.js) and PASS / MISS per target; always exits 0 (it is a
// report, not a test). `npm run bench -- --quick` for a shorter, noisier run.
// See bench/README.md for what is measured and how to read it.

import os from 'node:os';
import { REVISION } from 'three';
import { serializeScene } from '../src/scene/index.ts';
import { generateScene } from './data.ts';
import { gltfTable, measureExport, measureImport } from './gltf.ts';
import { fmt, fmtRange, formatTable, type MeasureOptions, measurePair } from './harness.ts';
import { loaders, loadSink } from './load.ts';
import { STEPS_PER_ITERATION, scenePlayers, sceneSink } from './scene.ts';
import {
  checkAgreement,
  KEY_COUNTS,
  PLAYBACK_STEP,
  SAMPLES_PER_ITERATION,
  sink,
  TRACK_KINDS,
  type TrackCase,
  type TrackKind,
  trackCases,
} from './tracks.ts';

const quick = process.argv.includes('--quick');
const scaleTime = quick ? 0.3 : 1;

const TRACK_OPTIONS: MeasureOptions = {
  work: SAMPLES_PER_ITERATION,
  rounds: quick ? 3 : 8,
  timeMs: 80 * scaleTime,
  minIterations: 20,
  warmupMs: 100 * scaleTime,
  clock: 'wall',
};
const SCENE_OPTIONS: MeasureOptions = {
  work: STEPS_PER_ITERATION,
  rounds: quick ? 3 : 8,
  timeMs: 300 * scaleTime,
  minIterations: 20,
  warmupMs: 300 * scaleTime,
  clock: 'wall',
};
const LOAD_OPTIONS: MeasureOptions = {
  work: 1,
  rounds: quick ? 2 : 3,
  timeMs: 1000 * scaleTime,
  minIterations: 3,
  warmupMs: 0,
  clock: 'cpu',
};

/** Scene size: 100 groups × (1 + 9 meshes) = 1000 nodes below the root, 100 keys per channel. */
const SCENE_GROUPS = 100;
const SCENE_MESHES_PER_GROUP = 9;
const SCENE_KEYS = 100;
const SCENE_KEY_STEP_FRAMES = 3;

interface Target {
  label: string;
  measured: number;
  limit: number;
}

const targets: Target[] = [];
const sanityFailures: string[] = [];

function target(label: string, measured: number, limit: number): string[] {
  targets.push({ label, measured, limit });
  return [`≤ ${fmt(limit)}`, measured <= limit ? 'PASS' : 'MISS'];
}

function progress(message: string): void {
  process.stderr.write(`  … ${message}\n`);
}

function section(title: string): void {
  console.log(`\n## ${title}\n`);
}

// ---------------------------------------------------------------- header

const started = performance.now();
const cpus = os.cpus();
console.log('# keyframe-editor benchmarks: ours vs three.js');
console.log(
  `machine: ${cpus[0]?.model ?? 'unknown CPU'}, ${cpus.length} cores, ` +
    `node ${process.version}, ${os.platform()} ${os.arch()}, three.js r${REVISION}, tinybench`,
);
const loadAverage = os
  .loadavg()
  .map((l) => l.toFixed(2))
  .join(' ');
console.log(
  `load average at start: ${loadAverage}${quick ? '   (--quick: fewer, shorter rounds)' : ''}`,
);
console.log(
  'Times: median over alternating rounds of tinybench p50 latencies. Ratio: median of the ' +
    'per-round ratios (rounds range = their min–max). Compare ratios, not absolute times.',
);

// ---------------------------------------------------------------- 1. per track

section('1. Per track: sampleTrack vs three.js Interpolant.evaluate');
console.log(
  `${SAMPLES_PER_ITERATION} samples per iteration; keys 1 frame apart; sequential = t += ${PLAYBACK_STEP} ` +
    'frame per sample, wrapping; random = a precomputed uniform sequence, the same for both.',
);
console.log(
  'catmull-rom vs three.js CubicInterpolant (InterpolateSmooth): different splines, cost only.',
);

for (const kind of ['vec3 linear', 'quat slerp'] as const) {
  const check = checkAgreement(kind);
  const verdict = check.ok ? 'OK' : 'FAIL';
  if (!check.ok) sanityFailures.push(`${kind} values disagree`);
  console.log(
    `sanity ${kind}: max |ours − three.js| = ${check.maxAbsDiff.toExponential(2)} ` +
      `(tolerance ${check.tolerance.toExponential(2)}, |values| ≤ ${fmt(check.maxAbs)}) ${verdict}`,
  );
}

progress('building tracks');
const cases = trackCases();
// Run every loop once before measuring anything, so each side is measured with
// the type feedback it has in an app that uses all three modes (polymorphic),
// whichever case happens to run first.
progress('pre-warming every case');
for (let pass = 0; pass < 30; pass++) {
  for (const c of cases) {
    c.ours();
    c.three();
  }
}

const trackRows: string[][] = [];
for (const c of cases as TrackCase[]) {
  progress(`${c.kind}, K = ${c.keyCount}, ${c.access}`);
  const r = measurePair(c.ours, c.three, TRACK_OPTIONS);
  trackRows.push([
    c.kind,
    c.keyCount.toLocaleString('en-US'),
    c.access,
    fmt(r.oursNs),
    fmt(r.threeNs),
    fmt(r.ratio),
    fmtRange(r),
    ...target(`${c.kind} K=${c.keyCount} ${c.access}: ours ÷ three.js`, r.ratio, 1),
  ]);
}
console.log();
console.log(
  formatTable(
    [
      'case',
      'K',
      'access',
      'ours ns/sample',
      'three.js ns/sample',
      'ours ÷ three',
      'rounds range',
      'target',
      'met?',
    ],
    trackRows,
  ),
);

console.log(
  '\nRandom-access scaling of our sampler, K = 100 000 against K = 10, measured as a pair ' +
    '(alternating rounds, like ours vs three.js):\n',
);
const scalingRows: string[][] = [];
const kMin = KEY_COUNTS[0];
const kMax = KEY_COUNTS[KEY_COUNTS.length - 1];
const randomCase = (kind: TrackKind, keyCount: number) =>
  cases.find((c) => c.kind === kind && c.keyCount === keyCount && c.access === 'random')!;
for (const kind of TRACK_KINDS) {
  progress(`${kind}, random, K = ${kMax} vs K = ${kMin}`);
  const r = measurePair(randomCase(kind, kMax).ours, randomCase(kind, kMin).ours, TRACK_OPTIONS);
  scalingRows.push([
    kind,
    fmt(r.threeNs),
    fmt(r.oursNs),
    fmt(r.ratio),
    fmtRange(r),
    ...target(`${kind} random: ours K=${kMax} ÷ ours K=${kMin}`, r.ratio, 3),
  ]);
}
console.log(
  formatTable(
    [
      'case',
      `ours K=${kMin} ns/sample`,
      `ours K=${kMax.toLocaleString('en-US')} ns/sample`,
      'ratio',
      'rounds range',
      'target',
      'met?',
    ],
    scalingRows,
  ),
);
console.log(
  `(sink ${sink.value.toExponential(3)}${Number.isFinite(sink.value) ? '' : ' NOT FINITE'})`,
);
if (!Number.isFinite(sink.value)) sanityFailures.push('per-track sink is not finite');

// ---------------------------------------------------------------- 2. whole scene

section('2. Whole scene: compileScene().sample() + apply vs AnimationMixer.update()');
progress('generating the scene');
const bench = generateScene(
  SCENE_GROUPS,
  SCENE_MESHES_PER_GROUP,
  SCENE_KEYS,
  SCENE_KEY_STEP_FRAMES,
  1234,
);
const players = scenePlayers(bench);
console.log(
  `${players.nodeCount} nodes (${SCENE_GROUPS} groups × ${SCENE_MESHES_PER_GROUP} meshes, nested up to ` +
    `${2 + Math.ceil(SCENE_MESHES_PER_GROUP / 3)} deep), ${SCENE_KEYS} keys per channel every ` +
    `${SCENE_KEY_STEP_FRAMES} frames at ${bench.scene.fps} fps, ${players.trackCount} three.js tracks; ` +
    `linear; 1/60 s per step, ${STEPS_PER_ITERATION} step(s) per iteration.`,
);
let worstPose = 0;
for (const timeSec of [0, 1.234, 4.2, 9.89])
  worstPose = Math.max(worstPose, players.maxPoseDiff(timeSec));
const poseOk = worstPose < 1e-4;
if (!poseOk) sanityFailures.push('scene poses disagree with AnimationMixer');
console.log(
  `sanity: max |ours − three.js| over all poses at 4 times = ${worstPose.toExponential(2)} ` +
    `(three.js keys are float32; tolerance 1e-4) ${poseOk ? 'OK' : 'FAIL'}`,
);
for (let i = 0; i < 200; i++) {
  players.oursWithApply();
  players.oursSampleOnly();
  players.three();
}
progress('scene: sample + apply vs mixer');
const withApply = measurePair(players.oursWithApply, players.three, SCENE_OPTIONS);
progress('scene: sample only vs mixer');
const sampleOnly = measurePair(players.oursSampleOnly, players.three, SCENE_OPTIONS);
const sceneRows: string[][] = [
  [
    'sample + apply to Object3Ds',
    fmt(withApply.oursNs / 1000),
    fmt(withApply.threeNs / 1000),
    fmt(withApply.ratio),
    fmtRange(withApply),
    ...target('scene: sample + apply ÷ AnimationMixer.update', withApply.ratio, 0.5),
  ],
  [
    'sample only (information)',
    fmt(sampleOnly.oursNs / 1000),
    fmt(sampleOnly.threeNs / 1000),
    fmt(sampleOnly.ratio),
    fmtRange(sampleOnly),
    '—',
    '—',
  ],
];
console.log();
console.log(
  formatTable(
    [
      'ours',
      'ours µs/frame',
      'mixer.update µs/frame',
      'ours ÷ three',
      'rounds range',
      'target',
      'met?',
    ],
    sceneRows,
  ),
);
console.log(
  `(sink ${sceneSink.value.toExponential(3)}${Number.isFinite(sceneSink.value) ? '' : ' NOT FINITE'})`,
);
if (!Number.isFinite(sceneSink.value)) sanityFailures.push('scene sink is not finite');

// ---------------------------------------------------------------- 3. loading

section('3. Loading: parseScene(text) vs JSON.parse(text), CPU time');
progress('serialising the scene');
const text = serializeScene(bench.scene);
console.log(
  `${players.nodeCount}-node × ${SCENE_KEYS}-key document from serializeScene: ` +
    `${(text.length / 1e6).toFixed(1)} MB of JSON text.`,
);
const load = loaders(text);
load.parseScene();
load.jsonParse();
progress('loading: parseScene vs JSON.parse');
const loadResult = measurePair(load.parseScene, load.jsonParse, LOAD_OPTIONS);
const loadRatio = loadResult.ratio;
console.log();
console.log(
  formatTable(
    ['case', 'parseScene ms', 'JSON.parse ms', 'ratio', 'rounds range', 'target', 'met?'],
    [
      [
        'load 1000 nodes × 100 keys',
        fmt(loadResult.oursNs / 1e6),
        fmt(loadResult.threeNs / 1e6),
        fmt(loadRatio),
        fmtRange(loadResult),
        ...target('load: parseScene ÷ JSON.parse', loadRatio, 5),
      ],
    ],
  ),
);
if (!Number.isFinite(loadSink.value)) sanityFailures.push('load sink is not finite');

// ---------------------------------------------------------------- 4. glTF (bench/gltf.ts)

section('4. glTF: exportGlb vs serializeScene, readGltfModel vs GLTFLoader.parse, CPU time');
progress('glTF export');
console.log(
  gltfTable(
    ['exportGlb', 'serializeScene'],
    await measureExport(bench.scene, quick ? 3 : 5),
    target,
  ),
);
progress('glTF import');
console.log();
console.log(
  gltfTable(
    ['readGltfModel', 'GLTFLoader.parse'],
    await measureImport(bench.scene, quick ? 3 : 5),
    target,
  ),
);

// ---------------------------------------------------------------- summary

section('Summary');
const met = targets.filter((t) => t.measured <= t.limit);
for (const t of targets) {
  if (t.measured > t.limit) {
    console.log(
      `MISS ${t.label}: ${fmt(t.measured)} > ${fmt(t.limit)} (${fmt(t.measured / t.limit)}× the limit)`,
    );
  }
}
console.log(
  `sanity checks: ${sanityFailures.length === 0 ? 'all OK' : `FAILED: ${sanityFailures.join('; ')}`}`,
);
console.log(`targets: ${met.length}/${targets.length} met`);
console.log(`(${((performance.now() - started) / 1000).toFixed(0)} s)`);
process.exitCode = 0;
