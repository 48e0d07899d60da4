// Creating documents and nodes, and the defaults a new node starts from.
// Factories return detached nodes (insert them with addNode) whose full
// default state is keyed at frame 0, so they are valid documents on their own.

import { assertFrame, copyChannel } from './frames.ts';
import { newId } from './ids.ts';
import type { ReadonlySceneNode } from './readonly.ts';
import {
  type Channel,
  type Color,
  type GroupNode,
  type Interpolation,
  type Key,
  LIGHT_CHANNELS,
  type Lighting,
  type LightKind,
  type LightNode,
  type LightParams,
  type Material,
  type MeshNode,
  type NodeState,
  type Primitive,
  type PrimitiveKind,
  type Scene,
  type SceneNode,
  TRANSFORM_CHANNELS,
} from './types.ts';

export const ROOT_ID = 'root';

export interface SceneInit {
  name?: string;
  /** Frames per second, > 0. */
  fps?: number;
  /** Last frame of the timeline (inclusive), integer >= 0. */
  endFrame?: number;
  interpolation?: Interpolation;
  /** Omitted: 'physical' (no field in the document). */
  lighting?: Lighting;
}

/** A new document: a 'Root' group (id 'root') keyed at frame 0 with the identity transform. */
export function createScene(init: SceneInit = {}): Scene {
  const fps = init.fps ?? 30;
  const endFrame = init.endFrame ?? 300;
  if (!(Number.isFinite(fps) && fps > 0)) {
    throw new RangeError(`fps must be a finite number > 0, got ${fps}`);
  }
  if (!(Number.isInteger(endFrame) && endFrame >= 0)) {
    throw new RangeError(`endFrame must be an integer >= 0, got ${endFrame}`);
  }
  const root: GroupNode = {
    id: ROOT_ID,
    name: 'Root',
    type: 'group',
    keys: [{ frame: 0, ...identityTransform() }],
    children: [],
  };
  return {
    name: init.name ?? 'Untitled',
    fps,
    endFrame,
    interpolation: init.interpolation ?? 'linear',
    ...(init.lighting === undefined ? {} : { lighting: init.lighting }),
    root,
  };
}

/** The channels a node animates: the transform, plus colour and intensity on lights. */
export function nodeChannels(node: ReadonlySceneNode): readonly Channel[] {
  return node.type === 'light' ? LIGHT_CHANNELS : TRANSFORM_CHANNELS;
}

function identityTransform(): Pick<NodeState, 'translation' | 'rotation' | 'scale'> {
  return { translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] };
}

function defaultIntensity(kind: LightKind): number {
  // An ambient light at full strength washes out the scene; 0.3 reads as fill.
  return kind === 'ambient' ? 0.3 : 1;
}

/** The identity transform, plus white at the kind's default intensity for lights. */
export function defaultState(node: ReadonlySceneNode): NodeState {
  const state: NodeState = identityTransform();
  if (node.type === 'light') {
    state.color = [1, 1, 1];
    state.intensity = defaultIntensity(node.light.kind);
  }
  return state;
}

/** Default sizes in scene units: each primitive about one unit across. */
export function defaultPrimitive(kind: PrimitiveKind): Primitive {
  switch (kind) {
    case 'box':
      return { kind, width: 1, height: 1, depth: 1 };
    case 'sphere':
      return { kind, radius: 0.5 };
    case 'cylinder':
      return { kind, radiusTop: 0.5, radiusBottom: 0.5, height: 1 };
    case 'cone':
      return { kind, radius: 0.5, height: 1 };
    case 'torus':
      return { kind, radius: 0.5, tube: 0.2 };
    case 'plane':
      return { kind, width: 2, height: 2 };
    case 'teapot':
      return { kind, size: 0.5 };
    case 'placeholder':
      return { kind, sourceType: 'unknown' };
    case 'model':
      throw new TypeError('A model mesh has no default: it comes from an imported glTF asset');
    default:
      throw new TypeError(`Unknown primitive kind '${String(kind satisfies never)}'`);
  }
}

/** A light-grey diffuse Phong material with a soft highlight. */
export function defaultMaterial(): Material {
  const grey: Color = [0.8, 0.8, 0.8];
  return {
    color: grey,
    ambient: [0, 0, 0],
    specular: [0.3, 0.3, 0.3],
    shininess: 40,
    opacity: 1,
  };
}

/** Default parameters per light kind (spot: 30° half-angle, 0.2 penumbra; range 0 = infinite). */
export function defaultLightParams(kind: LightKind): LightParams {
  switch (kind) {
    case 'point':
      return { kind, distance: 0 };
    case 'spot':
      return { kind, distance: 0, angleDeg: 30, penumbra: 0.2 };
    case 'directional':
    case 'ambient':
      return { kind };
    default:
      throw new TypeError(`Unknown light kind '${String(kind satisfies never)}'`);
  }
}

const PRIMITIVE_NAMES: Record<PrimitiveKind, string> = {
  box: 'Box',
  sphere: 'Sphere',
  cylinder: 'Cylinder',
  cone: 'Cone',
  torus: 'Torus',
  plane: 'Plane',
  teapot: 'Teapot',
  placeholder: 'Placeholder',
  model: 'Model',
};

const LIGHT_NAMES: Record<LightKind, string> = {
  point: 'Point Light',
  directional: 'Directional Light',
  spot: 'Spot Light',
  ambient: 'Ambient Light',
};

/** A detached group with a fresh id, its identity state keyed at frame 0. */
export function createGroup(scene: Scene, name = 'Group'): GroupNode {
  return {
    id: newId(scene, name),
    name,
    type: 'group',
    keys: [{ frame: 0, ...identityTransform() }],
    children: [],
  };
}

/**
 * A detached mesh with a fresh id: the given primitive (copied) or the kind's
 * default size, the default material, identity state keyed at frame 0.
 */
export function createMesh(
  scene: Scene,
  kindOrPrimitive: PrimitiveKind | Primitive,
  name?: string,
): MeshNode {
  const primitive =
    typeof kindOrPrimitive === 'string'
      ? defaultPrimitive(kindOrPrimitive)
      : structuredClone(kindOrPrimitive);
  const displayName = name ?? PRIMITIVE_NAMES[primitive.kind];
  return {
    id: newId(scene, displayName),
    name: displayName,
    type: 'mesh',
    primitive,
    material: defaultMaterial(),
    keys: [{ frame: 0, ...identityTransform() }],
    children: [],
  };
}

/** A detached light with a fresh id and the kind's default parameters and state keyed at frame 0. */
export function createLight(scene: Scene, kind: LightKind, name?: string): LightNode {
  const displayName = name ?? LIGHT_NAMES[kind];
  const node: LightNode = {
    id: newId(scene, displayName),
    name: displayName,
    type: 'light',
    light: defaultLightParams(kind),
    keys: [],
    children: [],
  };
  node.keys.push({ frame: 0, ...defaultState(node) });
  return node;
}

/**
 * Makes one node's key list valid for the document, in place: frames checked
 * (integers >= 0, no duplicates), keys sorted, and a frame-0 key carrying every
 * channel. A channel missing at frame 0 takes the value of the first key that
 * carries it (what evaluation already holds before that key, so the animation
 * does not change), or the node's default when no key carries it.
 */
export function completeFrameZeroKey(node: SceneNode): void {
  const keys = node.keys;
  for (const key of keys) key.frame = assertFrame(key.frame, `Key frame of node '${node.id}'`);
  let sorted = true;
  for (let i = 1; i < keys.length; i++) {
    if (keys[i].frame <= keys[i - 1].frame) sorted = false;
  }
  if (!sorted) {
    keys.sort((a, b) => a.frame - b.frame);
    for (let i = 1; i < keys.length; i++) {
      if (keys[i].frame === keys[i - 1].frame) {
        throw new Error(`Node '${node.id}' has two keys at frame ${keys[i].frame}`);
      }
    }
  }
  if (keys.length === 0 || keys[0].frame !== 0) keys.unshift({ frame: 0 });
  const first = keys[0];
  const defaults: Key = { frame: 0, ...defaultState(node) };
  for (const channel of nodeChannels(node)) {
    if (first[channel] !== undefined) continue;
    const source = keys.find((key) => key[channel] !== undefined) ?? defaults;
    copyChannel(source, first, channel);
  }
}
