// Imported models in an export: a 'model' mesh node gets its glTF node's mesh
// copied from the asset's own document — primitives, accessors, morph
// targets, materials, textures and the material extensions they use — so
// that export → import gives the same model back and a three.js app draws it
// as the editor does. Only the mesh: the node's transform is ours (its keys),
// and its children are scene nodes of their own. Skinning attributes are
// dropped (we export no skins; the editor draws the bind pose).
//
// The copy is gltf-transform's property-by-property transfer (as
// @gltf-transform/functions' copyToDocument does it): every source property
// reached from the mesh gets one stub in the target, filled with `copy` and
// a resolver that maps its references to the target's stubs; all buffers map
// to the export's single GLB buffer. Each source property is copied once per
// export, so nodes sharing a mesh or a material still share it.

import {
  type Buffer,
  type Document,
  type Extension,
  ExtensionProperty,
  type Graph,
  type Mesh,
  type Property,
  PropertyType,
  WebIO,
} from '@gltf-transform/core';
import { KHRONOS_EXTENSIONS } from '@gltf-transform/extensions';
import { assetBytes, type ReadonlyScene, usedAssetKeys } from '../../scene/index.ts';

/** The asset documents of a scene's model meshes, by asset key (read once per export). */
export type ModelSources = ReadonlyMap<string, Document>;

/** Reads the asset of every model mesh of `scene` (unreadable ones are left out: they export as boxes). */
export async function readModelSources(scene: ReadonlyScene): Promise<ModelSources> {
  const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
  const sources = new Map<string, Document>();
  for (const key of usedAssetKeys(scene)) {
    const asset = scene.assets?.[key];
    if (asset === undefined) continue;
    try {
      sources.set(key, await io.readBinary(assetBytes(asset)));
    } catch {
      // Reported by the caller as a placeholder: nothing to copy from.
    }
  }
  return sources;
}

type PropertyClass = new (graph: Graph<Property>) => Property;
type ExtensionClass = new (document: Document) => Extension;

/** Copies model meshes into one export's document. */
export class ModelMeshes {
  readonly #target: Document;
  readonly #buffer: Buffer;
  readonly #sources: ModelSources;
  readonly #copies = new Map<Property, Property>();

  constructor(target: Document, buffer: Buffer, sources: ModelSources) {
    this.#target = target;
    this.#buffer = buffer;
    this.#sources = sources;
  }

  /** The target's copy of glTF node `node`'s mesh in asset `key`; null when there is none to copy. */
  meshOf(key: string, node: number): Mesh | null {
    const source = this.#sources.get(key);
    const mesh = source?.getRoot().listNodes()[node]?.getMesh() ?? null;
    if (source === undefined || mesh === null) return null;
    const known = this.#copies.get(mesh);
    if (known !== undefined) return known as Mesh;
    const copy = this.#resolve(source, mesh) as Mesh;
    for (const primitive of copy.listPrimitives()) {
      for (const semantic of primitive.listSemantics()) {
        if (/^(JOINTS|WEIGHTS)_\d+$/.test(semantic)) primitive.setAttribute(semantic, null);
      }
    }
    return copy;
  }

  #resolve(source: Document, property: Property): Property {
    // A TextureInfo belongs to its material: the material's copy fills its own.
    if (property.propertyType === PropertyType.TEXTURE_INFO) return property;
    if (property.propertyType === PropertyType.BUFFER) return this.#buffer;
    const known = this.#copies.get(property);
    if (known !== undefined) return known;
    if (property instanceof ExtensionProperty) this.#useExtension(source, property.extensionName);
    const copy = new (property.constructor as PropertyClass)(this.#target.getGraph());
    this.#copies.set(property, copy);
    copy.copy(property, (child) => this.#resolve(source, child));
    return copy;
  }

  /** Registers the source's extension `name` in the target (before its properties are made there). */
  #useExtension(source: Document, name: string): void {
    const root = this.#target.getRoot();
    if (root.listExtensionsUsed().some((e) => e.extensionName === name)) return;
    const used = source
      .getRoot()
      .listExtensionsUsed()
      .find((e) => e.extensionName === name);
    if (used === undefined) return;
    this.#target.createExtension(used.constructor as ExtensionClass).setRequired(used.isRequired());
  }
}
