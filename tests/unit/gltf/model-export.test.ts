// Export of imported models: a 'model' mesh node carries its glTF node's mesh
// and materials (textures, material extensions) copied from the asset, so
// export → import gives the same model back; the file stays validator-clean.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { deflateSync } from 'node:zlib';
import { Document, WebIO } from '@gltf-transform/core';
import {
  type EmissiveStrength,
  KHRMaterialsEmissiveStrength,
  KHRONOS_EXTENSIONS,
} from '@gltf-transform/extensions';
import validator from 'gltf-validator';
import { describe, expect, test } from 'vitest';
import { Editor } from '../../../src/editor/index.ts';
import { exportGlb, modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import {
  createScene,
  type MeshNode,
  modelNodeSummary,
  type ReadonlyScene,
  walkNodes,
} from '../../../src/scene/index.ts';
import { REPO } from './helpers.ts';

const LAMP = new Uint8Array(readFileSync(resolve(REPO, 'scenes/models/desk-lamp.glb')));

async function importInto(editor: Editor, bytes: Uint8Array, name: string) {
  const model = await readGltfModel(bytes, name, {
    fps: editor.scene.fps,
    interpolation: editor.scene.interpolation,
  });
  const { group, assets } = modelToSceneNodes(model);
  return editor.insertNodes(group, undefined, `Import ${name}`, assets);
}

/** Name → triangles of every model mesh node, read from the asset it draws. */
function modelTriangles(scene: ReadonlyScene): Map<string, number> {
  const out = new Map<string, number>();
  for (const node of walkNodes(scene)) {
    if (node.type !== 'mesh' || node.primitive.kind !== 'model') continue;
    const asset = scene.assets![node.primitive.asset];
    out.set(node.name, modelNodeSummary(asset, node.primitive.node)!.triangles);
  }
  return out;
}

async function expectValid(bytes: Uint8Array): Promise<void> {
  const report = await validator.validateBytes(bytes);
  expect(report.issues.messages.filter((m) => m.severity <= 1)).toEqual([]);
}

/** A 2×2 RGBA PNG (valid CRCs), for a textured model. */
function tinyPng(): Uint8Array {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (bytes: Buffer) => {
    let c = 0xffffffff;
    for (const b of bytes) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type: string, data: Buffer) => {
    const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    body.copy(out, 4);
    out.writeUInt32BE(crc(body), 8 + data.length);
    return out;
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(2, 0);
  header.writeUInt32BE(2, 4);
  header.set([8, 6, 0, 0, 0], 8);
  const rows = Buffer.from([
    0, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255,
  ]);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header),
    chunk('IDAT', deflateSync(rows)),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

/** One textured quad with an emissive-strength material, under a parent without a mesh. */
async function texturedModel(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const accessor = (type: 'VEC3' | 'VEC2' | 'SCALAR', array: Float32Array | Uint16Array) =>
    doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const texture = doc.createTexture('checker').setImage(tinyPng()).setMimeType('image/png');
  const strength = doc
    .createExtension(KHRMaterialsEmissiveStrength)
    .createEmissiveStrength()
    .setEmissiveStrength(3);
  const material = doc
    .createMaterial('Checker')
    .setBaseColorTexture(texture)
    .setEmissiveFactor([1, 0.5, 0])
    .setExtension('KHR_materials_emissive_strength', strength);
  const quad = doc
    .createPrimitive()
    .setAttribute(
      'POSITION',
      accessor('VEC3', new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])),
    )
    .setAttribute(
      'NORMAL',
      accessor('VEC3', new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1])),
    )
    .setAttribute('TEXCOORD_0', accessor('VEC2', new Float32Array([0, 0, 1, 0, 1, 1, 0, 1])))
    .setIndices(accessor('SCALAR', new Uint16Array([0, 1, 2, 0, 2, 3])))
    .setMaterial(material);
  const tile = doc.createNode('Tile').setMesh(doc.createMesh('Tile').addPrimitive(quad));
  doc.createScene().addChild(doc.createNode('Board').addChild(tile));
  return new WebIO().registerExtensions(KHRONOS_EXTENSIONS).writeBinary(doc);
}

describe('exporting imported models', () => {
  test('the desk lamp: every part keeps its mesh; export → import gives the same meshes', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Desk' }) });
    await importInto(editor, LAMP, 'desk-lamp.glb');
    const { bytes, notes } = await exportGlb(editor.scene);
    expect(notes).toEqual([]);
    await expectValid(bytes);

    const again = new Editor({ scene: createScene({ name: 'Again' }) });
    await importInto(again, bytes, 'Desk.glb');
    const before = modelTriangles(editor.scene);
    const after = modelTriangles(again.scene);
    expect(before.size).toBe(8);
    expect(after).toEqual(before);
    // The lamp's four materials come through as they were.
    const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
    const source = await io.readBinary(LAMP);
    const exported = await io.readBinary(bytes);
    const colours = (d: Document) =>
      d
        .getRoot()
        .listMaterials()
        .map((m) => m.getBaseColorFactor().join(','))
        .sort();
    expect(colours(exported)).toEqual(colours(source));
  });

  test('textures and material extensions are copied; the file is validator-clean', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Board' }) });
    await importInto(editor, await texturedModel(), 'board.glb');
    const { bytes } = await exportGlb(editor.scene);
    await expectValid(bytes);
    const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
    const exported = await io.readBinary(bytes);
    const [material] = exported.getRoot().listMaterials();
    expect(material.getName()).toBe('Checker');
    const image = material.getBaseColorTexture()?.getImage();
    expect(image && Buffer.from(image).equals(Buffer.from(tinyPng()))).toBe(true);
    const strength = material.getExtension<EmissiveStrength>('KHR_materials_emissive_strength');
    expect(strength?.getEmissiveStrength()).toBe(3);
    // One mesh (the tile's), drawn by the exported 'Tile' node; 'Board' has none.
    const nodes = exported.getRoot().listNodes();
    expect(
      nodes
        .find((n) => n.getName() === 'Tile')
        ?.getMesh()
        ?.listPrimitives().length,
    ).toBe(1);
    expect(nodes.find((n) => n.getName() === 'Board')?.getMesh()).toBeNull();
  });

  test('a model mesh whose asset is missing exports as a box, with a note', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Desk' }) });
    await importInto(editor, LAMP, 'desk-lamp.glb');
    const scene = structuredClone(editor.scene) as { assets?: unknown } & typeof editor.scene;
    delete scene.assets;
    const { bytes, notes } = await exportGlb(scene);
    await expectValid(bytes);
    expect(notes.join(' ')).toMatch(/8 model mesh\(es\) .* exported as boxes/);
    const meshes = [...walkNodes(scene)].filter((n): n is MeshNode => n.type === 'mesh');
    expect(meshes.length).toBe(8);
  });
});
