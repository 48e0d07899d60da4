// Inputs for the importLegacyScene fuzzer (fuzz.test.ts): odd YAML scalars,
// anchors, aliases and alias bombs, random modeler scenes, a YAML writer in
// the three layouts SnakeYAML-era files use (block, block with one-line
// snapshots, all flow), and the recipe → text builder.

import fc from 'fast-check';
import { edgeNumbers, edgeStrings, type Sample } from './fuzz-json.ts';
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
  treeOpArb,
  value,
} from './fuzz-tree.ts';

// ---------------------------------------------------------------- values

/** `levels` of anchors, each a list of `width` aliases to the one before: a "billion laughs". */
function laughs(levels: number, width: number): string {
  const parts = [`&l0 [${Array(width).fill('lol').join(', ')}]`];
  for (let i = 1; i < levels; i++) {
    parts.push(
      `&l${i} [${Array(width)
        .fill(`*l${i - 1}`)
        .join(', ')}]`,
    );
  }
  return `[${parts.join(', ')}]`;
}

/** The same as a node list: every level a node whose children are aliases of the level below. */
function nodeLaughs(levels: number, width: number): string {
  const parts = ['&n0 {name: Leaf, children: []}'];
  for (let i = 1; i < levels; i++) {
    const kids = Array(width)
      .fill(`*n${i - 1}`)
      .join(', ');
    parts.push(`&n${i} {name: Level${i}, type: SceneNode, children: [${kids}]}`);
  }
  return `[${parts.join(', ')}]`;
}

/** Scalars the YAML 1.1 and 1.2 schemas read differently, tags, aliases, syntax fragments. */
const YAML_TOKENS = [
  '.nan',
  '.NaN',
  '.inf',
  '-.inf',
  '+.inf',
  '~',
  'null',
  'Null',
  'NULL',
  '',
  '0x1F',
  '0o17',
  '0b101',
  '1_000',
  '+12',
  '-0',
  '-0.0',
  '1e308',
  '-1e308',
  '1e400',
  '-1e400',
  '2e-400',
  '9007199254740993',
  '12:30:00',
  '2001-12-14',
  'yes',
  'no',
  'on',
  'off',
  'y',
  'n',
  'True',
  'FALSE',
  "'it''s'",
  '"dq \\0 \\x00 \\ud800 \\U0001F600 \\N \\_ \\L \\P"',
  '"\\q bad escape"',
  '!!str 1',
  '!!int x',
  '!!int 0x1F',
  '!!float .nan',
  '!!binary aGk=',
  '!!bool yes',
  '!!null ""',
  '!!set {a, b}',
  '!!omap [a: 1, b: 2]',
  '!!pairs [a: 1, a: 2]',
  '!!map [1, 2]',
  '!!seq {a: 1}',
  '!!python/object:os.system {}',
  '!foo bar',
  '!<tag:yaml.org,2002:str> x',
  '*undefined_alias',
  '&lonely',
  '&a1 1',
  '? x',
  '{a: 1, a: 2}',
  '{? [a]: b}',
  '{[1, 2]: 3, {a: b}: c, ~: d}',
  '[a: 1]',
  '@reserved',
  '`backtick',
  '%percent',
  '- item',
  '|\nblock line\n  indented line',
  '>-\nfolded\ntext',
  '"multi\n  line"',
  '#comment',
  'a #comment',
  'a: b',
  '[',
  ']',
  '{',
  '}',
  ',',
  ':',
  '- - -',
  '!!',
  '&',
  '*',
  '---',
  '...',
  '<<',
  'x'.repeat(1025),
  laughs(4, 4),
  laughs(9, 9),
  nodeLaughs(3, 3),
  nodeLaughs(6, 6),
];

const scalarTree: fc.Arbitrary<Tree> = fc.oneof(
  { weight: 4, arbitrary: edgeNumbers.map(value) },
  { weight: 3, arbitrary: edgeStrings.map(value) },
  { weight: 1, arbitrary: fc.constantFrom(true, false, null).map(value) },
  { weight: 3, arbitrary: fc.constantFrom(...YAML_TOKENS).map((text) => raw(text, null)) },
);

// ---------------------------------------------------------------- random modeler scenes

/** Mostly numbers as the modeler wrote them (`-45.0`, `0.25`), sometimes an edge case. */
const number = fc.oneof(
  { weight: 6, arbitrary: fc.integer({ min: -3600, max: 3600 }).map((n) => n / 10) },
  { weight: 1, arbitrary: edgeNumbers },
);
const vector = fc.oneof(
  { weight: 8, arbitrary: fc.array(number, { minLength: 3, maxLength: 3 }) },
  { weight: 2, arbitrary: fc.array(number, { minLength: 4, maxLength: 4 }) },
  { weight: 1, arbitrary: fc.array(number, { maxLength: 6 }) },
);
const rgba = fc.array(
  fc.oneof(
    { weight: 8, arbitrary: fc.integer({ min: 0, max: 100 }).map((n) => n / 100) },
    { weight: 1, arbitrary: edgeNumbers },
  ),
  { minLength: 4, maxLength: 4 },
);
const BASE_TYPES = ['SceneNode', 'MeshNode', 'LightNode'];
const nodeType = fc.constantFrom(
  ...BASE_TYPES,
  ...BASE_TYPES.map((t) => `${t}Keyframeable`),
  'CameraNode',
  'Keyframeable',
  '',
);
const meshType = fc.constantFrom(
  'Cube',
  'Sphere',
  'Cylinder',
  'Torus',
  'Teapot',
  'Spline',
  'RevMesh',
  ' ',
);
const nodeName = fc.oneof(
  fc.constantFrom('Root', 'Cube', 'Lamp', 'y', 'n', 'yes', '~', 'null', '1.0', '0x1F', ''),
  fc.string({ maxLength: 8 }),
  edgeStrings,
);
const frameLabel = fc.oneof(
  { weight: 6, arbitrary: fc.integer({ min: 0, max: 300 }).map(String) },
  {
    weight: 1,
    arbitrary: fc.constantFrom(
      '0',
      '0.0',
      '00',
      '1e3',
      '-1',
      ' 5',
      '1000000',
      '1000001',
      '1.5',
      'abc',
      '__proto__',
    ),
  },
);
const stateFields = { translation: vector, rotation: vector, scaling: vector };

const snapshot = fc.record(
  {
    name: nodeName,
    type: fc.constantFrom(...BASE_TYPES),
    ...stateFields,
    intensity: rgba,
    children: fc.constant([]),
  },
  { requiredKeys: [] },
);

const { node: legacyNode } = fc.letrec<{ node: unknown }>((tie) => ({
  node: fc.record(
    {
      type: nodeType,
      name: nodeName,
      ...stateFields,
      mesh: fc.oneof(fc.record({ type: meshType }), meshType),
      material: fc.record(
        {
          type: fc.constantFrom('PhongMaterial', 'LambertMaterial'),
          ambient: rgba,
          diffuse: rgba,
          specular: rgba,
          shininess: fc.oneof(fc.double({ min: 0, max: 200, noNaN: true }), edgeNumbers),
        },
        { requiredKeys: [] },
      ),
      intensity: rgba,
      ambient: rgba,
      frames: fc
        .array(fc.tuple(frameLabel, snapshot), { maxLength: 2 })
        .map((entries) => Object.fromEntries(entries)),
      children: fc.oneof(
        { maxDepth: 1, depthIdentifier: 'legacy-node' },
        fc.constant([]),
        fc.array(tie('node'), { maxLength: 2, depthIdentifier: 'legacy-node' }),
      ),
    },
    { requiredKeys: ['type', 'name'] },
  ),
}));

const legacySceneArb = fc.oneof(
  fc.record({
    frames: fc
      .array(frameLabel, { maxLength: 4 })
      .map((labels) => Object.fromEntries(labels.map((l) => [l, Number(l)]))),
    root: legacyNode,
  }),
  legacyNode,
);

/** What a mutation puts somewhere: a scalar or token, a list of numbers, an empty collection, a node. */
const yamlValues: fc.Arbitrary<Tree> = fc.oneof(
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
  { weight: 2, arbitrary: legacyNode.map(fromJs) },
);

// ---------------------------------------------------------------- writer

export type YamlLayout = 'block' | 'snake' | 'flow';

const PLAIN = /^[A-Za-z_][A-Za-z0-9_ ().-]*$/;
/** Words some YAML schema reads as something other than a string; SnakeYAML quoted them. */
const RESERVED = /^(true|false|null|y|n|yes|no|on|off)$/i;

function yamlString(s: string): string {
  return PLAIN.test(s) && !RESERVED.test(s) && !s.endsWith(' ') ? s : JSON.stringify(s);
}

/** Numbers as SnakeYAML wrote them (`0.0`, `-45.0`), the non-finite ones as YAML spells them. */
function yamlNumber(n: number): string {
  if (Number.isNaN(n)) return '.nan';
  if (!Number.isFinite(n)) return n > 0 ? '.inf' : '-.inf';
  if (Object.is(n, -0)) return '-0.0';
  return Number.isInteger(n) && Math.abs(n) < 1e16 ? `${n}.0` : String(n);
}

function yamlScalar(v: unknown): string {
  if (typeof v === 'number') return yamlNumber(v);
  if (typeof v === 'string') return yamlString(v);
  if (typeof v === 'boolean') return String(v);
  if (v === null || v === undefined) return 'null';
  try {
    return JSON.stringify(v) ?? 'null';
  } catch {
    return 'null';
  }
}

/** YAML text of a tree, indented by `step` spaces in the block layouts. */
export function writeYaml(tree: Tree, layout: YamlLayout, step: number): string {
  const unit = ' '.repeat(step);
  const anchorOf = (t: Tree) => (t.anchor === undefined ? '' : `&${t.anchor} `);
  const key = (k: string) => (/^\d+$/.test(k) ? k : yamlString(k));
  const flow = (t: Tree, pad: string): string => {
    switch (t.kind) {
      case 'value':
        return anchorOf(t) + yamlScalar(t.value);
      case 'raw':
        // Multi-line tokens (block scalars) are indented below their key.
        return anchorOf(t) + t.text.replaceAll('\n', `\n${pad}`);
      case 'seq':
        return `${anchorOf(t)}[${t.items.map((x) => flow(x, pad)).join(', ')}]`;
      case 'map':
        return `${anchorOf(t)}{${t.pairs.map((p) => `${key(p.key)}: ${flow(p.value, pad)}`).join(', ')}}`;
      case 'nest': {
        const [open, close] = t.map ? ['{a: ', '}'] : ['[', ']'];
        return anchorOf(t) + open.repeat(t.depth) + flow(t.inner, pad) + close.repeat(t.depth);
      }
    }
  };
  const scalarLike = (t: Tree) => t.kind === 'value' || t.kind === 'raw';
  const isBlock = (t: Tree): t is Extract<Tree, { kind: 'seq' | 'map' }> => {
    if (layout === 'flow' || scalarLike(t) || t.kind === 'nest' || t.flow === true) return false;
    if (t.kind === 'seq') return t.items.length > 0 && !t.items.every(scalarLike);
    if (t.kind !== 'map' || t.pairs.length === 0) return false;
    // SnakeYAML wrote a map of scalars and number lists (a snapshot, `{type: Cube}`) on one line.
    const simple = t.pairs.every(
      (p) => scalarLike(p.value) || (p.value.kind === 'seq' && p.value.items.every(scalarLike)),
    );
    return !(layout === 'snake' && simple);
  };
  const blockMap = (t: Extract<Tree, { kind: 'map' }>, pad: string, out: string[]) => {
    for (const p of t.pairs) {
      const head = `${pad}${key(p.key)}:`;
      const v = p.value;
      if (!isBlock(v)) out.push(`${head} ${flow(v, pad + unit)}`);
      else {
        out.push(head + (v.anchor === undefined ? '' : ` &${v.anchor}`));
        if (v.kind === 'map') blockMap(v, pad + unit, out);
        else blockSeq(v, pad, out);
      }
    }
  };
  const blockSeq = (t: Extract<Tree, { kind: 'seq' }>, pad: string, out: string[]) => {
    for (const item of t.items) {
      if (!isBlock(item)) out.push(`${pad}- ${flow(item, `${pad}  `)}`);
      else if (item.anchor !== undefined || item.kind === 'seq') {
        out.push(`${pad}-${item.anchor === undefined ? '' : ` &${item.anchor}`}`);
        if (item.kind === 'map') blockMap(item, `${pad}  `, out);
        else blockSeq(item, `${pad}  `, out);
      } else {
        const lines: string[] = [];
        blockMap(item, `${pad}  `, lines);
        lines[0] = `${pad}- ${lines[0].slice(pad.length + 2)}`;
        out.push(...lines);
      }
    }
  };
  if (!isBlock(tree)) return `${flow(tree, unit)}\n`;
  const out: string[] = tree.anchor === undefined ? [] : [`&${tree.anchor}`];
  if (tree.kind === 'map') blockMap(tree, '', out);
  else blockSeq(tree, '', out);
  return `${out.join('\n')}\n`;
}

// ---------------------------------------------------------------- recipes

const FIELD_NAMES = [
  'frames',
  'root',
  'name',
  'type',
  'translation',
  'rotation',
  'scaling',
  'children',
  'mesh',
  'material',
  'intensity',
  'ambient',
  'diffuse',
  'specular',
  'shininess',
  '0',
  '300',
  '0.0',
  '1000001',
  '__proto__',
  'constructor',
  '<<',
  '~',
  '',
  'x'.repeat(1025),
];

const FOCUS = [
  'frames',
  'root',
  'name',
  'type',
  'translation',
  'rotation',
  'scaling',
  'children',
  'mesh',
  'material',
  'intensity',
  'ambient',
  'diffuse',
  'shininess',
  '0',
];

export const YAML_HOOKS: FormatHooks = {
  nodeField: 'children',
  docIsNode: (doc) => doc.kind === 'map' && pairOf(doc, 'root') === undefined,
  fieldNames: FIELD_NAMES,
  chainTotals: [63, 64, 65, 66, 80],
  wrapDepths: [1, 2, 3, 8, 100, 1000],
  maxGrowth: 300,
  chainNode: (template, _level, minimal) =>
    minimal ? fromJs({ name: 'n', type: 'SceneNode' }) : clone(template),
};

/** Verbatim sample texts are cut to a window of about this many characters (YAML parses slowly). */
const VERBATIM_WINDOW = 1500;

export interface YamlRecipe {
  /**
   * A real file: its text (a window of a long one, from `start` ppm; only text
   * mutations apply), or its tree (entries kept per list, chosen by `seed`;
   * 0 keeps all); or a random modeler scene.
   */
  source:
    | { verbatim: number; start: number; textOps: TextOp[] }
    | { sample: number; seed: number; keep: number }
    | { scene: unknown };
  ops: TreeOp[];
  textOps: TextOp[];
  layout: YamlLayout;
  indent: number;
  /** options.name, which the importer takes verbatim. */
  name: string | null;
}

const snippets = fc.constantFrom(
  ...YAML_TOKENS.filter((t) => t.length < 100),
  '\n- ',
  '\n  ',
  ': ',
  '\t',
  '&a ',
  '*a',
  '\n---\n',
  '%YAML 1.1\n---\n',
  '%TAG ! tag:x,2000:\n---\n',
  '\uFEFF',
);

export const yamlRecipeArb: fc.Arbitrary<YamlRecipe> = fc.record({
  source: fc.oneof(
    {
      weight: 1,
      arbitrary: fc.record({
        verbatim: fc.nat(),
        start: fc.oneof(fc.constant(0), fc.nat(1_000_000)),
        textOps: fc.array(textOpArb(snippets), { minLength: 1, maxLength: 3 }),
      }),
    },
    {
      weight: 3,
      arbitrary: fc.record({
        sample: fc.nat(),
        seed: fc.nat(),
        keep: fc.oneof(
          { weight: 24, arbitrary: fc.constant(1) },
          { weight: 6, arbitrary: fc.constant(2) },
          { weight: 1, arbitrary: fc.constant(0) },
        ),
      }),
    },
    { weight: 2, arbitrary: fc.record({ scene: legacySceneArb }) },
  ),
  ops: fc.array(treeOpArb([...TREE_OPS, 'alias', 'alias'], FOCUS, yamlValues), { maxLength: 4 }),
  textOps: fc.oneof(
    { weight: 3, arbitrary: fc.constant<TextOp[]>([]) },
    { weight: 1, arbitrary: fc.array(textOpArb(snippets), { minLength: 1, maxLength: 3 }) },
  ),
  layout: fc.constantFrom<YamlLayout>('block', 'snake', 'snake', 'flow'),
  indent: fc.constantFrom(2, 4),
  name: fc.option(edgeStrings, { freq: 8 }),
});

/** A line-aligned window of a long text, starting near `start` (ppm of its length). */
function window(text: string, start: number): string {
  if (text.length <= VERBATIM_WINDOW) return text;
  const from =
    text.lastIndexOf('\n', Math.floor((start / 1e6) * (text.length - VERBATIM_WINDOW))) + 1;
  const to = text.lastIndexOf('\n', from + VERBATIM_WINDOW);
  return text.slice(from, to > from ? to + 1 : from + VERBATIM_WINDOW);
}

/** The text a recipe describes. */
export function buildYamlInput(recipe: YamlRecipe, samples: readonly Sample[]): string {
  const { source } = recipe;
  if ('verbatim' in source) {
    let text = window(samples[source.verbatim % samples.length].text, source.start);
    for (const op of source.textOps) text = applyTextOp(text, op);
    return text;
  }
  const doc =
    'scene' in source
      ? fromJs(source.scene)
      : source.keep === 0
        ? clone(samples[source.sample % samples.length].tree)
        : prune(samples[source.sample % samples.length].tree, source.seed, source.keep, [
            'children',
            'frames',
          ]);
  const holder: Tree = { kind: 'seq', items: [doc] };
  for (const op of recipe.ops) applyTreeOp(holder, op, YAML_HOOKS);
  let text = writeYaml(
    (holder as Extract<Tree, { kind: 'seq' }>).items[0],
    recipe.layout,
    recipe.indent,
  );
  for (const op of recipe.textOps) text = applyTextOp(text, op);
  return text;
}
