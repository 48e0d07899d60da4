// setPrimitive: a kind change starts from that kind's defaults (as setLightParams does).

import { describe, expect, it } from 'vitest';
import { defaultPrimitive, type MeshNode } from '../../../src/scene/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

const primitiveOf = (node: unknown) => (node as MeshNode).primitive;

describe('setPrimitive', () => {
  it('a kind alone gives that kind with its default sizes', () => {
    const { editor } = makeEditor();
    editor.setPrimitive('box', { width: 3 });
    editor.setPrimitive('box', { kind: 'torus' });
    expect(primitiveOf(editor.node('box'))).toEqual(defaultPrimitive('torus'));
    expect(editor.undoLabel).toBe('Change Box shape');
  });

  it('a kind with some sizes: the given ones over the defaults; other kinds’ fields dropped', () => {
    const { editor } = makeEditor();
    editor.setPrimitive('box', { kind: 'cylinder', height: 4 });
    expect(primitiveOf(editor.node('box'))).toEqual({
      kind: 'cylinder',
      radiusTop: 0.5,
      radiusBottom: 0.5,
      height: 4,
    });
    const stray = { kind: 'sphere', radius: 2, width: 9 } as unknown as { kind: 'sphere' };
    editor.setPrimitive('box', stray);
    expect(primitiveOf(editor.node('box'))).toEqual({ kind: 'sphere', radius: 2 });
  });

  it('the same kind (or no kind) changes only the given fields', () => {
    const { editor } = makeEditor();
    editor.setPrimitive('box', { depth: 5 });
    expect(primitiveOf(editor.node('box'))).toEqual({ kind: 'box', width: 1, height: 1, depth: 5 });
    editor.setPrimitive('box', { kind: 'box', width: 2 });
    expect(primitiveOf(editor.node('box'))).toEqual({ kind: 'box', width: 2, height: 1, depth: 5 });
  });

  it('undo restores the previous shape exactly; no change adds no step', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.setPrimitive('box', { kind: 'teapot' });
    editor.undo();
    expect(snapshot(editor)).toBe(before);
    editor.setPrimitive('box', { kind: 'box' });
    expect(editor.undoDepth).toBe(0);
  });

  it('refuses an unknown kind or a bad size of the new kind, with a notice', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.setPrimitive('box', { kind: 'blob' } as unknown as { kind: 'box' });
    editor.setPrimitive('box', { kind: 'sphere', radius: 0 });
    expect(snapshot(editor)).toBe(before);
    expect(events.of('notice').map((n) => n.level)).toEqual(['warning', 'warning']);
  });

  it('refuses turning a mesh into a model mesh (only a glTF import makes one), with a notice', () => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.setPrimitive('box', { kind: 'model', asset: 'a'.repeat(64), node: 0 });
    expect(snapshot(editor)).toBe(before);
    expect(events.of('notice').map((n) => n.message)).toEqual([
      'A model mesh comes only from importing a glTF file (File ▸ Import glTF…)',
    ]);
  });
});
