// How the CS 4621 modeler's nodes become scene nodes (see legacy.ts for the
// mapping and the reading of the YAML). One Importer walks one file's node
// tree, collecting problems (reported together) and warnings (repairs).

import { newId, slugify } from '../model/ids.ts';
import { createScene, ROOT_ID } from '../model/model.ts';
import type {
  Color,
  Key,
  Material,
  Primitive,
  Scene,
  SceneNode,
  Vec3,
  WarningHandler,
} from '../model/types.ts';
import { describeValue, fail, isRecord, type SceneFormatProblem } from './format-errors.ts';
import { SCENE_LIMITS } from './schema.ts';

export const LEGACY_SUMMARY = 'Cannot import the legacy scene';
/** The original's Animation panel ran 0–300. */
export const LEGACY_END_FRAME = 300;
export const LEGACY_FPS = 30;
/** Longest slug an id is derived from, so ids stay readable and within the format's limit. */
const MAX_ID_SLUG = 48;
/** Most missing frames a warning names; the rest are counted. */
const LISTED_FRAMES = 10;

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

export class Importer {
  readonly problems: SceneFormatProblem[] = [];
  /** Holds the id index that newId uses; its root is replaced at the end. */
  readonly scene: Scene;
  private nodeCount = 0;
  /** Every frame a key was made at, for endFrame. */
  readonly keyFrames = new Set<number>();
  private readonly sceneFrameSet: ReadonlySet<number>;

  constructor(
    readonly warn: WarningHandler,
    name: string,
    /** The file's scene-wide keyframe list (animated files, no duplicates), to spot missing snapshots. */
    private readonly sceneFrames: readonly number[],
  ) {
    this.scene = createScene({ name, fps: LEGACY_FPS, endFrame: LEGACY_END_FRAME });
    this.sceneFrameSet = new Set(sceneFrames);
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
    const missing = this.missingFrames(byFrame);
    if (missing.count > 0) {
      const more = missing.count > missing.first.length ? `, … (${missing.count} in all)` : '';
      this.warn(
        `${path}.frames: no snapshot for frame(s) ${missing.first.join(', ')}${more} of the file's frames`,
      );
    }
    return [...byFrame.keys()].sort((a, b) => a - b).map((f) => byFrame.get(f)!);
  }

  /**
   * How many of the file's frames a node has no snapshot for, and the first
   * few. Costs O(the node's snapshots), not O(the file's frames): with every
   * node listing all of them, 200 000 frames and 3 000 nodes took minutes.
   */
  private missingFrames(byFrame: ReadonlyMap<number, Key>): { count: number; first: number[] } {
    let present = 0;
    for (const frame of byFrame.keys()) if (this.sceneFrameSet.has(frame)) present += 1;
    const count = this.sceneFrames.length - present;
    const first: number[] = [];
    // Passes at most one frame per snapshot before it has found the ones it names.
    for (const frame of this.sceneFrames) {
      if (first.length === Math.min(count, LISTED_FRAMES)) break;
      if (!byFrame.has(frame)) first.push(frame);
    }
    return { count, first };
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
        LEGACY_SUMMARY,
      );
    }
    this.nodeCount += 1;
    if (this.nodeCount > SCENE_LIMITS.maxNodes) {
      fail('root', `more than ${SCENE_LIMITS.maxNodes} nodes (the limit)`, LEGACY_SUMMARY);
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
export function frameNumber(label: string): number | undefined {
  if (!/^\s*\d+(\.0*)?\s*$/.test(label)) return undefined;
  const frame = Number(label);
  return Number.isInteger(frame) && frame <= SCENE_LIMITS.maxFrame ? frame : undefined;
}
