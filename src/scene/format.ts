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
//      unknown fields (ignored, reported once).
// Every failure is a SceneFormatError listing `path: problem` lines; any other
// exception escaping these steps is converted into one.
//
// See scenes/README.md for the format and what is repaired vs rejected.

import {
  asSceneFormatError,
  cappedWarnings,
  checkTextSize,
  childPath,
  describeValue,
  fail,
  formatPath,
  isRecord,
  SceneFormatError,
  type SceneFormatProblem,
} from './format-errors.ts';
import { defaultState, nodeChannels } from './model.ts';
import {
  SCENE_FORMAT,
  SCENE_FORMAT_VERSION,
  SCENE_LIMITS,
  SceneFileSchema,
  VECTOR_MESSAGE_PREFIX,
} from './schema.ts';
import type { Channel, Key, Scene, SceneNode, WarningHandler } from './types.ts';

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
  let where = '';
  const byPosition = /at position (\d+)/.exec(raw);
  const byLine = /line (\d+) column (\d+)/.exec(raw);
  if (byLine) where = ` at line ${byLine[1]}, column ${byLine[2]}`;
  else if (byPosition) {
    const { line, column } = lineColumn(text, Number(byPosition[1]));
    where = ` at line ${line}, column ${column}`;
  } else if (/end of (JSON )?input|unexpected end/i.test(raw)) {
    const { line, column } = lineColumn(text, text.length);
    where = ` at line ${line}, column ${column} (the end of the text)`;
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

function parseJsonText(text: string): unknown {
  checkTextSize(text);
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

// ---------------------------------------------------------------- 3. tree shape

/** Position of a node in the tree, kept as a parent chain so paths are only built on demand. */
interface NodeAt {
  parent: NodeAt | null;
  index: number;
}

function nodePathOf(at: NodeAt): string {
  const indices: number[] = [];
  for (let p: NodeAt | null = at; p?.parent; p = p.parent) indices.push(p.index);
  let out = 'root';
  for (let i = indices.length - 1; i >= 0; i--) out += `.children[${indices[i]}]`;
  return out;
}

/** Path of a very deep node, shortened to its first and last levels. */
function abbreviatedPath(at: NodeAt, depth: number): string {
  const full = nodePathOf(at);
  if (depth <= 8) return full;
  const parts = full.split('.');
  return `${parts.slice(0, 4).join('.')}.….${parts.slice(-2).join('.')}`;
}

/**
 * Bounds the node tree before any recursive code sees it: depth, node count,
 * and no object reachable twice (only possible for object input; a cycle would
 * otherwise recurse forever and a shared subtree could blow up exponentially).
 */
function checkTreeShape(root: unknown): void {
  if (!isRecord(root)) return; // the schema reports it
  const seen = new Set<object>([root]);
  const stack: { node: Record<string, unknown>; at: NodeAt; depth: number }[] = [
    { node: root, at: { parent: null, index: 0 }, depth: 1 },
  ];
  let count = 1;
  while (stack.length > 0) {
    const { node, at, depth } = stack.pop()!;
    const children = node.children;
    if (!Array.isArray(children)) continue;
    if (children.length > 0 && depth >= SCENE_LIMITS.maxDepth) {
      fail(
        abbreviatedPath(at, depth),
        `nodes are nested more than ${SCENE_LIMITS.maxDepth} levels deep (the limit)`,
      );
    }
    count += children.length;
    if (count > SCENE_LIMITS.maxNodes) {
      fail('root', `more than ${SCENE_LIMITS.maxNodes.toLocaleString('en-US')} nodes (the limit)`);
    }
    for (let i = children.length - 1; i >= 0; i--) {
      const child = children[i];
      if (!isRecord(child)) continue;
      const childAt = { parent: at, index: i };
      if (seen.has(child)) {
        fail(nodePathOf(childAt), 'the same node object appears twice (a cycle or shared subtree)');
      }
      seen.add(child);
      stack.push({ node: child, at: childAt, depth: depth + 1 });
    }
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

// ---------------------------------------------------------------- 5. semantics

const LIGHT_ONLY: readonly Channel[] = ['color', 'intensity'];
const ALL_CHANNELS: readonly Channel[] = ['translation', 'rotation', 'scale', 'color', 'intensity'];

const KNOWN_TOP = new Set([
  '$schema',
  'format',
  'version',
  'name',
  'fps',
  'endFrame',
  'interpolation',
  'root',
]);
const KNOWN_NODE: Record<SceneNode['type'], Set<string>> = {
  group: new Set(['type', 'id', 'name', 'keys', 'children']),
  mesh: new Set(['type', 'id', 'name', 'keys', 'children', 'primitive', 'material']),
  light: new Set(['type', 'id', 'name', 'keys', 'children', 'light']),
};
const KNOWN_KEY = new Set(['frame', ...ALL_CHANNELS]);
const KNOWN_MATERIAL = new Set(['color', 'ambient', 'specular', 'shininess', 'opacity']);
const KNOWN_LIGHT = new Set(['kind', 'distance', 'angleDeg', 'penumbra', 'ambient']);

/** Collects fields the schema stripped, to report them in one warning. */
class UnknownFields {
  count = 0;
  readonly examples: string[] = [];

  check(raw: Record<string, unknown>, known: ReadonlySet<string>, path: () => string): void {
    for (const field in raw) {
      if (known.has(field) || !Object.hasOwn(raw, field)) continue;
      this.count += 1;
      if (this.examples.length < 5) this.examples.push(childPath(path(), field));
    }
  }
}

function fmtVec(value: unknown): string {
  return Array.isArray(value) ? `[${value.join(', ')}]` : String(value);
}

/**
 * Key order, duplicate frames, light-only channels and the frame-0 key of one
 * node (validated by the schema already). Repairs in place; returns problems.
 */
function checkKeys(
  node: SceneNode,
  path: string,
  warn: WarningHandler,
  problems: SceneFormatProblem[],
): void {
  const keys = node.keys;
  const isLight = node.type === 'light';
  let ordered = true;
  let strippedLightChannels = 0;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i];
    if (i > 0 && key.frame <= keys[i - 1].frame) ordered = false;
    if (!isLight && (key.color !== undefined || key.intensity !== undefined)) {
      for (const ch of LIGHT_ONLY) delete key[ch];
      strippedLightChannels += 1;
    }
  }
  if (strippedLightChannels > 0) {
    warn(
      `${path}.keys: removed color/intensity from ${strippedLightChannels} key(s) of a ${node.type} (only lights animate them)`,
    );
  }
  if (!ordered) {
    const order = keys.map((_, i) => i).sort((a, b) => keys[a].frame - keys[b].frame || a - b);
    let duplicates = false;
    for (let j = 1; j < order.length; j++) {
      const [a, b] = [order[j - 1], order[j]];
      if (keys[a].frame === keys[b].frame) {
        duplicates = true;
        problems.push({
          path: `${path}.keys[${b}].frame`,
          message: `two keys at frame ${keys[b].frame} (keys[${a}] is the other); keep one`,
        });
      }
    }
    if (duplicates) return;
    const sorted = order.map((i) => keys[i]);
    keys.splice(0, keys.length, ...sorted);
    warn(`${path}.keys: keys were not in frame order; sorted them`);
  }

  const channels = nodeChannels(node);
  let first = keys[0];
  const createdFirst = first === undefined || first.frame !== 0;
  if (createdFirst) {
    first = { frame: 0 };
    keys.unshift(first);
  }
  const filled: string[] = [];
  let defaults: Key | undefined;
  for (const channel of channels) {
    if (first[channel] !== undefined) continue;
    let source: Key | undefined;
    for (const key of keys) {
      if (key[channel] !== undefined) {
        source = key;
        break;
      }
    }
    let from: string;
    if (source === undefined) {
      defaults ??= { frame: 0, ...defaultState(node) };
      source = defaults;
      from = 'default';
    } else {
      from = `frame ${source.frame}`;
    }
    const value = source[channel];
    if (channel === 'intensity') first.intensity = value as number;
    else first[channel] = [...(value as number[])] as [number, number, number];
    filled.push(`${channel} ${fmtVec(first[channel])} (${from})`);
  }
  if (createdFirst) {
    warn(`${path}: no key at frame 0; added one with ${filled.join(', ')}`);
  } else if (filled.length > 0) {
    warn(`${path}.keys[0]: the frame-0 key lacked some channels; filled ${filled.join(', ')}`);
  }
}

function checkSemantics(
  raw: Record<string, unknown>,
  root: SceneNode,
  warn: WarningHandler,
): SceneFormatProblem[] {
  const problems: SceneFormatProblem[] = [];
  const unknown = new UnknownFields();
  unknown.check(raw, KNOWN_TOP, () => '');
  const ids = new Map<string, string>();
  const stack: { node: SceneNode; raw: Record<string, unknown>; at: NodeAt }[] = [
    { node: root, raw: raw.root as Record<string, unknown>, at: { parent: null, index: 0 } },
  ];
  while (stack.length > 0) {
    const { node, raw: rawNode, at } = stack.pop()!;
    const path = nodePathOf(at);
    const other = ids.get(node.id);
    if (other !== undefined) {
      problems.push({
        path: `${path}.id`,
        message: `duplicate id ${JSON.stringify(node.id)} (also used by ${other})`,
      });
    } else {
      ids.set(node.id, path);
    }

    unknown.check(rawNode, KNOWN_NODE[node.type], () => path);
    if (node.type === 'mesh') {
      const prim = rawNode.primitive as Record<string, unknown>;
      unknown.check(
        prim,
        new Set(['kind', ...Object.keys(node.primitive)]),
        () => `${path}.primitive`,
      );
      unknown.check(
        rawNode.material as Record<string, unknown>,
        KNOWN_MATERIAL,
        () => `${path}.material`,
      );
    } else if (node.type === 'light') {
      unknown.check(rawNode.light as Record<string, unknown>, KNOWN_LIGHT, () => `${path}.light`);
    }
    const rawKeys = rawNode.keys;
    if (Array.isArray(rawKeys)) {
      for (let i = 0; i < rawKeys.length; i++) {
        unknown.check(rawKeys[i] as Record<string, unknown>, KNOWN_KEY, () => `${path}.keys[${i}]`);
      }
    }

    checkKeys(node, path, warn, problems);

    const rawChildren = Array.isArray(rawNode.children) ? rawNode.children : [];
    for (let i = node.children.length - 1; i >= 0; i--) {
      stack.push({
        node: node.children[i],
        raw: rawChildren[i] as Record<string, unknown>,
        at: { parent: at, index: i },
      });
    }
  }
  if (unknown.count > 0) {
    const more = unknown.count > unknown.examples.length ? ', …' : '';
    warn(
      `ignored ${unknown.count} unknown field(s) (${unknown.examples.join(', ')}${more}); they are not kept when saving`,
    );
  }
  return problems;
}

// ---------------------------------------------------------------- entry points

function validateDocument(raw: unknown, warn: WarningHandler): Scene {
  checkEnvelope(raw);
  checkTreeShape(raw.root);
  const result = SceneFileSchema.safeParse(raw, { error: issueMessage as never });
  if (!result.success) {
    throw new SceneFormatError(schemaProblems(raw, result.error.issues as ZodIssueLike[]));
  }
  const file = result.data;
  const root = file.root as SceneNode;
  const problems = checkSemantics(raw, root, warn);
  if (problems.length > 0) throw new SceneFormatError(problems);
  return {
    name: file.name,
    fps: file.fps,
    endFrame: file.endFrame,
    interpolation: file.interpolation,
    root,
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
    const raw = typeof textOrObject === 'string' ? parseJsonText(textOrObject) : textOrObject;
    scene = validateDocument(raw, warn);
  } catch (error) {
    throw asSceneFormatError(error);
  }
  flush();
  return scene;
}
