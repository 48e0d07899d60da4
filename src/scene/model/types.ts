// The scene document's data model. Plain data (JSON-shaped) so that it can be
// deep-compared, cloned with structuredClone and serialised as it is.
//
// Units and conventions:
// - lengths in scene units; angles in DEGREES; rotation is Euler (a, b, c):
//   rotate a about X, then b about Y, then c about Z (q = qz·qy·qx, the
//   src/anim convention; three.js Euler order 'ZYX').
// - colours are linear RGB in [0, 1] (values above 1 allowed for lights).
// - frames are integers >= 0; fps converts frames to seconds.
// - a node's local matrix is T · Rz · Ry · Rx · S.

export type Vec3 = [number, number, number];
export type Color = [number, number, number];
/** A unit quaternion stored x, y, z, w. */
export type Quat = [number, number, number, number];

export type Interpolation = 'linear' | 'catmull-rom';

/**
 * How the viewport lights the scene. 'physical': three.js physically based
 * shading (sRGB output, tone mapping). 'classic': the CS 4621 (2013) modeler's
 * per-pixel Blinn-Phong on a black background, colours used as display values.
 */
export type Lighting = 'classic' | 'physical';

/** The channels a key may carry. color and intensity exist on lights only. */
export type Channel = 'translation' | 'rotation' | 'scale' | 'color' | 'intensity';
export const TRANSFORM_CHANNELS: readonly Channel[] = ['translation', 'rotation', 'scale'];
export const LIGHT_CHANNELS: readonly Channel[] = [
  'translation',
  'rotation',
  'scale',
  'color',
  'intensity',
];

/** The state of a node's animatable channels (what a key stores, all present). */
export interface NodeState {
  translation: Vec3;
  /** Euler degrees, X then Y then Z. */
  rotation: Vec3;
  scale: Vec3;
  /** Lights only. */
  color?: Color;
  /** Lights only. */
  intensity?: number;
}

/**
 * One key of one node. `frame` is an integer >= 0. A key carries any subset of
 * the node's channels; each channel interpolates over the keys that carry it.
 */
export interface Key {
  frame: number;
  translation?: Vec3;
  rotation?: Vec3;
  scale?: Vec3;
  color?: Color;
  intensity?: number;
}

/** Mesh primitives and their size parameters (scene units). */
export type Primitive =
  | { kind: 'box'; width: number; height: number; depth: number }
  | { kind: 'sphere'; radius: number }
  /** Axis Y, centred on the origin. */
  | { kind: 'cylinder'; radiusTop: number; radiusBottom: number; height: number }
  /** Axis Y, apex up, centred on the origin. */
  | { kind: 'cone'; radius: number; height: number }
  /** Ring in the XY plane (axis Z): `radius` is the major radius, `tube` the minor. */
  | { kind: 'torus'; radius: number; tube: number }
  /** In the XZ plane, facing +Y. */
  | { kind: 'plane'; width: number; height: number }
  /** The classic teapot, up +Y, spout toward +X; `size` is its half-width in X. */
  | { kind: 'teapot'; size: number }
  /** A mesh type we cannot build (e.g. the old modeler's Spline / RevMesh). Drawn as a wire box. */
  | { kind: 'placeholder'; sourceType: string };

export type PrimitiveKind = Primitive['kind'];

/** Phong-style material. Carries the original modeler's ambient / diffuse / specular / shininess. */
export interface Material {
  /** Diffuse colour. */
  color: Color;
  ambient: Color;
  specular: Color;
  shininess: number;
  opacity: number;
}

export type LightKind = 'point' | 'directional' | 'spot' | 'ambient';

export interface LightParams {
  kind: LightKind;
  /** Point and spot: range in scene units, 0 = infinite. */
  distance?: number;
  /** Spot: cone half-angle in degrees. */
  angleDeg?: number;
  /** Spot: 0..1 soft edge. */
  penumbra?: number;
  /** The original modeler's scene-wide ambient term carried by its lights (not animated). */
  ambient?: Color;
}

interface NodeBase {
  /** Stable, unique within the scene. */
  id: string;
  /** Display name; not necessarily unique. */
  name: string;
  /** Sorted by frame, strictly increasing; frame 0 is always present and carries every channel. */
  keys: Key[];
  /** In order. */
  children: SceneNode[];
}

export interface GroupNode extends NodeBase {
  type: 'group';
}

export interface MeshNode extends NodeBase {
  type: 'mesh';
  primitive: Primitive;
  material: Material;
}

export interface LightNode extends NodeBase {
  type: 'light';
  light: LightParams;
}

export type SceneNode = GroupNode | MeshNode | LightNode;
export type NodeType = SceneNode['type'];

export interface Scene {
  name: string;
  /** Frames per second, > 0. Default 30. */
  fps: number;
  /** Last frame of the timeline (inclusive). Default 300, as in the original. */
  endFrame: number;
  interpolation: Interpolation;
  /** Absent means 'physical' (files from before the field, new scenes); legacy imports are 'classic'. */
  lighting?: Lighting;
  root: SceneNode;
}

/** What evaluateScene returns per node. */
export interface NodePose {
  translation: Vec3;
  /** Euler degrees, X then Y then Z. */
  rotation: Vec3;
  quaternion: Quat;
  scale: Vec3;
  color?: Color;
  intensity?: number;
}

/** Called by the loaders with a human-readable note when they repair or approximate something. */
export type WarningHandler = (message: string) => void;
