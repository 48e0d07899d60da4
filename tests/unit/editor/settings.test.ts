import { describe, expect, it } from 'vitest';
import { DEFAULT_PREFS, type Editor } from '../../../src/editor/index.ts';
import { makeEditor, snapshot } from './helpers.ts';

describe('scene settings', () => {
  it('set fps, end frame, interpolation and name as labelled steps', () => {
    const { editor } = makeEditor();
    editor.setFps(24);
    expect(editor.scene.fps).toBe(24);
    expect(editor.undoLabel).toBe('Set frame rate');
    editor.setEndFrame(90);
    expect(editor.scene.endFrame).toBe(90);
    expect(editor.undoLabel).toBe('Set end frame');
    editor.setInterpolation('catmull-rom');
    expect(editor.scene.interpolation).toBe('catmull-rom');
    expect(editor.undoLabel).toBe('Set interpolation');
    editor.setSceneName(' Crane ');
    expect(editor.scene.name).toBe('Crane');
    expect(editor.fileName).toBe('Crane.json');
    expect(editor.undoLabel).toBe('Rename scene');
  });

  it.each([
    ['fps 0', (e: Editor) => e.setFps(0)],
    ['fps NaN', (e: Editor) => e.setFps(Number.NaN)],
    ['fps negative', (e: Editor) => e.setFps(-30)],
    ['fps infinite', (e: Editor) => e.setFps(Number.POSITIVE_INFINITY)],
    // Beyond what the file format reads back (1–240 fps, frames ≤ 1 000 000).
    ['fps below the format', (e: Editor) => e.setFps(0.5)],
    ['fps above the format', (e: Editor) => e.setFps(500)],
    ['end frame above the format', (e: Editor) => e.setEndFrame(2_000_000)],
    ['end frame 0', (e: Editor) => e.setEndFrame(0)],
    ['end frame negative', (e: Editor) => e.setEndFrame(-5)],
    ['end frame fractional', (e: Editor) => e.setEndFrame(10.5)],
    ['interpolation', (e: Editor) => e.setInterpolation('cubic' as 'linear')],
    ['scene name', (e: Editor) => e.setSceneName('  ')],
    ['primitive size', (e: Editor) => e.setPrimitive('box', { kind: 'sphere', radius: -1 })],
    ['primitive on a light', (e: Editor) => e.setPrimitive('lamp', { kind: 'sphere', radius: 1 })],
    ['material opacity', (e: Editor) => e.setMaterial('box', { opacity: 2 })],
    ['material colour', (e: Editor) => e.setMaterial('box', { color: [1, Number.NaN, 0] })],
    ['light on a mesh', (e: Editor) => e.setLightParams('box', { distance: 3 })],
    ['light angle', (e: Editor) => e.setLightParams('lamp', { kind: 'spot', angleDeg: 120 })],
    ['unknown node', (e: Editor) => e.setMaterial('nope', { opacity: 1 })],
  ])('refuses invalid %s with a notice and no change', (_what, command) => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    command(editor);
    expect(snapshot(editor)).toBe(before);
    expect(editor.undoDepth).toBe(0);
    const notices = events.of('notice');
    expect(notices).toHaveLength(1);
    expect(notices[0].level).toBe('warning');
  });
});

describe('mesh and light fields', () => {
  it('edit primitive, material and light parameters; colour drags merge', () => {
    const { editor, clock } = makeEditor();
    editor.setPrimitive('box', { kind: 'box', width: 2, height: 1, depth: 1 });
    expect(editor.node('box')).toMatchObject({ primitive: { kind: 'box', width: 2 } });
    expect(editor.undoLabel).toBe('Change Box shape');
    const depth = editor.undoDepth;
    for (let r = 0; r < 5; r++) {
      clock.advance(50);
      editor.setMaterial('box', { color: [r / 4, 0, 0] });
    }
    expect(editor.undoDepth).toBe(depth + 1);
    expect(editor.undoLabel).toBe('Edit Box material');
    expect(editor.node('box')).toMatchObject({ material: { color: [1, 0, 0], opacity: 1 } });
    editor.setLightParams('lamp', { kind: 'spot' });
    expect(editor.node('lamp')).toMatchObject({
      light: { kind: 'spot', distance: 0, angleDeg: 30, penumbra: 0.2 },
    });
    expect(editor.undoLabel).toBe('Edit Lamp light');
  });
});

describe('preferences', () => {
  it('start from the defaults or the given ones, change with a prefs event, and are not undoable', () => {
    const { editor, events } = makeEditor({ prefs: { loop: true } });
    expect(editor.prefs).toEqual({ ...DEFAULT_PREFS, loop: true });
    editor.setPrefs({ gizmoMode: 'rotate', gizmoSpace: 'world' });
    expect(editor.prefs).toEqual({
      autoKey: false,
      loop: true,
      gizmoMode: 'rotate',
      gizmoSpace: 'world',
    });
    expect(events.of('prefs')).toEqual([{ prefs: editor.prefs }]);
    editor.setPrefs({ loop: true }); // no change, no event
    expect(events.of('prefs')).toHaveLength(1);
    expect(editor.undoDepth).toBe(0);
    editor.setPrefs({ gizmoMode: 'shear' as 'scale', autoKey: true });
    expect(editor.prefs.gizmoMode).toBe('rotate');
    expect(editor.prefs.autoKey).toBe(true);
    expect(events.notices()).toEqual(['Invalid preference gizmoMode: "shear"']);
  });

  it('on() returns an unsubscribe function; dispose drops every handler', () => {
    const { editor } = makeEditor();
    const seen: string[] = [];
    const off = editor.on('document', (e) => seen.push(e.reason));
    editor.renameNode('box', 'A');
    off();
    editor.renameNode('box', 'B');
    editor.on('document', (e) => seen.push(e.reason));
    editor.dispose();
    editor.renameNode('box', 'C');
    expect(seen).toEqual(['Rename Box']);
  });
});
