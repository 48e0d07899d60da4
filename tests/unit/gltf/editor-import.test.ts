// An imported model enters the document through Editor.insertNodes as ONE
// undo step, with fresh document ids and its .glb asset; a malformed subtree
// is refused.

import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Format, WebIO } from '@gltf-transform/core';
import { KHRONOS_EXTENSIONS } from '@gltf-transform/extensions';
import { describe, expect, test } from 'vitest';
import { Editor } from '../../../src/editor/index.ts';
import { modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import {
  assetBytes,
  createScene,
  findNode,
  type MeshNode,
  walkNodes,
} from '../../../src/scene/index.ts';
import { REPO } from './helpers.ts';

const LAMP = resolve(REPO, 'scenes/models/desk-lamp.glb');

async function lampFor(editor: Editor) {
  const bytes = new Uint8Array(readFileSync(LAMP));
  const model = await readGltfModel(bytes, 'desk-lamp.glb', {
    fps: editor.scene.fps,
    interpolation: editor.scene.interpolation,
  });
  return modelToSceneNodes(model);
}

describe('Editor.insertNodes with an imported model', () => {
  test('adds the group with every node and key, selects it; undo removes it', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Desk' }) });
    const { group, assets } = await lampFor(editor);
    const id = editor.insertNodes(group, undefined, 'Import desk-lamp.glb', assets);
    expect(findNode(editor.scene, id)?.name).toBe('desk-lamp');
    expect(editor.selection).toEqual([id]);
    expect(editor.undoLabel).toBe('Import desk-lamp.glb');
    const head = [...walkNodes(editor.scene)].find((n) => n.name === 'Head')!;
    expect(head.keys.map((k) => k.frame)).toEqual([0, 30, 60]);
    expect(editor.poseOf(head.id).rotation[0]).toBeCloseTo(10, 5);
    editor.goToFrame(30);
    expect(editor.poseOf(head.id).rotation[0]).toBeCloseTo(35, 5);
    editor.undo();
    expect(findNode(editor.scene, id)).toBeUndefined();
    editor.redo();
    expect(findNode(editor.scene, id)).toBeDefined();
  });

  test("ids are the document's own: the same model twice gives two copies, no id shared", async () => {
    const editor = new Editor({ scene: createScene() });
    const { group, assets } = await lampFor(editor);
    const first = editor.insertNodes(group, undefined, 'Import', assets);
    const second = editor.insertNodes(group, undefined, 'Import', assets);
    expect(first).not.toBe(second);
    const ids = [...walkNodes(editor.scene)].map((n) => n.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(ids.length).toBe(1 + 2 * 14);
  });

  test('a node without its frame-0 key is refused with a notice, nothing changes', async () => {
    const editor = new Editor({ scene: createScene() });
    const notices: string[] = [];
    editor.on('notice', (n) => notices.push(n.message));
    const { group } = await lampFor(editor);
    const broken = structuredClone(group);
    broken.children[0].keys[0].frame = 5;
    const before = JSON.stringify(editor.scene);
    expect(editor.insertNodes(broken)).toBe('');
    expect(JSON.stringify(editor.scene)).toBe(before);
    expect(notices.at(-1)).toMatch(/has no frame-0 key/);
  });
});

describe('the imported model file as an asset', () => {
  test('the .glb bytes as they were, keyed by their SHA-256, added in the same undo step', async () => {
    const editor = new Editor({ scene: createScene() });
    const { group, assets } = await lampFor(editor);
    const original = readFileSync(LAMP);
    const key = createHash('sha256').update(original).digest('hex');
    expect(Object.keys(assets)).toEqual([key]);
    expect(assets[key].name).toBe('desk-lamp.glb');
    expect(assets[key].mediaType).toBe('model/gltf-binary');
    expect(Buffer.from(assetBytes(assets[key])).equals(original)).toBe(true);

    editor.insertNodes(group, undefined, 'Import desk-lamp.glb', assets);
    expect(Object.keys(editor.scene.assets ?? {})).toEqual([key]);
    const meshes = [...walkNodes(editor.scene)].filter((n): n is MeshNode => n.type === 'mesh');
    expect(meshes.length).toBeGreaterThan(0);
    for (const mesh of meshes) {
      expect(mesh.primitive).toMatchObject({ kind: 'model', asset: key });
    }
    // Distinct glTF nodes, each drawn by one scene node.
    const drawn = meshes.map((m) => (m.primitive.kind === 'model' ? m.primitive.node : -1));
    expect(new Set(drawn).size).toBe(drawn.length);
    editor.undo();
    expect(editor.scene.assets?.[key]).toBeUndefined();
    expect(editor.undoDepth).toBe(0);
    editor.redo();
    expect(editor.scene.assets?.[key]).toBeDefined();
  });

  test('the same file twice is stored once; the second import adds only nodes', async () => {
    const editor = new Editor({ scene: createScene() });
    const { group, assets } = await lampFor(editor);
    editor.insertNodes(group, undefined, 'Import', assets);
    const table = editor.scene.assets;
    editor.insertNodes(group, undefined, 'Import', assets);
    expect(editor.scene.assets).toBe(table);
    editor.undo();
    expect(editor.scene.assets).toBe(table);
  });

  test('a model mesh whose asset is neither given nor in the document is refused', async () => {
    const editor = new Editor({ scene: createScene() });
    const notices: string[] = [];
    editor.on('notice', (n) => notices.push(n.message));
    const { group } = await lampFor(editor);
    const before = JSON.stringify(editor.scene);
    expect(editor.insertNodes(group)).toBe('');
    expect(JSON.stringify(editor.scene)).toBe(before);
    expect(notices.at(-1)).toMatch(/model file of '.+' was not given/);
  });

  test('an asset that is not a glTF binary under a hash key is refused', async () => {
    const editor = new Editor({ scene: createScene() });
    const notices: string[] = [];
    editor.on('notice', (n) => notices.push(n.message));
    const { group, assets } = await lampFor(editor);
    const [key] = Object.keys(assets);
    const wrongType = { [key]: { ...assets[key], mediaType: 'image/png' as 'model/gltf-binary' } };
    expect(editor.insertNodes(group, undefined, 'Import', wrongType)).toBe('');
    expect(notices.at(-1)).toMatch(/is not a glTF binary asset/);
    expect(editor.scene.assets).toBeUndefined();
  });

  test('a .gltf with embedded buffers becomes a .glb asset of the same model', async () => {
    const editor = new Editor({ scene: createScene() });
    const glb = new Uint8Array(readFileSync(LAMP));
    const io = new WebIO().registerExtensions(KHRONOS_EXTENSIONS);
    const json = await io.writeJSON(await io.readBinary(glb), { format: Format.GLTF });
    const { json: gltfJson, resources } = json;
    for (const buffer of gltfJson.buffers ?? []) {
      const data = resources[buffer.uri!];
      buffer.uri = `data:application/octet-stream;base64,${Buffer.from(data).toString('base64')}`;
    }
    const text = new TextEncoder().encode(JSON.stringify(gltfJson));
    const model = await readGltfModel(text, 'lamp.gltf', { fps: 30, interpolation: 'linear' });
    const asset = model.asset.value;
    expect(asset.name).toBe('lamp.glb');
    const bytes = assetBytes(asset);
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    const reread = await io.readBinary(bytes);
    const source = await io.readBinary(glb);
    expect(
      reread
        .getRoot()
        .listNodes()
        .map((n) => n.getName()),
    ).toEqual(
      source
        .getRoot()
        .listNodes()
        .map((n) => n.getName()),
    );
    expect(reread.getRoot().listMeshes().length).toBeGreaterThan(0);
    const { group, assets } = modelToSceneNodes(model);
    expect(editor.insertNodes(group, undefined, 'Import', assets)).not.toBe('');
  });
});
