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

import { type Accessor, type Document, type Node, WebIO } from '@gltf-transform/core';
import { KHRONOS_EXTENSIONS } from '@gltf-transform/extensions';
import { type InterpolationMode, quatToEuler } from '../../anim/index.ts';
import {
  type Asset,
  bytesToBase64,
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

/** An accessor's elements as plain numbers, normalised integers decoded. */
function accessorNumbers(accessor: Accessor): Float64Array {
  const size = accessor.getElementSize();
  const out = new Float64Array(accessor.getCount() * size);
  const element: number[] = [];
  for (let i = 0; i < accessor.getCount(); i++) {
    accessor.getElement(i, element);
    for (let c = 0; c < size; c++) out[i * size + c] = element[c];
  }
  return out;
}

async function readDocument(bytes: Uint8Array, fileName: string, binary: boolean, json: object) {
  const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
  try {
    return binary
      ? await io.readBinary(bytes)
      : await io.readJSON({ json: json as never, resources: {} });
  } catch (error) {
    throw new GltfImportError(
      `'${fileName}' could not be read as glTF: ${error instanceof Error ? error.message : String(error)}`,
    );
  }
}

/** Reads and checks a model file; throws GltfImportError with a message for the user. */
export async function readGltfModel(
  bytes: Uint8Array,
  fileName: string,
  options: GltfReadOptions,
): Promise<GltfModel> {
  const { binary, json } = checkGltfFile(bytes, fileName);
  const document = await readDocument(bytes, fileName, binary, json);
  const root = document.getRoot();
  const allNodes = root.listNodes();
  const nodeIndex = new Map<Node, number>(allNodes.map((node, index) => [node, index]));
  const warnings: string[] = [];
  const vectorMode: InterpolationMode = options.interpolation;

  // Channels of the first animation, by node and path.
  const channels = new Map<Node, Map<TransformPath, ImportedChannel>>();
  const animations = root.listAnimations();
  if (animations.length > 1) {
    warnings.push(
      `'${fileName}' has ${animations.length} animations: only the first, '${animations[0].getName() || 'unnamed'}', became keys (a scene has one timeline).`,
    );
  }
  let skippedChannels = 0;
  for (const channel of animations[0]?.listChannels() ?? []) {
    const node = channel.getTargetNode();
    const path = channel.getTargetPath();
    const sampler = channel.getSampler();
    const input = sampler?.getInput();
    const output = sampler?.getOutput();
    if (
      node === null ||
      !input ||
      !output ||
      (path !== 'translation' && path !== 'rotation' && path !== 'scale')
    ) {
      skippedChannels++;
      continue;
    }
    const gltfSampler: GltfSampler = {
      interpolation: sampler!.getInterpolation() as GltfInterpolation,
      input: accessorNumbers(input),
      output: accessorNumbers(output),
      stride: path === 'rotation' ? 4 : 3,
      quaternion: path === 'rotation',
    };
    if (gltfSampler.input.length === 0) continue;
    const mode = path === 'rotation' ? 'slerp' : vectorMode;
    const byPath = channels.get(node) ?? new Map<TransformPath, ImportedChannel>();
    byPath.set(path, importChannel(gltfSampler, options.fps, mode));
    channels.set(node, byPath);
  }
  if (skippedChannels > 0) {
    warnings.push(
      `${skippedChannels} animation channel(s) of '${fileName}' (morph weights or extension pointers) were not imported.`,
    );
  }
  warnings.push(...resamplingWarnings(fileName, options.fps, channels));
  if (root.listSkins().length > 0) {
    warnings.push(`'${fileName}' has skinned meshes: they are drawn in their bind pose.`);
  }

  let lastFrame = 0;
  const toModelNode = (node: Node): ModelNode => {
    const keys = nodeKeys(node, channels.get(node));
    lastFrame = Math.max(lastFrame, keys[keys.length - 1].frame);
    return {
      gltfNode: nodeIndex.get(node)!,
      name: node.getName() || `Node ${nodeIndex.get(node)}`,
      hasMesh: node.getMesh() !== null,
      keys,
      children: node.listChildren().map(toModelNode),
    };
  };
  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  const roots = scene?.listChildren().map(toModelNode) ?? [];
  if (roots.length === 0) throw new GltfImportError(`'${fileName}' has no nodes to import.`);
  // The original bytes when they are a .glb already (what the user gave, bit for bit).
  const glb = binary ? bytes : await writeGlb(document, fileName);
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

async function writeGlb(document: Document, fileName: string): Promise<Uint8Array> {
  try {
    return await new WebIO().registerExtensions(KHRONOS_EXTENSIONS).writeBinary(document);
  } catch (error) {
    throw new GltfImportError(
      `'${fileName}' could not be converted to .glb: ${error instanceof Error ? error.message : String(error)}`,
    );
  }
}

/** The node's keys: the rest TRS at frame 0, then every animated channel's keys. */
function nodeKeys(node: Node, animated: Map<TransformPath, ImportedChannel> | undefined): Key[] {
  const byFrame = new Map<number, Key>();
  const keyAt = (frame: number): Key => {
    let key = byFrame.get(frame);
    if (key === undefined) {
      key = { frame };
      byFrame.set(frame, key);
    }
    return key;
  };
  const rest = keyAt(0);
  rest.translation = [...node.getTranslation()] as Vec3;
  rest.rotation = eulerOf(node.getRotation(), 0);
  rest.scale = [...node.getScale()] as Vec3;
  for (const [path, channel] of animated ?? []) {
    // Before its first key a channel holds the first value: that is its frame-0 value.
    const value = (k: number) =>
      path === 'rotation'
        ? eulerOf(channel.values, k * 4)
        : (channel.values.slice(k * 3, k * 3 + 3) as Vec3);
    rest[path] = value(0);
    for (let k = 0; k < channel.frames.length; k++) keyAt(channel.frames[k])[path] = value(k);
  }
  return [...byFrame.values()].sort((a, b) => a.frame - b.frame);
}

function eulerOf(values: ArrayLike<number>, offset: number): Vec3 {
  const q = [values[offset], values[offset + 1], values[offset + 2], values[offset + 3]];
  return Array.from(quatToEuler(q)).slice(0, 3) as Vec3;
}

function resamplingWarnings(
  fileName: string,
  fps: number,
  channels: Map<Node, Map<TransformPath, ImportedChannel>>,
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
