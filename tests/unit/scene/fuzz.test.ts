// Fuzzing both scene loaders with hostile documents: parseScene (our JSON) and
// importLegacyScene (the CS 4621 modeler's YAML). Each property runs 10 000
// inputs built from the real files (scenes/*.json; tests/fixtures/legacy and,
// when present, ../shared/fixtures/cs4621) or from random scenes, then mutated
// in the tree (fields dropped, duplicated, retyped, renamed, numbers swapped
// for strings, NaN, 1e308, 2^53; nodes nested past the depth limit; anchors,
// aliases and alias bombs) and in the text (truncated, characters inserted,
// ranges deleted or duplicated, tabs). See fuzz-tree.ts, fuzz-text.ts,
// fuzz-json.ts and fuzz-yaml.ts.
//
// What must hold for every input:
// - the loader returns or throws a SceneFormatError, and that error is a
//   deliberate rejection: both loaders turn any stray exception into a
//   SceneFormatError as a last resort, so a `cause` other than JSON.parse's
//   SyntaxError means a TypeError or a stack overflow was caught there — a bug;
// - at most 50 warnings and a count line, all strings;
// - a returned scene is valid: serializeScene writes it, parseScene reads it
//   back deep-equal and without a single repair, and every node's first key is
//   at frame 0 and carries every channel of the node.
// Inputs are bounded in size so none should take more than a second; the
// slowest time per loader is logged, not asserted (the per-test timeout is the
// guard against a hang).
//
// The seed is fixed so a failure reproduces; fast-check prints it with the
// shrunk recipe. FUZZ_SEED and FUZZ_RUNS override seed and run count when
// hunting (e.g. `FUZZ_SEED=7 FUZZ_RUNS=100000 npx vitest run tests/unit/scene/fuzz.test.ts`).

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parse as parseYaml } from 'yaml';
import {
  importLegacyScene,
  nodeChannels,
  parseScene,
  type Scene,
  SceneFormatError,
  serializeScene,
  type WarningHandler,
  walkNodes,
} from '../../../src/scene/index.ts';
import { buildJsonInput, jsonRecipeArb, type Sample } from './fuzz-json.ts';
import { fromJs } from './fuzz-tree.ts';
import { buildYamlInput, yamlRecipeArb } from './fuzz-yaml.ts';
import { REPO, SCENES_DIR } from './io-helpers.ts';

const SEED = Number(process.env.FUZZ_SEED ?? 4621);
const RUNS = Number(process.env.FUZZ_RUNS ?? 10_000);
/**
 * Per-test timeout. 10 000 YAML imports take 20–30 s on an idle 2-core machine
 * and twice that when it is busy, so the configured 60 s would make the legacy
 * property flaky; a run that is slower still means some input has become
 * expensive. Stretched for a longer hunt (FUZZ_RUNS).
 */
const TIMEOUT = Math.max(120_000, RUNS * 12);

/** Most warnings a loader reports one by one, plus the "…and N more" line. */
const MAX_WARNING_CALLS = 51;

function textFiles(dir: string, extension: string): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir, { recursive: true, encoding: 'utf8' })
    .filter((file) => file.endsWith(extension))
    .sort()
    .map((file) => readFileSync(join(dir, file), 'utf8'));
}

// The samples, and a file using every format-v2 field (curves, rotationMode, a model and its asset).
const jsonSamples: Sample[] = [
  ...readdirSync(SCENES_DIR)
    .filter((file) => file.endsWith('.json') && file !== 'scene.schema.json')
    .sort()
    .map((file) => readFileSync(join(SCENES_DIR, file), 'utf8')),
  ...textFiles(resolve(REPO, 'tests/fixtures/v2'), '.json'),
].map((text) => ({ text, tree: fromJs(JSON.parse(text)) }));

const legacySamples: Sample[] = [
  ...textFiles(resolve(REPO, 'tests/fixtures/legacy'), '.txt'),
  ...textFiles(resolve(REPO, '../shared/fixtures/cs4621'), '.txt'),
].map((text) => ({ text, tree: fromJs(parseYaml(text, { schema: 'core', uniqueKeys: false })) }));

class Stats {
  runs = 0;
  accepted = 0;
  slowestMs = 0;
  /** Length of the slowest input's text; undefined for an object input. */
  slowestSize: number | undefined;
  readonly rejections = new Set<string>();

  note(ms: number, size: number | undefined): void {
    this.runs += 1;
    if (ms > this.slowestMs) {
      this.slowestMs = ms;
      this.slowestSize = size;
    }
  }

  report(loader: string, samples: number): string {
    const what =
      this.slowestSize === undefined
        ? 'an object input'
        : `a ${this.slowestSize.toLocaleString('en-US')}-character input`;
    return (
      `[fuzz] ${loader}: ${this.runs} inputs from ${samples} sample files and random scenes, ` +
      `${this.accepted} accepted, ${this.rejections.size} kinds of rejection; ` +
      `slowest ${this.slowestMs.toFixed(1)} ms (${what})`
    );
  }
}

/** Throws (failing the property) unless `ok`; plain code, as expect() is slow in a 10 000-run loop. */
function ensure(ok: boolean, message: () => string, cause?: unknown): void {
  if (!ok) throw new Error(message(), { cause });
}

/** A rejection the loader meant: a SceneFormatError it built, not a crash it caught. */
function expectDeliberateRejection(error: unknown, stats: Stats): void {
  if (!(error instanceof SceneFormatError)) throw error;
  const { cause, problems } = error;
  const jsonSyntax =
    cause instanceof SyntaxError && problems[0]?.message.startsWith('malformed JSON');
  ensure(
    cause === undefined || jsonSyntax,
    () => `a stray exception surfaced as a SceneFormatError: ${error.message}`,
    cause,
  );
  ensure(
    problems.length > 0 &&
      problems.every(
        (p) => typeof p.path === 'string' && typeof p.message === 'string' && p.message !== '',
      ),
    () => `malformed problem list: ${JSON.stringify(problems).slice(0, 500)}`,
  );
  const unplaced = problems.find(
    (p) =>
      /^malformed (JSON|YAML)/.test(p.message) &&
      !/^malformed \w+ at line \d+, column \d+/.test(p.message),
  );
  ensure(unplaced === undefined, () => `a syntax error without its place: ${unplaced?.message}`);
  // Values and places vary; the rest of the first message says which rule rejected the input.
  const rule = problems[0].message
    .replace(/^(malformed \w+).*$/s, '$1')
    .replace(/, got .*$|"[^"]*"|\d+/gs, '_');
  stats.rejections.add(rule.slice(0, 60));
}

/** A scene a loader returned is one the editor can save and read back unchanged. */
function expectValidScene(scene: Scene): void {
  const text = serializeScene(scene);
  const repairs: string[] = [];
  const again = parseScene(text, { onWarning: (w) => repairs.push(w) });
  expect(again).toStrictEqual(scene);
  ensure(repairs.length === 0, () => `reading a saved result back repaired it: ${repairs}`);
  for (const node of walkNodes(scene)) {
    const first = node.keys[0];
    ensure(Object.is(first?.frame, 0), () => `${node.id}: the first key is not at frame 0`);
    for (const channel of nodeChannels(node)) {
      ensure(first[channel] !== undefined, () => `${node.id}: the frame-0 key lacks ${channel}`);
    }
  }
}

/** Runs one input through `load` and checks the outcome; returns the scene when accepted. */
function check(
  stats: Stats,
  size: number | undefined,
  load: (onWarning: WarningHandler) => Scene,
): Scene | undefined {
  const warnings: unknown[] = [];
  let scene: Scene | undefined;
  let error: unknown;
  const start = performance.now();
  try {
    scene = load((w) => warnings.push(w));
  } catch (caught) {
    error = caught;
  }
  stats.note(performance.now() - start, size);
  ensure(
    warnings.length <= MAX_WARNING_CALLS && warnings.every((w) => typeof w === 'string'),
    () => `${warnings.length} warnings: ${String(warnings.slice(0, 3))}…`,
  );
  if (scene === undefined) expectDeliberateRejection(error, stats);
  else {
    stats.accepted += 1;
    expectValidScene(scene);
  }
  return scene;
}

/** Accepted scenes using each format-v2 field, so the fuzzer is seen to reach them. */
class V2Coverage {
  curves = 0;
  rotationMode = 0;
  models = 0;
  assets = 0;

  note(scene: Scene): void {
    const nodes = walkNodes(scene);
    if (nodes.some((n) => n.keys.some((k) => k.curves !== undefined))) this.curves += 1;
    if (nodes.some((n) => n.rotationMode !== undefined)) this.rotationMode += 1;
    if (nodes.some((n) => n.type === 'mesh' && n.primitive.kind === 'model')) this.models += 1;
    if (scene.assets !== undefined) this.assets += 1;
  }
}

describe('fuzzing the scene loaders', () => {
  it(
    `parseScene: ${RUNS} mutated and generated documents`,
    () => {
      expect(jsonSamples.length).toBeGreaterThanOrEqual(4);
      const stats = new Stats();
      const v2 = new V2Coverage();
      fc.assert(
        fc.property(jsonRecipeArb, (recipe) => {
          const input = buildJsonInput(recipe, jsonSamples);
          const size = typeof input === 'string' ? input.length : undefined;
          const scene = check(stats, size, (onWarning) => parseScene(input, { onWarning }));
          if (scene !== undefined) v2.note(scene);
        }),
        { seed: SEED, numRuns: RUNS },
      );
      console.info(stats.report('parseScene', jsonSamples.length));
      console.info(
        `[fuzz] parseScene accepted with v2 fields: ${v2.curves} with curves, ` +
          `${v2.rotationMode} with a rotationMode, ${v2.models} with a model mesh, ${v2.assets} with assets`,
      );
      // The v2 fields are reached in accepted documents, not only rejected ones.
      for (const count of [v2.curves, v2.rotationMode, v2.models, v2.assets]) {
        expect(count).toBeGreaterThan(RUNS / 200);
      }
      // Both outcomes are exercised, so the round-trip checks are not vacuous.
      expect(stats.accepted).toBeGreaterThan(RUNS / 20);
      expect(stats.runs - stats.accepted).toBeGreaterThan(RUNS / 2);
    },
    TIMEOUT,
  );

  it(
    `importLegacyScene: ${RUNS} mutated and generated documents`,
    () => {
      expect(legacySamples.length).toBeGreaterThanOrEqual(5);
      const stats = new Stats();
      fc.assert(
        fc.property(yamlRecipeArb, (recipe) => {
          const text = buildYamlInput(recipe, legacySamples);
          const name = recipe.name ?? undefined;
          check(stats, text.length, (onWarning) => importLegacyScene(text, { name, onWarning }));
        }),
        { seed: SEED, numRuns: RUNS },
      );
      console.info(stats.report('importLegacyScene', legacySamples.length));
      expect(stats.accepted).toBeGreaterThan(RUNS / 20);
      expect(stats.runs - stats.accepted).toBeGreaterThan(RUNS / 20);
    },
    TIMEOUT,
  );
});
