// Inputs for the parseScene fuzzer (fuzz.test.ts): hostile values, random
// scenes, a JSON writer that can write what JSON.stringify cannot (duplicate
// keys, `1e400`, `-0`, `NaN`), and the recipe → input builder.

import fc from 'fast-check';
import { applyTextOp, type TextOp, textOpArb } from './fuzz-text.ts';
import {
  applyTreeOp,
  clone,
  type FormatHooks,
  fromJs,
  pairOf,
  prune,
  raw,
  TREE_OPS,
  type Tree,
  type TreeOp,
  toJs,
  treeOpArb,
  value,
} from './fuzz-tree.ts';

// ---------------------------------------------------------------- values

/** Numbers at and around the format's limits, and the usual floating-point suspects. */
export const edgeNumbers: fc.Arbitrary<number> = fc.oneof(
  fc.constantFrom(
    0,
    -0,
    1,
    -1,
    0.5,
    1.5,
    2 ** 53,
    2 ** 53 + 2,
    -(2 ** 53),
    1e308,
    -1e308,
    Number.MAX_VALUE,
    Number.MIN_VALUE,
    1e-7,
    90,
    90.000001,
    240,
    240.5,
    10_000,
    10_001,
    1e6,
    1e6 + 1,
    1e21,
  ),
  fc.double(),
  fc.integer({ min: -10, max: 1_000_010 }),
);

const WORDS = [
  '',
  ' ',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e308',
  '0',
  '10',
  ' 1',
  '0x1F',
  '1_000',
  '.nan',
  '~',
  '__proto__',
  'constructor',
  'toString',
  'hasOwnProperty',
  'group',
  'mesh',
  'light',
  'box',
  'sphere',
  'placeholder',
  'point',
  'spot',
  'linear',
  'catmull-rom',
  'keyframe-editor-scene',
  'root',
  // format v2
  'auto',
  'constant',
  'bezier',
  'smooth',
  'ease-in',
  'ease-in-out',
  'auto-clamped',
  'aligned',
  'free',
  'vector',
  'quaternion',
  'euler',
  'model',
  'model/gltf-binary',
  'Z2xURg==',
  'AAAA',
  'A===',
];

/** Characters long strings are made of: ASCII, accents, NFKD-expanding ligatures, astral, lone surrogates. */
const LONG_UNITS = ['a', '-', ' ', 'é', 'ﷺ', '㍿', '😀', '\ud800', '\u0000', '"', '\\'];
const LONG_LENGTHS = [48, 49, 256, 257, 1000, 1001, 5000, 20_000];

export const edgeStrings: fc.Arbitrary<string> = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom(...WORDS) },
  { weight: 2, arbitrary: fc.string({ unit: 'binary', maxLength: 12 }) },
  {
    weight: 1,
    arbitrary: fc.string({
      unit: fc.integer({ min: 0, max: 0xffff }).map((code) => String.fromCharCode(code)),
      maxLength: 8,
    }),
  },
  {
    weight: 1,
    arbitrary: fc
      .tuple(fc.constantFrom(...LONG_UNITS), fc.constantFrom(...LONG_LENGTHS))
      .map(([unit, length]) => unit.repeat(Math.ceil(length / unit.length))),
  },
);

/** JSON tokens written verbatim (some invalid JSON), with what an object input would hold instead. */
const JSON_TOKENS: readonly [string, unknown][] = [
  ['1e400', Number.POSITIVE_INFINITY],
  ['-1e400', Number.NEGATIVE_INFINITY],
  ['1e-400', 0],
  ['-0', -0],
  ['-0.0e0', -0],
  ['1E2', 100],
  ['1.0e+2', 100],
  ['9007199254740993', 9007199254740992],
  ['123456789012345678901234567890', 1.2345678901234568e29],
  ['NaN', Number.NaN],
  ['Infinity', Number.POSITIVE_INFINITY],
  ['-Infinity', Number.NEGATIVE_INFINITY],
  ['0x1F', 31],
  ['01', 1],
  ['.5', 0.5],
  ['1.', 1],
  ['+1', 1],
  ['1_000', 1000],
  ['undefined', undefined],
  ["'single'", 'single'],
  ['"\\u0000"', '\u0000'],
  ['"\\ud800"', '\ud800'],
  ['"\\udfff\\ud800"', '\udfff\ud800'],
  ['"tab\there"', 'tab\there'],
  ['[1,]', [1]],
  ['{"a":1,}', { a: 1 }],
  ['/* comment */ 1', 1],
  ['{"a":1 "b":2}', { a: 1, b: 2 }],
  ['[1 2 3]', [1, 2, 3]],
];

/** Values only an object input can hold (IndexedDB's structured clone keeps all of them). */
function objectOnly(): fc.Arbitrary<unknown> {
  return fc
    .constantFrom<() => unknown>(
      () => undefined,
      () => Number.NaN,
      () => 10n,
      () => new Date(0),
      () => new Map([['frame', 0]]),
      () => new Set([1, 2, 3]),
      () => Float64Array.of(1, 2, 3),
      // biome-ignore lint/suspicious/noSparseArray: a hole is the point
      () => [1, , 3],
      () => new Array(3),
      () => Object.assign(Object.create(null), { kind: 'box', width: 1, height: 1, depth: 1 }),
      () => Object.freeze([0, 0, 0]),
    )
    .map((make) => make());
}

const scalarTree: fc.Arbitrary<Tree> = fc.oneof(
  { weight: 4, arbitrary: edgeNumbers.map(value) },
  { weight: 3, arbitrary: edgeStrings.map(value) },
  { weight: 1, arbitrary: fc.constantFrom(true, false, null).map(value) },
  { weight: 2, arbitrary: fc.constantFrom(...JSON_TOKENS).map(([text, v]) => raw(text, v)) },
  { weight: 1, arbitrary: objectOnly().map(value) },
);

/** What a mutation puts somewhere: a scalar, a vector-ish list, a small object, a node. */
export function jsonValues(): fc.Arbitrary<Tree> {
  return fc.oneof(
    { weight: 6, arbitrary: scalarTree },
    {
      weight: 3,
      arbitrary: fc
        .array(fc.oneof({ weight: 5, arbitrary: edgeNumbers.map(value) }, scalarTree), {
          maxLength: 5,
        })
        .map((items): Tree => ({ kind: 'seq', items })),
    },
    {
      weight: 1,
      arbitrary: fc.constantFrom<Tree>({ kind: 'seq', items: [] }, { kind: 'map', pairs: [] }),
    },
    { weight: 2, arbitrary: nodeArb.map(fromJs) },
  );
}

// ---------------------------------------------------------------- random scenes

const coordinate = fc.oneof(
  { weight: 5, arbitrary: fc.double({ min: -1000, max: 1000, noNaN: true }) },
  { weight: 1, arbitrary: edgeNumbers },
);
const vec3 = fc.tuple(coordinate, coordinate, coordinate);
const unit = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: 0, max: 1, noNaN: true }) },
  { weight: 1, arbitrary: edgeNumbers },
);
const unitColor = fc.tuple(unit, unit, unit);
const positive = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: 1e-3, max: 100, noNaN: true }) },
  { weight: 1, arbitrary: edgeNumbers },
);
const frame = fc.oneof(
  { weight: 8, arbitrary: fc.integer({ min: 0, max: 120 }) },
  { weight: 1, arbitrary: fc.constantFrom(0, 1e6, 1e6 + 1, -1, 0.5, 2 ** 53) },
);
const shortText = fc.oneof(
  { weight: 4, arbitrary: fc.string({ minLength: 1, maxLength: 8 }) },
  { weight: 1, arbitrary: edgeStrings },
);

// Format v2 curves: mostly valid (so that many scenes load), with every mode,
// easing and handle type, handle lists of the right and wrong length, and edge
// numbers; a rotation mode on some nodes; model meshes and assets.

const frameOffset = fc.oneof(
  { weight: 6, arbitrary: fc.double({ min: 0, max: 50, noNaN: true }) },
  { weight: 1, arbitrary: edgeNumbers },
);
const handlePair = fc
  .tuple(frameOffset, coordinate, frameOffset, coordinate)
  .map(([dIn, vIn, dOut, vOut]) => ({ in: [-dIn, vIn], out: [dOut, vOut] }));
const curveArb = fc.record(
  {
    interpolation: fc.constantFrom('auto', 'constant', 'linear', 'catmull-rom', 'bezier', 'smooth'),
    easing: fc.oneof(
      fc.constantFrom('ease-in', 'ease-out', 'ease-in-out'),
      fc.tuple(unit, coordinate, unit, coordinate),
    ),
    handleType: fc.constantFrom('auto-clamped', 'aligned', 'free', 'vector'),
    handles: fc.oneof(
      { weight: 4, arbitrary: fc.array(handlePair, { minLength: 3, maxLength: 3 }) },
      { weight: 2, arbitrary: fc.array(handlePair, { minLength: 1, maxLength: 1 }) },
      { weight: 1, arbitrary: fc.array(handlePair, { maxLength: 4 }) },
    ),
  },
  { requiredKeys: [] },
);
const curvesArb = fc.record(
  {
    translation: curveArb,
    rotation: curveArb,
    scale: curveArb,
    color: curveArb,
    intensity: curveArb,
  },
  { requiredKeys: [] },
);

const keyArb = fc.record(
  {
    frame,
    translation: vec3,
    rotation: vec3,
    scale: vec3,
    color: fc.tuple(positive, positive, positive),
    intensity: positive,
    curves: curvesArb,
  },
  { requiredKeys: ['frame'] },
);

/** Asset keys: two valid SHA-256 hex digests (one often missing from `assets`) and a bad one. */
const ASSET_KEYS = ['0'.repeat(64), 'ab'.repeat(32), 'not-a-hash'];
const assetArb = fc.record({
  name: shortText,
  mediaType: fc.constantFrom('model/gltf-binary', 'model/gltf-binary', 'model/gltf+json'),
  data: fc.oneof(
    { weight: 6, arbitrary: fc.constantFrom('Z2xURgIAAAAMAAAA', 'AAAA', 'Z2xURg==', 'Z2xUR/+=') },
    { weight: 1, arbitrary: fc.constantFrom('', 'A', 'A===', 'Z2xU*g==', 'Z2xURg==\n') },
    { weight: 1, arbitrary: edgeStrings },
  ),
});
const assetsArb = fc.dictionary(fc.constantFrom(...ASSET_KEYS), assetArb, { maxKeys: 3 });

const primitiveArb = fc.oneof(
  fc.record({ kind: fc.constant('box'), width: positive, height: positive, depth: positive }),
  fc.record({ kind: fc.constant('sphere'), radius: positive }),
  fc.record({
    kind: fc.constant('cylinder'),
    radiusTop: positive,
    radiusBottom: positive,
    height: positive,
  }),
  fc.record({ kind: fc.constant('cone'), radius: positive, height: positive }),
  fc.record({ kind: fc.constant('torus'), radius: positive, tube: positive }),
  fc.record({ kind: fc.constant('plane'), width: positive, height: positive }),
  fc.record({ kind: fc.constant('teapot'), size: positive }),
  fc.record({ kind: fc.constant('placeholder'), sourceType: shortText }),
  fc.record({
    kind: fc.constant('model'),
    asset: fc.constantFrom(...ASSET_KEYS),
    node: fc.oneof(fc.nat(30), edgeNumbers),
  }),
);

const materialArb = fc.record({
  color: unitColor,
  ambient: unitColor,
  specular: unitColor,
  shininess: fc.oneof(fc.double({ min: 0, max: 10_000, noNaN: true }), edgeNumbers),
  opacity: unit,
});

const lightArb = fc.record(
  {
    kind: fc.constantFrom('point', 'directional', 'spot', 'ambient'),
    distance: positive,
    angleDeg: fc.oneof(fc.double({ min: 1, max: 90, noNaN: true }), edgeNumbers),
    penumbra: unit,
    ambient: fc.tuple(positive, positive, positive),
  },
  { requiredKeys: ['kind'] },
);

const nodeBase = {
  id: shortText,
  name: shortText,
  keys: fc.array(keyArb, { maxLength: 4 }),
  rotationMode: fc.constantFrom('quaternion', 'euler', undefined, undefined),
};

const { node: nodeArb } = fc.letrec<{ node: unknown }>((tie) => {
  const children = fc.oneof(
    { maxDepth: 3, depthIdentifier: 'scene-node' },
    fc.constant([]),
    fc.array(tie('node'), { maxLength: 3, depthIdentifier: 'scene-node' }),
  );
  return {
    node: fc.oneof(
      fc.record({ type: fc.constant('group'), ...nodeBase, children }),
      fc.record({
        type: fc.constant('mesh'),
        ...nodeBase,
        primitive: primitiveArb,
        material: materialArb,
        children,
      }),
      fc.record({ type: fc.constant('light'), ...nodeBase, light: lightArb, children }),
    ),
  };
});

const sceneArb = fc.record({
  format: fc.constant('keyframe-editor-scene'),
  version: fc.constantFrom(1, 2),
  name: shortText,
  fps: fc.oneof(fc.double({ min: 1, max: 240, noNaN: true }), fc.constantFrom(1, 29.97, 240)),
  endFrame: frame,
  interpolation: fc.constantFrom('linear', 'catmull-rom'),
  root: nodeArb,
  assets: fc.option(assetsArb, { nil: undefined }),
});

/** Makes every node id unique (appending a counter), so that random scenes are often valid. */
function uniquifyIds(tree: Tree): void {
  let counter = 0;
  const visit = (node: Tree) => {
    if (node.kind !== 'map') return;
    const id = pairOf(node, 'id');
    if (id?.value.kind === 'value' && typeof id.value.value === 'string') {
      id.value = value(`${id.value.value}~${counter++}`);
    }
    const children = pairOf(node, 'children');
    if (children?.value.kind === 'seq') children.value.items.forEach(visit);
  };
  const root = pairOf(tree, 'root');
  if (root) visit(root.value);
}

// ---------------------------------------------------------------- writer

function numberText(n: number): string {
  if (Number.isNaN(n)) return 'NaN';
  if (n === Number.POSITIVE_INFINITY) return '1e400';
  if (n === Number.NEGATIVE_INFINITY) return '-1e400';
  return Object.is(n, -0) ? '-0' : String(n);
}

function scalarText(v: unknown): string {
  if (typeof v === 'number') return numberText(v);
  if (typeof v === 'bigint') return String(v);
  try {
    return JSON.stringify(v) ?? 'null';
  } catch {
    return 'null';
  }
}

/** JSON text of a tree; `indent` '' writes it on one line. Lists and maps marked `flow` stay on one line. */
export function writeJson(tree: Tree, indent: string): string {
  const write = (t: Tree, pad: string, inline: boolean): string => {
    if (t.kind === 'value') return scalarText(t.value);
    if (t.kind === 'raw') return t.text;
    if (t.kind === 'nest') {
      const [open, close] = t.map ? ['{"a":', '}'] : ['[', ']'];
      return open.repeat(t.depth) + write(t.inner, pad, true) + close.repeat(t.depth);
    }
    const oneLine = inline || indent === '' || t.flow === true;
    const inner = oneLine ? '' : pad + indent;
    const [open, sep, close] = oneLine ? ['', ',', ''] : ['\n', ',\n', `\n${pad}`];
    if (t.kind === 'seq') {
      if (t.items.length === 0) return '[]';
      const items = t.items.map((x) => inner + write(x, inner, oneLine));
      return `[${open}${items.join(sep)}${close}]`;
    }
    const pairs = t.pairs.filter((p) => !(p.value.kind === 'value' && p.value.value === undefined));
    if (pairs.length === 0) return '{}';
    const colon = oneLine ? ':' : ': ';
    const body = pairs.map(
      (p) => inner + JSON.stringify(p.key) + colon + write(p.value, inner, oneLine),
    );
    return `{${open}${body.join(sep)}${close}}`;
  };
  return write(tree, '', false);
}

// ---------------------------------------------------------------- recipes

/** Format v2's fields that renames, inserts and focused mutations pick from. */
const V2_FIELDS = [
  'curves',
  'easing',
  'handles',
  'in',
  'out',
  'rotationMode',
  'assets',
  'asset',
  'data',
];

const FIELD_NAMES = [
  'format',
  'version',
  'name',
  'fps',
  'endFrame',
  'interpolation',
  'root',
  '$schema',
  'id',
  'type',
  'keys',
  'children',
  'primitive',
  'material',
  'light',
  'frame',
  'translation',
  'rotation',
  'scale',
  'color',
  'intensity',
  'kind',
  'width',
  'radius',
  'sourceType',
  'ambient',
  'shininess',
  'opacity',
  'angleDeg',
  'penumbra',
  ...V2_FIELDS,
  'handleType',
  'node',
  'mediaType',
  '__proto__',
  'constructor',
  'toString',
  '',
  'Keys',
  'x'.repeat(300),
];

const FOCUS = [
  'format',
  'version',
  'fps',
  'endFrame',
  'root',
  'id',
  'type',
  'keys',
  'children',
  'primitive',
  'material',
  'light',
  'frame',
  'translation',
  'rotation',
  'color',
  'intensity',
  'kind',
  ...V2_FIELDS,
];

export const JSON_HOOKS: FormatHooks = {
  nodeField: 'children',
  docIsNode: () => false,
  fieldNames: FIELD_NAMES,
  chainTotals: [63, 64, 65, 66, 300],
  wrapDepths: [1, 2, 3, 8, 100, 10_000],
  maxGrowth: 1500,
  chainNode(template, level, minimal) {
    const node = minimal ? fromJs({ type: 'group', name: 'n' }) : clone(template);
    if (node.kind === 'map') {
      node.pairs = node.pairs.filter((p) => p.key !== 'id');
      node.pairs.unshift({ key: 'id', value: value(`chain-${level}`) });
    }
    return node;
  },
};

export interface Sample {
  text: string;
  tree: Tree;
}

export interface JsonRecipe {
  /**
   * A real sample: its text as it is (only text mutations apply), or its
   * tree (entries kept per list, chosen by `seed`; 0 keeps all); or a random scene.
   */
  source:
    | { verbatim: number; textOps: TextOp[] }
    | { sample: number; seed: number; keep: number }
    | { scene: unknown; uniqueIds: boolean };
  ops: TreeOp[];
  textOps: TextOp[];
  /** Text (written with this indent) or the value itself, as IndexedDB would hand it over. */
  as: { text: string } | { object: true };
}

const snippets = fc.constantFrom(
  ...JSON_TOKENS.map(([text]) => text),
  '{',
  '}',
  '[',
  ']',
  '"',
  ',',
  ':',
  '"a":',
  '{"format":"keyframe-editor-scene"}',
  '\uFEFF',
);

export const jsonRecipeArb: fc.Arbitrary<JsonRecipe> = fc.record({
  source: fc.oneof(
    {
      weight: 1,
      arbitrary: fc.record({
        verbatim: fc.nat(),
        textOps: fc.array(textOpArb(snippets), { minLength: 1, maxLength: 3 }),
      }),
    },
    {
      weight: 3,
      arbitrary: fc.record({
        sample: fc.nat(),
        seed: fc.nat(),
        keep: fc.oneof({ weight: 12, arbitrary: fc.integer({ min: 1, max: 4 }) }, fc.constant(0)),
      }),
    },
    { weight: 2, arbitrary: fc.record({ scene: sceneArb, uniqueIds: fc.boolean() }) },
  ),
  ops: fc.array(treeOpArb(TREE_OPS, FOCUS, jsonValues()), { maxLength: 4 }),
  textOps: fc.oneof(
    { weight: 3, arbitrary: fc.constant<TextOp[]>([]) },
    { weight: 1, arbitrary: fc.array(textOpArb(snippets), { minLength: 1, maxLength: 3 }) },
  ),
  as: fc.oneof(
    { weight: 4, arbitrary: fc.record({ text: fc.constantFrom('', '  ', '\t', ' '.repeat(4)) }) },
    { weight: 1, arbitrary: fc.constant({ object: true as const }) },
  ),
});

/** The input a recipe describes: JSON text, or a value for parseScene's object form. */
export function buildJsonInput(recipe: JsonRecipe, samples: readonly Sample[]): unknown {
  let doc: Tree;
  const { source } = recipe;
  if ('verbatim' in source) {
    let text = samples[source.verbatim % samples.length].text;
    for (const op of source.textOps) text = applyTextOp(text, op);
    return text;
  }
  if ('sample' in source) {
    const sample = samples[source.sample % samples.length].tree;
    doc =
      source.keep === 0
        ? clone(sample)
        : prune(sample, source.seed, source.keep, ['children', 'keys']);
  } else {
    doc = fromJs(source.scene);
    if (source.uniqueIds) uniquifyIds(doc);
  }
  const holder: Tree = { kind: 'seq', items: [doc] };
  for (const op of recipe.ops) applyTreeOp(holder, op, JSON_HOOKS);
  const [result] = (holder as Extract<Tree, { kind: 'seq' }>).items;
  if ('object' in recipe.as) return toJs(result);
  let text = writeJson(result, recipe.as.text);
  for (const op of recipe.textOps) text = applyTextOp(text, op);
  return text;
}
