// Exporter to the YAML scene files of the CS 4621 (Cornell, Fall 2013) Java
// modeler: the inverse of legacy.ts, so that work done here can go back to the
// course's program. Format: /work/shared/fixtures/cs4621/FORMAT.md.
//
// What the format holds, and how this writes it:
//   - always the animated layout (`frames` + `root`), every node
//     `*Keyframeable` with a snapshot at every frame of the scene's keyframe
//     list, as the modeler wrote them; a snapshot is the node's evaluated state
//     there, so keys that carry only some channels come out complete.
//   - groups → SceneNode; meshes → MeshNode with one of the five unit meshes
//     (Cube [-1, 1]³, Sphere r 1, Cylinder r 1 h 2, Torus 0.75 / 0.25, Teapot
//     half-width 1), the primitive's size folded into the node's scaling (for
//     a node with children, into a child mesh of the same name inside a group
//     that carries the node's transform, so the children are not scaled);
//     lights → LightNode, `intensity` = colour × intensity, translation written
//     as 4 numbers (x, y, z, 1) as the modeler did.
//   - everything else is dropped or approximated, and each such loss is listed
//     in `dropped` (one line per kind of loss) for the user to read.
// Numbers are written as YAML 1.1 floats (always with a '.'), names quoted
// whenever YAML 1.1 (SnakeYAML) could read them as anything but a string.

import { stateAt } from '../eval/evaluate.ts';
import { keyframeList } from '../model/keys.ts';
import { nodeChannels } from '../model/model.ts';
import { walkNodes } from '../model/tree.ts';
import type {
  Color,
  LightNode,
  MeshNode,
  NodeState,
  Scene,
  SceneNode,
  Vec3,
} from '../model/types.ts';

/** The original's frame rate and timeline (its Animation panel ran 0–300 at 30 fps). */
const LEGACY_FPS = 30;
const LEGACY_LAST_FRAME = 300;
/** Thickness of the flat Cube a plane becomes (scene units): thin, but a regular matrix. */
const PLANE_THICKNESS = 0.001;

export interface LegacyExport {
  /** The file's text (YAML). */
  text: string;
  /** What the format could not express, one human-readable line per kind of loss; empty when nothing was lost. */
  dropped: string[];
}

/** The legacy mesh a primitive becomes, and the scaling that gives the unit mesh its size. */
interface LegacyMesh {
  type: 'Cube' | 'Sphere' | 'Cylinder' | 'Torus' | 'Teapot';
  size: Vec3;
}

/** Collects losses by kind, naming the first few nodes of each. */
class Losses {
  private readonly byKind = new Map<string, string[]>();
  add(kind: string, nodeName: string): void {
    const names = this.byKind.get(kind) ?? [];
    names.push(nodeName);
    this.byKind.set(kind, names);
  }
  note(message: string): void {
    this.byKind.set(message, []);
  }
  lines(): string[] {
    const listed = 3;
    return [...this.byKind].map(([kind, names]) => {
      if (names.length === 0) return kind;
      const quoted = names.slice(0, listed).map((n) => JSON.stringify(n));
      const more = names.length > listed ? ` and ${names.length - listed} more` : '';
      return `${kind}: ${quoted.join(', ')}${more}`;
    });
  }
}

// ------------------------------------------------------------ YAML scalars

/** YAML 1.1 words SnakeYAML reads as booleans or null. */
const YAML11_WORDS = /^(y|n|yes|no|true|false|on|off|null)$/i;

/** A string as a YAML scalar: plain when unambiguous, else double-quoted with ASCII-only escapes. */
function yamlString(text: string): string {
  if (/^[A-Za-z_][A-Za-z0-9_ .-]*$/.test(text) && !text.endsWith(' ') && !YAML11_WORDS.test(text)) {
    return text;
  }
  // JSON's escapes (\" \\ \n \t \uXXXX) are YAML's too; anything outside
  // printable ASCII is escaped as well, so the file reads the same in any encoding.
  return JSON.stringify(text).replace(
    /[^\x20-\x7e]/g,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
}

/** A number as a YAML 1.1 float, which needs a '.' ('1.0', '1.0e-7', '-0.0'), as SnakeYAML writes Java floats. */
function yamlFloat(value: number): string {
  if (Object.is(value, -0)) return '-0.0';
  const text = String(value);
  const e = text.indexOf('e');
  const mantissa = e < 0 ? text : text.slice(0, e);
  const withDot = mantissa.includes('.') ? mantissa : `${mantissa}.0`;
  return e < 0 ? withDot : `${withDot}e${text.slice(e + 1)}`;
}

function yamlList(values: readonly number[]): string {
  return `[${values.map(yamlFloat).join(', ')}]`;
}

/** rgb plus alpha 1, as the modeler's rgba colours. */
function rgba(color: readonly number[]): string {
  return yamlList([color[0], color[1], color[2], 1]);
}

// ------------------------------------------------------------ mapping

function legacyMesh(node: MeshNode, losses: Losses): LegacyMesh | undefined {
  const p = node.primitive;
  switch (p.kind) {
    case 'box':
      return { type: 'Cube', size: [p.width / 2, p.height / 2, p.depth / 2] };
    case 'sphere':
      return { type: 'Sphere', size: [p.radius, p.radius, p.radius] };
    case 'cylinder': {
      if (p.radiusTop !== p.radiusBottom) {
        losses.add('a tapered cylinder became a straight one (the larger radius)', node.name);
      }
      const r = Math.max(p.radiusTop, p.radiusBottom);
      return { type: 'Cylinder', size: [r, p.height / 2, r] };
    }
    case 'torus': {
      // The unit torus has tube / radius = 1/3; another ratio keeps the outer radius.
      if (Math.abs(p.tube * 3 - p.radius) > 1e-9 * p.radius) {
        losses.add('a torus of other proportions than 3 : 1 kept only its outer radius', node.name);
      }
      const k = (p.radius + p.tube) / 1;
      return { type: 'Torus', size: [k, k, k] };
    }
    case 'teapot':
      return { type: 'Teapot', size: [p.size, p.size, p.size] };
    case 'plane':
      losses.add('a plane became a flat Cube', node.name);
      return { type: 'Cube', size: [p.width / 2, PLANE_THICKNESS / 2, p.height / 2] };
    case 'cone':
      losses.add('a cone has no counterpart; exported as an empty node (children kept)', node.name);
      return undefined;
    case 'placeholder':
      losses.add(
        'a placeholder (a mesh type read but not built, e.g. Spline) carries no geometry; exported as an empty node',
        `${node.name} (${p.sourceType})`,
      );
      return undefined;
  }
}

function materialYaml(node: MeshNode, losses: Losses): string {
  const m = node.material;
  if (m.opacity < 1) losses.add('transparency (the modeler drew every mesh opaque)', node.name);
  return (
    `{type: PhongMaterial, ambient: ${rgba(m.ambient)}, diffuse: ${rgba(m.color)}, ` +
    `specular: ${rgba(m.specular)}, shininess: ${yamlFloat(m.shininess)}}`
  );
}

/** A light's `intensity` (colour × intensity) in one state. */
function lightIntensity(state: NodeState): Color {
  const c = state.color ?? [1, 1, 1];
  const i = state.intensity ?? 1;
  return [c[0] * i, c[1] * i, c[2] * i];
}

/** The modeler's per-light ambient term: `light.ambient`, or an ambient light's own colour. */
function lightAmbient(node: LightNode, frame0: NodeState): Color | undefined {
  if (node.light.kind === 'ambient') return lightIntensity(frame0);
  return node.light.ambient;
}

function noteLight(node: LightNode, states: readonly NodeState[], losses: Losses): void {
  const kind = node.light.kind;
  if (kind === 'directional' || kind === 'spot') {
    losses.add(`a ${kind} light became a point light at its position`, node.name);
  }
  if (kind === 'ambient') {
    losses.add('an ambient light became a dark light carrying it as its ambient term', node.name);
    if (states.some((s) => lightIntensity(s).some((c, i) => c !== lightIntensity(states[0])[i]))) {
      losses.add("an ambient light's animation (the ambient term is not keyframed)", node.name);
    }
  }
  if ((node.light.distance ?? 0) > 0) losses.add("a light's range (no fall-off there)", node.name);
  const varies = (get: (s: NodeState) => unknown) =>
    states.some((s) => JSON.stringify(get(s)) !== JSON.stringify(get(states[0])));
  if (varies((s) => s.color) && varies((s) => s.intensity)) {
    losses.add(
      'colour and intensity animated together are multiplied per key, so in-betweens differ slightly',
      node.name,
    );
  }
}

// ------------------------------------------------------------ writing

interface Writer {
  scene: Scene;
  frames: readonly number[];
  losses: Losses;
  lines: string[];
}

/** One node's scalar fields for a given state (everything but `frames` and `children`). */
function stateFields(type: string, out: OutNode, state: NodeState): string[] {
  const light = out.type === 'LightNode';
  const t = state.translation;
  return [
    `type: ${type}`,
    `name: ${yamlString(out.name)}`,
    `translation: ${light ? yamlList([t[0], t[1], t[2], 1]) : yamlList(t)}`,
    `rotation: ${yamlList(state.rotation)}`,
    `scaling: ${yamlList(state.scale)}`,
    ...out.extra(state),
  ];
}

/** A node to write: the base type, its state per frame and its type-specific fields. */
interface OutNode {
  type: 'SceneNode' | 'MeshNode' | 'LightNode';
  name: string;
  states: NodeState[];
  /** The type-specific fields (mesh, material, intensity, ambient) of one state. */
  extra: (state: NodeState) => string[];
  children: readonly OutNode[] | null;
  /** Scene children still to convert (null when `children` is set). */
  sceneChildren: readonly SceneNode[];
}

const NO_FIELDS = (): string[] => [];

function scaled(state: NodeState, size: Vec3): NodeState {
  const s = state.scale;
  return { ...state, scale: [s[0] * size[0], s[1] * size[1], s[2] * size[2]] };
}

function isUnit(size: Vec3): boolean {
  return size[0] === 1 && size[1] === 1 && size[2] === 1;
}

function convert(node: SceneNode, w: Writer): OutNode {
  const states = w.frames.map((frame) => stateAt(node, frame, w.scene.interpolation));
  const base = { name: node.name, states, children: null, sceneChildren: node.children };
  if (node.type === 'group') return { ...base, type: 'SceneNode', extra: NO_FIELDS };
  if (node.type === 'light') {
    noteLight(node, states, w.losses);
    const ambient = lightAmbient(node, states[0]);
    const dark = node.light.kind === 'ambient';
    const extra = (s: NodeState) => [
      `intensity: ${rgba(dark ? [0, 0, 0] : lightIntensity(s))}`,
      ...(ambient ? [`ambient: ${rgba(ambient)}`] : []),
    ];
    return { ...base, type: 'LightNode', extra };
  }
  const mesh = legacyMesh(node, w.losses);
  if (mesh === undefined) return { ...base, type: 'SceneNode', extra: NO_FIELDS };
  const fields = [`mesh: {type: ${mesh.type}}`, `material: ${materialYaml(node, w.losses)}`];
  const extra = () => fields;
  if (isUnit(mesh.size)) return { ...base, type: 'MeshNode', extra };
  if (node.children.length === 0) {
    return { ...base, type: 'MeshNode', states: states.map((s) => scaled(s, mesh.size)), extra };
  }
  // The size goes on a child mesh, so that the node's children keep their scale.
  w.losses.add(
    'a sized mesh with children became a group (its transform) holding the mesh (its size)',
    node.name,
  );
  const sizeState: NodeState = { translation: [0, 0, 0], rotation: [0, 0, 0], scale: mesh.size };
  const inner: OutNode = {
    type: 'MeshNode',
    name: node.name,
    states: w.frames.map(() => sizeState),
    extra,
    children: [],
    sceneChildren: [],
  };
  return {
    ...base,
    type: 'SceneNode',
    extra: NO_FIELDS,
    children: [inner, ...node.children.map((c) => convert(c, w))],
  };
}

function writeNode(out: OutNode, w: Writer, indent: string, bullet: boolean): void {
  // The node's own fields hold its state at frame 0, where the modeler saved.
  const fields = stateFields(`${out.type}Keyframeable`, out, out.states[0]);
  const first = bullet ? `${indent}- ` : indent;
  const rest = bullet ? `${indent}  ` : indent;
  fields.forEach((field, i) => {
    w.lines.push(`${i === 0 ? first : rest}${field}`);
  });
  w.lines.push(`${rest}frames:`);
  w.frames.forEach((frame, i) => {
    const snapshot = stateFields(out.type, out, out.states[i]);
    w.lines.push(`${rest}  ${frame}: {${[...snapshot, 'children: []'].join(', ')}}`);
  });
  const children = out.children ?? out.sceneChildren.map((c) => convert(c, w));
  if (children.length === 0) {
    w.lines.push(`${rest}children: []`);
    return;
  }
  w.lines.push(`${rest}children:`);
  for (const child of children) writeNode(child, w, rest, true);
}

function noteScene(scene: Scene, frames: readonly number[], losses: Losses): void {
  if (scene.fps !== LEGACY_FPS) {
    losses.note(`the frame rate (${scene.fps} fps; the course program plays at ${LEGACY_FPS})`);
  }
  const last = frames[frames.length - 1];
  if (last > LEGACY_LAST_FRAME) {
    losses.note(
      `keyframes after frame ${LEGACY_LAST_FRAME} (up to ${last}), which the course program's timeline does not reach`,
    );
  }
  if (scene.interpolation === 'catmull-rom') {
    losses.note(
      'the interpolation (Catmull-Rom): the file does not store it; tick "Cubic spline interp." in the course program',
    );
    // Resampling a channel at frames where it had no key changes its spline.
    for (const node of walkNodes(scene)) {
      const channels = nodeChannels(node);
      const partial = node.keys.some((k) => channels.some((c) => k[c] === undefined));
      if (partial || node.keys.length !== frames.length) {
        losses.add(
          'curves between keys differ slightly (every node is keyed at every keyframe)',
          node.name,
        );
      }
    }
  }
}

/**
 * The scene as a CS 4621 modeler file (YAML, the animated layout), and the
 * list of what that format could not express. Never throws for a valid scene.
 * `importLegacyScene(text)` evaluates like `scene` wherever nothing was dropped.
 */
export function exportLegacyScene(scene: Scene): LegacyExport {
  const frames = keyframeList(scene);
  const losses = new Losses();
  noteScene(scene, frames, losses);
  const w: Writer = { scene, frames, losses, lines: [] };
  w.lines.push(`frames: {${frames.map((f) => `${f}: ${f}`).join(', ')}}`);
  w.lines.push('root:');
  writeNode(convert(scene.root, w), w, '  ', false);
  return { text: `${w.lines.join('\n')}\n`, dropped: losses.lines() };
}
