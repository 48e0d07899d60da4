// The supported value ranges (src/scene/model/limits.ts): the file format
// refuses values outside them naming the path, and rangeProblem words the
// message the editor and the inspector show.
import { describe, expect, it } from 'vitest';
import {
  formatLimit,
  parseScene,
  rangeProblem,
  SCENE_LIMITS,
  VALUE_LIMITS,
} from '../../../src/scene/index.ts';
import { expectFormatError, type LooseFile, validFile } from './io-helpers.ts';

function withBox(edit: (box: LooseFile) => void): LooseFile {
  const file = validFile();
  edit(file.root.children[0]);
  return file;
}

describe('VALUE_LIMITS in the file format', () => {
  it.each([
    ['translation', [0, 1e308, 0], 'expected 3 numbers between -1e6 and 1e6'],
    ['translation', [-1e6 - 1, 0, 0], 'expected 3 numbers between -1e6 and 1e6'],
    ['rotation', [0, 0, 1e30], 'expected 3 numbers between -1e6 and 1e6'],
    [
      'scale',
      [1, 0, 1],
      'expected 3 numbers between -1e6 and 1e6, each at least 1e-6 in magnitude',
    ],
    ['scale', [1, -1e-7, 1], 'expected 3 numbers between -1e6 and 1e6, each at least 1e-6'],
    ['scale', [1e7, 1, 1], 'expected 3 numbers between -1e6 and 1e6'],
  ])('a key %s of %j is refused at its path', (channel, value, message) => {
    const file = withBox((box) => {
      box.keys[0][channel] = value;
    });
    expectFormatError(() => parseScene(file), `root.children[0].keys[0].${channel}: ${message}`);
  });

  it('accepts the bounds themselves and a mirrored scale', () => {
    const file = withBox((box) => {
      box.keys[0].translation = [1e6, -1e6, 0];
      box.keys[0].scale = [-1, 1e-6, 1e6];
    });
    const box = parseScene(file).root.children[0];
    expect(box.keys[0].translation).toEqual([1e6, -1e6, 0]);
    expect(box.keys[0].scale).toEqual([-1, 1e-6, 1e6]);
  });

  it.each([
    [0, 'must be >= 0.000001'],
    [1e9, 'must be <= 1000000'],
  ])('a box width of %s is refused', (width, message) => {
    const file = withBox((box) => {
      box.primitive.width = width;
    });
    expectFormatError(() => parseScene(file), 'root.children[0].primitive.width:', message);
  });

  it('frames and fps share the limits table', () => {
    expect(SCENE_LIMITS.maxFrame).toBe(VALUE_LIMITS.frame.max);
    expect(SCENE_LIMITS.minFps).toBe(VALUE_LIMITS.fps.min);
    expect(SCENE_LIMITS.maxFps).toBe(VALUE_LIMITS.fps.max);
  });
});

describe('rangeProblem', () => {
  it('words each kind of problem, or returns null', () => {
    const t = VALUE_LIMITS.translation;
    expect(rangeProblem(t, 5, 'Translation X')).toBeNull();
    expect(rangeProblem(t, 1e30, 'Translation X')).toBe(
      'Translation X must be between -1e6 and 1e6',
    );
    expect(rangeProblem(VALUE_LIMITS.size, 0, 'Width')).toBe('Width must be between 1e-6 and 1e6');
    expect(rangeProblem(VALUE_LIMITS.intensity, -1, 'Intensity')).toBe(
      'Intensity must be from 0 to 1e6',
    );
    expect(rangeProblem(VALUE_LIMITS.scale, 0, 'Scale X')).toMatch(
      /^Scale X must be at least 1e-6 in magnitude/,
    );
    expect(rangeProblem(VALUE_LIMITS.frame, 2.5, 'End')).toBe(
      'End must be a whole number from 0 to 1e6',
    );
    expect(rangeProblem(VALUE_LIMITS.rotation, Number.NaN, 'Rotation X')).toBe(
      'Rotation X must be a finite number',
    );
    expect(rangeProblem(VALUE_LIMITS.rotation, 2e6, 'Rotation X')).toBe(
      'Rotation X must be between -1e6° and 1e6°',
    );
  });

  it('formats bounds as people read them', () => {
    expect(formatLimit(1_000_000)).toBe('1e6');
    expect(formatLimit(-1e6)).toBe('-1e6');
    expect(formatLimit(1e-6)).toBe('1e-6');
    expect(formatLimit(240)).toBe('240');
    expect(formatLimit(0)).toBe('0');
  });
});
