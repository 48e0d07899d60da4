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
// some) are accepted, the last one wins. Aliases are capped against
// expansion bombs; depth and node count are capped as for JSON, the text at
// SCENE_LIMITS.maxLegacyTextLength because YAML parses slowly.

import { parseDocument } from 'yaml';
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
import { newId, slugify } from './ids.ts';
import { createScene, ROOT_ID } from './model.ts';
import { SCENE_FORMAT, SCENE_FORMAT_VERSION, SCENE_LIMITS } from './schema.ts';
import type {
  Color,
  Key,
  Material,
  Primitive,
  Scene,
  SceneNode,
  Vec3,
  WarningHandler,
} from './types.ts';

export interface LegacyImportOptions extends SceneReadOptions {
  /** Scene name, e.g. the file name; 'Imported scene' when absent. */
  name?: string;
}

const SUMMARY = 'Cannot import the legacy scene';
/** The original's Animation panel ran 0–300. */
const LEGACY_END_FRAME = 300;
const LEGACY_FPS = 30;
/** Alias nodes one alias may expand to (the yaml package's guard against "billion laughs"). */
const MAX_ALIAS_COUNT = 100;
/** Longest slug an id is derived from, so ids stay readable and within the format's limit. */
const MAX_ID_SLUG = 48;

/** Defaults of the modeler's PhongMaterial (FORMAT.md). */
const DEFAULT_MATERIAL = {
  ambient: [0, 0, 0, 1],
  diffuse: [0.9, 0, 0, 1],
  specular: [1, 1, 1, 1],
  shininess: 40,
} as const;

type NodeType = SceneNode['type'];

/** A node's animatable state as the legacy file stores it. */
interface LegacyState {
  translation: Vec3;
  rotation: Vec3;
  scale: Vec3;
  /** Lights: the rgb of `intensity`. */
  color?: Color;
}

const IDENTITY: LegacyState = { translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] };
const WHITE: Color = [1, 1, 1];

function fmt(v: readonly number[]): string {
  return `[${v.join(', ')}]`;
}

class Importer {
  readonly problems: SceneFormatProblem[] = [];
  /** Holds the id index that newId uses; its root is replaced at the end. */
  readonly scene: Scene;
  private nodeCount = 0;
  /** Every frame a key was made at, for endFrame. */
  readonly keyFrames = new Set<number>();

  constructor(
    readonly warn: WarningHandler,
    name: string,
    /** The file's scene-wide keyframe list (animated files), to spot missing snapshots. */
    private readonly sceneFrames: readonly number[],
  ) {
    this.scene = createScene({ name, fps: LEGACY_FPS, endFrame: LEGACY_END_FRAME });
  }

  problem(path: string, message: string): void {
    this.problems.push({ path, message });
  }

  // ------------------------------------------------------------ values

  /** The first three of a list of 3 or more finite numbers (translations and colours come as 4). */
  private triple(value: unknown, path: string): Vec3 | undefined {
    if (
      Array.isArray(value) &&
      value.length >= 3 &&
      value.slice(0, 3).every((x) => typeof x === 'number' && Number.isFinite(x))
    ) {
      if (value.length > 4) this.warn(`${path}: ${value.length} numbers; used the first 3`);
      return [value[0], value[1], value[2]];
    }
    this.problem(path, `expected 3 numbers, got ${describeValue(value)}`);
    return undefined;
  }

  /** A vector field, or `fallback` (with a warning) when absent. */
  private vec(raw: Record<string, unknown>, field: string, path: string, fallback: Vec3): Vec3 {
    const value = raw[field];
    if (value === undefined || value === null) {
      this.warn(`${path}.${field}: missing; using ${fmt(fallback)}`);
      return [...fallback];
    }
    return this.triple(value, `${path}.${field}`) ?? [...fallback];
  }

  /** An rgb(a) colour clamped into [min, max] (with a warning when clamped). */
  private color(
    raw: Record<string, unknown>,
    field: string,
    path: string,
    fallback: readonly number[],
    max = 1,
  ): Color {
    const value = raw[field];
    if (value === undefined || value === null) {
      this.warn(`${path}.${field}: missing; using ${fmt(fallback.slice(0, 3))}`);
      return [fallback[0], fallback[1], fallback[2]];
    }
    const rgb = this.triple(value, `${path}.${field}`);
    if (rgb === undefined) return [fallback[0], fallback[1], fallback[2]];
    const clamped = rgb.map((c) => Math.min(max, Math.max(0, c))) as Color;
    if (clamped.some((c, i) => c !== rgb[i])) {
      const range = max === 1 ? '[0, 1]' : '>= 0';
      this.warn(`${path}.${field}: ${fmt(rgb)} clamped to ${range}`);
    }
    return clamped;
  }

  private state(
    raw: Record<string, unknown>,
    path: string,
    type: NodeType,
    fallback: LegacyState,
  ): LegacyState {
    const state: LegacyState = {
      translation: this.vec(raw, 'translation', path, fallback.translation),
      rotation: this.vec(raw, 'rotation', path, fallback.rotation),
      scale: this.vec(raw, 'scaling', path, fallback.scale),
    };
    if (type === 'light') {
      state.color = this.color(raw, 'intensity', path, fallback.color ?? WHITE, Infinity);
    }
    return state;
  }

  private key(frame: number, state: LegacyState): Key {
    this.keyFrames.add(frame);
    const key: Key = {
      frame,
      translation: [...state.translation],
      rotation: [...state.rotation],
      scale: [...state.scale],
    };
    if (state.color !== undefined) {
      key.color = [...state.color];
      key.intensity = 1;
    }
    return key;
  }

  // ------------------------------------------------------------ nodes

  private nodeType(raw: Record<string, unknown>, path: string): { type: NodeType; keyed: boolean } {
    const inferred: NodeType = 'mesh' in raw ? 'mesh' : 'intensity' in raw ? 'light' : 'group';
    const legacy = raw.type;
    if (typeof legacy !== 'string') {
      this.warn(`${path}.type: missing; read as a ${inferred} from its fields`);
      return { type: inferred, keyed: isRecord(raw.frames) };
    }
    const keyed = legacy.endsWith('Keyframeable');
    switch (keyed ? legacy.slice(0, -'Keyframeable'.length) : legacy) {
      case 'SceneNode':
        return { type: 'group', keyed };
      case 'MeshNode':
        return { type: 'mesh', keyed };
      case 'LightNode':
        return { type: 'light', keyed };
      default:
        this.warn(
          `${path}.type: unknown node type ${describeValue(legacy)}; imported as a ${inferred}`,
        );
        return { type: inferred, keyed };
    }
  }

  private nodeName(raw: Record<string, unknown>, path: string, type: NodeType): string {
    const name = raw.name;
    if (typeof name === 'string') {
      if (name.length <= SCENE_LIMITS.maxNameLength) return name;
      this.warn(`${path}.name: longer than ${SCENE_LIMITS.maxNameLength} characters; shortened`);
      return name.slice(0, SCENE_LIMITS.maxNameLength);
    }
    if (typeof name === 'number' || typeof name === 'boolean') return String(name);
    const fallback = { group: 'Group', mesh: 'Mesh', light: 'Light' }[type];
    this.warn(`${path}.name: missing; named it ${JSON.stringify(fallback)}`);
    return fallback;
  }

  private keys(
    raw: Record<string, unknown>,
    path: string,
    type: NodeType,
    keyed: boolean,
    own: LegacyState,
  ): Key[] {
    const frames = raw.frames;
    if (frames === undefined || frames === null) {
      if (keyed) this.warn(`${path}: keyframed but has no frames; keyed its own state at frame 0`);
      return [this.key(0, own)];
    }
    if (!isRecord(frames)) {
      this.problem(
        `${path}.frames`,
        `expected a map of frame: snapshot, got ${describeValue(frames)}`,
      );
      return [this.key(0, own)];
    }
    const byFrame = new Map<number, Key>();
    for (const [label, snapshot] of Object.entries(frames)) {
      const frame = frameNumber(label);
      if (frame === undefined) {
        this.problem(`${path}.frames`, `${JSON.stringify(label)} is not a frame number`);
        continue;
      }
      const snapPath = `${path}.frames[${frame}]`;
      if (byFrame.has(frame)) {
        this.warn(
          `${snapPath}: a second snapshot for frame ${frame} (${JSON.stringify(label)}); ignored`,
        );
        continue;
      }
      if (!isRecord(snapshot)) {
        this.problem(snapPath, `expected a snapshot (a map), got ${describeValue(snapshot)}`);
        continue;
      }
      byFrame.set(frame, this.key(frame, this.state(snapshot, snapPath, type, own)));
    }
    if (!byFrame.has(0)) {
      this.warn(`${path}.frames: no snapshot for frame 0; used the node's own state`);
      byFrame.set(0, this.key(0, own));
    }
    const missing = this.sceneFrames.filter((f) => !byFrame.has(f));
    if (missing.length > 0) {
      this.warn(
        `${path}.frames: no snapshot for frame(s) ${missing.join(', ')} of the file's frames`,
      );
    }
    return [...byFrame.keys()].sort((a, b) => a - b).map((f) => byFrame.get(f)!);
  }

  private primitive(raw: Record<string, unknown>, path: string): Primitive {
    const mesh = raw.mesh;
    const type = typeof mesh === 'string' ? mesh : isRecord(mesh) ? mesh.type : undefined;
    switch (type) {
      case 'Cube':
        return { kind: 'box', width: 2, height: 2, depth: 2 };
      case 'Sphere':
        return { kind: 'sphere', radius: 1 };
      case 'Cylinder':
        return { kind: 'cylinder', radiusTop: 1, radiusBottom: 1, height: 2 };
      case 'Torus':
        return { kind: 'torus', radius: 0.75, tube: 0.25 };
      case 'Teapot':
        return { kind: 'teapot', size: 1 };
      default: {
        const sourceType =
          typeof type === 'string' && type.trim() !== ''
            ? type.trim().slice(0, SCENE_LIMITS.maxIdLength)
            : 'unknown';
        this.warn(
          `${path}.mesh: ${type === undefined ? 'no mesh type' : `mesh type ${describeValue(type)} is not supported`}; imported as a placeholder`,
        );
        return { kind: 'placeholder', sourceType };
      }
    }
  }

  private material(raw: Record<string, unknown>, path: string): Material {
    const mat = raw.material;
    const matPath = `${path}.material`;
    const defaults: Material = {
      color: [...DEFAULT_MATERIAL.diffuse.slice(0, 3)] as Color,
      ambient: [...DEFAULT_MATERIAL.ambient.slice(0, 3)] as Color,
      specular: [...DEFAULT_MATERIAL.specular.slice(0, 3)] as Color,
      shininess: DEFAULT_MATERIAL.shininess,
      opacity: 1,
    };
    if (mat === undefined || mat === null) {
      this.warn(`${matPath}: missing; using the modeler's default Phong material`);
      return defaults;
    }
    if (!isRecord(mat)) {
      this.problem(matPath, `expected a material (a map), got ${describeValue(mat)}`);
      return defaults;
    }
    if (mat.type !== undefined && mat.type !== 'PhongMaterial') {
      this.warn(`${matPath}.type: ${describeValue(mat.type)} read as a PhongMaterial`);
    }
    const material: Material = {
      color: this.color(mat, 'diffuse', matPath, DEFAULT_MATERIAL.diffuse),
      ambient: this.color(mat, 'ambient', matPath, DEFAULT_MATERIAL.ambient),
      specular: this.color(mat, 'specular', matPath, DEFAULT_MATERIAL.specular),
      shininess: defaults.shininess,
      opacity: 1,
    };
    const shininess = mat.shininess;
    if (shininess === undefined || shininess === null) {
      this.warn(`${matPath}.shininess: missing; using ${DEFAULT_MATERIAL.shininess}`);
    } else if (typeof shininess !== 'number' || !Number.isFinite(shininess)) {
      this.problem(`${matPath}.shininess`, `expected a number, got ${describeValue(shininess)}`);
    } else {
      material.shininess = Math.min(10_000, Math.max(0, shininess));
      if (material.shininess !== shininess) {
        this.warn(`${matPath}.shininess: ${shininess} clamped to ${material.shininess}`);
      }
    }
    const alpha = Array.isArray(mat.diffuse) ? mat.diffuse[3] : undefined;
    if (typeof alpha === 'number' && alpha !== 1) {
      this.warn(`${matPath}.diffuse: alpha ${alpha} ignored (the modeler drew every mesh opaque)`);
    }
    return material;
  }

  node(raw: unknown, path: string, depth: number): SceneNode | undefined {
    if (!isRecord(raw)) {
      this.problem(path, `expected a node (a map), got ${describeValue(raw)}`);
      return undefined;
    }
    if (depth > SCENE_LIMITS.maxDepth) {
      fail(
        path,
        `nodes are nested more than ${SCENE_LIMITS.maxDepth} levels deep (the limit)`,
        SUMMARY,
      );
    }
    this.nodeCount += 1;
    if (this.nodeCount > SCENE_LIMITS.maxNodes) {
      fail('root', `more than ${SCENE_LIMITS.maxNodes} nodes (the limit)`, SUMMARY);
    }
    const { type, keyed } = this.nodeType(raw, path);
    const name = this.nodeName(raw, path, type);
    const own = this.state(raw, path, type, IDENTITY);
    const keys = this.keys(raw, path, type, keyed, own);
    const id =
      depth === 1
        ? ROOT_ID
        : newId(this.scene, slugify(name).slice(0, MAX_ID_SLUG).replace(/-+$/, ''));
    const children: SceneNode[] = [];
    const rawChildren = raw.children;
    if (Array.isArray(rawChildren)) {
      rawChildren.forEach((child, i) => {
        const node = this.node(child, `${path}.children[${i}]`, depth + 1);
        if (node !== undefined) children.push(node);
      });
    } else if (rawChildren !== undefined && rawChildren !== null) {
      this.problem(
        `${path}.children`,
        `expected a list of nodes, got ${describeValue(rawChildren)}`,
      );
    }
    const base = { id, name, keys, children };
    switch (type) {
      case 'group':
        return { ...base, type };
      case 'mesh':
        return {
          ...base,
          type,
          primitive: this.primitive(raw, path),
          material: this.material(raw, path),
        };
      case 'light': {
        const light: { kind: 'point'; distance: number; ambient?: Color } = {
          kind: 'point',
          distance: 0,
        };
        if (raw.ambient !== undefined && raw.ambient !== null) {
          light.ambient = this.color(raw, 'ambient', path, [0, 0, 0], Infinity);
        }
        return { ...base, type, light };
      }
    }
  }
}

/** A frame label of a `frames` map ("110" or 110) as an integer in range, else undefined. */
function frameNumber(label: string): number | undefined {
  if (!/^\s*\d+(\.0*)?\s*$/.test(label)) return undefined;
  const frame = Number(label);
  return Number.isInteger(frame) && frame <= SCENE_LIMITS.maxFrame ? frame : undefined;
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
    throw new SceneFormatError(problems, { summary: SUMMARY });
  }
  for (const w of doc.warnings) {
    const at = w.linePos?.[0];
    warn(
      `YAML${at ? ` line ${at.line}` : ''}: ${w.message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '')}`,
    );
  }
  try {
    return doc.toJS({ maxAliasCount: MAX_ALIAS_COUNT });
  } catch (error) {
    if (error instanceof ReferenceError && /alias/i.test(error.message)) {
      fail('', 'too many YAML aliases (a resource-exhaustion attack?)', SUMMARY);
    }
    throw error;
  }
}

function importDocument(text: unknown, options: LegacyImportOptions, warn: WarningHandler): Scene {
  if (typeof text !== 'string')
    fail('', `expected the file's text, got ${describeValue(text)}`, SUMMARY);
  checkTextSize(text, SCENE_LIMITS.maxLegacyTextLength);
  if (!/\S/.test(text)) fail('', 'the file is empty', SUMMARY);
  const top = parseYaml(text, warn);
  if (!isRecord(top)) {
    fail('', `expected a YAML map at the top level, got ${describeValue(top)}`, SUMMARY);
  }
  const animated = 'root' in top;
  if (!animated && !('type' in top || 'children' in top || 'name' in top)) {
    fail(
      '',
      'not a modeler scene: expected `frames` and `root`, or a root node at the top level',
      SUMMARY,
    );
  }
  const problems: SceneFormatProblem[] = [];
  const frames = animated ? sceneFrames(top.frames, problems) : [];
  if (animated && top.frames === undefined) warn('frames: missing; keys come from the nodes alone');
  const name = (options.name ?? '').trim().slice(0, SCENE_LIMITS.maxNameLength) || 'Imported scene';
  const importer = new Importer(warn, name, frames);
  importer.problems.push(...problems);
  const root = importer.node(animated ? top.root : top, 'root', 1);
  if (importer.problems.length > 0 || root === undefined) {
    throw new SceneFormatError(
      importer.problems.length > 0 ? importer.problems : [{ path: 'root', message: 'missing' }],
      { summary: SUMMARY },
    );
  }
  let lastFrame = 0;
  for (const frame of [...frames, ...importer.keyFrames]) lastFrame = Math.max(lastFrame, frame);
  const scene: Scene = {
    name,
    fps: LEGACY_FPS,
    endFrame: Math.max(LEGACY_END_FRAME, lastFrame),
    interpolation: 'linear',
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
    throw asSceneFormatError(error, SUMMARY);
  }
  flush();
  return scene;
}
