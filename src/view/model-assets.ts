// Imported models ('model' meshes, Scene.assets) as three.js objects: each
// asset's .glb bytes are decoded ONCE per hash with three's GLTFLoader (the
// same loader a three.js app uses, so textures, PBR materials and extensions
// come out as they would there) and shared by every graph (the viewport and
// the offscreen exporter) and every scene node that draws a part of it.
//
// A scene node stands for one glTF node and draws only that node's OWN
// meshes — the node's children are scene nodes of their own, with their own
// transforms and keys — so a part is the glTF node's mesh (a Mesh, or the
// Group of Meshes three makes for a mesh of several primitives), placed
// relative to the node, without the node's transform (the scene node carries
// the TRS). Instances share the decoded geometry and materials; a skinned
// mesh is drawn in its bind pose (the importer says so).
//
// Decoding is asynchronous: until it is done the graph draws the placeholder
// box, then `onReady` asks it for a new sync. A file three cannot decode is
// reported once on the console and stays a placeholder.

import * as THREE from 'three';
import { type GLTF, GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { type Asset, assetBytes, type DeepReadonly } from '../scene/index.ts';

/** Decoded models kept after no graph uses them (undo / redo of an import does not decode again). */
const KEPT_UNUSED = 2;

/** One glTF node's own drawables: templates whose matrix is relative to the node. */
type NodeParts = readonly THREE.Mesh[];

interface Decoded {
  readonly parts: ReadonlyMap<number, NodeParts>;
  readonly geometries: ReadonlySet<THREE.BufferGeometry>;
  readonly materials: ReadonlySet<THREE.Material>;
  readonly textures: ReadonlySet<THREE.Texture>;
}

type Slot =
  | { state: 'loading'; waiting: Set<() => void>; users: number }
  | { state: 'ready'; model: Decoded; users: number }
  | { state: 'failed'; users: number };

export class ModelAssets {
  readonly #slots = new Map<string, Slot>();
  /** Unused ready models, oldest first. */
  readonly #unused: string[] = [];

  /**
   * A new group drawing glTF node `node` of asset `key` (shared geometry and
   * materials), or 'loading' (onReady is called once it has decoded or
   * failed), or null when the asset cannot be decoded or the node draws
   * nothing of its own.
   */
  instance(
    key: string,
    asset: DeepReadonly<Asset>,
    node: number,
    onReady: () => void,
  ): THREE.Group | 'loading' | null {
    const slot = this.#slot(key, asset);
    if (slot.state === 'loading') {
      slot.waiting.add(onReady);
      return 'loading';
    }
    if (slot.state === 'failed') return null;
    const templates = slot.model.parts.get(node);
    if (templates === undefined || templates.length === 0) return null;
    const group = new THREE.Group();
    for (const template of templates) {
      const mesh = new THREE.Mesh(template.geometry, template.material);
      mesh.name = template.name;
      mesh.matrixAutoUpdate = false;
      mesh.matrix.copy(template.matrix);
      group.add(mesh);
    }
    return group;
  }

  /** Graph users: counts which assets some graph draws, so unused ones can be disposed. */
  retain(key: string): void {
    const slot = this.#slots.get(key);
    if (slot === undefined) return;
    slot.users++;
    const unused = this.#unused.indexOf(key);
    if (unused >= 0) this.#unused.splice(unused, 1);
  }

  release(key: string): void {
    const slot = this.#slots.get(key);
    if (slot === undefined || slot.users === 0) return;
    slot.users--;
    if (slot.users === 0) this.#keepUnused(key);
  }

  #keepUnused(key: string): void {
    this.#unused.push(key);
    while (this.#unused.length > KEPT_UNUSED) this.#drop(this.#unused.shift()!);
  }

  #slot(key: string, asset: DeepReadonly<Asset>): Slot {
    let slot = this.#slots.get(key);
    if (slot !== undefined) return slot;
    const loading: Slot = { state: 'loading', waiting: new Set(), users: 0 };
    this.#slots.set(key, loading);
    slot = loading;
    decode(asset).then(
      (model) => this.#settle(key, loading, { state: 'ready', model, users: loading.users }),
      (error: unknown) => {
        console.warn(`The model '${asset.name}' could not be drawn:`, error);
        this.#settle(key, loading, { state: 'failed', users: loading.users });
      },
    );
    return slot;
  }

  #settle(key: string, loading: Slot & { state: 'loading' }, done: Slot): void {
    if (this.#slots.get(key) !== loading) {
      if (done.state === 'ready') disposeDecoded(done.model);
      return;
    }
    this.#slots.set(key, done);
    if (done.users === 0) this.#keepUnused(key);
    for (const ready of loading.waiting) ready();
  }

  #drop(key: string): void {
    const slot = this.#slots.get(key);
    if (slot === undefined || slot.users > 0) return;
    this.#slots.delete(key);
    if (slot.state === 'ready') disposeDecoded(slot.model);
  }
}

/** The one cache of the page: the viewport and the offscreen exporter share decoded models. */
export const sharedModelAssets = new ModelAssets();

function parseGlb(bytes: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(bytes, '', resolve, reject));
}

async function decode(asset: DeepReadonly<Asset>): Promise<Decoded> {
  const gltf = await parseGlb(assetBytes(asset).buffer);
  const parser = gltf.parser;
  const nodeDefs = (parser.json.nodes ?? []) as { children?: number[] }[];
  const parts = new Map<number, NodeParts>();
  const geometries = new Set<THREE.BufferGeometry>();
  const materials = new Set<THREE.Material>();
  for (let index = 0; index < nodeDefs.length; index++) {
    // Cached by the parser: the very objects of gltf.scene.
    const object = (await parser.getDependency('node', index)) as THREE.Object3D;
    const children = new Set<THREE.Object3D>();
    for (const child of nodeDefs[index].children ?? []) {
      children.add((await parser.getDependency('node', child)) as THREE.Object3D);
    }
    object.updateWorldMatrix(true, true);
    const toNode = new THREE.Matrix4().copy(object.matrixWorld).invert();
    const own: THREE.Mesh[] = [];
    const visit = (part: THREE.Object3D): void => {
      if (part !== object && children.has(part)) return;
      if ((part as THREE.Mesh).isMesh) {
        const mesh = part as THREE.Mesh;
        const template = new THREE.Mesh(mesh.geometry, mesh.material);
        template.name = mesh.name;
        // The node's own transform is the scene node's: only what lies below it stays.
        template.matrix.multiplyMatrices(toNode, mesh.matrixWorld);
        own.push(template);
        geometries.add(mesh.geometry);
        for (const material of [mesh.material].flat()) materials.add(material);
      }
      for (const child of part.children) visit(child);
    };
    visit(object);
    parts.set(index, own);
  }
  return { parts, geometries, materials, textures: texturesOf(materials) };
}

function texturesOf(materials: ReadonlySet<THREE.Material>): Set<THREE.Texture> {
  const textures = new Set<THREE.Texture>();
  for (const material of materials) {
    for (const value of Object.values(material)) {
      if (value instanceof THREE.Texture) textures.add(value);
    }
  }
  return textures;
}

function disposeDecoded(model: Decoded): void {
  for (const geometry of model.geometries) geometry.dispose();
  for (const material of model.materials) material.dispose();
  for (const texture of model.textures) texture.dispose();
}
