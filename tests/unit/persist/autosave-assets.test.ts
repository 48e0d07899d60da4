// Autosave of imported models: each asset (Scene.assets) is stored ONCE per
// slot, as a Blob under `<slot>/asset/<sha256>`, written with the first
// manifest that names it and never again while it stays; node records and
// manifests name it by hash. Restoring re-attaches it to the document.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { Editor } from '../../../src/editor/index.ts';
import { modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import { createScene } from '../../../src/scene/index.ts';
import { REPO } from '../gltf/helpers.ts';
import { type FakeStore, openTab, setup } from './fakes.ts';

const LAMP_BYTES = new Uint8Array(readFileSync(resolve(REPO, 'scenes/models/desk-lamp.glb')));

async function importLamp(editor: Editor): Promise<{ id: string; hash: string }> {
  const model = await readGltfModel(LAMP_BYTES, 'desk-lamp.glb', {
    fps: editor.scene.fps,
    interpolation: editor.scene.interpolation,
  });
  const { group, assets } = modelToSceneNodes(model);
  const id = editor.insertNodes(group, undefined, 'Import desk-lamp.glb', assets);
  return { id, hash: model.asset.key };
}

function assetKeys(store: FakeStore): string[] {
  return [...store.data.keys()].filter((key) => key.includes('/asset/'));
}

describe('autosave of imported models', () => {
  it('stores the .glb once as a Blob keyed by its hash; records and manifest only name it', async () => {
    const { store, timers, editor } = await setup({ scene: createScene({ name: 'Desk' }) });
    const { hash } = await importLamp(editor);
    await timers.advance(1000);
    const [manifest] = store.manifests();
    expect(manifest.assets).toEqual([hash]);
    expect(assetKeys(store)).toEqual([`${manifest.slot}/asset/${hash}`]);
    const record = store.data.get(`${manifest.slot}/asset/${hash}`) as { name: string; data: Blob };
    expect(record.name).toBe('desk-lamp.glb');
    expect(record.data).toBeInstanceOf(Blob);
    expect(record.data.type).toBe('model/gltf-binary');
    expect(Buffer.from(await record.data.arrayBuffer()).equals(LAMP_BYTES)).toBe(true);
    // No node record and no manifest carries the bytes.
    const base64Start = editor.scene.assets![hash].data.slice(0, 40);
    for (const [key, value] of store.data) {
      if (key.includes('/asset/')) continue;
      expect(JSON.stringify(value)).not.toContain(base64Start);
    }
  });

  it('later saves, and importing the same file again, do not write it again', async () => {
    const { store, timers, editor } = await setup({ scene: createScene({ name: 'Desk' }) });
    const { id } = await importLamp(editor);
    await timers.advance(1000);
    const writtenBefore = store.transactions.length;
    editor.renameNode(id, 'Lamp');
    await timers.advance(1000);
    await importLamp(editor);
    await timers.advance(1000);
    const later = store.transactions.slice(writtenBefore).filter((t) => t.committed);
    expect(later.length).toBe(2);
    for (const t of later) expect(t.puts.filter((key) => key.includes('/asset/'))).toEqual([]);
    expect(assetKeys(store).length).toBe(1);
  });

  it('deleting every node that draws it deletes the stored asset with the next save', async () => {
    const { store, timers, editor } = await setup({ scene: createScene({ name: 'Desk' }) });
    const { id } = await importLamp(editor);
    await timers.advance(1000);
    editor.removeNodes([id]);
    await timers.advance(1000);
    expect(assetKeys(store)).toEqual([]);
    expect(store.manifests()[0].assets).toBeUndefined();
    // Undo brings the nodes back, and the asset is stored again.
    editor.undo();
    await timers.advance(1000);
    expect(assetKeys(store).length).toBe(1);
  });
});

describe('restoring work with imported models', () => {
  it('re-attaches the stored assets: the restored document draws the same model', async () => {
    const { store, tabs, timers, editor } = await setup({ scene: createScene({ name: 'Desk' }) });
    const { hash } = await importLamp(editor);
    await timers.advance(1000);
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    expect(next.start.restored).not.toBeNull();
    expect(next.editor.scene.assets?.[hash]).toEqual(editor.scene.assets![hash]);
    expect(JSON.stringify(next.editor.scene.root)).toBe(JSON.stringify(editor.scene.root));
    // The restored slot goes on without writing the asset again.
    const before = store.transactions.length;
    next.editor.renameNode(next.editor.scene.root.children[0].id, 'Lamp');
    await timers.advance(1000);
    for (const t of store.transactions.slice(before))
      expect(t.puts.filter((key) => key.includes('/asset/'))).toEqual([]);
  });
});
