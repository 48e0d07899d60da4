// A .glb / .gltf file → a model description our document can hold: the node
// hierarchy of the file's default scene (names, rest TRS as frame-0 keys) and
// its first animation as keys (see keys.ts for what is taken as it is and
// what is resampled). Node-runnable: gltf-transform reads the file.
//
// Each model node remembers its glTF node index (its position in the file's
// `nodes`), which is how the document refers to the part of the model it
// draws. Meshes are not converted: the file's .glb bytes become an asset of
// the document (Scene.assets, keyed by their SHA-256; a .gltf with embedded
// buffers is rewritten as .glb by gltf-transform) and a node with a mesh
// becomes a 'model' mesh that the viewport draws from those bytes with
// three.js's GLTFLoader.

import { type Document, WebIO } from '@gltf-transform/core';
import { KHRONOS_EXTENSIONS } from '@gltf-transform/extensions';
import { mat4, quat, vec3 } from 'gl-matrix';
import { type InterpolationMode, quatToEuler } from '../../anim/index.ts';
import {
  type Asset,
  bytesToBase64,
  type ChannelCurve,
  createGroup,
  createMesh,
  createScene,
  type GroupNode,
  type Interpolation,
  type Key,
  type MeshNode,
  sha256Hex,
  type Vec3,
} from '../../scene/index.ts';
import { checkGltfFile, GltfImportError } from './check.ts';
import { GlbReader, type GltfFile, MalformedGltf, UnsupportedLayout } from './glb-reader.ts';
import { type ImportedChannel, importChannel } from './keys.ts';
import type { GltfInterpolation, GltfSampler } from './sampler.ts';

export interface ModelNode {
  /** Index of the node in the file's `nodes`. */
  readonly gltfNode: number;
  readonly name: string;
  /** The glTF node draws a mesh of its own. */
  readonly hasMesh: boolean;
  /** Sorted by frame; frame 0 carries translation, rotation (Euler degrees) and scale. */
  readonly keys: Key[];
  readonly children: ModelNode[];
}

export interface GltfModel {
  /** The file name without its extension. */
  readonly name: string;
  readonly binary: boolean;
  readonly roots: ModelNode[];
  /** The file as a .glb asset and its key in Scene.assets (the SHA-256 of the .glb bytes). */
  readonly asset: { readonly key: string; readonly value: Asset };
  /** The last keyed frame (0 for a still model). */
  readonly lastFrame: number;
  /** For the user: what was approximated or left out. */
  readonly warnings: string[];
}

export interface GltfReadOptions {
  /** The scene's frames per second (key times become frames). */
  fps: number;
  /** The scene's interpolation of translation and scale. */
  interpolation: Interpolation;
}

type TransformPath = 'translation' | 'rotation' | 'scale';

function baseName(fileName: string): string {
  return fileName.replace(/^.*[\\/]/, '').replace(/\.(glb|gltf)$/i, '') || 'Model';
}

function failure(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** The file as .glb bytes through gltf-transform's full reader and writer (one buffer). */
async function rewriteAsGlb(bytes: Uint8Array, fileName: string, binary: boolean, json: object) {
  const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
  let document: Document;
  try {
    document = binary
      ? await io.readBinary(bytes)
      : await io.readJSON({ json: json as never, resources: {} });
  } catch (error) {
    throw new GltfImportError(`'${fileName}' could not be read as glTF: ${failure(error)}`);
  }
  // A .glb holds one buffer: everything moves into the first.
  const [first, ...others] = document.getRoot().listBuffers();
  if (others.length > 0) {
    for (const accessor of document.getRoot().listAccessors()) accessor.setBuffer(first);
    for (const buffer of others) buffer.dispose();
  }
  try {
    return await io.writeBinary(document);
  } catch (error) {
    throw new GltfImportError(`'${fileName}' could not be converted to .glb: ${failure(error)}`);
  }
}

interface ChannelSource {
  node: number;
  path: TransformPath;
  sampler: GltfSampler;
}

/** The transform channels of animation `index`. */
function readAnimation(reader: GlbReader, index: number) {
  const animation = reader.json.animations?.[index];
  const channels: ChannelSource[] = [];
  let skipped = 0;
  for (const channel of animation?.channels ?? []) {
    const path = channel.target?.path;
    const node = channel.target?.node;
    const sampler = animation?.samplers?.[channel.sampler ?? -1];
    if (
      node === undefined ||
      sampler?.input === undefined ||
      sampler.output === undefined ||
      (path !== 'translation' && path !== 'rotation' && path !== 'scale')
    ) {
      skipped++;
      continue;
    }
    const input = reader.accessor(sampler.input).values;
    const output = reader.accessor(sampler.output).values;
    channels.push({
      node,
      path,
      sampler: {
        interpolation: (sampler.interpolation ?? 'LINEAR') as GltfInterpolation,
        input,
        output,
        stride: path === 'rotation' ? 4 : 3,
        quaternion: path === 'rotation',
      },
    });
  }
  return { channels, skipped };
}

/** Reads and checks a model file; throws GltfImportError with a message for the user. */
export async function readGltfModel(
  bytes: Uint8Array,
  fileName: string,
  options: GltfReadOptions,
): Promise<GltfModel> {
  const { binary, json } = checkGltfFile(bytes, fileName);
  try {
    // The original bytes when they are a .glb already (what the user gave, bit for bit).
    const glb = binary ? bytes : await rewriteAsGlb(bytes, fileName, binary, json);
    try {
      return await modelOf(new GlbReader(glb), glb, fileName, binary, options);
    } catch (error) {
      if (!(error instanceof UnsupportedLayout)) throw error;
      // Data in more than the binary chunk: read the one-buffer rewrite, keep the original.
      const rewritten = await rewriteAsGlb(bytes, fileName, binary, json);
      return await modelOf(new GlbReader(rewritten), glb, fileName, binary, options);
    }
  } catch (error) {
    if (error instanceof GltfImportError) throw error;
    throw new GltfImportError(`'${fileName}' could not be read as glTF: ${failure(error)}`);
  }
}

async function modelOf(
  reader: GlbReader,
  glb: Uint8Array,
  fileName: string,
  binary: boolean,
  options: GltfReadOptions,
): Promise<GltfModel> {
  const file = reader.json;
  const nodeDefs = file.nodes ?? [];
  const warnings: string[] = [];
  const vectorMode: InterpolationMode = options.interpolation;

  // Channels of the first animation, by glTF node index and path.
  const channels = new Map<number, Map<TransformPath, ImportedChannel>>();
  const animations = file.animations ?? [];
  if (animations.length > 1) {
    warnings.push(
      `'${fileName}' has ${animations.length} animations: only the first, '${animations[0].name || 'unnamed'}', became keys (a scene has one timeline).`,
    );
  }
  const { channels: sources, skipped } = readAnimation(reader, 0);
  for (const { node, path, sampler } of sources) {
    if (nodeDefs[node] === undefined) throw new MalformedGltf(`an animation targets node ${node}`);
    if (sampler.input.length === 0) continue;
    const mode = path === 'rotation' ? 'slerp' : vectorMode;
    const byPath = channels.get(node) ?? new Map<TransformPath, ImportedChannel>();
    byPath.set(path, importChannel(sampler, options.fps, mode));
    channels.set(node, byPath);
  }
  if (skipped > 0) {
    warnings.push(
      `${skipped} animation channel(s) of '${fileName}' (morph weights or extension pointers) were not imported.`,
    );
  }
  warnings.push(...resamplingWarnings(fileName, options.fps, channels));
  if ((file.skins?.length ?? 0) > 0) {
    warnings.push(`'${fileName}' has skinned meshes: they are drawn in their bind pose.`);
  }

  let lastFrame = 0;
  const visiting = new Set<number>();
  const toModelNode = (index: number): ModelNode => {
    const def = nodeDefs[index];
    if (def === undefined || visiting.has(index))
      throw new MalformedGltf(`node ${index} is missing or its own ancestor`);
    visiting.add(index);
    const keys = nodeKeys(restPose(def), channels.get(index));
    lastFrame = Math.max(lastFrame, keys[keys.length - 1].frame);
    const model: ModelNode = {
      gltfNode: index,
      name: def.name || `Node ${index}`,
      hasMesh: def.mesh !== undefined,
      keys,
      children: (def.children ?? []).map(toModelNode),
    };
    visiting.delete(index);
    return model;
  };
  const scene = file.scenes?.[file.scene ?? 0];
  const roots = (scene?.nodes ?? []).map(toModelNode);
  if (roots.length === 0) throw new GltfImportError(`'${fileName}' has no nodes to import.`);
  const asset: Asset = {
    name: fileName.replace(/^.*[\\/]/, '').replace(/\.gltf$/i, '.glb'),
    mediaType: 'model/gltf-binary',
    data: bytesToBase64(glb),
  };
  return {
    name: baseName(fileName),
    binary,
    roots,
    asset: { key: await sha256Hex(glb), value: asset },
    lastFrame,
    warnings,
  };
}

interface RestPose {
  translation: Vec3;
  /** Unit quaternion x y z w. */
  rotation: ArrayLike<number>;
  scale: Vec3;
}

/** A node's rest TRS (glTF 2.0 §5.25: `matrix` or TRS, identity by default). */
function restPose(def: NonNullable<GltfFile['nodes']>[number]): RestPose {
  if (def.matrix !== undefined && def.matrix.length === 16) {
    const matrix = def.matrix as unknown as mat4;
    const t = mat4.getTranslation(vec3.create(), matrix);
    const s = mat4.getScaling(vec3.create(), matrix);
    const q = mat4.getRotation(quat.create(), matrix);
    return { translation: [t[0], t[1], t[2]], rotation: q, scale: [s[0], s[1], s[2]] };
  }
  const t = def.translation ?? [0, 0, 0];
  const s = def.scale ?? [1, 1, 1];
  return {
    translation: [t[0], t[1], t[2]],
    rotation: def.rotation ?? [0, 0, 0, 1],
    scale: [s[0], s[1], s[2]],
  };
}

/** The node's keys: the rest TRS at frame 0, then every animated channel's keys. */
function nodeKeys(
  rest: RestPose,
  animated: Map<TransformPath, ImportedChannel> | undefined,
): Key[] {
  const byFrame = new Map<number, Key>();
  const keyAt = (frame: number): Key => {
    let key = byFrame.get(frame);
    if (key === undefined) {
      key = { frame };
      byFrame.set(frame, key);
    }
    return key;
  };
  const first = keyAt(0);
  first.translation = rest.translation;
  first.rotation = eulerOf(rest.rotation, 0);
  first.scale = rest.scale;
  for (const [path, channel] of animated ?? []) {
    const { values, curves, frames } = channel;
    // Before its first key a channel holds the first value: that is its frame-0 value.
    const value = (k: number): Vec3 =>
      path === 'rotation'
        ? eulerOf(values, k * 4)
        : [values[k * 3], values[k * 3 + 1], values[k * 3 + 2]];
    first[path] = value(0);
    // Held until the first key, as glTF holds it (whatever the scene's interpolation).
    if (frames[0] > 0) setCurve(first, path, { interpolation: 'constant' });
    for (let k = 0; k < frames.length; k++) {
      const key = keyAt(frames[k]);
      key[path] = value(k);
      const curve = curves?.[k];
      if (curve !== undefined) setCurve(key, path, curve);
    }
  }
  return [...byFrame.values()].sort((a, b) => a.frame - b.frame);
}

function setCurve(key: Key, path: TransformPath, curve: ChannelCurve): void {
  // The key is new and ours: filled in place.
  key.curves ??= {};
  key.curves[path] = curve;
}

// quatToEuler's output; copied into a new key value at once.
const euler = new Float64Array(3);

function eulerOf(values: ArrayLike<number>, offset: number): Vec3 {
  const q = [values[offset], values[offset + 1], values[offset + 2], values[offset + 3]];
  quatToEuler(q, euler);
  return [euler[0], euler[1], euler[2]];
}

function resamplingWarnings(
  fileName: string,
  fps: number,
  channels: Map<number, Map<TransformPath, ImportedChannel>>,
): string[] {
  const all = [...channels.values()].flatMap((byPath) => [...byPath.entries()]);
  const resampled = all.filter(([, channel]) => channel.resampled);
  if (resampled.length === 0) return [];
  const offFrame = all.reduce((sum, [, channel]) => sum + channel.offFrameKeys, 0);
  const worst = (rotation: boolean) =>
    Math.max(
      0,
      ...resampled.filter(([p]) => (p === 'rotation') === rotation).map(([, c]) => c.deviation),
    );
  const parts = [
    offFrame > 0
      ? `${offFrame} key time(s) of '${fileName}' were not whole frames at ${fps} fps`
      : `${resampled.length} channel(s) of '${fileName}' interpolate in a way our keys cannot hold (STEP, CUBICSPLINE, or LINEAR in a Catmull-Rom scene)`,
    `: ${resampled.length} channel(s) were resampled at every whole frame`,
    `; worst deviation from the file between frames ${worst(false).toPrecision(3)} scene units, ${worst(true).toPrecision(3)}°.`,
  ];
  return [parts.join('')];
}

export interface ImportedNodes {
  /** The new group named after the file, holding the model's nodes. */
  readonly group: GroupNode;
  /** The asset the group's 'model' meshes draw from, to add to Scene.assets with it. */
  readonly assets: Record<string, Asset>;
  /** Scene node id → glTF node index, for every node that stands for a glTF node. */
  readonly gltfNodes: Map<string, number>;
}

/**
 * The model as a detached subtree of scene groups, ids unique within it
 * (Editor.insertNodes gives them the document's fresh ids as it inserts).
 */
export function modelToSceneNodes(model: GltfModel): ImportedNodes {
  // Ids are drawn from a scratch scene: unique among themselves, nothing reserved in a document.
  const scene = createScene();
  const group = createGroup(scene, model.name);
  const gltfNodes = new Map<string, number>();
  const toScene = (node: ModelNode): GroupNode | MeshNode => {
    // The create* factories reserve ids at once: siblings of the same name get -2, -3, …
    const created = node.hasMesh
      ? createMesh(scene, { kind: 'model', asset: model.asset.key, node: node.gltfNode }, node.name)
      : createGroup(scene, node.name);
    gltfNodes.set(created.id, node.gltfNode);
    created.keys = node.keys.map((key) => structuredClone(key));
    created.children = node.children.map(toScene);
    return created;
  };
  group.children = model.roots.map(toScene);
  return { group, assets: { [model.asset.key]: model.asset.value }, gltfNodes };
}
