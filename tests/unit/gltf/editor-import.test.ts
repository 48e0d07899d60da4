// An imported model enters the document through Editor.insertNodes as ONE
// undo step; a subtree with a taken id is refused with a notice.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { Editor } from '../../../src/editor/index.ts';
import { modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import { createScene, findNode, type Scene, walkNodes } from '../../../src/scene/index.ts';
import { REPO } from './helpers.ts';

async function lampFor(editor: Editor) {
  const bytes = new Uint8Array(readFileSync(resolve(REPO, 'scenes/models/desk-lamp.glb')));
  const model = await readGltfModel(bytes, 'desk-lamp.glb', {
    fps: editor.scene.fps,
    interpolation: editor.scene.interpolation,
  });
  // modelToSceneNodes reserves fresh ids in the scene it is given (an id allocation outside a command).
  return modelToSceneNodes(model, editor.scene as Scene);
}

describe('Editor.insertNodes with an imported model', () => {
  test('adds the group with every node and key, selects it; undo removes it', async () => {
    const editor = new Editor({ scene: createScene({ name: 'Desk' }) });
    const { group } = await lampFor(editor);
    const id = editor.insertNodes(group, undefined, 'Import desk-lamp.glb');
    expect(id).toBe(group.id);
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

  test('a subtree whose id is already in the document is refused, nothing changes', async () => {
    const editor = new Editor({ scene: createScene() });
    const notices: string[] = [];
    editor.on('notice', (n) => notices.push(n.message));
    const { group } = await lampFor(editor);
    editor.insertNodes(group);
    const again = structuredClone(group);
    const before = JSON.stringify(editor.scene);
    expect(editor.insertNodes(again)).toBe('');
    expect(JSON.stringify(editor.scene)).toBe(before);
    expect(notices.at(-1)).toMatch(/is taken/);
  });
});
