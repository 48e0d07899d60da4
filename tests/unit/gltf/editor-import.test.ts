// An imported model enters the document through Editor.insertNodes as ONE
// undo step, with fresh document ids; a malformed subtree is refused.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { Editor } from '../../../src/editor/index.ts';
import { modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import { createScene, findNode, walkNodes } from '../../../src/scene/index.ts';
import { REPO } from './helpers.ts';

async function lampFor(editor: Editor) {
  const bytes = new Uint8Array(readFileSync(resolve(REPO, 'scenes/models/desk-lamp.glb')));
  const model = await readGltfModel(bytes, 'desk-lamp.glb', {
    fps: editor.scene.fps,
    interpolation: editor.scene.interpolation,
  });
  return modelToSceneNodes(model);
}

describe('Editor.insertNodes with an imported model', () => {
  test('adds the group with every node and key, selects it; undo removes it', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Desk' }) });
    const { group } = await lampFor(editor);
    const id = editor.insertNodes(group, undefined, 'Import desk-lamp.glb');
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
    const { group } = await lampFor(editor);
    const first = editor.insertNodes(group);
    const second = editor.insertNodes(group);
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
