// The zod definition of the JSON scene file (format "keyframe-editor-scene").
//
// This is the single source of truth for the file's structure: parseScene
// (format.ts) validates with it, and scripts/gen-schema.ts turns it into
// scenes/scene.schema.json with z.toJSONSchema. Rules a JSON Schema cannot say
// (unique ids, sorted keys, the frame-0 key carrying every channel) are
// checked or repaired in format.ts after this schema has passed, and are
// described in scenes/README.md.
// The per-key curves (format v2) are in schema-curves.ts, the helpers in
// schema-doc.ts.

import { z } from 'zod';
import { formatLimit, VALUE_LIMITS, type ValueRange } from '../model/limits.ts';
import { KeyCurvesSchema } from './schema-curves.ts';
import { doc, finite, ranged, rangeWords, sceneSchemaRegistry } from './schema-doc.ts';

export { sceneSchemaRegistry } from './schema-doc.ts';

/** Value of the file's `format` field. */
export const SCENE_FORMAT = 'keyframe-editor-scene';
/**
 * The newest format version this code reads and the one it writes. Version 2
 * added per-key curves, node rotationMode, embedded assets and model meshes;
 * a version-1 file is a version-2 file without them and reads unchanged.
 */
export const SCENE_FORMAT_VERSION = 2;

const MIB = 1024 * 1024;

/** Hard limits of the loaders; everything beyond them is rejected with a SceneFormatError. */
export const SCENE_LIMITS = {
  /**
   * Longest accepted text in characters (UTF-16 code units; = bytes for
   * ASCII), not counting embedded model data: 48 MB. Room for a 100 000-key
   * scene pretty-printed with full-precision numbers.
   */
  maxTextLength: 48_000_000,
  /**
   * Largest embedded model, decoded: 100 MiB, the glTF importer's limit
   * (src/gltf MAX_MODEL_BYTES), so every model it accepts can be saved and read
   * back. Its base64 text is 4/3 as long (139.8 million characters).
   */
  maxAssetBytes: 100 * MIB,
  /**
   * All embedded models together, decoded: 200 MiB (two of the largest). The
   * file text may then reach 48 MB + 280 MB; a JavaScript string holds up to
   * 2^29 − 24 (≈ 537 million) characters in V8, and the tab holds the text,
   * the parsed strings and the decoded bytes at once.
   */
  maxTotalAssetBytes: 200 * MIB,
  /**
   * Longest legacy (YAML) file in characters: 1 MB, some 45 times the largest
   * known modeler file. YAML parses far slower than JSON (about 1–2 MB/s, and
   * about 16 µs per character for badly malformed text), so this is what
   * keeps an import, good or bad, within seconds.
   */
  maxLegacyTextLength: 1_000_000,
  /** Deepest node nesting; the root is level 1. */
  maxDepth: 64,
  /** Most nodes in one scene. */
  maxNodes: 100_000,
  /** Largest frame number (and endFrame). At 30 fps that is over nine hours. */
  maxFrame: VALUE_LIMITS.frame.max,
  minFps: VALUE_LIMITS.fps.min,
  maxFps: VALUE_LIMITS.fps.max,
  maxNameLength: 1000,
  maxIdLength: 256,
} as const;

// Messages of vector-valued fields. format.ts reports a bad element at the
// field's own path (`…rotation`, not `…rotation[1]`), recognising these by
// their shared prefix.
export const VECTOR_MESSAGE_PREFIX = 'expected 3 ';
const UNIT_COLOR_MESSAGE = 'expected 3 numbers in [0, 1]';

function triple<T extends z.ZodType>(element: T, message: string) {
  return z.tuple([element, element, element], { error: message });
}

/** Three numbers in `range`, with the vector message format.ts reports at the field's path. */
function rangedTriple(range: ValueRange, description: string) {
  const bounds = rangeWords(range);
  const magnitude =
    range.minMagnitude === undefined
      ? ''
      : `, each at least ${formatLimit(range.minMagnitude)} in magnitude`;
  const message = `expected 3 numbers ${bounds}${magnitude}`;
  return doc(triple(ranged(range, message), message), `${description} (${bounds}${magnitude}).`);
}

const LIGHT_COLOR_MESSAGE = `expected 3 numbers from 0 to ${formatLimit(VALUE_LIMITS.lightColor.max)}`;
/** Material colours: linear RGB in [0, 1]. */
export const TranslationSchema = rangedTriple(
  VALUE_LIMITS.translation,
  'Position in the parent frame, scene units',
);
export const RotationSchema = rangedTriple(
  VALUE_LIMITS.rotation,
  'Euler angles in DEGREES: a about X, then b about Y, then c about Z (R = Rz·Ry·Rx)',
);
export const ScaleSchema = rangedTriple(
  VALUE_LIMITS.scale,
  'Scale factors along the local X, Y, Z axes',
);
export const UnitColorSchema = doc(
  triple(
    finite(UNIT_COLOR_MESSAGE)
      .min(0, { error: UNIT_COLOR_MESSAGE })
      .max(1, { error: UNIT_COLOR_MESSAGE }),
    UNIT_COLOR_MESSAGE,
  ),
  'Linear RGB, each component in [0, 1].',
);
/** Light colours: linear RGB >= 0 (values above 1 brighten). */
export const LightColorSchema = doc(
  triple(ranged(VALUE_LIMITS.lightColor, LIGHT_COLOR_MESSAGE), LIGHT_COLOR_MESSAGE),
  `Linear RGB, each component from 0 to ${formatLimit(VALUE_LIMITS.lightColor.max)} (above 1 brightens).`,
);

export const FrameSchema = doc(
  // `-0` (valid JSON, and >= 0) is read as frame 0: the writer keeps the sign of
  // a zero, so a -0 frame would otherwise stay in every file saved after it.
  z
    .number()
    .int()
    .min(0)
    .max(SCENE_LIMITS.maxFrame)
    .overwrite((frame) => frame + 0),
  `Frame number: an integer in [0, ${SCENE_LIMITS.maxFrame}].`,
);

export const KeySchema = doc(
  z.object({
    frame: FrameSchema,
    translation: TranslationSchema.optional(),
    rotation: RotationSchema.optional(),
    scale: ScaleSchema.optional(),
    color: doc(LightColorSchema.optional(), 'Lights only: emitted colour.'),
    intensity: doc(
      ranged(VALUE_LIMITS.intensity).optional(),
      `Lights only: brightness multiplier, 0 to ${formatLimit(VALUE_LIMITS.intensity.max)}.`,
    ),
    curves: KeyCurvesSchema.optional(),
  }),
  'A key: the node channels set at one frame. Any subset of channels; the frame-0 key carries all of them.',
  'Key',
);

const size = () => ranged(VALUE_LIMITS.size);
const sizeOrZero = () => ranged(VALUE_LIMITS.sizeOrZero);

export const PrimitiveSchema = doc(
  z.discriminatedUnion('kind', [
    z.object({ kind: z.literal('box'), width: size(), height: size(), depth: size() }),
    z.object({ kind: z.literal('sphere'), radius: size() }),
    doc(
      z.object({
        kind: z.literal('cylinder'),
        radiusTop: sizeOrZero(),
        radiusBottom: sizeOrZero(),
        height: size(),
      }),
      'Axis Y, centred on the origin.',
    ),
    doc(
      z.object({ kind: z.literal('cone'), radius: size(), height: size() }),
      'Axis Y, apex up, centred on the origin.',
    ),
    doc(
      z.object({ kind: z.literal('torus'), radius: size(), tube: size() }),
      'Ring in the XY plane (axis Z); radius is the major radius, tube the minor.',
    ),
    doc(
      z.object({ kind: z.literal('plane'), width: size(), height: size() }),
      'In the XZ plane, facing +Y.',
    ),
    doc(
      z.object({ kind: z.literal('teapot'), size: size() }),
      'The classic teapot, up +Y, spout toward +X; size is its half-width in X.',
    ),
    doc(
      z.object({
        kind: z.literal('placeholder'),
        sourceType: z.string().min(1).max(SCENE_LIMITS.maxIdLength),
      }),
      'A mesh type that cannot be built (e.g. the old modeler’s Spline); drawn as a wire box.',
    ),
    doc(
      z.object({
        kind: z.literal('model'),
        asset: z.string().min(1).max(SCENE_LIMITS.maxIdLength),
        node: z.number().int().min(0),
      }),
      'Format version 2: glTF node `node` (an index into the glTF nodes array) of the embedded model `asset` (a key of the file’s assets), drawn with its own materials. A model whose asset the file lacks is read as a placeholder.',
    ),
  ]),
  `Mesh shape and its sizes in scene units, each from ${formatLimit(VALUE_LIMITS.size.min)} to ${formatLimit(VALUE_LIMITS.size.max)} (a cylinder radius may be 0).`,
  'Primitive',
);

export const MaterialSchema = doc(
  z.object({
    color: doc(UnitColorSchema, 'Diffuse colour.'),
    ambient: UnitColorSchema,
    specular: UnitColorSchema,
    shininess: doc(z.number().min(0).max(10_000), 'Phong exponent.'),
    opacity: z.number().min(0).max(1),
  }),
  'Phong material; not animated.',
  'Material',
);

export const LightParamsSchema = doc(
  z.object({
    kind: z.enum(['point', 'directional', 'spot', 'ambient']),
    distance: doc(
      ranged(VALUE_LIMITS.distance).optional(),
      `Point and spot: range in scene units, 0 = infinite, at most ${formatLimit(VALUE_LIMITS.distance.max)}.`,
    ),
    angleDeg: doc(z.number().positive().max(90).optional(), 'Spot: cone half-angle in degrees.'),
    penumbra: doc(z.number().min(0).max(1).optional(), 'Spot: soft edge, 0..1.'),
    ambient: doc(
      LightColorSchema.optional(),
      'Scene-wide ambient term carried by the light (from the old modeler); not animated.',
    ),
  }),
  'Static light parameters. Colour and intensity are animated and live in the keys.',
  'LightParams',
);

const IdSchema = doc(
  z.string().min(1).max(SCENE_LIMITS.maxIdLength),
  'Stable identifier, unique within the scene.',
);
const NameSchema = doc(
  z.string().max(SCENE_LIMITS.maxNameLength),
  'Display name; need not be unique.',
);
const RotationModeSchema = doc(
  z.enum(['quaternion', 'euler']).optional(),
  "Format version 2: how the rotation channel interpolates. 'quaternion' (the default when absent): keys as quaternions on the shortest arc. 'euler': the three keyed angles per component, so 0° → 720° spins twice.",
);
const KeysSchema = doc(
  z.array(KeySchema).default([]),
  'Keys sorted by frame, strictly increasing; the first is at frame 0 and carries every channel of the node.',
);

// Fields in the order serializeScene writes them, so problems are listed in file order.
// Each node variant spells out its `children` getter: a getter is how zod 4
// expresses recursion, and spreading a shared object would call it too early.
const GroupNodeSchema = z.object({
  id: IdSchema,
  name: NameSchema,
  type: z.literal('group'),
  rotationMode: RotationModeSchema,
  keys: KeysSchema,
  get children() {
    return z.array(SceneNodeSchema).default([]);
  },
});

const MeshNodeSchema = z.object({
  id: IdSchema,
  name: NameSchema,
  type: z.literal('mesh'),
  primitive: PrimitiveSchema,
  material: MaterialSchema,
  rotationMode: RotationModeSchema,
  keys: KeysSchema,
  get children() {
    return z.array(SceneNodeSchema).default([]);
  },
});

const LightNodeSchema = z.object({
  id: IdSchema,
  name: NameSchema,
  type: z.literal('light'),
  light: LightParamsSchema,
  rotationMode: RotationModeSchema,
  keys: KeysSchema,
  get children() {
    return z.array(SceneNodeSchema).default([]);
  },
});

/** How many bytes a valid, padded base64 text decodes to (computed, not decoded). */
export function base64ByteLength(data: string): number {
  const padding = data.endsWith('==') ? 2 : data.endsWith('=') ? 1 : 0;
  return (data.length / 4) * 3 - padding;
}

// One character class per character: a backtracking-free scan (about 0.4 s
// for the 140 million characters of a 100 MiB model in V8).
const BASE64 = /^[A-Za-z0-9+/]*={0,2}$/;
const BASE64_MESSAGE =
  'not valid base64 (the characters A–Z, a–z, 0–9, + and /, padded with = to a multiple of 4)';

export const AssetSchema = doc(
  z.object({
    name: doc(
      z.string().max(SCENE_LIMITS.maxNameLength),
      'The file name it was imported from, for display.',
    ),
    mediaType: z.literal('model/gltf-binary'),
    data: doc(
      z
        .string()
        .min(1, { error: 'empty (an embedded model has bytes)', abort: true })
        .regex(BASE64, { error: BASE64_MESSAGE, abort: true })
        .refine((data) => data.length % 4 === 0, { error: BASE64_MESSAGE, abort: true })
        .refine((data) => base64ByteLength(data) <= SCENE_LIMITS.maxAssetBytes, {
          error: (issue) =>
            `the model is ${base64ByteLength(String(issue.input)).toLocaleString('en-US')} bytes; the limit is ${SCENE_LIMITS.maxAssetBytes / MIB} MiB (${SCENE_LIMITS.maxAssetBytes.toLocaleString('en-US')} bytes)`,
        }),
      'The file’s bytes, base64 (standard alphabet, padded).',
    ),
  }),
  'An embedded file: a glTF binary (.glb) that model meshes draw from.',
  'Asset',
);

const AssetsSchema = doc(
  z.record(
    z.string().regex(/^[0-9a-f]{64}$/, {
      error: 'an asset key is the SHA-256 of its bytes: 64 lower-case hex digits',
    }),
    AssetSchema,
  ),
  'Format version 2: embedded files by the lower-case hex SHA-256 of their bytes. Only assets some node uses are written; a reader drops the others with a warning.',
);

export const SceneNodeSchema = doc(
  z.discriminatedUnion('type', [GroupNodeSchema, MeshNodeSchema, LightNodeSchema]),
  'A node: a group, a mesh or a light, with its keys and its children in order. Local matrix T·Rz·Ry·Rx·S.',
  'SceneNode',
);

/** The whole file. */
export const SceneFileSchema = doc(
  z.object({
    $schema: z.string().optional(),
    format: z.literal(SCENE_FORMAT),
    version: doc(
      z.literal([1, SCENE_FORMAT_VERSION]),
      'Format version: 2 is written; 1 (without curves, rotationMode, assets and model meshes) is read unchanged. A reader rejects versions newer than it knows.',
    ),
    name: NameSchema,
    fps: doc(
      z.number().min(SCENE_LIMITS.minFps).max(SCENE_LIMITS.maxFps),
      'Frames per second (may be fractional, e.g. 29.97).',
    ),
    endFrame: doc(FrameSchema, 'Last frame of the timeline, inclusive.'),
    interpolation: doc(
      z.enum(['linear', 'catmull-rom']),
      'How keys are interpolated between frames.',
    ),
    lighting: doc(
      z.enum(['classic', 'physical']).optional(),
      "How the viewport lights the scene: 'physical' (the default when absent) or 'classic' (the 2013 modeler's Blinn-Phong, no tone mapping, black background).",
    ),
    root: SceneNodeSchema,
    assets: AssetsSchema.optional(),
  }),
  'A keyframe-editor scene. Lengths in scene units, angles in degrees, colours linear RGB, frames integers.',
);

export type SceneFileInput = z.input<typeof SceneFileSchema>;

/** The JSON Schema of the scene file, generated from SceneFileSchema (what scenes/scene.schema.json holds). */
export function sceneJsonSchema(): Record<string, unknown> {
  const generated = z.toJSONSchema(SceneFileSchema, {
    io: 'input',
    target: 'draft-2020-12',
    metadata: sceneSchemaRegistry,
  }) as Record<string, unknown>;
  const { $schema, ...rest } = generated;
  return { $schema, title: 'Keyframe-editor scene', ...rest };
}

/** sceneJsonSchema() as the exact text of scenes/scene.schema.json (2-space JSON, trailing newline). */
export function sceneJsonSchemaText(): string {
  return `${JSON.stringify(sceneJsonSchema(), null, 2)}\n`;
}
