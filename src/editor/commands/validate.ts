// Argument checks for UI-facing commands. Each returns nothing or throws a
// Refusal with a message meant for the user, before the document is touched.

import {
  type Channel,
  defaultLightParams,
  defaultPrimitive,
  type LightKind,
  type LightParams,
  type Material,
  type NodeState,
  nodeChannels,
  type Primitive,
  type PrimitiveKind,
  rangeProblem,
  type SceneNode,
  VALUE_LIMITS,
  type ValueRange,
} from '../../scene/index.ts';
import { refuse } from './refusal.ts';

/** The kinds commands accept (a string from a script may be anything). */
export const LIGHT_KINDS: ReadonlySet<string> = new Set<LightKind>([
  'point',
  'directional',
  'spot',
  'ambient',
]);
export const PRIMITIVE_KINDS: ReadonlySet<string> = new Set<PrimitiveKind>([
  'box',
  'sphere',
  'cylinder',
  'cone',
  'torus',
  'plane',
  'teapot',
  'placeholder',
]);

/** What setPrimitive takes: any fields of one primitive kind (a whole Primitive is one too). */
export type PrimitivePatch = Partial<Primitive>;

/**
 * The primitive after applying `patch` to `current`, checked. A change of kind
 * starts from that kind's defaults (a box turned sphere gets the default
 * radius), as patchLightParams does for lights; fields the kind does not have
 * are dropped. Throws a Refusal for an unknown kind or a bad size.
 */
export function patchPrimitive(current: Primitive, patch: PrimitivePatch): Primitive {
  const kind = patch?.kind ?? current.kind;
  if (kind === 'model') {
    // A model mesh draws a glTF node of an embedded asset: only an import makes one.
    refuse(
      current.kind === 'model'
        ? 'A model mesh has no sizes to edit: it is drawn from its imported glTF file'
        : 'A model mesh comes only from importing a glTF file (File ▸ Import glTF…)',
    );
  }
  if (!PRIMITIVE_KINDS.has(kind)) refuse(`Unknown primitive ${JSON.stringify(patch)}`);
  const base: Primitive = kind === current.kind ? current : defaultPrimitive(kind);
  const next: Record<string, unknown> = { kind };
  for (const field of Object.keys(base)) {
    if (field === 'kind') continue;
    const given = (patch as Record<string, unknown>)[field];
    next[field] = given !== undefined ? given : (base as unknown as Record<string, unknown>)[field];
  }
  const primitive = next as unknown as Primitive;
  checkPrimitive(primitive);
  return primitive;
}
const CHANNELS: readonly Channel[] = ['translation', 'rotation', 'scale', 'color', 'intensity'];

export function isFiniteNumber(value: unknown): value is number {
  return typeof value === 'number' && Number.isFinite(value);
}

function isTriple(value: unknown, min = Number.NEGATIVE_INFINITY): boolean {
  return (
    Array.isArray(value) && value.length === 3 && value.every((v) => isFiniteNumber(v) && v >= min)
  );
}

/** The channels present in `state` (defined values only). */
export function stateChannels(state: Partial<NodeState>): Channel[] {
  return CHANNELS.filter((c) => state[c] !== undefined);
}

/** A copy of the channels of `state` (vectors copied), dropping anything else a caller passed. */
export function pickState(state: Partial<NodeState>): Partial<NodeState> {
  const out: Partial<NodeState> = {};
  for (const channel of stateChannels(state ?? {})) {
    const value = state[channel];
    (out as Record<string, unknown>)[channel] = Array.isArray(value) ? [...value] : value;
  }
  return out;
}

/** Each channel's supported range (scene/model/limits.ts) and the names of its components in messages. */
const CHANNEL_RANGES: Record<Channel, { range: ValueRange; names: readonly string[] }> = {
  translation: {
    range: VALUE_LIMITS.translation,
    names: ['Translation X', 'Translation Y', 'Translation Z'],
  },
  rotation: { range: VALUE_LIMITS.rotation, names: ['Rotation X', 'Rotation Y', 'Rotation Z'] },
  scale: { range: VALUE_LIMITS.scale, names: ['Scale X', 'Scale Y', 'Scale Z'] },
  color: { range: VALUE_LIMITS.lightColor, names: ['Colour R', 'Colour G', 'Colour B'] },
  intensity: { range: VALUE_LIMITS.intensity, names: ['Intensity'] },
};

/** Refuses `value` outside `range` with limits.ts's sentence, naming the node and the value given. */
function inRange(range: ValueRange, value: number, what: string): void {
  const problem = rangeProblem(range, value, what);
  if (problem !== null) refuse(`${problem}, got ${value}`);
}

/** A state edit must name at least one of the node's channels, each with values in its supported range. */
export function checkState(node: SceneNode, state: Partial<NodeState>): void {
  const given = stateChannels(state);
  if (given.length === 0) refuse(`Nothing to change on ${node.name}`);
  const allowed = nodeChannels(node);
  for (const channel of given) {
    if (!allowed.includes(channel)) refuse(`${node.name} has no ${channel} (only lights do)`);
    const value = state[channel];
    const ok = channel === 'intensity' ? isFiniteNumber(value) : isTriple(value);
    if (!ok) refuse(`Invalid ${channel} for ${node.name}: ${JSON.stringify(value)}`);
    const { range, names } = CHANNEL_RANGES[channel];
    const values = Array.isArray(value) ? value : [value as number];
    values.forEach((v, i) => {
      inRange(range, v, `${node.name}: ${names[i]}`);
    });
  }
}

function positive(value: unknown, what: string): void {
  if (!isFiniteNumber(value)) refuse(`${what} must be a number, got ${JSON.stringify(value)}`);
  inRange(VALUE_LIMITS.size, value, what);
}

export function checkPrimitive(primitive: Primitive): void {
  switch (primitive?.kind) {
    case 'box':
      positive(primitive.width, 'Width');
      positive(primitive.height, 'Height');
      positive(primitive.depth, 'Depth');
      return;
    case 'sphere':
      positive(primitive.radius, 'Radius');
      return;
    case 'cylinder':
      // One radius may be 0 (a cone-like cylinder), not both.
      for (const [v, what] of [
        [primitive.radiusTop, 'Top radius'],
        [primitive.radiusBottom, 'Bottom radius'],
      ] as const) {
        if (!isFiniteNumber(v)) refuse(`${what} must be a number, got ${JSON.stringify(v)}`);
        inRange(VALUE_LIMITS.sizeOrZero, v, what);
      }
      if (primitive.radiusTop === 0 && primitive.radiusBottom === 0) {
        refuse('A cylinder needs a radius greater than 0');
      }
      positive(primitive.height, 'Height');
      return;
    case 'cone':
      positive(primitive.radius, 'Radius');
      positive(primitive.height, 'Height');
      return;
    case 'torus':
      positive(primitive.radius, 'Radius');
      positive(primitive.tube, 'Tube radius');
      return;
    case 'plane':
      positive(primitive.width, 'Width');
      positive(primitive.height, 'Height');
      return;
    case 'teapot':
      positive(primitive.size, 'Size');
      return;
    case 'placeholder':
      if (typeof primitive.sourceType !== 'string') refuse('A placeholder needs its source type');
      return;
    default:
      refuse(`Unknown primitive ${JSON.stringify(primitive)}`);
  }
}

export function checkMaterial(material: Partial<Material>): void {
  for (const field of ['color', 'ambient', 'specular'] as const) {
    const value = material[field];
    if (value !== undefined && !isTriple(value, 0)) {
      refuse(`Material ${field} needs three numbers >= 0, got ${JSON.stringify(value)}`);
    }
  }
  const { shininess, opacity } = material;
  if (shininess !== undefined && !(isFiniteNumber(shininess) && shininess >= 0)) {
    refuse(`Shininess must be a number >= 0, got ${shininess}`);
  }
  if (opacity !== undefined && !(isFiniteNumber(opacity) && opacity >= 0 && opacity <= 1)) {
    refuse(`Opacity must be between 0 and 1, got ${opacity}`);
  }
}

/**
 * The light parameters after applying `patch` to `current`. A change of kind
 * starts from that kind's defaults (a point light turned spot gets a cone),
 * keeping the scene ambient term the original format carries.
 */
export function patchLightParams(current: LightParams, patch: Partial<LightParams>): LightParams {
  const kind = patch.kind ?? current.kind;
  if (!LIGHT_KINDS.has(kind)) refuse(`Unknown light kind '${kind}'`);
  const base: LightParams =
    kind === current.kind ? { ...current } : { ...defaultLightParams(kind), kind };
  if (kind !== current.kind && current.ambient !== undefined) base.ambient = current.ambient;
  const next: LightParams = { ...base, ...patch, kind };
  if (next.distance !== undefined) {
    if (!isFiniteNumber(next.distance)) refuse(`Range must be a number, got ${next.distance}`);
    inRange(VALUE_LIMITS.distance, next.distance, 'Range (0 = infinite)');
  }
  if (
    next.angleDeg !== undefined &&
    !(isFiniteNumber(next.angleDeg) && next.angleDeg > 0 && next.angleDeg <= 90)
  ) {
    refuse(`Spot angle must be in (0°, 90°], got ${next.angleDeg}`);
  }
  if (
    next.penumbra !== undefined &&
    !(isFiniteNumber(next.penumbra) && next.penumbra >= 0 && next.penumbra <= 1)
  ) {
    refuse(`Penumbra must be between 0 and 1, got ${next.penumbra}`);
  }
  if (
    next.ambient !== undefined &&
    !(isTriple(next.ambient, 0) && next.ambient.every((v) => v <= VALUE_LIMITS.lightColor.max))
  ) {
    refuse(
      `Light ambient needs three numbers from 0 to ${VALUE_LIMITS.lightColor.max}, got ${JSON.stringify(next.ambient)}`,
    );
  }
  return next;
}
