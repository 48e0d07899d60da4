// Reading and writing the JSON scene file (format "keyframe-editor-scene").
//
// parseScene runs, in order:
//   1. text checks: size limit (before JSON.parse), BOM, empty text, JSON
//      syntax errors reported with line and column;
//   2. the envelope: a top-level object whose `format` is ours and whose
//      `version` this code knows, so a newer file gets "made by a newer
//      version" rather than a pile of field errors;
//   3. an iterative walk of the node tree that bounds depth, node count and
//      rejects shared/cyclic objects BEFORE zod, whose recursive descent could
//      otherwise overflow the stack;
//   4. the zod schema (schema.ts), the structural source of truth;
//   5. rules JSON Schema cannot express: unique ids, key order, duplicate
//      frames, the frame-0 key (repaired), light-only channels (repaired),
//      curves a channel does not allow (dropped), model meshes without their
//      asset (placeholders), unused assets (dropped), unknown fields
//      (ignored, reported once).
// Every failure is a SceneFormatError listing `path: problem` lines; any other
// exception escaping these steps is converted into one.
//
// A file carrying embedded models (format v2 `assets`) may be longer than
// SCENE_LIMITS.maxTextLength by its models' base64 text, and only by that:
// step 1 lets such a text through only when it mentions "assets", and after
// parsing the rest of it is held to the plain limit.
//
// Steps 3 and 5 live in format-rules.ts (with format-curves.ts and
// format-assets.ts), locating a JSON syntax error the
// engine gives no position for in format-json-syntax.ts. See scenes/README.md
// for the format and what is repaired vs rejected.

import type { Asset, Scene, SceneNode, WarningHandler } from '../model/types.ts';
import { checkSceneTextSize } from './format-assets.ts';
import {
  asSceneFormatError,
  cappedWarnings,
  checkTextSize,
  describeValue,
  fail,
  formatPath,
  isRecord,
  SceneFormatError,
  type SceneFormatProblem,
} from './format-errors.ts';
import { jsonErrorOffset } from './format-json-syntax.ts';
import { checkSemantics, checkTreeShape } from './format-rules.ts';
import {
  SCENE_FORMAT,
  SCENE_FORMAT_VERSION,
  SCENE_LIMITS,
  SceneFileSchema,
  VECTOR_MESSAGE_PREFIX,
} from './schema.ts';

export { SceneFormatError, type SceneFormatProblem } from './format-errors.ts';
export { serializeScene } from './format-write.ts';

export interface SceneReadOptions {
  /** Receives a note for every repair or ignored field. */
  onWarning?: WarningHandler;
}

function valueAt(root: unknown, segments: readonly PropertyKey[]): unknown {
  let value = root;
  for (const seg of segments) {
    if (typeof value !== 'object' || value === null) return undefined;
    value = (value as Record<PropertyKey, unknown>)[seg];
  }
  return value;
}

function lineColumn(text: string, position: number): { line: number; column: number } {
  let line = 1;
  let lineStart = 0;
  const end = Math.min(position, text.length);
  for (let i = text.indexOf('\n'); i !== -1 && i < end; i = text.indexOf('\n', i + 1)) {
    line += 1;
    lineStart = i + 1;
  }
  return { line, column: end - lineStart + 1 };
}

function jsonSyntaxProblem(text: string, error: unknown): SceneFormatProblem {
  const raw = error instanceof Error ? error.message : String(error);
  let where: string;
  const byPosition = /at position (\d+)/.exec(raw);
  const byLine = /line (\d+) column (\d+)/.exec(raw);
  if (byLine) where = ` at line ${byLine[1]}, column ${byLine[2]}`;
  else {
    // Not every engine says where (V8's "Unexpected token" errors do not): then find it.
    const offset = byPosition ? Number(byPosition[1]) : jsonErrorOffset(text);
    const { line, column } = lineColumn(text, offset);
    where = ` at line ${line}, column ${column}${offset >= text.length ? ' (the end of the text)' : ''}`;
  }
  const reason = raw
    .replace(/^JSON\.parse: /, '')
    .replace(/ (in JSON )?at position \d+( \(line \d+ column \d+\))?/, '')
    .replace(/ at line \d+ column \d+ of the JSON data/, '')
    .slice(0, 200);
  const looksLegacy = /^\s*[A-Za-z_]+\s*:/.test(text.slice(0, 200));
  const hint = looksLegacy
    ? ' (this looks like YAML — an old CS 4621 modeler file? Import it with importLegacyScene)'
    : '';
  return { path: '', message: `malformed JSON${where}: ${reason}${hint}` };
}

/**
 * Longest text with embedded models: the plain limit plus the base64 of the
 * largest total of models, plus 1 MB for their keys and names.
 */
const MAX_TEXT_WITH_ASSETS =
  SCENE_LIMITS.maxTextLength + Math.ceil(SCENE_LIMITS.maxTotalAssetBytes / 3) * 4 + 1_000_000;

function checkTextLength(text: string): void {
  if (text.length <= SCENE_LIMITS.maxTextLength) return;
  // Without an embedded model the plain limit holds, and the text is refused unparsed.
  if (!text.includes('"assets"')) checkTextSize(text);
  checkTextSize(text, MAX_TEXT_WITH_ASSETS);
}

function parseJsonText(text: string): unknown {
  checkTextLength(text);
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  if (!/\S/.test(body)) fail('', 'the file is empty');
  try {
    return JSON.parse(body);
  } catch (error) {
    throw new SceneFormatError([jsonSyntaxProblem(body, error)], { cause: error });
  }
}

// ---------------------------------------------------------------- 2. envelope

function checkEnvelope(raw: unknown): asserts raw is Record<string, unknown> {
  if (!isRecord(raw)) {
    fail('', `expected a JSON object at the top level, got ${describeValue(raw)}`);
  }
  const { format, version } = raw;
  if (format !== SCENE_FORMAT) {
    fail(
      'format',
      format === undefined
        ? `missing; a scene file has "format": "${SCENE_FORMAT}"`
        : `unknown format ${describeValue(format)}; expected "${SCENE_FORMAT}"`,
    );
  }
  if (version === undefined) fail('version', `missing; expected ${SCENE_FORMAT_VERSION}`);
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    fail('version', `expected a positive integer, got ${describeValue(version)}`);
  }
  if (version > SCENE_FORMAT_VERSION) {
    fail(
      'version',
      `this file was made by a newer version of the editor (format version ${version}; ` +
        `this one reads up to version ${SCENE_FORMAT_VERSION}). Update the editor to open it.`,
    );
  }
}

// ---------------------------------------------------------------- 4. schema

interface ZodIssueLike {
  code: string;
  input?: unknown;
  expected?: string;
  minimum?: number | bigint;
  maximum?: number | bigint;
  inclusive?: boolean;
  origin?: string;
  values?: readonly unknown[];
  options?: readonly unknown[];
  discriminator?: string;
  path?: readonly PropertyKey[];
  /** invalid_key: what is wrong with the key itself. */
  issues?: readonly { message?: string }[];
}

const DISCRIMINATED: Record<string, string> = { type: 'node type', kind: 'primitive kind' };

function expectedName(expected: string | undefined): string {
  switch (expected) {
    case 'int':
      return 'an integer';
    case 'number':
      return 'a finite number';
    case 'string':
      return 'a string';
    case 'array':
      return 'an array';
    case 'object':
      return 'an object';
    default:
      return expected ?? 'something else';
  }
}

/** Per-parse zod error map: short messages in our own words. Must never throw. */
function issueMessage(issue: ZodIssueLike): string | undefined {
  try {
    const got = describeValue(issue.input);
    switch (issue.code) {
      case 'invalid_type':
        return issue.input === undefined
          ? `missing (expected ${expectedName(issue.expected)})`
          : `expected ${expectedName(issue.expected)}, got ${got}`;
      case 'too_small': {
        if (issue.origin === 'string') return 'must not be empty';
        if (issue.origin === 'array') return `expected at least ${issue.minimum} items`;
        return `must be ${issue.inclusive ? '>=' : '>'} ${issue.minimum}, got ${got}`;
      }
      case 'too_big': {
        if (issue.origin === 'string') return `must be at most ${issue.maximum} characters`;
        if (issue.origin === 'array') return `expected at most ${issue.maximum} items`;
        return `must be ${issue.inclusive ? '<=' : '<'} ${issue.maximum}, got ${got}`;
      }
      case 'invalid_value':
        return `expected ${(issue.values ?? []).map((v) => JSON.stringify(v)).join(' or ')}, got ${got}`;
      case 'invalid_key':
        return issue.issues?.[0]?.message;
      case 'invalid_union': {
        const what = DISCRIMINATED[issue.discriminator ?? ''];
        if (what === undefined) return undefined;
        const value = isRecord(issue.input) ? issue.input[issue.discriminator ?? ''] : undefined;
        const options = (issue.options ?? []).map((v) => JSON.stringify(v)).join(', ');
        return value === undefined
          ? `missing (expected a ${what}: ${options})`
          : `unknown ${what} ${describeValue(value)} (expected one of ${options})`;
      }
      default:
        return undefined;
    }
  } catch {
    return undefined;
  }
}

function schemaProblems(raw: unknown, issues: readonly ZodIssueLike[]): SceneFormatProblem[] {
  const problems: SceneFormatProblem[] = [];
  const reportedVectors = new Set<string>();
  for (const issue of issues) {
    let segments = (issue.path ?? []).map((s) => (typeof s === 'symbol' ? String(s) : s));
    let message = (issue as { message?: string }).message ?? 'invalid';
    if (message.startsWith(VECTOR_MESSAGE_PREFIX)) {
      // A bad element of a vector is reported once, at the vector's own path.
      if (typeof segments.at(-1) === 'number') segments = segments.slice(0, -1);
      const key = formatPath(segments);
      if (reportedVectors.has(key)) continue;
      reportedVectors.add(key);
      const value = valueAt(raw, segments);
      message =
        value === undefined ? `missing (${message})` : `${message}, got ${describeValue(value)}`;
    }
    problems.push({ path: formatPath(segments), message });
  }
  return problems;
}

// ---------------------------------------------------------------- entry points

/** `textLength`: the JSON text's length, or undefined for an object input. */
function validateDocument(
  raw: unknown,
  textLength: number | undefined,
  warn: WarningHandler,
): Scene {
  checkEnvelope(raw);
  checkTreeShape(raw.root);
  const result = SceneFileSchema.safeParse(raw, { error: issueMessage as never });
  if (!result.success) {
    throw new SceneFormatError(schemaProblems(raw, result.error.issues as ZodIssueLike[]));
  }
  const file = result.data;
  const fileAssets: Record<string, Asset> = file.assets ?? {};
  if (textLength !== undefined) checkSceneTextSize(textLength, fileAssets);
  const root = file.root as SceneNode;
  const { problems, assets } = checkSemantics(raw, root, fileAssets, warn);
  if (problems.length > 0) throw new SceneFormatError(problems);
  return {
    name: file.name,
    fps: file.fps,
    endFrame: file.endFrame,
    interpolation: file.interpolation,
    ...(file.lighting === undefined ? {} : { lighting: file.lighting }),
    root,
    ...(assets === undefined ? {} : { assets }),
  };
}

/**
 * Reads a scene from JSON text or from an already-parsed value (e.g. from
 * IndexedDB). Returns a fresh, valid Scene — sorted keys, a complete frame-0
 * key on every node — or throws a SceneFormatError listing what is wrong.
 * Repairs (see scenes/README.md) are reported through `onWarning`.
 */
export function parseScene(textOrObject: string | unknown, options: SceneReadOptions = {}): Scene {
  const { warn, flush } = cappedWarnings(options.onWarning);
  let scene: Scene;
  try {
    const isText = typeof textOrObject === 'string';
    const raw = isText ? parseJsonText(textOrObject) : textOrObject;
    scene = validateDocument(raw, isText ? textOrObject.length : undefined, warn);
  } catch (error) {
    throw asSceneFormatError(error);
  }
  flush();
  return scene;
}
