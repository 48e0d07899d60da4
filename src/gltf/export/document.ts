// The scene document → a gltf-transform Document → .glb bytes.
//
// Nodes: one glTF node per document node, same hierarchy, names and order;
// the node's id is kept in `extras.id`. Its TRS is the frame-0 key (every
// channel is keyed there): the rest pose. One animation (named after the
// scene) holds every channel with two or more keys, each over the keys that
// carry that channel (the document's rule), through `samplerFor` (curves.ts)
// or, for a channel with per-key curves, `curvedSampler` (keyed-curves.ts:
// exact segments kept, the others sampled at the frames inside them, their
// count in `notes`).
//
// Lights (KHR_lights_punctual; directional and spot along the node's −Z, as
// in the viewport): glTF intensity = ours × π (the viewport's three.js light
// is ours × π; three's GLTFLoader maps glTF intensity 1 : 1). glTF colours
// stop at 1: a light whose colour keys go above 1 has them divided by their
// largest component s and its intensities multiplied by s (the product, which
// is what lights the scene, is unchanged and still interpolates exactly).
// Colour and intensity animate through KHR_animation_pointer, with their
// per-key curves: the sampler is made from the rescaled track (key values and
// Bezier control values scaled alike, scaledTrack). glTF lights fall
// off with distance² (the viewport's do not) and have no ambient kind: an
// ambient light is exported as an empty node (listed in `notes`).
//
// Imported models: a 'model' mesh gets its glTF node's mesh and materials
// copied from the asset (models.ts); one whose asset is missing or cannot be
// read is exported as the placeholder box, with a note.

import {
  type Accessor,
  type Animation,
  type Buffer,
  Document,
  type Node,
  WebIO,
} from '@gltf-transform/core';
import { KHRLightsPunctual, KHRONOS_EXTENSIONS, type Light } from '@gltf-transform/extensions';
import type { Track } from '../../anim/index.ts';
import {
  buildNodeTracks,
  type Channel,
  type DeepReadonly,
  type Interpolation,
  type LightNode,
  type MeshNode,
  type ReadonlyScene,
  type ReadonlySceneNode,
} from '../../scene/index.ts';
import { KHRAnimationPointer } from './animation-pointer.ts';
import { type ChannelKeys, type SamplerData, type SegmentMode, samplerFor } from './curves.ts';
import { curvedSampler } from './keyed-curves.ts';
import { MeshTable } from './meshes.ts';
import { ModelMeshes, type ModelSources, readModelSources } from './models.ts';

export interface GltfExportOptions {
  /** Overrides the scene's interpolation (translation, scale, colour, intensity). */
  interpolation?: Interpolation;
  /** The model assets' documents (exportGlb reads them; without them model meshes export as boxes). */
  models?: ModelSources;
}

export interface GltfExport {
  readonly bytes: Uint8Array;
  /** What could not be carried over exactly, one sentence each. */
  readonly notes: string[];
}

interface Context {
  readonly document: Document;
  readonly buffer: Buffer;
  readonly meshes: MeshTable;
  readonly models: ModelMeshes;
  /** Model meshes exported as boxes (their asset missing or unreadable). */
  boxedModels: number;
  /** Segments whose per-key curves glTF cannot hold: sampled at every whole frame inside them. */
  sampledSegments: number;
  readonly lights: KHRLightsPunctual;
  readonly pointers: KHRAnimationPointer;
  readonly animation: Animation;
  readonly fps: number;
  readonly vectorMode: SegmentMode;
  readonly notes: string[];
  /** Sampler input accessors by their key frames: channels keyed together share one. */
  readonly inputs: Map<string, Accessor>;
  lightCount: number;
}

function trackKeys(track: Track): ChannelKeys {
  return { frames: track.times, values: track.values, stride: track.stride };
}

/**
 * The sampler of one channel from its evaluation track (values already as
 * glTF wants them): keyed-curves.ts for per-key curves, else curves.ts's
 * samplerFor with the channel's one mode. null for a single key (rest pose only).
 */
function channelSampler(
  context: Context,
  node: ReadonlySceneNode,
  channel: Channel,
  track: Track,
  mode: SegmentMode,
  euler?: Track,
): SamplerData | null {
  if (track.times.length < 2) return null;
  const eulerMode = euler && { track: euler, mode: context.vectorMode };
  const curved = curvedSampler(node, channel, track, mode, context.fps, eulerMode);
  if (curved === null) return samplerFor(trackKeys(track), () => mode, context.fps);
  context.sampledSegments += curved.sampledSegments;
  return curved.data;
}

/** Adds `data` as a sampler of the animation (inputs shared between channels keyed alike). */
function addSampler(context: Context, data: SamplerData, stride: number) {
  const { document, buffer } = context;
  const inputKey = Array.prototype.join.call(data.input, ',');
  let input = context.inputs.get(inputKey);
  if (input === undefined) {
    input = document.createAccessor().setType('SCALAR').setArray(data.input).setBuffer(buffer);
    context.inputs.set(inputKey, input);
  }
  const output = document
    .createAccessor()
    .setType(stride === 1 ? 'SCALAR' : stride === 3 ? 'VEC3' : 'VEC4')
    .setArray(data.output)
    .setBuffer(buffer);
  const sampler = document
    .createAnimationSampler()
    .setInput(input)
    .setOutput(output)
    .setInterpolation(data.interpolation);
  context.animation.addSampler(sampler);
  return sampler;
}

function exportNode(context: Context, node: ReadonlySceneNode): Node {
  const tracks = buildNodeTracks(node);
  const rest = (track: Track) => Array.from(track.values.subarray(0, track.stride));
  const gltfNode = context.document
    .createNode(node.name)
    .setTranslation(rest(tracks.translation) as [number, number, number])
    .setRotation(rest(tracks.rotation) as [number, number, number, number])
    .setScale(rest(tracks.scale) as [number, number, number])
    .setExtras({ id: node.id });
  const transforms = [
    ['translation', tracks.translation, context.vectorMode],
    ['rotation', tracks.rotation, 'slerp'],
    ['scale', tracks.scale, context.vectorMode],
  ] as const;
  for (const [path, track, mode] of transforms) {
    const euler = path === 'rotation' ? tracks.eulerRotation : undefined;
    const data = channelSampler(context, node, path, track, mode, euler);
    if (data === null) continue;
    const sampler = addSampler(context, data, track.stride);
    context.animation.addChannel(
      context.document
        .createAnimationChannel()
        .setTargetNode(gltfNode)
        .setTargetPath(path)
        .setSampler(sampler),
    );
  }
  if (node.type === 'mesh') gltfNode.setMesh(meshOf(context, node));
  if (node.type === 'light') exportLight(context, node, gltfNode, tracks.color, tracks.intensity);
  for (const child of node.children) gltfNode.addChild(exportNode(context, child));
  return gltfNode;
}

function meshOf(context: Context, node: DeepReadonly<MeshNode>) {
  const primitive = node.primitive;
  if (primitive.kind !== 'model') return context.meshes.meshFor(node);
  const copied = context.models.meshOf(primitive.asset, primitive.node);
  if (copied !== null) return copied;
  context.boxedModels++;
  return context.meshes.meshFor(node);
}

/**
 * `track` with its values v → max(0, v) · scale and its Bezier control values
 * y → y · scale (every kernel is linear in both, so it samples as the scaled
 * curve); times, modes and easings shared, read-only.
 */
function scaledTrack(track: Track, scale: number): Track {
  return {
    ...track,
    values: track.values.map((v) => Math.max(0, v) * scale),
    // x1, y1, x2, y2 per component: the odd entries are values.
    bezier: track.bezier?.map((b, i) => (i % 2 === 1 ? b * scale : b)),
    cursor: 0,
    intervalCache: null,
  };
}

function exportLight(
  context: Context,
  node: DeepReadonly<LightNode>,
  gltfNode: Node,
  color: Track | undefined,
  intensity: Track | undefined,
): void {
  if (node.light.kind === 'ambient') {
    context.notes.push(
      `Ambient light '${node.name}' has no glTF equivalent: exported as an empty node.`,
    );
    return;
  }
  if (color === undefined || intensity === undefined) return;
  // Colours above 1 move into the intensity (see the header).
  let colorScale = 1;
  for (const c of color.values) colorScale = Math.max(colorScale, c);
  const colorTrack = scaledTrack(color, 1 / colorScale);
  const intensityTrack = scaledTrack(intensity, Math.PI * colorScale);
  const light: Light = context.lights
    .createLight(node.name)
    .setType(node.light.kind)
    .setColor([colorTrack.values[0], colorTrack.values[1], colorTrack.values[2]])
    .setIntensity(intensityTrack.values[0]);
  const distance = node.light.distance ?? 0;
  if (node.light.kind !== 'directional' && distance > 0) light.setRange(distance);
  if (node.light.kind === 'spot') {
    const outer = (Math.min(89.9, Math.max(0.1, node.light.angleDeg ?? 30)) * Math.PI) / 180;
    // three's GLTFLoader: penumbra = 1 − inner / outer.
    light.setOuterConeAngle(outer).setInnerConeAngle(outer * (1 - (node.light.penumbra ?? 0)));
  }
  gltfNode.setExtension('KHR_lights_punctual', light);
  // KHR_lights_punctual writes its lights in creation order: this one's index.
  const index = context.lightCount++;
  for (const [property, track] of [
    ['color', colorTrack],
    ['intensity', intensityTrack],
  ] as const) {
    const data = channelSampler(context, node, property, track, context.vectorMode);
    if (data === null) continue;
    context.pointers.addChannel(
      context.animation,
      addSampler(context, data, track.stride),
      `/extensions/KHR_lights_punctual/lights/${index}/${property}`,
    );
  }
}

/** Builds the glTF document of `scene` (see the header for what maps to what). */
export function buildGltfDocument(
  scene: ReadonlyScene,
  options: GltfExportOptions = {},
): { document: Document; notes: string[] } {
  const document = new Document();
  const buffer = document.createBuffer();
  const interpolation = options.interpolation ?? scene.interpolation;
  const context: Context = {
    document,
    buffer,
    meshes: new MeshTable(document, buffer, scene),
    models: new ModelMeshes(document, buffer, options.models ?? new Map()),
    boxedModels: 0,
    sampledSegments: 0,
    lights: document.createExtension(KHRLightsPunctual),
    pointers: document.createExtension(KHRAnimationPointer),
    animation: document.createAnimation(scene.name),
    fps: scene.fps,
    vectorMode: interpolation === 'catmull-rom' ? 'catmull-rom' : 'linear',
    notes: [],
    inputs: new Map(),
    lightCount: 0,
  };
  const gltfScene = document.createScene(scene.name).addChild(exportNode(context, scene.root));
  if (context.sampledSegments > 0) {
    context.notes.push(
      `${context.sampledSegments} eased, Smooth, Euler-mode or free-timed Bezier segment(s) were sampled at every frame inside them (exact at frames, linear between).`,
    );
  }
  if (context.boxedModels > 0) {
    context.notes.push(
      `${context.boxedModels} model mesh(es) whose glTF file is missing or unreadable were exported as boxes.`,
    );
  }
  document.getRoot().setDefaultScene(gltfScene);
  // Only what is used: no empty animation, no unused extension declared.
  if (context.animation.listSamplers().length === 0) context.animation.dispose();
  if (context.lightCount === 0) context.lights.dispose();
  if (context.pointers.channelCount === 0) context.pointers.dispose();
  document.getRoot().getAsset().generator = 'Keyframe Editor glTF exporter';
  return { document, notes: context.notes };
}

/** `scene` as one binary glTF (.glb). */
export async function exportGlb(
  scene: ReadonlyScene,
  options: GltfExportOptions = {},
): Promise<GltfExport> {
  const models = options.models ?? (await readModelSources(scene));
  const { document, notes } = buildGltfDocument(scene, { ...options, models });
  // Every Khronos extension: a copied model's materials may use any of them.
  const io = new WebIO().registerExtensions([...KHRONOS_EXTENSIONS, KHRAnimationPointer]);
  const bytes = await io.writeBinary(document);
  return { bytes, notes };
}
