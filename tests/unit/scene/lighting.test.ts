// The scene's "lighting" setting in the file format: optional ('physical' when
// absent, so files written before it read and write unchanged), 'classic' for
// imports from the 2013 modeler, saved and read back, bad values refused.

import { describe, expect, it } from 'vitest';
import {
  createScene,
  importLegacyScene,
  parseScene,
  serializeScene,
} from '../../../src/scene/index.ts';
import { expectFormatError, readSample, SAMPLE_FILES, validFile } from './io-helpers.ts';

describe('scene lighting in the file', () => {
  it('is absent in new scenes, and then not written: older files read and write byte for byte', () => {
    const scene = createScene();
    expect(scene.lighting).toBeUndefined();
    expect(serializeScene(scene)).not.toContain('lighting');
    for (const file of SAMPLE_FILES) {
      const text = readSample(file);
      const parsed = parseScene(text);
      expect(parsed.lighting).toBeUndefined();
      expect(serializeScene(parsed)).toBe(text);
    }
  });

  it.each(['classic', 'physical'] as const)('%s is saved and read back', (mode) => {
    const scene = createScene({ lighting: mode });
    const text = serializeScene(scene);
    expect(text).toContain(`"lighting": "${mode}"`);
    expect(parseScene(text)).toEqual(scene);
    expect(parseScene({ ...validFile(), lighting: mode }).lighting).toBe(mode);
  });

  it('refuses anything else, naming the field', () => {
    expectFormatError(() => parseScene({ ...validFile(), lighting: 'neon' }), 'lighting');
    expectFormatError(() => parseScene({ ...validFile(), lighting: 1 }), 'lighting');
  });

  it('is classic for files of the original modeler', () => {
    const text = 'name: Root\ntype: SceneNode\nchildren: []\n';
    const scene = importLegacyScene(text, { onWarning: () => {} });
    expect(scene.lighting).toBe('classic');
    expect(parseScene(serializeScene(scene)).lighting).toBe('classic');
  });
});
