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
 * How the segment that LEAVES a key interpolates one channel (format v2).
 * 'auto' (also: absent) follows the scene's `interpolation` exactly as format
 * v1 did: linear or Catmull-Rom for vectors, slerp for quaternion rotations.
 * 'smooth' is for rotations only (a C¹ quaternion spline through the keys).
 */
export type KeyInterpolation = 'auto' | 'constant' | 'linear' | 'catmull-rom' | 'bezier' | 'smooth';
export const KEY_INTERPOLATIONS: readonly KeyInterpolation[] = [
  'auto',
  'constant',
  'linear',
  'catmull-rom',
  'bezier',
  'smooth',
];

/** Blender's Bezier handle types. Absent means 'auto-clamped'. */
export type HandleType = 'auto-clamped' | 'aligned' | 'free' | 'vector';
export const HANDLE_TYPES: readonly HandleType[] = ['auto-clamped', 'aligned', 'free', 'vector'];

/**
 * A remap of the leaving segment's progress before it is interpolated: a CSS
 * preset or cubic-bezier(x1, y1, x2, y2) control points (x1, x2 in [0, 1]).
 */
export type KeyEasing = 'ease-in' | 'ease-out' | 'ease-in-out' | [number, number, number, number];

/** A Bezier handle of one component: an offset from its key, in (frames, value units). */
export type Handle = [number, number];

/** One component's two handles: `in` (frame offset ≤ 0) and `out` (frame offset ≥ 0). */
export interface ComponentHandles {
  in: Handle;
  out: Handle;
}

/**
 * Per-key, per-channel curve settings (format v2). Every field is optional:
 * a key without `curves` (or a channel without an entry) is 'auto' with no
 * easing, exactly as in format v1. `handles` has one entry per component of
 * the channel (3 for vectors, 1 for intensity); when absent they are computed
 * from the neighbouring keys by the handle type's rule (scenes/README.md).
 */
export interface ChannelCurve {
  interpolation?: KeyInterpolation;
  easing?: KeyEasing;
  handleType?: HandleType;
  handles?: ComponentHandles[];
}

/**
 * One key of one node. `frame` is an integer >= 0. A key carries any subset of
 * the node's channels; each channel interpolates over the keys that carry it.
 * `curves` holds per-channel interpolation settings for channels the key
 * carries (format v2; absent on most keys).
 */
export interface Key {
  frame: number;
  translation?: Vec3;
  rotation?: Vec3;
  scale?: Vec3;
  color?: Color;
  intensity?: number;
  curves?: Partial<Record<Channel, ChannelCurve>>;
}

/**
 * How a node's rotation channel interpolates (like Blender's rotation modes).
 * 'quaternion' (the default, format v1's rule): keys are converted to
 * quaternions and interpolated on the shortest arc. 'euler': the three Euler
 * angles interpolate per component, so 0° → 720° spins twice.
 */
export type RotationMode = 'quaternion' | 'euler';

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
  | { kind: 'placeholder'; sourceType: string }
  /**
   * An imported model's mesh: glTF node `node` (index into the asset's
   * `nodes`) of the asset `asset` (a key of Scene.assets), drawn as three.js
   * draws it (its own PBR materials; the node's `material` is unused).
   */
  | { kind: 'model'; asset: string; node: number };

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
  /** Absent means 'quaternion' (format v1's rule). */
  rotationMode?: RotationMode;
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
  /**
   * Binary files the scene uses (format v2), keyed by the lower-case hex
   * SHA-256 of their bytes. Absent when there are none.
   */
  assets?: Record<string, Asset>;
}

/** An embedded file: today a glTF binary (.glb) that 'model' meshes draw from. */
export interface Asset {
  /** The file name it was imported from, for display. */
  name: string;
  mediaType: 'model/gltf-binary';
  /** The file's bytes, base64 (standard alphabet, padded). */
  data: string;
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
