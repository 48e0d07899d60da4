// Node ids: unique within a scene, readable (a slug of a hint plus a counter:
// 'box', 'box-2', 'box-3'), never handed out twice in a session.
//
// Each scene gets a private index (a WeakMap entry, so the document itself
// stays plain JSON-shaped data): the set of every id seen or handed out, and
// per slug the next counter to try. The index is built from the tree on first
// use and rebuilt if `scene.root` is replaced; addNode registers the ids it
// inserts. Ids of removed nodes stay reserved, so an undone removal can bring
// its node back without a clash. newId is O(1) amortised, so creating or
// importing thousands of nodes in a loop is linear, not quadratic.

import type { Scene, SceneNode } from './types.ts';

interface IdIndex {
  root: SceneNode;
  used: Set<string>;
  /** Per slug, the next suffix to try (2 for 'box' means 'box-2' is next). */
  next: Map<string, number>;
}

const indexes = new WeakMap<Scene, IdIndex>();

function collectIds(node: SceneNode, into: Set<string>): void {
  into.add(node.id);
  for (const child of node.children) collectIds(child, into);
}

function indexOf(scene: Scene): IdIndex {
  let index = indexes.get(scene);
  if (index === undefined || index.root !== scene.root) {
    const used = new Set<string>();
    collectIds(scene.root, used);
    // Keep the ids an older index reserved (handed out but maybe not inserted yet).
    if (index !== undefined) for (const id of index.used) used.add(id);
    index = { root: scene.root, used, next: index?.next ?? new Map() };
    indexes.set(scene, index);
  }
  return index;
}

/** Lower-case ASCII slug of a hint ('Point Light' → 'point-light'); 'node' if nothing is left. */
export function slugify(hint: string): string {
  const slug = hint
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '') // accents split off by NFKD: 'é' → 'e'
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '');
  return slug === '' ? 'node' : slug;
}

/**
 * A fresh id, unique in `scene` and reserved at once (two calls never return
 * the same id, even before either node is inserted). Readable: the slug of
 * `hint` ('node' by default), then 'slug-2', 'slug-3', ….
 */
export function newId(scene: Scene, hint = 'node'): string {
  const index = indexOf(scene);
  const slug = slugify(hint);
  let n = index.next.get(slug) ?? 1;
  let id = n === 1 ? slug : `${slug}-${n}`;
  while (index.used.has(id)) {
    n += 1;
    id = `${slug}-${n}`;
  }
  index.next.set(slug, n + 1);
  index.used.add(id);
  return id;
}

/** `count` fresh ids for the same hint (see newId). */
export function newIds(scene: Scene, count: number, hint = 'node'): string[] {
  const ids: string[] = [];
  for (let i = 0; i < count; i++) ids.push(newId(scene, hint));
  return ids;
}

/** Marks every id of `node`'s subtree as used in `scene` (called by addNode). */
export function reserveIds(scene: Scene, node: SceneNode): void {
  collectIds(node, indexOf(scene).used);
}
