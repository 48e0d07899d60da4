// Importer for the YAML scene files of the CS 4621 (Cornell, Fall 2013) Java
// modeler that this editor descends from. The format is described in
// /work/shared/fixtures/cs4621/FORMAT.md and, as implemented, in
// scenes/README.md ("Importing old modeler files").
//
// Mapping:
//   SceneNode[Keyframeable] → group; MeshNode[Keyframeable] → mesh;
//   LightNode[Keyframeable] → point light.
//   Cube → box 2×2×2, Sphere → sphere r 1, Cylinder → cylinder r 1 h 2,
//   Torus → torus 0.75 / 0.25 (XY plane), Teapot → teapot size 1; any other
//   mesh type (Spline, RevMesh, …) → a placeholder primitive, with a warning.
//   PhongMaterial diffuse/ambient/specular (rgb; alpha dropped)/shininess →
//   material; opacity 1, because the original renderer drew every mesh opaque.
//   A light's `intensity` rgba → key colour (rgb) with key intensity 1, so
//   interpolating colour reproduces the original's interpolated intensity;
//   its `ambient` → light.ambient.
//   Each `frames` snapshot N → a key at N with every channel. A node without
//   snapshots gets one frame-0 key from its own state; a keyframed node with no
//   frame-0 snapshot uses its own state (the state at frame 0, where the
//   modeler saved) for frame 0, with a warning.
//
// YAML: SnakeYAML quotes every plain scalar its YAML 1.1 resolver would not
// read as a string ('yes', 'on', '1:30', …), so the YAML 1.2 core schema reads
// its output exactly, while the `yaml` package's broader 1.1 schema would turn
// a node named `y` or `n` into a boolean. Duplicate map keys (SnakeYAML wrote
// some) are accepted, the last one wins. Aliases are resolved here, in one
// pass (yamlData), and together may stand for at most MAX_ALIAS_NODES nodes,
// against expansion bombs; depth and node count are capped as for JSON, the
// text at SCENE_LIMITS.maxLegacyTextLength because YAML parses slowly.

import {
  type Document,
  isAlias,
  isMap,
  isNode,
  isPair,
  isScalar,
  isSeq,
  parseDocument,
} from 'yaml';
import type { Scene, WarningHandler } from '../model/types.ts';
import { parseScene, type SceneReadOptions } from './format.ts';
import {
  asSceneFormatError,
  cappedWarnings,
  checkTextSize,
  describeValue,
  fail,
  isRecord,
  SceneFormatError,
  type SceneFormatProblem,
} from './format-errors.ts';
import {
  frameNumber,
  Importer,
  LEGACY_END_FRAME,
  LEGACY_FPS,
  LEGACY_SUMMARY,
} from './legacy-nodes.ts';
import { SCENE_FORMAT, SCENE_FORMAT_VERSION, SCENE_LIMITS } from './schema.ts';

/**
 * Most YAML nodes the aliases of one file may stand for, all together (an
 * alias stands for every node under its anchor). The modeler's files have no
 * aliases; SnakeYAML writes one for each object referenced twice. This is
 * what refuses a "billion laughs" without expanding it, and it bounds what a
 * few aliases can cost: at most as much as some 100 kB of plain YAML.
 */
const MAX_ALIAS_NODES = 10_000;

export interface LegacyImportOptions extends SceneReadOptions {
  /** Scene name, e.g. the file name; 'Imported scene' when absent. */
  name?: string;
}

/** The file's scene-wide `frames` (a map N: N, or a list). */
function sceneFrames(value: unknown, problems: SceneFormatProblem[]): number[] {
  if (value === undefined || value === null) return [];
  const labels = Array.isArray(value)
    ? value.map(String)
    : isRecord(value)
      ? Object.keys(value)
      : undefined;
  if (labels === undefined) {
    problems.push({
      path: 'frames',
      message: `expected a map of frames, got ${describeValue(value)}`,
    });
    return [];
  }
  const frames = new Set<number>();
  for (const label of labels) {
    const frame = frameNumber(label);
    if (frame === undefined) {
      problems.push({ path: 'frames', message: `${JSON.stringify(label)} is not a frame number` });
    } else frames.add(frame);
  }
  return [...frames].sort((a, b) => a - b);
}

function parseYaml(text: string, warn: WarningHandler): unknown {
  const doc = parseDocument(text, {
    schema: 'core',
    uniqueKeys: false,
    prettyErrors: true,
    strict: false,
  });
  if (doc.errors.length > 0) {
    const deep = doc.errors.some((e) => e.code === 'RESOURCE_EXHAUSTION');
    const problems = deep
      ? [{ path: '', message: 'the YAML is nested too deeply to read' }]
      : doc.errors.map((e) => {
          const at = e.linePos?.[0];
          const where = at ? ` at line ${at.line}, column ${at.col}` : '';
          const reason = e.message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '');
          return { path: '', message: `malformed YAML${where}: ${reason}` };
        });
    throw new SceneFormatError(problems, { summary: LEGACY_SUMMARY });
  }
  for (const w of doc.warnings) {
    const at = w.linePos?.[0];
    warn(
      `YAML${at ? ` line ${at.line}` : ''}: ${w.message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '')}`,
    );
  }
  return yamlData(doc);
}

/** A YAML node read as data, and how many YAML nodes it stands for (aliases included). */
interface YamlValue {
  data: unknown;
  size: number;
}

/** A map key as a field name, as Document.toJS names it: null → '', a list or map → its JSON. */
function keyText(key: unknown): string {
  if (key === null) return '';
  return typeof key === 'object' ? JSON.stringify(key) : String(key);
}

/**
 * The document as plain data — maps as objects with string keys, sequences as
 * arrays, scalars as their values — with aliases resolved in one pass, in
 * document order, an alias sharing its anchor's data. Document.toJS does the
 * same, but it resolves each alias by scanning every anchor and alias before
 * it, and inside an anchored collection the whole document: a 1 MB file of
 * anchors and aliases took over a minute. Here an alias costs O(1).
 * The recursion goes no deeper than the composer's, which reports deeper
 * nesting as RESOURCE_EXHAUSTION, and an alias is not descended into.
 */
function yamlData(doc: Document.Parsed): unknown {
  /** Anchors seen so far; null while the anchored node itself is being read. */
  const anchors = new Map<string, YamlValue | null>();
  let aliasNodes = 0;
  const read = (node: unknown): YamlValue => {
    if (isAlias(node)) {
      const target = anchors.get(node.source);
      if (target === undefined) {
        fail(
          '',
          `YAML alias *${node.source} has no anchor &${node.source} before it`,
          LEGACY_SUMMARY,
        );
      }
      if (target === null) {
        fail('', `YAML alias *${node.source} lies inside its own anchor (a cycle)`, LEGACY_SUMMARY);
      }
      aliasNodes += target.size;
      if (aliasNodes > MAX_ALIAS_NODES) {
        fail('', 'too many YAML aliases (a resource-exhaustion attack?)', LEGACY_SUMMARY);
      }
      return target;
    }
    const anchor = isNode(node) ? node.anchor : undefined;
    if (anchor) anchors.set(anchor, null);
    let value: YamlValue = { data: null, size: 1 }; // an empty node, e.g. `key:` without a value
    if (isScalar(node)) value = { data: node.value, size: 1 };
    else if (isSeq(node)) {
      const items: unknown[] = [];
      for (const item of node.items) {
        const v = read(item);
        items.push(v.data);
        value.size += v.size;
      }
      value.data = items;
    } else if (isMap(node) || isPair(node)) {
      // A pair outside a map (a list item of `!!pairs`) reads as a one-field map, as in toJS.
      const fields: Record<string, unknown> = {};
      for (const pair of isPair(node) ? [node] : node.items) {
        const key = read(pair.key);
        const v = read(pair.value);
        // defineProperty: a `__proto__` key is a field, not the object's prototype.
        Object.defineProperty(fields, keyText(key.data), {
          value: v.data,
          enumerable: true,
          writable: true,
          configurable: true,
        });
        value.size += key.size + v.size;
      }
      value.data = fields;
    }
    if (anchor) anchors.set(anchor, value);
    return value;
  };
  return read(doc.contents).data;
}

function importDocument(text: unknown, options: LegacyImportOptions, warn: WarningHandler): Scene {
  if (typeof text !== 'string')
    fail('', `expected the file's text, got ${describeValue(text)}`, LEGACY_SUMMARY);
  checkTextSize(text, SCENE_LIMITS.maxLegacyTextLength);
  if (!/\S/.test(text)) fail('', 'the file is empty', LEGACY_SUMMARY);
  const top = parseYaml(text, warn);
  if (!isRecord(top)) {
    fail('', `expected a YAML map at the top level, got ${describeValue(top)}`, LEGACY_SUMMARY);
  }
  const animated = 'root' in top;
  if (!animated && !('type' in top || 'children' in top || 'name' in top)) {
    fail(
      '',
      'not a modeler scene: expected `frames` and `root`, or a root node at the top level',
      LEGACY_SUMMARY,
    );
  }
  const problems: SceneFormatProblem[] = [];
  const frames = animated ? sceneFrames(top.frames, problems) : [];
  if (animated && top.frames === undefined) warn('frames: missing; keys come from the nodes alone');
  const name = (options.name ?? '').trim().slice(0, SCENE_LIMITS.maxNameLength) || 'Imported scene';
  const importer = new Importer(warn, name, frames);
  // Not push(...problems): a spread of 150 000 bad frame labels overflows the stack.
  for (const problem of problems) importer.problems.push(problem);
  const root = importer.node(animated ? top.root : top, 'root', 1);
  if (importer.problems.length > 0 || root === undefined) {
    throw new SceneFormatError(
      importer.problems.length > 0 ? importer.problems : [{ path: 'root', message: 'missing' }],
      { summary: LEGACY_SUMMARY },
    );
  }
  let lastFrame = 0;
  for (const frame of [...frames, ...importer.keyFrames]) lastFrame = Math.max(lastFrame, frame);
  const scene: Scene = {
    name,
    fps: LEGACY_FPS,
    endFrame: Math.max(LEGACY_END_FRAME, lastFrame),
    interpolation: 'linear',
    // The look of the program the file came from (scenes/README.md, "Lighting").
    lighting: 'classic',
    root,
  };
  // The result goes through the JSON loader's validation: whatever the
  // importer builds is a document parseScene would accept.
  return parseScene(
    { format: SCENE_FORMAT, version: SCENE_FORMAT_VERSION, ...scene },
    { onWarning: warn },
  );
}

/**
 * Imports a scene file of the CS 4621 (2013) Java modeler — animated
 * (`frames` + `root`) or static (the root node at the top level). Missing
 * optional fields take the modeler's defaults and unsupported mesh types
 * become placeholders, each reported through `onWarning`; anything unreadable
 * throws a SceneFormatError naming the path (e.g. `root.children[1].rotation`).
 */
export function importLegacyScene(text: string, options: LegacyImportOptions = {}): Scene {
  const { warn, flush } = cappedWarnings(options.onWarning);
  let scene: Scene;
  try {
    scene = importDocument(text, options, warn);
  } catch (error) {
    throw asSceneFormatError(error, LEGACY_SUMMARY);
  }
  flush();
  return scene;
}
