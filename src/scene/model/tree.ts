// The node tree: lookup, traversal and structural edits (insert, remove,
// reparent, clone). Structural edits mutate the scene in place and throw a
// plain Error, leaving the scene untouched, when the edit is invalid.
//
// Lookups scan the tree (O(n)): the document is plain data that callers may
// also edit directly, so a cached index could silently go stale. Hot paths
// (playback) use compileScene instead.

import { newId, reserveIds } from './ids.ts';
import { completeFrameZeroKey } from './model.ts';
import type { ReadonlyScene, ReadonlySceneNode } from './readonly.ts';
import type { Scene, SceneNode } from './types.ts';

/** Every node of `scene`, depth-first pre-order, root first (compileScene's order). */
export function walkNodes(scene: Scene): SceneNode[];
export function walkNodes(scene: ReadonlyScene): ReadonlySceneNode[];
export function walkNodes(scene: ReadonlyScene): ReadonlySceneNode[] {
  return walkSubtree(scene.root);
}

/** `node` and its descendants, depth-first pre-order. Iterative: deep chains do not overflow the stack. */
export function walkSubtree(node: SceneNode): SceneNode[];
export function walkSubtree(node: ReadonlySceneNode): ReadonlySceneNode[];
export function walkSubtree(node: ReadonlySceneNode): ReadonlySceneNode[] {
  const out: ReadonlySceneNode[] = [];
  const stack: ReadonlySceneNode[] = [node];
  while (stack.length > 0) {
    const current = stack.pop()!;
    out.push(current);
    for (let i = current.children.length - 1; i >= 0; i--) stack.push(current.children[i]);
  }
  return out;
}

/** The node with this id, or undefined. */
export function findNode(scene: Scene, id: string): SceneNode | undefined;
export function findNode(scene: ReadonlyScene, id: string): ReadonlySceneNode | undefined;
export function findNode(scene: ReadonlyScene, id: string): ReadonlySceneNode | undefined {
  const stack: ReadonlySceneNode[] = [scene.root];
  while (stack.length > 0) {
    const current = stack.pop()!;
    if (current.id === id) return current;
    for (let i = current.children.length - 1; i >= 0; i--) stack.push(current.children[i]);
  }
  return undefined;
}

/** The parent of node `id` and its index among the parent's children; undefined for the root or an unknown id. */
export function findParent(
  scene: Scene,
  id: string,
): { parent: SceneNode; index: number } | undefined;
export function findParent(
  scene: ReadonlyScene,
  id: string,
): { parent: ReadonlySceneNode; index: number } | undefined;
export function findParent(
  scene: ReadonlyScene,
  id: string,
): { parent: ReadonlySceneNode; index: number } | undefined {
  const stack: ReadonlySceneNode[] = [scene.root];
  while (stack.length > 0) {
    const current = stack.pop()!;
    const children = current.children;
    for (let i = 0; i < children.length; i++) {
      if (children[i].id === id) return { parent: current, index: i };
    }
    for (let i = children.length - 1; i >= 0; i--) stack.push(children[i]);
  }
  return undefined;
}

/** The chain of nodes from the root down to node `id` (both included), or undefined for an unknown id. */
export function nodePath(scene: Scene, id: string): SceneNode[] | undefined;
export function nodePath(scene: ReadonlyScene, id: string): ReadonlySceneNode[] | undefined;
export function nodePath(scene: ReadonlyScene, id: string): ReadonlySceneNode[] | undefined {
  const path: ReadonlySceneNode[] = [];
  const visit = (node: ReadonlySceneNode): boolean => {
    path.push(node);
    if (node.id === id) return true;
    for (const child of node.children) if (visit(child)) return true;
    path.pop();
    return false;
  };
  return visit(scene.root) ? path : undefined;
}

function requireNode(scene: Scene, id: string, role: string): SceneNode {
  const node = findNode(scene, id);
  if (node === undefined) throw new Error(`${role} '${id}' is not in the scene`);
  return node;
}

function checkIndex(index: number, length: number): void {
  if (!(Number.isInteger(index) && index >= 0 && index <= length)) {
    throw new RangeError(`Child index must be an integer in 0..${length}, got ${index}`);
  }
}

/**
 * Inserts the detached `node` (with its subtree) under `parentId` at `index`
 * (appended by default). Every inserted node is given a frame-0 key carrying
 * all its channels (see completeFrameZeroKey). Throws on an unknown parent,
 * an out-of-range index, or an id already in the scene (or repeated in the subtree).
 */
export function addNode(scene: Scene, parentId: string, node: SceneNode, index?: number): void {
  const parent = requireNode(scene, parentId, 'Parent node');
  const at = index ?? parent.children.length;
  checkIndex(at, parent.children.length);
  const subtree = walkSubtree(node);
  const incoming = new Set<string>();
  for (const n of subtree) {
    if (typeof n.id !== 'string' || n.id === '') {
      throw new Error(`Node '${n.name}' needs a non-empty string id`);
    }
    if (incoming.has(n.id)) throw new Error(`The inserted subtree has id '${n.id}' twice`);
    incoming.add(n.id);
  }
  for (const present of walkNodes(scene)) {
    if (incoming.has(present.id)) {
      throw new Error(`A node with id '${present.id}' is already in the scene`);
    }
  }
  for (const n of subtree) completeFrameZeroKey(n);
  parent.children.splice(at, 0, node);
  reserveIds(scene, node);
}

/** Detaches node `id` with its subtree and says where it was (for undo). Throws for the root or an unknown id. */
export function removeNode(
  scene: Scene,
  id: string,
): { node: SceneNode; parentId: string; index: number } {
  if (id === scene.root.id) throw new Error('The root node cannot be removed');
  const found = findParent(scene, id);
  if (found === undefined) throw new Error(`Node '${id}' is not in the scene`);
  const [node] = found.parent.children.splice(found.index, 1);
  return { node, parentId: found.parent.id, index: found.index };
}

/**
 * Reparents or reorders node `id`: it becomes child number `index` of
 * `newParentId` (counted after it has left its old place; appended by
 * default). The node keeps its keys, i.e. its LOCAL transform, so its world
 * pose follows the new parent. Returns where it was (for undo). Throws for
 * the root, unknown ids, an out-of-range index, or a move into its own subtree.
 */
export function moveNode(
  scene: Scene,
  id: string,
  newParentId: string,
  index?: number,
): { parentId: string; index: number } {
  if (id === scene.root.id) throw new Error('The root node cannot be moved');
  const found = findParent(scene, id);
  if (found === undefined) throw new Error(`Node '${id}' is not in the scene`);
  const node = found.parent.children[found.index];
  if (findNodeIn(node, newParentId)) {
    throw new Error(`Cannot move node '${id}' into itself or its own subtree ('${newParentId}')`);
  }
  const newParent = requireNode(scene, newParentId, 'Parent node');
  const lengthAfterRemoval = newParent.children.length - (newParent === found.parent ? 1 : 0);
  const at = index ?? lengthAfterRemoval;
  checkIndex(at, lengthAfterRemoval);
  found.parent.children.splice(found.index, 1);
  newParent.children.splice(at, 0, node);
  return { parentId: found.parent.id, index: found.index };
}

function findNodeIn(root: ReadonlySceneNode, id: string): boolean {
  return walkSubtree(root).some((n) => n.id === id);
}

/** A deep copy of the whole document (same ids). */
export function cloneScene(scene: ReadonlyScene): Scene {
  return structuredClone(scene) as Scene;
}

/**
 * A detached deep copy of node `id` and its subtree with fresh ids (derived
 * from the names), for Duplicate. Insert it with addNode.
 */
export function cloneNode(scene: Scene, id: string): SceneNode {
  const copy = structuredClone(requireNode(scene, id, 'Node')) as SceneNode;
  for (const n of walkSubtree(copy)) n.id = newId(scene, n.name);
  return copy;
}
