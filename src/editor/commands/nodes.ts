// Tree commands: add, insert (a prepared subtree), remove, rename, reparent, group, duplicate. They check
// everything first (unknown ids, the root, cycles) and refuse with a message;
// then they edit through the Transaction, which records where each node was.

import {
  type Asset,
  cloneNode,
  createGroup,
  createLight,
  createMesh,
  newId,
  type ReadonlySceneNode,
  type SceneNode,
  walkSubtree,
} from '../../scene/index.ts';
import type { NewNodeKind } from '../types.ts';
import type { Transaction } from './edits.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import { LIGHT_KINDS, PRIMITIVE_KINDS } from './validate.ts';

export function requireNode(tx: Transaction, id: string): SceneNode {
  const node = tx.store.node(id);
  if (node === undefined) refuse(`There is no node '${id}'`);
  return node;
}

function isRoot(tx: Transaction, id: string): boolean {
  return id === tx.scene.root.id;
}

function isAncestor(tx: Transaction, ancestorId: string, id: string): boolean {
  for (let p = tx.store.parentOf(id); p !== undefined; p = tx.store.parentOf(p)) {
    if (p === ancestorId) return true;
  }
  return false;
}

/**
 * The distinct, existing, non-root ids among `ids`, without those whose
 * ancestor is also listed (they go along with it), in document order.
 * `verb` / `done` name the action in messages ('delete' / 'deleted').
 */
function topLevel(
  tx: Transaction,
  ids: readonly string[],
  verb: string,
  done: string,
): SceneNode[] {
  const wanted = new Set(ids);
  for (const id of wanted) requireNode(tx, id);
  if (wanted.delete(tx.scene.root.id) && wanted.size === 0) refuse(`The root cannot be ${done}`);
  if (wanted.size === 0) refuse(`No nodes to ${verb}`);
  const listedAncestor = (id: string): boolean => {
    for (let p = tx.store.parentOf(id); p !== undefined; p = tx.store.parentOf(p)) {
      if (wanted.has(p)) return true;
    }
    return false;
  };
  const out: SceneNode[] = [];
  for (const node of tx.store.nodes()) {
    if (wanted.has(node.id) && !listedAncestor(node.id)) out.push(node);
  }
  return out;
}

function countLabel(verb: string, nodes: readonly SceneNode[]): string {
  return nodes.length === 1 ? `${verb} ${nodes[0].name}` : `${verb} ${nodes.length} nodes`;
}

function createNode(tx: Transaction, kind: NewNodeKind): SceneNode {
  switch (kind?.type) {
    case 'group':
      return createGroup(tx.scene);
    case 'mesh':
      if (!PRIMITIVE_KINDS.has(kind.primitive)) refuse(`Unknown primitive '${kind.primitive}'`);
      return createMesh(tx.scene, kind.primitive);
    case 'light':
      if (!LIGHT_KINDS.has(kind.light)) refuse(`Unknown light kind '${kind.light}'`);
      return createLight(tx.scene, kind.light);
    default:
      refuse(`Unknown node type ${JSON.stringify(kind)}`);
  }
}

export function addNodeUnder(tx: Transaction, kind: NewNodeKind, parentId: string): CommandInfo {
  requireNode(tx, parentId);
  const node = createNode(tx, kind);
  tx.insert(parentId, node);
  return { label: `Add ${node.name}`, ids: [node.id] };
}

/**
 * Inserts a copy of a detached subtree built elsewhere (e.g. an imported
 * model) under `parentId`, every node with a fresh id of this document (the
 * given ids only need to be unique within the subtree). Refused when a node
 * lacks its frame-0 key.
 */
export function insertSubtree(
  tx: Transaction,
  node: ReadonlySceneNode,
  parentId: string,
  label: string,
  assets: Readonly<Record<string, Readonly<Asset>>> = {},
): CommandInfo {
  requireNode(tx, parentId);
  const copy = structuredClone(node) as SceneNode;
  const known = tx.scene.assets ?? {};
  for (const part of walkSubtree(copy)) {
    if (part.keys[0]?.frame !== 0)
      refuse(`Cannot insert '${node.name}': '${part.name}' has no frame-0 key`);
    if (part.type === 'mesh' && part.primitive.kind === 'model') {
      const key = part.primitive.asset;
      if (known[key] === undefined && assets[key] === undefined)
        refuse(`Cannot insert '${node.name}': the model file of '${part.name}' was not given`);
    }
  }
  for (const [key, asset] of Object.entries(assets)) {
    if (
      !/^[0-9a-f]{64}$/.test(key) ||
      asset?.mediaType !== 'model/gltf-binary' ||
      typeof asset.data !== 'string' ||
      typeof asset.name !== 'string'
    )
      refuse(`Cannot insert '${node.name}': '${asset?.name ?? key}' is not a glTF binary asset`);
  }
  // Assets are content-addressed: one already in the document is the same file.
  const added = Object.keys(assets).filter((key) => known[key] === undefined);
  if (added.length > 0) {
    const merged: Record<string, Asset> = { ...known };
    for (const key of added) merged[key] = { ...assets[key] };
    tx.setSceneFields({ assets: merged });
  }
  for (const part of walkSubtree(copy)) part.id = newId(tx.scene, part.name);
  tx.insert(parentId, copy);
  return { label, ids: [copy.id] };
}

export function removeNodes(tx: Transaction, ids: readonly string[]): CommandInfo {
  const nodes = topLevel(tx, ids, 'delete', 'deleted');
  for (const node of nodes) tx.remove(node.id);
  return { label: countLabel('Delete', nodes) };
}

export function renameNode(tx: Transaction, id: string, name: string): CommandInfo {
  const node = requireNode(tx, id);
  const trimmed = typeof name === 'string' ? name.trim() : '';
  if (trimmed === '') refuse('A name cannot be empty');
  const label = `Rename ${node.name}`;
  if (trimmed !== node.name) tx.setNodeFields(node, { name: trimmed });
  return { label, mergeKey: `name:${id}` };
}

export function reparentNode(
  tx: Transaction,
  id: string,
  newParentId: string,
  index?: number,
): CommandInfo {
  const node = requireNode(tx, id);
  const parent = requireNode(tx, newParentId);
  if (isRoot(tx, id)) refuse('The root cannot be moved');
  if (id === newParentId || isAncestor(tx, id, newParentId)) {
    refuse(`${node.name} cannot go inside itself or one of its own children`);
  }
  if (index !== undefined && !(Number.isInteger(index) && index >= 0)) {
    refuse(`Child position must be a whole number >= 0, got ${index}`);
  }
  tx.move(id, newParentId, index);
  return { label: `Move ${node.name} into ${parent.name}` };
}

/**
 * Puts the nodes in a new group standing where the first of them (in
 * document order) was. Their keys — local transforms — are kept; the group
 * starts at the identity, so nodes that shared a parent keep their world pose.
 */
export function groupNodes(tx: Transaction, ids: readonly string[]): CommandInfo {
  const nodes = topLevel(tx, ids, 'group', 'grouped');
  const first = nodes[0];
  const parentId = tx.store.parentOf(first.id)!;
  const index = tx.store.node(parentId)!.children.indexOf(first);
  const group = createGroup(tx.scene);
  tx.insert(parentId, group, index);
  for (const node of nodes) tx.move(node.id, group.id);
  return { label: countLabel('Group', nodes), ids: [group.id] };
}

/**
 * Blender's copy name: the base name (without a trailing ".NNN") with the
 * lowest ".001", ".002", … that no sibling in `taken` uses. "Fore" → "Fore.001",
 * "Fore.001" → "Fore.002" (when Fore.002 is free).
 */
export function duplicateName(name: string, taken: ReadonlySet<string>): string {
  const base = name.replace(/\.\d{3,}$/, '');
  for (let n = 1; ; n++) {
    const candidate = `${base}.${String(n).padStart(3, '0')}`;
    if (!taken.has(candidate)) return candidate;
  }
}

/** Copies each node (with its subtree, fresh ids) right after the original, named like Blender ("Fore.001"). */
export function duplicateNodes(tx: Transaction, ids: readonly string[]): CommandInfo {
  const nodes = topLevel(tx, ids, 'duplicate', 'duplicated');
  const created: string[] = [];
  for (const node of nodes) {
    const parentId = tx.store.parentOf(node.id)!;
    const siblings = tx.store.node(parentId)!.children;
    const index = siblings.indexOf(node) + 1;
    const copy = cloneNode(tx.scene, node.id);
    // Only the copied node is renamed: its descendants have new siblings of their own.
    copy.name = duplicateName(node.name, new Set(siblings.map((s) => s.name)));
    tx.insert(parentId, copy, index);
    created.push(copy.id);
  }
  return { label: countLabel('Duplicate', nodes), ids: created };
}
