import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  addNode,
  type Color,
  createGroup,
  createLight,
  createMesh,
  createScene,
  type Key,
  keyNode,
  type LightKind,
  type LightNode,
  type Material,
  type Primitive,
  parseScene,
  type Scene,
  SceneFormatError,
  type SceneNode,
  serializeScene,
  type Vec3,
} from '../../../src/scene/index.ts';
import { expectFormatError, readSample, SAMPLE_FILES, validFile } from './io-helpers.ts';

function builtScene(): Scene {
  const scene = createScene({
    name: 'Built',
    fps: 24,
    endFrame: 120,
    interpolation: 'catmull-rom',
  });
  const arm = createGroup(scene, 'Arm');
  addNode(scene, 'root', arm);
  const box = createMesh(scene, 'box', 'Box');
  addNode(scene, arm.id, box);
  const lamp = createLight(scene, 'spot', 'Lamp');
  addNode(scene, 'root', lamp);
  keyNode(arm, 12, { rotation: [0, 0, 45] });
  keyNode(box, 30, { translation: [1.5, -0.25, 1e-9], scale: [2, 2, 2] });
  keyNode(lamp, 60, { color: [2, 0.5, 0], intensity: 3.25 });
  return scene;
}

describe('serializeScene', () => {
  it('writes 2-space pretty JSON with the format envelope first and a trailing newline', () => {
    const text = serializeScene(builtScene());
    expect(
      text.startsWith(
        '{\n  "format": "keyframe-editor-scene",\n  "version": 2,\n  "name": "Built",',
      ),
    ).toBe(true);
    expect(text.endsWith('}\n')).toBe(true);
    const file = JSON.parse(text);
    expect(Object.keys(file)).toEqual([
      'format',
      'version',
      'name',
      'fps',
      'endFrame',
      'interpolation',
      'root',
    ]);
    for (const line of text.split('\n')) expect(line).toMatch(/^( {2})*\S|^$/);
  });

  it('keeps number arrays on one line and writes node fields in a fixed order', () => {
    const text = serializeScene(builtScene());
    expect(text).toContain('"rotation": [0, 0, 45]');
    expect(text).toContain('"color": [2, 0.5, 0]');
    const root = JSON.parse(text).root;
    expect(Object.keys(root)).toEqual(['id', 'name', 'type', 'keys', 'children']);
    expect(Object.keys(root.children[0].children[0])).toEqual([
      'id',
      'name',
      'type',
      'primitive',
      'material',
      'keys',
      'children',
    ]);
    expect(Object.keys(root.children[1])).toEqual([
      'id',
      'name',
      'type',
      'light',
      'keys',
      'children',
    ]);
  });

  it('writes only the format fields, not extra in-memory properties', () => {
    const scene = builtScene() as Scene & { selection?: string };
    scene.selection = 'box';
    (scene.root as SceneNode & { expanded?: boolean }).expanded = true;
    const file = JSON.parse(serializeScene(scene));
    expect(file.selection).toBeUndefined();
    expect(file.root.expanded).toBeUndefined();
  });

  it('preserves -0 so a round trip is exact under Object.is', () => {
    const scene = builtScene();
    scene.root.keys[0].translation = [-0, 0, -0];
    const text = serializeScene(scene);
    expect(text).toContain('"translation": [-0, 0, -0]');
    const back = parseScene(text);
    expect(Object.is(back.root.keys[0].translation![0], -0)).toBe(true);
    expect(Object.is(back.root.keys[0].translation![1], 0)).toBe(true);
  });

  it('refuses a non-finite number, naming where it is', () => {
    const scene = builtScene();
    scene.root.children[0].keys[0].translation = [0, Number.NaN, 0];
    const error = expectFormatError(() => serializeScene(scene), 'Cannot save the scene');
    expect(error.problems[0].path).toBe('root.children[0].keys[0].translation[1]');
  });

  it('refuses a node that contains itself instead of overflowing the stack', () => {
    const scene = builtScene();
    scene.root.children[0].children.push(scene.root.children[0]);
    expectFormatError(() => serializeScene(scene), 'nested more than 64 levels');
  });
});

describe('parseScene round trip', () => {
  it('reproduces a scene built with the model factories exactly', () => {
    const scene = builtScene();
    expect(parseScene(serializeScene(scene))).toStrictEqual(scene);
  });

  it('reproduces every sample exactly and re-serializes to the same text', () => {
    for (const file of SAMPLE_FILES) {
      const text = readSample(file);
      const scene = parseScene(text);
      expect(serializeScene(scene)).toBe(text);
      expect(parseScene(serializeScene(scene))).toStrictEqual(scene);
    }
  });

  it('accepts a parsed object and returns a copy that does not share arrays with it', () => {
    const file = validFile();
    const scene = parseScene(file);
    scene.root.keys[0].translation![0] = 99;
    expect(file.root.keys[0].translation[0]).toBe(0);
  });

  it('drops undefined-valued fields of an object input (they could not round-trip)', () => {
    const file = validFile();
    file.root.children[0].keys[1].scale = undefined;
    file.root.children.push({
      id: 'l',
      name: 'L',
      type: 'light',
      light: { kind: 'point', distance: undefined },
    });
    const scene = parseScene(file);
    expect(Object.keys(scene.root.children[0].keys[1])).toEqual(['frame', 'rotation']);
    expect(Object.keys((scene.root.children[1] as LightNode).light)).toEqual(['kind']);
    expect(parseScene(serializeScene(scene))).toStrictEqual(scene);
  });

  it('round-trips random valid scenes (fast-check)', () => {
    fc.assert(
      fc.property(sceneArbitrary(), (scene) => {
        const text = serializeScene(scene);
        const warnings: string[] = [];
        const back = parseScene(text, { onWarning: (w) => warnings.push(w) });
        expect(warnings).toEqual([]);
        expect(back).toStrictEqual(scene);
        expect(serializeScene(back)).toBe(text);
      }),
      { numRuns: 150 },
    );
  });
});

describe('parseScene repairs (reported through onWarning)', () => {
  function parseWithWarnings(value: unknown) {
    const warnings: string[] = [];
    const scene = parseScene(value, { onWarning: (w) => warnings.push(w) });
    return { scene, warnings };
  }

  it('a valid file gives no warnings', () => {
    expect(parseWithWarnings(validFile()).warnings).toEqual([]);
  });

  it('sorts keys that are out of frame order', () => {
    const file = validFile();
    const box = file.root.children[0];
    box.keys = [box.keys[1], box.keys[0]];
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys.map((k) => k.frame)).toEqual([0, 10]);
    expect(warnings).toEqual(['root.children[0].keys: keys were not in frame order; sorted them']);
  });

  it('adds a missing frame-0 key from each channel’s first key, else the defaults', () => {
    const file = validFile();
    file.root.children[0].keys = [
      { frame: 5, rotation: [0, 30, 0] },
      { frame: 8, translation: [1, 1, 1], rotation: [0, 60, 0] },
    ];
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys[0]).toEqual({
      frame: 0,
      translation: [1, 1, 1],
      rotation: [0, 30, 0],
      scale: [1, 1, 1],
    });
    expect(scene.root.children[0].keys).toHaveLength(3);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain('root.children[0]: no key at frame 0');
    expect(warnings[0]).toContain('rotation [0, 30, 0] (frame 5)');
    expect(warnings[0]).toContain('scale [1, 1, 1] (default)');
  });

  it('fills channels missing from the frame-0 key, lights included', () => {
    const file = validFile();
    file.root.children.push({
      id: 'lamp',
      name: 'Lamp',
      type: 'light',
      light: { kind: 'point' },
      keys: [
        { frame: 0, translation: [0, 3, 0] },
        { frame: 20, color: [1, 0, 0] },
      ],
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[1].keys[0]).toEqual({
      frame: 0,
      translation: [0, 3, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
      color: [1, 0, 0],
      intensity: 1,
    });
    expect(warnings[0]).toContain('root.children[1].keys[0]: the frame-0 key lacked some channels');
  });

  it('a node with no keys at all gets a default frame-0 key; missing children become []', () => {
    const file = validFile();
    file.root.children[0] = { ...file.root.children[0] };
    delete file.root.children[0].keys;
    delete file.root.children[0].children;
    const { scene, warnings } = parseWithWarnings(file);
    const box = scene.root.children[0];
    expect(box.keys).toEqual([
      { frame: 0, translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] },
    ]);
    expect(box.children).toEqual([]);
    expect(warnings).toHaveLength(1);
  });

  it('drops colour and intensity keyed on a node that is not a light', () => {
    const file = validFile();
    file.root.children[0].keys[1].color = [1, 0, 0];
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys[1]).toEqual({ frame: 10, rotation: [0, 90, 0] });
    expect(warnings[0]).toContain('root.children[0].keys: removed color/intensity from 1 key(s)');
  });

  it('ignores unknown fields with one warning naming them, and accepts $schema silently', () => {
    const file = validFile();
    file.$schema = './scene.schema.json';
    file.author = 'someone';
    file.root.children[0].visible = false;
    file.root.children[0].keys[0].easing = 'in-out';
    file.root.children[0].material.roughness = 0.5;
    const { scene, warnings } = parseWithWarnings(file);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain('ignored 4 unknown field(s)');
    for (const path of [
      'author',
      'root.children[0].visible',
      'root.children[0].keys[0].easing',
      'root.children[0].material.roughness',
    ]) {
      expect(warnings[0]).toContain(path);
    }
    expect(scene).not.toHaveProperty('author');
    expect(scene.root.children[0]).not.toHaveProperty('visible');
    expect(scene.root.children[0].keys[0]).not.toHaveProperty('easing');
  });

  it('caps the number of warnings one file can produce', () => {
    const file = validFile();
    file.root.children = Array.from({ length: 200 }, (_, i) => ({
      id: `g${i}`,
      name: 'G',
      type: 'group',
    }));
    const { warnings } = parseWithWarnings(file);
    expect(warnings).toHaveLength(51);
    expect(warnings[50]).toBe('…and 150 more warnings');
  });
});

describe('SceneFormatError', () => {
  it('names the path and the problem, one line per problem, up to 10 then "…and N more"', () => {
    const file = validFile();
    file.root.children = Array.from({ length: 14 }, (_, i) => ({
      id: `g${i}`,
      name: 'G',
      type: 'group',
      keys: [{ frame: 0, rotation: [0, 'x', 0] }],
    }));
    const error = expectFormatError(() => parseScene(file), 'Invalid scene file (14 problems):');
    expect(error.problems).toHaveLength(14);
    expect(error.problems[2]).toEqual({
      path: 'root.children[2].keys[0].rotation',
      message: 'expected 3 numbers between -1e6 and 1e6, got [0, "x", 0]',
    });
    const lines = error.message.split('\n');
    expect(lines).toHaveLength(12);
    expect(lines[3]).toBe(
      '  root.children[2].keys[0].rotation: expected 3 numbers between -1e6 and 1e6, got [0, "x", 0]',
    );
    expect(lines[11]).toBe('  …and 4 more');
  });

  it('is an Error subclass usable with instanceof', () => {
    const error = expectFormatError(() => parseScene('{'));
    expect(error).toBeInstanceOf(Error);
    expect(error).toBeInstanceOf(SceneFormatError);
    expect(String(error)).toMatch(/^SceneFormatError: Invalid scene file: malformed JSON/);
  });
});

// ------------------------------------------------------------------ random scenes

const finite = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 });
const vec3 = fc.tuple(finite, finite, finite) as fc.Arbitrary<Vec3>;
// Scale factors are at least 1e-6 in magnitude (VALUE_LIMITS.scale).
const factor = finite.filter((v) => Math.abs(v) >= 1e-6);
const scale3 = fc.tuple(factor, factor, factor) as fc.Arbitrary<Vec3>;
const unit = fc.double({ noNaN: true, min: 0, max: 1 });
const unitColor = fc.tuple(unit, unit, unit) as fc.Arbitrary<Color>;
const lightColor = fc.tuple(
  ...[0, 0, 0].map(() => fc.double({ noNaN: true, min: 0, max: 10 })),
) as fc.Arbitrary<Color>;
const size = fc.double({ noNaN: true, min: 1e-3, max: 100 });

const primitive: fc.Arbitrary<Primitive> = fc.oneof(
  fc.record({ kind: fc.constant('box' as const), width: size, height: size, depth: size }),
  fc.record({ kind: fc.constant('sphere' as const), radius: size }),
  fc.record({
    kind: fc.constant('cylinder' as const),
    radiusTop: size,
    radiusBottom: size,
    height: size,
  }),
  fc.record({ kind: fc.constant('cone' as const), radius: size, height: size }),
  fc.record({ kind: fc.constant('torus' as const), radius: size, tube: size }),
  fc.record({ kind: fc.constant('plane' as const), width: size, height: size }),
  fc.record({ kind: fc.constant('teapot' as const), size }),
  fc.record({
    kind: fc.constant('placeholder' as const),
    sourceType: fc.string({ minLength: 1, maxLength: 20 }),
  }),
);

const material: fc.Arbitrary<Material> = fc.record({
  color: unitColor,
  ambient: unitColor,
  specular: unitColor,
  shininess: fc.double({ noNaN: true, min: 0, max: 1000 }),
  opacity: unit,
});

function keysArbitrary(light: boolean): fc.Arbitrary<Key[]> {
  const channels = {
    translation: vec3,
    rotation: vec3,
    scale: scale3,
    ...(light
      ? { color: lightColor, intensity: fc.double({ noNaN: true, min: 0, max: 100 }) }
      : {}),
  };
  const full = fc.record(channels);
  const partial = fc.record(channels, { requiredKeys: [] });
  return fc
    .tuple(
      full,
      fc.uniqueArray(fc.integer({ min: 1, max: 1_000_000 }), { maxLength: 5 }),
      fc.array(partial, { minLength: 5, maxLength: 5 }),
    )
    .map(([first, frames, rest]) => [
      { frame: 0, ...first },
      ...[...frames].sort((a, b) => a - b).map((frame, i) => ({ frame, ...rest[i] })),
    ]);
}

type NodeShape = { node: Omit<SceneNode, 'id' | 'children'>; children: NodeShape[] };

const nodeFields = fc.oneof(
  fc.record({
    type: fc.constant('group' as const),
    name: fc.string({ maxLength: 12 }),
    keys: keysArbitrary(false),
  }),
  fc.record({
    type: fc.constant('mesh' as const),
    name: fc.string({ maxLength: 12 }),
    keys: keysArbitrary(false),
    primitive,
    material,
  }),
  fc.record({
    type: fc.constant('light' as const),
    name: fc.string({ maxLength: 12 }),
    keys: keysArbitrary(true),
    light: fc.record(
      {
        kind: fc.constantFrom<LightKind>('point', 'directional', 'spot', 'ambient'),
        distance: fc.double({ noNaN: true, min: 0, max: 100 }),
        angleDeg: fc.double({ noNaN: true, min: 0.5, max: 90 }),
        penumbra: unit,
        ambient: lightColor,
      },
      { requiredKeys: ['kind'] },
    ),
  }),
);

/** Trees up to `depth` levels below this node, at most 3 children each. */
function nodeShape(depth: number): fc.Arbitrary<NodeShape> {
  return fc.record({
    node: nodeFields,
    children: depth === 0 ? fc.constant([]) : fc.array(nodeShape(depth - 1), { maxLength: 3 }),
  }) as fc.Arbitrary<NodeShape>;
}

function sceneArbitrary(): fc.Arbitrary<Scene> {
  return fc
    .record({
      name: fc.string({ maxLength: 20 }),
      fps: fc.double({ noNaN: true, min: 1, max: 240 }),
      endFrame: fc.integer({ min: 0, max: 1_000_000 }),
      interpolation: fc.constantFrom('linear' as const, 'catmull-rom' as const),
      root: nodeShape(3),
    })
    .map(({ root, ...rest }) => {
      let next = 0;
      const build = (shape: NodeShape): SceneNode =>
        ({ ...shape.node, id: `n${next++}`, children: shape.children.map(build) }) as SceneNode;
      // structuredClone: fast-check may build records without a prototype; a scene is plain data.
      return structuredClone({ ...rest, root: build(root) });
    });
}
