// How an autosave is laid out in the key-value store, and the incremental
// snapshot writer that keeps its main-thread cost proportional to what changed.
//
// Layout, per slot (one slot per tab, see autosave.ts):
//   `<slot>/manifest`     the scene settings, the tree (ids + parent indices)
//                         and, per node, the key of the record holding it;
//   `<slot>/node/<r>.<n>` one node without its children (fields + keys);
//   `<slot>/asset/<sha256>` one imported file (Scene.assets) as a Blob, written
//                         once, when a save first needs it: the node records
//                         and manifests name it by hash, never copy it.
// Node records are never overwritten: a node whose content changed gets a
// record under a new key (r = the manifest revision that wrote it), and the
// records no manifest references any more are deleted in the transaction
// that commits the new manifest. So the committed manifest always names
// records that exist, even if a save written in several transactions is cut
// short by a crash: the store holds the last complete snapshot.
//
// Why per-node records: storing the Scene object whole costs one structured
// clone of every key on the main thread at each save (~0.8 s for 1000 nodes ×
// 100 keys in Chromium here; serializeScene is slower still, and posting the
// scene to a worker clones just as much). The editor never mutates a stored
// value in place — key lists and node fields are replaced by new objects
// (commands/edits.ts) — so object identity tells which nodes changed, and a
// typical save clones one node record plus the small manifest.

import {
  type Asset,
  assetBytes,
  bytesToBase64,
  type DeepReadonly,
  type Interpolation,
  type Lighting,
  type LightParams,
  type Material,
  type Primitive,
  parseScene,
  type ReadonlyKey,
  type ReadonlyScene,
  type ReadonlySceneNode,
  SCENE_FORMAT,
  SCENE_FORMAT_VERSION,
  type Scene,
  type SceneNode,
  usedAssetKeys,
} from '../scene/index.ts';

export const AUTOSAVE_FORMAT = 'keyframe-editor-autosave';
export const AUTOSAVE_VERSION = 1;

export interface AutosaveManifest {
  format: typeof AUTOSAVE_FORMAT;
  version: number;
  /** The slot (tab) that wrote it. */
  slot: string;
  /** Increases with every save of the slot. */
  rev: number;
  /** Wall-clock time of the save (ms since 1970): comparable across tabs. */
  savedAt: number;
  /** Editor.fileName at the save ('<scene name>.json'). */
  fileName: string;
  /** Editor.sourceName: the file the document was last opened from. */
  sourceName: string;
  /** The document had changes since its last Save / Open / New. */
  dirty: boolean;
  scene: {
    name: string;
    fps: number;
    endFrame: number;
    interpolation: Interpolation;
    lighting?: Lighting;
  };
  /** Nodes in pre-order (the root first); parents[i] indexes ids (-1 for the root). */
  ids: string[];
  parents: number[];
  /** Store key of each node's record. */
  records: string[];
  /** Hashes of the assets the scene's model meshes use (each in `<slot>/asset/<hash>`); absent = none. */
  assets?: string[];
}

/** An asset as stored: its bytes as a Blob of its media type (IndexedDB keeps Blobs as they are). */
export interface AssetRecord {
  name: string;
  data: Blob;
}

export function assetKey(slot: string, hash: string): string {
  return `${slot}/asset/${hash}`;
}

/** The stored asset record as Scene.assets holds it, or undefined when it is not one. */
export async function readAssetRecord(value: unknown): Promise<Asset | undefined> {
  const record = value as Partial<AssetRecord> | null;
  if (typeof record?.name !== 'string' || !(record.data instanceof Blob)) return undefined;
  if (record.data.type !== 'model/gltf-binary') return undefined;
  const bytes = new Uint8Array(await record.data.arrayBuffer());
  return { name: record.name, mediaType: 'model/gltf-binary', data: bytesToBase64(bytes) };
}

/** A node without its children: exactly the scene-file fields. */
export interface NodeRecord {
  id: string;
  name: string;
  type: SceneNode['type'];
  primitive?: DeepReadonly<Primitive>;
  material?: DeepReadonly<Material>;
  light?: DeepReadonly<LightParams>;
  keys: readonly ReadonlyKey[];
}

export function manifestKey(slot: string): string {
  return `${slot}/manifest`;
}

/** The slot a store key belongs to, or null for a key that is not ours. */
export function slotOfKey(key: string): string | null {
  const slash = key.indexOf('/');
  return slash > 0 ? key.slice(0, slash) : null;
}

/** A structural check of a stored manifest (the records are validated by parseScene on restore). */
export function isManifest(value: unknown): value is AutosaveManifest {
  if (typeof value !== 'object' || value === null) return false;
  const m = value as Partial<AutosaveManifest>;
  return (
    m.format === AUTOSAVE_FORMAT &&
    m.version === AUTOSAVE_VERSION &&
    typeof m.slot === 'string' &&
    typeof m.rev === 'number' &&
    typeof m.savedAt === 'number' &&
    typeof m.fileName === 'string' &&
    typeof m.sourceName === 'string' &&
    typeof m.dirty === 'boolean' &&
    typeof m.scene === 'object' &&
    m.scene !== null &&
    Array.isArray(m.ids) &&
    Array.isArray(m.parents) &&
    Array.isArray(m.records) &&
    (m.assets === undefined || Array.isArray(m.assets)) &&
    m.ids.length > 0 &&
    m.parents.length === m.ids.length &&
    m.records.length === m.ids.length
  );
}

/**
 * The scene a manifest and its records (in manifest order) describe, read
 * back through parseScene like any file: validated and repaired, or a
 * SceneFormatError. Throws a TypeError when the tree itself is malformed.
 */
export function decodeSnapshot(
  manifest: AutosaveManifest,
  records: readonly unknown[],
  assets: Readonly<Record<string, Asset>> = {},
): Scene {
  const nodes: Record<string, unknown>[] = [];
  for (let i = 0; i < manifest.ids.length; i++) {
    const record = records[i];
    if (typeof record !== 'object' || record === null) {
      throw new TypeError(`the record of node '${manifest.ids[i]}' is missing`);
    }
    nodes.push({ ...record, id: manifest.ids[i], children: [] });
  }
  for (let i = 1; i < nodes.length; i++) {
    const parent = manifest.parents[i];
    if (!(Number.isInteger(parent) && parent >= 0 && parent < i)) {
      throw new TypeError(`node '${manifest.ids[i]}' has no valid parent`);
    }
    (nodes[parent].children as unknown[]).push(nodes[i]);
  }
  return parseScene({
    format: SCENE_FORMAT,
    version: SCENE_FORMAT_VERSION,
    ...manifest.scene,
    root: nodes[0],
    ...(Object.keys(assets).length > 0 ? { assets } : {}),
  });
}

/** What a written record holds, by identity: the node changed when any of these did. */
interface Written {
  record: string;
  name: string;
  keys: readonly ReadonlyKey[];
  primitive: unknown;
  material: unknown;
  light: unknown;
}

function fieldsOf(node: ReadonlySceneNode): Omit<Written, 'record'> {
  return {
    name: node.name,
    keys: node.keys,
    primitive: node.type === 'mesh' ? node.primitive : undefined,
    material: node.type === 'mesh' ? node.material : undefined,
    light: node.type === 'light' ? node.light : undefined,
  };
}

function sameFields(a: Omit<Written, 'record'>, b: Omit<Written, 'record'>): boolean {
  return (
    a.name === b.name &&
    a.keys === b.keys &&
    a.primitive === b.primitive &&
    a.material === b.material &&
    a.light === b.light
  );
}

function recordOf(node: ReadonlySceneNode): NodeRecord {
  const record: NodeRecord = { id: node.id, name: node.name, type: node.type, keys: node.keys };
  if (node.type === 'mesh') {
    record.primitive = node.primitive;
    record.material = node.material;
  } else if (node.type === 'light') {
    record.light = node.light;
  }
  return record;
}

/** One planned record write: the node it came from and its fields when planned. */
export interface PlannedRecord {
  key: string;
  value: NodeRecord;
  node: ReadonlySceneNode;
  fields: Omit<Written, 'record'>;
  /** Rough clone cost: one per key plus one for the record. */
  cost: number;
}

/** An asset record to write (with the manifest that first names it). */
export interface PlannedAsset {
  key: string;
  value: AssetRecord;
}

/** A captured snapshot: the manifest and the records and assets that are not in the store yet. */
export interface SnapshotPlan {
  manifest: AutosaveManifest;
  records: PlannedRecord[];
  assets: PlannedAsset[];
}

export interface SnapshotMeta {
  savedAt: number;
  fileName: string;
  sourceName: string;
  dirty: boolean;
}

/**
 * Plans snapshots of one slot and remembers what the store holds. plan() is
 * synchronous and captures the document as it is (the values it references
 * are never mutated later); committed() is told which records a finished
 * transaction wrote, and garbage() lists the records to delete with a manifest.
 */
export class SnapshotWriter {
  readonly slot: string;
  #rev: number;
  /** The record holding each node's content as last written (valid only while in #stored). */
  readonly #written = new WeakMap<ReadonlySceneNode, Written>();
  /** Record keys of this slot that the store holds. */
  readonly #stored = new Set<string>();

  /** `existing`: keys of the slot already in the store (e.g. after a crash), for garbage collection. */
  constructor(slot: string, rev = 0, existing: readonly string[] = []) {
    this.slot = slot;
    this.#rev = rev;
    for (const key of existing) if (key !== manifestKey(slot)) this.#stored.add(key);
  }

  /** Marks `node`'s current content as stored under `record` (used for a restored document). */
  adopt(node: ReadonlySceneNode, record: string): void {
    if (this.#stored.has(record)) this.#written.set(node, { record, ...fieldsOf(node) });
  }

  plan(scene: ReadonlyScene, meta: SnapshotMeta): SnapshotPlan {
    const rev = ++this.#rev;
    const ids: string[] = [];
    const parents: number[] = [];
    const keys: string[] = [];
    const records: PlannedRecord[] = [];
    const visit = (node: ReadonlySceneNode, parent: number) => {
      const index = ids.length;
      ids.push(node.id);
      parents.push(parent);
      const fields = fieldsOf(node);
      const written = this.#written.get(node);
      if (
        written !== undefined &&
        this.#stored.has(written.record) &&
        sameFields(written, fields)
      ) {
        keys.push(written.record);
      } else {
        const key = `${this.slot}/node/${rev}.${records.length}`;
        keys.push(key);
        records.push({ key, value: recordOf(node), node, fields, cost: node.keys.length + 1 });
      }
      for (const child of node.children) visit(child, index);
    };
    visit(scene.root, -1);
    const hashes = [...usedAssetKeys(scene)].filter((hash) => scene.assets?.[hash] !== undefined);
    const assets: PlannedAsset[] = [];
    for (const hash of hashes) {
      const key = assetKey(this.slot, hash);
      if (this.#stored.has(key)) continue;
      const asset = scene.assets![hash];
      const data = new Blob([assetBytes(asset)], { type: asset.mediaType });
      assets.push({ key, value: { name: asset.name, data } });
    }
    const { name, fps, endFrame, interpolation, lighting } = scene;
    const manifest: AutosaveManifest = {
      format: AUTOSAVE_FORMAT,
      version: AUTOSAVE_VERSION,
      slot: this.slot,
      rev,
      ...meta,
      scene: {
        name,
        fps,
        endFrame,
        interpolation,
        ...(lighting === undefined ? {} : { lighting }),
      },
      ids,
      parents,
      records: keys,
      ...(hashes.length > 0 ? { assets: hashes.sort() } : {}),
    };
    return { manifest, records, assets };
  }

  /** The records `plan` references that the store may not keep once its manifest commits. */
  garbage(manifest: AutosaveManifest): string[] {
    const live = new Set(manifest.records);
    for (const hash of manifest.assets ?? []) live.add(assetKey(this.slot, hash));
    return [...this.#stored].filter((key) => !live.has(key));
  }

  /** A transaction wrote `records` (and the assets `assetKeys`) and deleted `deleted`. */
  committed(
    records: readonly PlannedRecord[],
    deleted: readonly string[] = [],
    assetKeys: readonly string[] = [],
  ): void {
    for (const key of assetKeys) this.#stored.add(key);
    for (const r of records) {
      this.#stored.add(r.key);
      this.#written.set(r.node, { record: r.key, ...r.fields });
    }
    for (const key of deleted) this.#stored.delete(key);
  }
}
