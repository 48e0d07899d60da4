// Commands refuse values outside the supported ranges (src/scene/model/limits.ts)
// with a notice in limits.ts's words, and change nothing.
import { describe, expect, it } from 'vitest';
import { makeEditor, snapshot } from './helpers.ts';

describe('supported value ranges in the editor commands', () => {
  it.each([
    [{ translation: [1e30, 0, 0] }, 'Translation X must be between -1e6 and 1e6, got 1e+30'],
    [{ rotation: [0, -2e6, 0] }, 'Rotation Y must be between -1e6° and 1e6°'],
    [{ scale: [1, 1, 0] }, 'Scale Z must be at least 1e-6 in magnitude'],
    [{ scale: [1e-9, 1, 1] }, 'Scale X must be at least 1e-6 in magnitude'],
  ] as const)('editState %o is refused with a notice', (state, message) => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.editState('box', state as never);
    expect(events.notices().at(-1)).toContain(message);
    expect(snapshot(editor)).toEqual(before);
    expect(editor.pendingIds).toEqual([]);
  });

  it('accepts the bounds and a mirrored scale', () => {
    const { editor, events } = makeEditor();
    editor.editState('box', { translation: [1e6, -1e6, 0], scale: [-1, 1e-6, 1] });
    expect(events.notices()).toEqual([]);
    expect(editor.poseOf('box').translation).toEqual([1e6, -1e6, 0]);
  });

  it.each([
    [0, 'Width must be between 1e-6 and 1e6, got 0'],
    [1e9, 'Width must be between 1e-6 and 1e6, got 1000000000'],
  ])('setPrimitive width %s is refused', (width, message) => {
    const { editor, events } = makeEditor();
    const before = snapshot(editor);
    editor.setPrimitive('box', { kind: 'box', width });
    expect(events.notices().at(-1)).toBe(message);
    expect(snapshot(editor)).toEqual(before);
  });

  it('a light intensity beyond 1e6 is refused', () => {
    const { editor, events } = makeEditor();
    editor.editState('lamp', { intensity: 2e6 });
    expect(events.notices().at(-1)).toContain('Intensity must be from 0 to 1e6');
  });
});
