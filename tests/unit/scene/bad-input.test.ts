// Hostile and broken input to parseScene (and, at the end, importLegacyScene):
// every case must end in a clear SceneFormatError naming the path — never
// another exception, a stack overflow or a hang.

import { afterEach, describe, expect, it, vi } from 'vitest';
import {
  importLegacyScene,
  parseScene,
  SCENE_LIMITS,
  SceneFormatError,
  serializeScene,
} from '../../../src/scene/index.ts';
import { expectFormatError, type LooseFile, validFile } from './io-helpers.ts';

const text = (file: unknown) => JSON.stringify(file);

function withBox(edit: (box: LooseFile, file: LooseFile) => void): LooseFile {
  const file = validFile();
  edit(file.root.children[0], file);
  return file;
}

function problemsOf(value: unknown) {
  return expectFormatError(() => parseScene(value)).problems;
}

describe('text and syntax', () => {
  it('malformed JSON says where (line and column)', () => {
    const source = '{\n  "format": "keyframe-editor-scene",\n  "version" 1\n}';
    expectFormatError(() => parseScene(source), 'malformed JSON at line 3, column 13');
  });

  it('malformed JSON says where even when JSON.parse does not (NaN, a cut-off literal)', () => {
    // V8's "Unexpected token" errors carry no position.
    const source = '{\n  "format": "keyframe-editor-scene",\n  "fps": NaN\n}';
    expectFormatError(() => parseScene(source), 'malformed JSON at line 3, column 10');
    expectFormatError(
      () => parseScene('{"format": tru'),
      'malformed JSON at line 1, column 15 (the end of the text)',
    );
  });

  it('truncated JSON points at the end of the text', () => {
    expectFormatError(
      () => parseScene('{"format": "keyframe-editor-scene",\n "root": [1, 2'),
      'at line 2, column',
    );
  });

  it('empty or blank text', () => {
    expectFormatError(() => parseScene(''), 'the file is empty');
    expectFormatError(() => parseScene(' \n\t '), 'the file is empty');
  });

  it('a byte-order mark is skipped', () => {
    expect(parseScene(`\uFEFF${text(validFile())}`).name).toBe('Test');
  });

  it('legacy YAML given to the JSON loader gets a hint', () => {
    expectFormatError(
      () => parseScene('frames: {0: 0}\nroot:\n  name: Root\n'),
      'importLegacyScene',
    );
  });

  describe('size limit', () => {
    afterEach(() => vi.restoreAllMocks());

    it('rejects a 50 MB text before JSON.parse, giving the size', () => {
      const big = `{"pad": "${'x'.repeat(50_000_000)}"}`;
      const parse = vi.spyOn(JSON, 'parse');
      const error = expectFormatError(
        () => parseScene(big),
        'the file is 50.0 MB',
        'the limit is 48 MB',
      );
      expect(parse).not.toHaveBeenCalled();
      expect(error.problems).toHaveLength(1);
    });
  });
});

describe('the envelope', () => {
  it.each([
    ['an array', '[]', 'got []'],
    ['a number', '42', 'got 42'],
    ['a string', '"scene"', 'got "scene"'],
    ['null', 'null', 'got null'],
    ['true', 'true', 'got true'],
  ])('non-object top level: %s', (_label, source, detail) => {
    expectFormatError(() => parseScene(source), 'expected a JSON object at the top level', detail);
  });

  it.each([undefined, null, 7, [validFile()]])('non-object input value %#', (value) => {
    expectFormatError(() => parseScene(value), 'expected a JSON object at the top level');
  });

  it('a missing or unknown format', () => {
    const file = validFile();
    delete file.format;
    expectFormatError(() => parseScene(file), 'format: missing');
    expectFormatError(
      () => parseScene({ ...validFile(), format: 'gltf' }),
      'format: unknown format "gltf"',
    );
  });

  it('a version newer than this code reads', () => {
    expectFormatError(
      () => parseScene({ ...validFile(), version: 3, root: { something: 'new' } }),
      'version: this file was made by a newer version of the editor (format version 3; this one reads up to version 2)',
    );
  });

  it.each([0, -1, 1.5, '1', null])('an invalid version %s', (version) => {
    expectFormatError(() => parseScene({ ...validFile(), version }), 'version:');
  });
});

describe('types and values', () => {
  it('wrong types name the field', () => {
    const problems = problemsOf({ ...validFile(), name: 5, fps: '30', interpolation: 'cubic' });
    expect(problems).toEqual([
      { path: 'name', message: 'expected a string, got 5' },
      { path: 'fps', message: 'expected a finite number, got "30"' },
      { path: 'interpolation', message: 'expected "linear" or "catmull-rom", got "cubic"' },
    ]);
  });

  it('root, children and keys of the wrong kind', () => {
    expectFormatError(
      () => parseScene({ ...validFile(), root: [] }),
      'root: expected an object, got []',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.children = {}))),
      'root.children[0].children: expected an array',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys = 'none'))),
      'root.children[0].keys: expected an array',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[1] = 10))),
      'root.children[0].keys[1]: expected an object, got 10',
    );
  });

  it('NaN and Infinity in an object input, and their string spellings', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[0].translation = [0, Number.NaN, 0]))),
      'root.children[0].keys[0].translation: expected 3 numbers between -1e6 and 1e6, got [0, NaN, 0]',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[1].rotation = [Number.POSITIVE_INFINITY, 0, 0]))),
      'root.children[0].keys[1].rotation: expected 3 numbers between -1e6 and 1e6, got [Infinity, 0, 0]',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[0].scale = ['NaN', 1, 'Infinity']))),
      'root.children[0].keys[0].scale: expected 3 numbers between -1e6 and 1e6, each at least 1e-6 in magnitude, got ["NaN", 1, "Infinity"]',
    );
    expectFormatError(
      () => parseScene({ ...validFile(), fps: Number.NaN }),
      'fps: expected a finite number, got NaN',
    );
  });

  it('a number too large for a double in JSON text (1e400 parses as Infinity)', () => {
    const source = text(validFile()).replace('"fps":30', '"fps":1e400');
    expectFormatError(() => parseScene(source), 'fps: expected a finite number, got Infinity');
  });

  it('vectors of the wrong length', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[0].translation = [1, 2]))),
      'root.children[0].keys[0].translation: expected 3 numbers between -1e6 and 1e6, got [1, 2]',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[0].translation = [1, 2, 3, 4]))),
      'root.children[0].keys[0].translation: expected 3 numbers between -1e6 and 1e6, got [1, 2, 3, 4]',
    );
  });

  it.each([
    [-1, 'must be >= 0, got -1'],
    [2.5, 'expected an integer, got 2.5'],
    [SCENE_LIMITS.maxFrame + 1, `must be <= ${SCENE_LIMITS.maxFrame}`],
    [1e300, `must be <= ${SCENE_LIMITS.maxFrame}`],
    ['10', 'expected a finite number, got "10"'],
  ])('key frame %s', (frame, message) => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.keys[1].frame = frame))),
      `root.children[0].keys[1].frame: ${message}`,
    );
  });

  it('a frame or endFrame written -0 is read as 0, so it is not saved back as -0', () => {
    const source = text(validFile())
      .replace('"frame":0', '"frame":-0')
      .replace('"endFrame":100', '"endFrame":-0');
    const scene = parseScene(source);
    expect(scene.root.keys[0].frame).toBe(0); // toBe is Object.is: -0 fails
    expect(scene.endFrame).toBe(0);
    expect(serializeScene(scene)).not.toContain('-0');
  });

  it('accepts a key at the largest frame', () => {
    const scene = parseScene(withBox((box) => (box.keys[1].frame = SCENE_LIMITS.maxFrame)));
    expect(scene.root.children[0].keys[1].frame).toBe(SCENE_LIMITS.maxFrame);
  });

  it.each([
    [{ fps: 0 }, 'fps: must be >= 1, got 0'],
    [{ fps: -30 }, 'fps: must be >= 1, got -30'],
    [{ fps: 1e9 }, 'fps: must be <= 240, got 1000000000'],
    [{ endFrame: -1 }, 'endFrame: must be >= 0, got -1'],
    [{ endFrame: 12.5 }, 'endFrame: expected an integer, got 12.5'],
    [{ endFrame: 2e6 }, 'endFrame: must be <= 1000000, got 2000000'],
  ])('scene field %o', (fields, message) => {
    expectFormatError(() => parseScene({ ...validFile(), ...fields }), message);
  });

  it('unknown node type, primitive kind and light kind', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.type = 'camera'))),
      'root.children[0].type: unknown node type "camera" (expected one of "group", "mesh", "light")',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.primitive = { kind: 'spline' }))),
      'root.children[0].primitive.kind: unknown primitive kind "spline"',
    );
    expectFormatError(
      () => parseScene(withBox((box) => delete box.type)),
      'root.children[0].type: missing',
    );
    const file = validFile();
    file.root.children.push({
      id: 'l',
      name: 'L',
      type: 'light',
      light: { kind: 'laser' },
      keys: [],
    });
    expectFormatError(
      () => parseScene(file),
      'root.children[1].light.kind: expected "point" or "directional" or "spot" or "ambient", got "laser"',
    );
  });

  it('negative and zero sizes', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.primitive.width = -1))),
      'root.children[0].primitive.width: must be >= 0.000001, got -1',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.primitive = { kind: 'sphere', radius: 0 }))),
      'root.children[0].primitive.radius: must be >= 0.000001, got 0',
    );
  });

  it('material and light values out of range', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.material.color = [1.5, 0, 0]))),
      'root.children[0].material.color: expected 3 numbers in [0, 1], got [1.5, 0, 0]',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.material.opacity = 2))),
      'root.children[0].material.opacity: must be <= 1',
    );
    const file = validFile();
    file.root.children.push({
      id: 'l',
      name: 'L',
      type: 'light',
      light: { kind: 'spot', angleDeg: 120 },
      keys: [{ frame: 0, color: [-1, 0, 0], intensity: -2 }],
    });
    const problems = problemsOf(file);
    expect(problems.map((p) => p.path)).toEqual([
      'root.children[1].light.angleDeg',
      'root.children[1].keys[0].color',
      'root.children[1].keys[0].intensity',
    ]);
  });

  it('empty and over-long ids and names', () => {
    expectFormatError(
      () => parseScene(withBox((box) => (box.id = ''))),
      'root.children[0].id: must not be empty',
    );
    expectFormatError(
      () => parseScene(withBox((box) => (box.name = 'n'.repeat(5000)))),
      'root.children[0].name: must be at most 1000 characters',
    );
  });
});

describe('rules beyond the schema', () => {
  it('rejects duplicate key frames, naming both keys', () => {
    const error = expectFormatError(
      () => parseScene(withBox((box) => box.keys.push({ frame: 10, scale: [2, 2, 2] }))),
      'root.children[0].keys[2].frame: two keys at frame 10 (keys[1] is the other)',
    );
    expect(error.problems).toHaveLength(1);
  });

  it('sorts 150 000 keys given in reverse order (no stack overflow)', () => {
    const count = 150_000;
    const file = withBox((box) => {
      box.keys = Array.from({ length: count }, (_, i) => ({ frame: count - i }));
      box.keys.push({ frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] });
    });
    const warnings: string[] = [];
    const keys = parseScene(file, { onWarning: (w) => warnings.push(w) }).root.children[0].keys;
    expect(keys).toHaveLength(count + 1);
    expect([keys[0].frame, keys[1].frame, keys[count].frame]).toEqual([0, 1, count]);
    expect(warnings).toEqual(['root.children[0].keys: keys were not in frame order; sorted them']);
  });

  it('rejects duplicate ids, naming both nodes', () => {
    const file = withBox((box) => (box.id = 'root'));
    expectFormatError(
      () => parseScene(file),
      'root.children[0].id: duplicate id "root" (also used by root)',
    );
  });

  it('the prototype is not polluted by a "__proto__" field', () => {
    const source = text(validFile()).replace(
      '"name":"Test"',
      '"name":"Test","__proto__":{"polluted":true}',
    );
    const warnings: string[] = [];
    parseScene(source, { onWarning: (w) => warnings.push(w) });
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(warnings.join()).toContain('__proto__');
  });
});

describe('depth, cycles and size of the tree', () => {
  /** JSON text with nodes nested `depth` levels (root = level 1), built without recursion. */
  function nestedText(depth: number): string {
    const open = '{"type":"group","id":"n%","name":"n","children":[';
    let body = '';
    for (let i = 0; i < depth; i++) body += open.replace('%', String(i));
    body += ']}'.repeat(depth);
    return text({ ...validFile(), root: 'ROOT' }).replace('"ROOT"', body);
  }

  it('rejects nodes nested 10 000 deep with a clear message (no stack overflow)', () => {
    const error = expectFormatError(
      () => parseScene(nestedText(10_000)),
      'nested more than 64 levels deep',
    );
    expect(error.problems[0].path.startsWith('root.children[0].children[0]')).toBe(true);
  });

  it('accepts exactly the depth limit and rejects one more', () => {
    expect(() => parseScene(nestedText(SCENE_LIMITS.maxDepth))).not.toThrow();
    expectFormatError(
      () => parseScene(nestedText(SCENE_LIMITS.maxDepth + 1)),
      'nested more than 64 levels deep',
    );
  });

  it('rejects a 10 000-deep object input built in memory', () => {
    const root: LooseFile = { type: 'group', id: 'n0', name: 'n', children: [] };
    let node = root;
    for (let i = 1; i < 10_000; i++) {
      const child = { type: 'group', id: `n${i}`, name: 'n', children: [] };
      node.children.push(child);
      node = child;
    }
    expectFormatError(
      () => parseScene({ ...validFile(), root }),
      'nested more than 64 levels deep',
    );
  });

  it('deep nesting inside a value (not the node tree) is a type error, not an overflow', () => {
    const deep = `${'['.repeat(100_000)}${']'.repeat(100_000)}`;
    const source = text(validFile()).replace('"name":"Test"', `"name":${deep}`);
    expectFormatError(() => parseScene(source), 'name: expected a string, got an array of 1');
  });

  it('deep nesting inside an unknown field is ignored with a warning', () => {
    const deep = `${'{"a":'.repeat(50_000)}1${'}'.repeat(50_000)}`;
    const source = text(validFile()).replace('"name":"Test"', `"name":"Test","extra":${deep}`);
    const warnings: string[] = [];
    expect(parseScene(source, { onWarning: (w) => warnings.push(w) }).name).toBe('Test');
    expect(warnings[0]).toContain('extra');
  });

  it('rejects a cyclic object input', () => {
    const file = validFile();
    file.root.children[0].children.push(file.root);
    expectFormatError(
      () => parseScene(file),
      'root.children[0].children[0]: the same node object appears twice',
    );
  });

  it('rejects a shared subtree (which could otherwise blow up exponentially)', () => {
    let node: LooseFile = { type: 'group', id: 'leaf', name: 'n', children: [] };
    for (let i = 0; i < 40; i++)
      node = { type: 'group', id: `g${i}`, name: 'n', children: [node, node] };
    expectFormatError(
      () => parseScene({ ...validFile(), root: node }),
      'the same node object appears twice',
    );
  });

  it('rejects more nodes than the limit', () => {
    const children = Array.from({ length: SCENE_LIMITS.maxNodes + 1 }, (_, i) => ({
      type: 'group',
      id: `g${i}`,
      name: 'g',
    }));
    expectFormatError(
      () => parseScene({ ...validFile(), root: { ...validFile().root, children } }),
      'more than 100,000 nodes',
    );
  });
});

describe('catch-all', () => {
  it('a throwing getter in an object input becomes a SceneFormatError', () => {
    const file = validFile();
    Object.defineProperty(file.root.children[0], 'name', {
      enumerable: true,
      get() {
        throw new Error('boom');
      },
    });
    const error = expectFormatError(() => parseScene(file), 'boom');
    expect(error.cause).toBeInstanceOf(Error);
  });

  it('a hostile Proxy becomes a SceneFormatError', () => {
    const trap = () => {
      throw new TypeError('trapped');
    };
    const proxy = new Proxy(
      {},
      { get: trap, has: trap, ownKeys: trap, getOwnPropertyDescriptor: trap },
    );
    expectFormatError(() => parseScene(proxy), 'trapped');
    expectFormatError(() => parseScene({ ...validFile(), root: proxy }), 'trapped');
  });

  it('an onWarning handler that throws is reported as a SceneFormatError with the cause', () => {
    const file = withBox((box) => box.keys.reverse());
    let caught: unknown;
    try {
      parseScene(file, {
        onWarning: () => {
          throw new RangeError('handler failed');
        },
      });
    } catch (error) {
      caught = error;
    }
    expect(caught).toBeInstanceOf(SceneFormatError);
    expect((caught as SceneFormatError).cause).toBeInstanceOf(RangeError);
  });
});

describe('legacy YAML', () => {
  const legacyNode = (name: string) => `{name: ${name}, type: SceneNode, children: []}`;

  it('an alias without an anchor before it is named as such', () => {
    expectFormatError(
      () => importLegacyScene('name: *nowhere\nchildren: []\n'),
      'YAML alias *nowhere has no anchor &nowhere before it',
    );
  });

  it('an alias inside its own anchor (a cycle) is refused', () => {
    expectFormatError(
      () => importLegacyScene('root: &r {name: R, children: [*r]}\n'),
      'YAML alias *r lies inside its own anchor',
    );
  });

  it('an aliased node is imported once per alias, with its own id', () => {
    const scene = importLegacyScene(`name: R\nchildren: [&c ${legacyNode('Cube')}, *c, *c]\n`);
    expect(scene.root.children.map((n) => [n.id, n.name])).toEqual([
      ['cube', 'Cube'],
      ['cube-2', 'Cube'],
      ['cube-3', 'Cube'],
    ]);
  });

  it('thousands of aliases in a large file are resolved in one pass', () => {
    // The yaml package's own resolution visits the whole document for every
    // alias inside an aliased collection (`*all`): about four minutes for this
    // 0.9 MB file on a loaded 2-core machine, so the test timeout fails it.
    // The padding makes the document large; the aliases stay within the
    // 10 000 nodes the aliases of a file may stand for.
    const count = 4900;
    const anchors = Array.from({ length: count }, (_, i) => `&a${i} ${i}`).join(', ');
    const aliases = Array.from({ length: count }, (_, i) => `*a${i}`).join(', ');
    const padding = Array(400_000).fill('0').join(',');
    const text = `name: R\npadding: [${padding}]\nvalues: [${anchors}]\nagain: &all [${aliases}]\nonce: *all\n`;
    const warnings: string[] = [];
    expect(importLegacyScene(text, { onWarning: (w) => warnings.push(w) }).root.name).toBe('R');
    expect(warnings.join('\n')).toContain('root.type: missing');
  });

  it('aliases standing for more than 10 000 nodes in all are refused', () => {
    const list = `&list [${Array(99).fill('x').join(', ')}]`;
    const uses = (n: number) => Array(n).fill('*list').join(', ');
    expect(() => importLegacyScene(`name: R\na: ${list}\nb: [${uses(99)}]\n`)).not.toThrow();
    expectFormatError(
      () => importLegacyScene(`name: R\na: ${list}\nb: [${uses(101)}]\n`),
      'too many YAML aliases',
    );
  });

  it('a node missing most of the file’s frames gets one short warning', () => {
    const frames = Array.from({ length: 1000 }, (_, i) => `${i}: ${i}`).join(', ');
    const warnings: string[] = [];
    importLegacyScene(
      `frames: {${frames}}\nroot: {name: R, type: SceneNodeKeyframeable, frames: {0: ${legacyNode('R')}}}\n`,
      { onWarning: (w) => warnings.push(w) },
    );
    expect(warnings).toContain(
      "root.frames: no snapshot for frame(s) 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, … (999 in all) of the file's frames",
    );
  });

  it('150 000 bad frame labels are all reported (no stack overflow)', () => {
    const error = expectFormatError(
      () =>
        importLegacyScene(`frames: [${Array(150_000).fill('x').join(', ')}]\nroot: {name: R}\n`),
      'frames: "x" is not a frame number',
    );
    expect(error.problems).toHaveLength(150_000);
  });
});
