// The document the editor hands out is deeply read-only for the compiler:
// "never mutate what these return" (the rule autosave's identity diff relies
// on) is checked by tsc, which compiles this file (npm run typecheck): each
// expected-error directive below fails the typecheck if its mutation ever
// compiles. The mutations sit in a function that is type-checked but never
// called.

import { describe, expect, it } from 'vitest';
import type { Editor } from '../../../src/editor/index.ts';
import {
  compileScene,
  evaluateNode,
  type ReadonlyScene,
  type Scene,
  serializeScene,
  stateAt,
} from '../../../src/scene/index.ts';
import { makeEditor } from './helpers.ts';

function attemptedMutations(editor: Editor): void {
  const scene = editor.scene;
  // @ts-expect-error scene fields are read-only
  scene.name = 'x';
  // @ts-expect-error the tree is read-only
  scene.root.children.push(scene.root.children[0]);
  // @ts-expect-error a node's fields are read-only
  scene.root.children[0].name = 'x';
  const node = editor.node('box')!;
  // @ts-expect-error key lists are read-only
  node.keys.splice(0, 1);
  // @ts-expect-error keys are read-only
  node.keys[0].frame = 3;
  // @ts-expect-error channel values are read-only tuples
  node.keys[0].translation![0] = 1;
  if (node.type === 'mesh') {
    // @ts-expect-error so are materials
    node.material.color[1] = 0;
    // @ts-expect-error and primitives
    node.primitive.kind = 'sphere';
  }
  // @ts-expect-error a read-only scene is no mutable Scene
  const mutable: Scene = editor.scene;
  // @ts-expect-error preferences are read-only
  editor.prefs.loop = true;
  // @ts-expect-error the selection is read-only
  editor.selection.push('box');
  // @ts-expect-error the key selection too
  editor.keySelection[0].frame = 2;
  void mutable;
}

describe('read-only document', () => {
  it('what the editor hands out still works with every reading function', () => {
    const { editor } = makeEditor();
    const scene: ReadonlyScene = editor.scene;
    const box = editor.node('box')!;
    expect(serializeScene(scene)).toContain('"Box"');
    expect(compileScene(scene).nodeIds).toContain('box');
    expect(stateAt(box, 0, scene.interpolation).scale).toEqual([1, 1, 1]);
    expect(evaluateNode(box, 0, scene.interpolation).translation).toEqual([0, 0, 0]);
    expect(typeof attemptedMutations).toBe('function');
  });
});
