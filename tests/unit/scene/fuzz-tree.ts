// The document model of the scene-loader fuzzers (fuzz.test.ts): a tree that
// can say what a JS value cannot — duplicate map keys, a token written
// verbatim into the text (`1e400`, `.nan`, an anchor) — plus the tree and text
// mutations both fuzzers apply (text mutations are in fuzz-text.ts).
// Format-specific values and writers live in fuzz-json.ts and fuzz-yaml.ts.
//
// Every input is a pure function of the recipe fast-check generates (sample
// index, prune seed, mutation list), so a failure prints a short recipe and
// its seed rather than a 30 kB text, and shrinks by dropping mutations.

import fc from 'fast-check';

export type Tree =
  /** A scalar; in object mode any JS value (undefined, NaN, a bigint, a Date…). */
  (
    | { kind: 'value'; value: unknown }
    /** Written verbatim into the text; `value` stands in for it in object mode. */
    | { kind: 'raw'; text: string; value: unknown }
    | { kind: 'seq'; items: Tree[]; flow?: boolean }
    /** Pairs, not an object: duplicate keys are allowed (the last one wins when read). */
    | { kind: 'map'; pairs: Pair[]; flow?: boolean }
    /**
     * `inner` inside `depth` one-item lists (or one-field maps `{a: …}`). Its own
     * kind so that writing a 100 000-deep value takes no recursion in the fuzzer.
     */
    | { kind: 'nest'; depth: number; map: boolean; inner: Tree }
  ) & {
    /** YAML only: an anchor on this value (`&name`), for aliases elsewhere. */
    anchor?: string;
  };

export interface Pair {
  key: string;
  value: Tree;
}

export const value = (v: unknown): Tree => ({ kind: 'value', value: v });
export const raw = (text: string, v: unknown): Tree => ({ kind: 'raw', text, value: v });

/** A parsed JSON/YAML value as a tree. */
export function fromJs(v: unknown): Tree {
  if (Array.isArray(v)) return { kind: 'seq', items: v.map(fromJs) };
  if (typeof v === 'object' && v !== null) {
    return {
      kind: 'map',
      pairs: Object.entries(v).map(([key, x]) => ({ key, value: fromJs(x) })),
    };
  }
  return value(v);
}

/** The value a loader given an object would see: duplicate keys resolved as JSON.parse does. */
export function toJs(tree: Tree): unknown {
  switch (tree.kind) {
    case 'nest': {
      let out = toJs(tree.inner);
      for (let i = 0; i < tree.depth; i++) out = tree.map ? { a: out } : [out];
      return out;
    }
    case 'value':
    case 'raw':
      return tree.value;
    case 'seq':
      return tree.items.map(toJs);
    case 'map': {
      const out: Record<string, unknown> = {};
      for (const { key, value: v } of tree.pairs) {
        // defineProperty: `__proto__` becomes an own field, as JSON.parse makes it.
        Object.defineProperty(out, key, {
          value: toJs(v),
          enumerable: true,
          writable: true,
          configurable: true,
        });
      }
      return out;
    }
  }
}

export function clone(tree: Tree): Tree {
  switch (tree.kind) {
    case 'nest':
      return { ...tree, inner: clone(tree.inner) };
    case 'value':
    case 'raw':
      return { ...tree };
    case 'seq':
      return { ...tree, items: tree.items.map(clone) };
    case 'map':
      return { ...tree, pairs: tree.pairs.map((p) => ({ key: p.key, value: clone(p.value) })) };
  }
}

/** Number of tree nodes, a cheap stand-in for the size of the written text. */
export function weight(tree: Tree): number {
  if (tree.kind === 'seq') return tree.items.reduce((n, t) => n + weight(t), 1);
  if (tree.kind === 'map') return tree.pairs.reduce((n, p) => n + weight(p.value), 1);
  if (tree.kind === 'nest') return tree.depth + weight(tree.inner);
  return 1;
}

export function pairOf(tree: Tree, key: string): Pair | undefined {
  if (tree.kind !== 'map') return undefined;
  for (let i = tree.pairs.length - 1; i >= 0; i--)
    if (tree.pairs[i].key === key) return tree.pairs[i];
  return undefined;
}

// ---------------------------------------------------------------- pruning

/** mulberry32: a tiny seeded PRNG, so pruning is reproducible from one integer. */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A smaller copy of a sample: every list or map under one of `fields`
 * (children, keys, frames) keeps a random, order-preserving selection of at
 * most `keep` entries. Keeps parsing cheap enough for 10 000 runs while every
 * field of the real file stays in place.
 */
export function prune(tree: Tree, seed: number, keep: number, fields: readonly string[]): Tree {
  const random = prng(seed);
  const pick = <T>(entries: T[]): T[] => {
    if (entries.length <= keep) return entries;
    const chosen = new Set<number>();
    while (chosen.size < keep) chosen.add(Math.floor(random() * entries.length));
    return entries.filter((_, i) => chosen.has(i));
  };
  const walk = (t: Tree, field: string | null): Tree => {
    if (t.kind === 'nest') return { ...t, inner: walk(t.inner, null) };
    const selective = field !== null && fields.includes(field);
    if (t.kind === 'seq') {
      const items = selective ? pick(t.items) : t.items;
      return { ...t, items: items.map((x) => walk(x, null)) };
    }
    if (t.kind === 'map') {
      const pairs = selective ? pick(t.pairs) : t.pairs;
      return { ...t, pairs: pairs.map((p) => ({ key: p.key, value: walk(p.value, p.key) })) };
    }
    return clone(t);
  };
  return walk(tree, null);
}

// ---------------------------------------------------------------- tree mutations

/** One place in the tree: the container holding it and its index there. */
interface Place {
  parent: Extract<Tree, { kind: 'seq' | 'map' }>;
  index: number;
  /** The map key it sits under, or the key of the nearest map entry above a list item. */
  key: string | null;
  /** Node nesting level (root = 1) if this is a scene node under `children`, else 0. */
  nodeDepth: number;
}

function placeTree(place: Place): Tree {
  const { parent, index } = place;
  return parent.kind === 'seq' ? parent.items[index] : parent.pairs[index].value;
}

function setPlace(place: Place, tree: Tree): void {
  const { parent, index } = place;
  if (parent.kind === 'seq') parent.items[index] = tree;
  else parent.pairs[index].value = tree;
}

/** Every place in pre-order; `holder` is a one-item list around the document. */
function places(holder: Tree, hooks: FormatHooks): Place[] {
  const out: Place[] = [];
  const doc = holder.kind === 'seq' ? holder.items[0] : undefined;
  // `enclosing`: depth of the nearest scene node above (0 outside the node tree).
  const visit = (t: Tree, key: string | null, depth: number, enclosing: number) => {
    const here = depth > 0 ? depth : enclosing;
    if (t.kind === 'seq') {
      t.items.forEach((item, index) => {
        const itemDepth = key === hooks.nodeField && here > 0 ? here + 1 : 0;
        out.push({ parent: t, index, key, nodeDepth: itemDepth });
        visit(item, key, itemDepth, here);
      });
    } else if (t.kind === 'map') {
      t.pairs.forEach((p, index) => {
        const valueDepth = t === doc && p.key === 'root' && !hooks.docIsNode(t) ? 1 : 0;
        out.push({ parent: t, index, key: p.key, nodeDepth: valueDepth });
        visit(p.value, p.key, valueDepth, here);
      });
    }
  };
  if (doc !== undefined) {
    const depth = hooks.docIsNode(doc) ? 1 : 0;
    out.push({ parent: holder as Place['parent'], index: 0, key: null, nodeDepth: depth });
    visit(doc, null, depth, 0);
  }
  return out;
}

export type TreeOpKind =
  | 'delete'
  | 'duplicate'
  | 'replace'
  | 'retype'
  | 'wrap'
  | 'rename'
  | 'insert'
  | 'shuffle'
  | 'transplant'
  | 'repeat'
  | 'chain'
  | 'flow'
  | 'alias';

export interface TreeOp {
  kind: TreeOpKind;
  /** Prefer places under this field name (children, frame, type…); else any place. */
  focus: string | null;
  /** Chooses the place (modulo the number of candidates). */
  at: number;
  /** Op-specific small integer (depth, count, new key…). */
  arg: number;
  /** Op-specific value (the replacement, the inserted field's value). */
  value: Tree;
}

export interface FormatHooks {
  /** The field holding a node's children (`children` in both formats). */
  nodeField: string;
  /** Whether the document itself is the root node (a static legacy file) rather than holding `root`. */
  docIsNode(doc: Tree): boolean;
  /** Field names a rename or an insert picks from. */
  fieldNames: readonly string[];
  /** A node for a deep chain, made from the node at the top of the chain (`level` from 1). */
  chainNode(template: Tree, level: number, minimal: boolean): Tree;
  /** Total node depths a chain reaches: around the limit (64) and far past it. */
  chainTotals: readonly number[];
  /** Nesting depths a `wrap` adds around a value. */
  wrapDepths: readonly number[];
  /** Most tree nodes a `repeat` or `transplant` adds (keeps the text, and the parse time, bounded). */
  maxGrowth: number;
}

/**
 * Deepest tree the fuzzer builds (a `nest` counts as one level), so that its
 * own recursive helpers never overflow the stack of a Vitest worker.
 */
const MAX_TREE_HEIGHT = 1200;

function height(tree: Tree): number {
  if (tree.kind === 'seq') return 1 + tree.items.reduce((h, t) => Math.max(h, height(t)), 0);
  if (tree.kind === 'map') return 1 + tree.pairs.reduce((h, p) => Math.max(h, height(p.value)), 0);
  if (tree.kind === 'nest') return 1 + height(tree.inner);
  return 1;
}

function retype(tree: Tree, arg: number): Tree {
  if (tree.kind === 'value') {
    const v = tree.value;
    if (typeof v === 'number') return arg % 2 === 0 ? value(String(v)) : value([v]);
    if (typeof v === 'string') {
      const n = Number(v);
      return value(arg % 2 === 0 && v.trim() !== '' ? n : { value: v });
    }
    if (typeof v === 'boolean') return value(v ? 1 : 0);
    return value(arg % 2 === 0 ? 0 : '');
  }
  if (tree.kind === 'seq') {
    // A list as an object with index keys (and a length), or as its first item.
    if (arg % 2 === 0) {
      const pairs = tree.items.map((item, i) => ({ key: String(i), value: item }));
      pairs.push({ key: 'length', value: value(tree.items.length) });
      return { kind: 'map', pairs };
    }
    return tree.items[0] ?? value(null);
  }
  if (tree.kind === 'map') {
    return arg % 2 === 0 ? { kind: 'seq', items: tree.pairs.map((p) => p.value) } : value('{}');
  }
  if (tree.kind === 'nest') return tree.inner;
  return value(tree.text);
}

/**
 * Applies one mutation in place to the document inside `holder`. The op is
 * left as it is (its value is copied in): fast-check runs a recipe again
 * while shrinking.
 */
export function applyTreeOp(holder: Tree, op: TreeOp, hooks: FormatHooks): void {
  const all = places(holder, hooks);
  if (all.length === 0) return;
  const focused = op.focus === null ? [] : all.filter((p) => p.key === op.focus);
  const candidates = focused.length > 0 ? focused : all;
  const place = candidates[op.at % candidates.length];
  const target = placeTree(place);
  const { parent, index } = place;
  switch (op.kind) {
    case 'delete':
      if (parent === holder) return;
      if (parent.kind === 'seq') parent.items.splice(index, 1);
      else parent.pairs.splice(index, 1);
      return;
    case 'duplicate':
      // Map: the same key again, with another value (duplicate keys). List: the
      // same item twice (duplicate frames, ids, nodes).
      if (parent.kind === 'seq') parent.items.splice(index, 0, clone(target));
      else
        parent.pairs.splice(index + 1, 0, { key: parent.pairs[index].key, value: clone(op.value) });
      return;
    case 'replace':
      setPlace(place, clone(op.value));
      return;
    case 'retype':
      setPlace(place, retype(target, op.arg));
      return;
    case 'wrap': {
      const depth = hooks.wrapDepths[op.arg % hooks.wrapDepths.length];
      setPlace(place, { kind: 'nest', depth, map: op.arg % 2 === 1, inner: target });
      return;
    }
    case 'rename':
      if (parent.kind === 'map') {
        parent.pairs[index] = {
          key: hooks.fieldNames[op.arg % hooks.fieldNames.length],
          value: target,
        };
      }
      return;
    case 'insert': {
      const container = target.kind === 'map' || target.kind === 'seq' ? target : parent;
      const key = hooks.fieldNames[op.arg % hooks.fieldNames.length];
      if (container.kind === 'map') container.pairs.unshift({ key, value: clone(op.value) });
      else container.items.splice(op.arg % (container.items.length + 1), 0, clone(op.value));
      return;
    }
    case 'shuffle': {
      // Reverse, then rotate: out of order (keys, frames, children) without a PRNG.
      if (target.kind === 'seq') {
        target.items.reverse();
        target.items.push(...target.items.splice(0, op.arg % (target.items.length + 1)));
      } else if (target.kind === 'map') {
        target.pairs.reverse();
      }
      return;
    }
    case 'transplant': {
      // A copy of another place's value here: shared ids, a key in the wrong list, a node as a vector.
      const source = placeTree(all[op.arg % all.length]);
      if (weight(source) <= hooks.maxGrowth) setPlace(place, clone(source));
      return;
    }
    case 'repeat': {
      if (parent.kind !== 'seq') return;
      const count = Math.min(2 + (op.arg % 60), Math.floor(hooks.maxGrowth / weight(target)));
      const copies = Array.from({ length: count }, () => clone(target));
      parent.items.splice(index, 0, ...copies);
      return;
    }
    case 'chain': {
      // Nodes nested right up to, at and past the depth limit below a real node.
      const nodes = all.filter((p) => p.nodeDepth > 0);
      if (nodes.length === 0) return;
      const node = place.nodeDepth > 0 ? place : nodes[op.at % nodes.length];
      const top = placeTree(node);
      const total = hooks.chainTotals[op.arg % hooks.chainTotals.length];
      if (height(holder) + 3 * total > MAX_TREE_HEIGHT) return;
      const minimal = total > 100 || weight(top) * total > hooks.maxGrowth;
      let chain: Tree | undefined;
      for (let level = total - node.nodeDepth; level >= 1; level--) {
        const link = hooks.chainNode(top, level, minimal);
        // On one line: block layouts would indent a 300-deep chain quadratically.
        if (link.kind === 'map' || link.kind === 'seq') link.flow = true;
        if (link.kind === 'map') {
          link.pairs = link.pairs.filter((p) => p.key !== hooks.nodeField);
          if (chain)
            link.pairs.push({ key: hooks.nodeField, value: { kind: 'seq', items: [chain] } });
        }
        chain = link;
      }
      if (chain && top.kind === 'map') {
        top.pairs = top.pairs.filter((p) => p.key !== hooks.nodeField);
        top.pairs.push({ key: hooks.nodeField, value: { kind: 'seq', items: [chain] } });
      }
      return;
    }
    case 'flow':
      if (target.kind === 'map' || target.kind === 'seq') target.flow = !target.flow;
      return;
    case 'alias': {
      // Anchor the earlier of two places and refer to it from the later one
      // (a later place inside the anchored value makes the alias circular).
      const other = all[op.arg % all.length];
      const [first, second] =
        all.indexOf(other) < all.indexOf(place) ? [other, place] : [place, other];
      if (first === second) return;
      const name = `a${op.arg}`;
      placeTree(first).anchor = name;
      setPlace(second, raw(`*${name}`, null));
      return;
    }
  }
}

/** Mutation kinds, repeated for weight. */
export const TREE_OPS: readonly TreeOpKind[] = [
  'delete',
  'delete',
  'duplicate',
  'replace',
  'replace',
  'replace',
  'retype',
  'retype',
  'wrap',
  'rename',
  'insert',
  'shuffle',
  'transplant',
  'repeat',
  'chain',
  'flow',
];

export function treeOpArb(
  kinds: readonly TreeOpKind[],
  focus: readonly string[],
  values: fc.Arbitrary<Tree>,
): fc.Arbitrary<TreeOp> {
  return fc.record({
    kind: fc.constantFrom(...kinds),
    focus: fc.option(fc.constantFrom(...focus), { freq: 2 }),
    at: fc.nat(),
    arg: fc.nat(1000),
    value: values,
  });
}
