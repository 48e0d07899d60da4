// The primitive, invertible document edits every command is made of, and the
// Transaction that performs them while recording them.
//
// A command is a label plus a list of Edits. Each Edit stores only what it
// touched — one node's key list, a few node or scene fields, one subtree
// being inserted / removed / moved — before and after, so a 1000-node scene
// does not get copied per undo step. Only New / Open keep whole documents.
//
// Stored values are never mutated afterwards: key lists are replaced, not
// edited in place (editKeys works on a deep copy), and field values are
// replaced by new objects. So the `before` of one edit and the `after` of the
// previous one can be the very same object and undo restores it exactly.

import {
  addNode,
  type Key,
  type LightParams,
  type Material,
  type Primitive,
  type RotationMode,
  removeNode,
  type Scene,
  type SceneNode,
} from '../../scene/index.ts';
import type { DocumentStore } from '../document.ts';

/** Node fields besides keys and children that commands edit. */
export interface NodeFields {
  name: string;
  primitive: Primitive;
  material: Material;
  light: LightParams;
  /** undefined: the field is removed (absent = 'quaternion'). */
  rotationMode: RotationMode | undefined;
}

/** Scene-wide settings, and the asset table (replaced whole, never edited in place). */
export type SceneFields = Pick<
  Scene,
  'name' | 'fps' | 'endFrame' | 'interpolation' | 'lighting' | 'assets'
>;

export interface Place {
  parentId: string;
  index: number;
}

export type Edit =
  | { kind: 'keys'; id: string; before: Key[]; after: Key[] }
  | { kind: 'node'; id: string; before: Partial<NodeFields>; after: Partial<NodeFields> }
  | { kind: 'scene'; before: Partial<SceneFields>; after: Partial<SceneFields> }
  /** `node` (with its subtree) inserted at `place`; reverted by removing it. */
  | { kind: 'insert'; place: Place; node: SceneNode }
  /** `node` (with its subtree) removed from `place`; reverted by inserting it back. */
  | { kind: 'remove'; place: Place; node: SceneNode }
  /** `to.index` counts after the node left `from`, as scene.moveNode does. */
  | { kind: 'move'; id: string; from: Place; to: Place }
  /** New / Open: the whole document, and the file it is in (null: none), so undo brings the old name back too. */
  | {
      kind: 'document';
      before: Scene;
      after: Scene;
      sourceBefore: string | null;
      sourceAfter: string | null;
    };

function requireNode(store: DocumentStore, id: string): SceneNode {
  const node = store.node(id);
  if (node === undefined) throw new Error(`Edit on node '${id}', which is not in the scene`);
  return node;
}

function assignFields(node: SceneNode, fields: Partial<NodeFields>): void {
  // Field presence was checked against the node type when the edit was made.
  Object.assign(node, fields);
  // Optional fields set to undefined are removed, so the document stays as a file has it.
  const record = node as unknown as Record<string, unknown>;
  for (const name of Object.keys(fields)) if (record[name] === undefined) delete record[name];
}

function moveTo(store: DocumentStore, id: string, place: Place): void {
  const { node } = removeNode(store.scene, id);
  requireNode(store, place.parentId).children.splice(place.index, 0, node);
}

/** Applies an edit (`forward`) or its inverse to the document and tells the store. */
export function applyEdit(store: DocumentStore, edit: Edit, forward: boolean): void {
  switch (edit.kind) {
    case 'keys':
      requireNode(store, edit.id).keys = forward ? edit.after : edit.before;
      store.changed('keys');
      return;
    case 'node':
      assignFields(requireNode(store, edit.id), forward ? edit.after : edit.before);
      store.changed('fields');
      return;
    case 'scene':
      Object.assign(store.scene, forward ? edit.after : edit.before);
      store.changed('fields');
      return;
    case 'insert':
    case 'remove': {
      if ((edit.kind === 'insert') === forward) {
        addNode(store.scene, edit.place.parentId, edit.node, edit.place.index);
      } else {
        removeNode(store.scene, edit.node.id);
      }
      store.changed('structure');
      return;
    }
    case 'move':
      // Direct splices rather than scene.moveNode: the inverse place is
      // already known to be valid, and both directions use the same rule.
      moveTo(store, edit.id, forward ? edit.to : edit.from);
      store.changed('structure');
      return;
    case 'document':
      store.sourceName = forward ? edit.sourceAfter : edit.sourceBefore;
      store.replace(forward ? edit.after : edit.before);
      return;
    default:
      throw new TypeError(`Unknown edit ${JSON.stringify(edit satisfies never)}`);
  }
}

export function applyEdits(store: DocumentStore, edits: readonly Edit[]): void {
  for (const edit of edits) applyEdit(store, edit, true);
}

export function revertEdits(store: DocumentStore, edits: readonly Edit[]): void {
  for (let i = edits.length - 1; i >= 0; i--) applyEdit(store, edits[i], false);
}

function sameKeys(a: readonly Key[], b: readonly Key[]): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}

/**
 * Performs primitive edits on the live document and records them. A command
 * builder gets one, validates first, then edits; the recorded list is the
 * undo step. rollback() undoes everything recorded (used if a builder fails
 * half-way, so a failed command never leaves a half-applied document).
 */
export class Transaction {
  readonly edits: Edit[] = [];
  readonly store: DocumentStore;

  constructor(store: DocumentStore) {
    this.store = store;
  }

  get scene(): Scene {
    return this.store.scene;
  }

  #do(edit: Edit): void {
    applyEdit(this.store, edit, true);
    this.edits.push(edit);
  }

  /**
   * Runs `mutate` on a scratch copy of the node whose keys are a deep copy,
   * then installs the resulting key list. Returns whether the keys changed.
   */
  editKeys(node: SceneNode, mutate: (scratch: SceneNode) => void): boolean {
    const scratch = { ...node, keys: structuredClone(node.keys) } as SceneNode;
    mutate(scratch);
    if (sameKeys(node.keys, scratch.keys)) return false;
    this.#do({ kind: 'keys', id: node.id, before: node.keys, after: scratch.keys });
    return true;
  }

  /**
   * Installs a key list built elsewhere (sorted, valid, never mutated
   * afterwards); for edits of many nodes where editKeys' deep copy and
   * comparison would cost more than the edit. Returns whether it changed.
   */
  replaceKeys(node: SceneNode, keys: Key[]): boolean {
    const before = node.keys;
    if (keys.length === before.length && keys.every((key, i) => key === before[i])) return false;
    this.#do({ kind: 'keys', id: node.id, before, after: keys });
    return true;
  }

  /** Replaces the given fields with (copies of) new values. */
  setNodeFields(node: SceneNode, fields: Partial<NodeFields>): void {
    const before: Partial<NodeFields> = {};
    const record = node as unknown as Record<string, unknown>;
    for (const name of Object.keys(fields) as (keyof NodeFields)[]) {
      (before as Record<string, unknown>)[name] = record[name];
    }
    this.#do({ kind: 'node', id: node.id, before, after: structuredClone(fields) });
  }

  setSceneFields(fields: Partial<SceneFields>): void {
    const before: Partial<SceneFields> = {};
    for (const name of Object.keys(fields) as (keyof SceneFields)[]) {
      (before as Record<string, unknown>)[name] = this.scene[name];
    }
    this.#do({ kind: 'scene', before, after: { ...fields } });
  }

  /** Inserts a detached node under `parentId` (appended by default). */
  insert(parentId: string, node: SceneNode, index?: number): void {
    const parent = requireNode(this.store, parentId);
    this.#do({ kind: 'insert', place: { parentId, index: index ?? parent.children.length }, node });
  }

  remove(id: string): void {
    const parentId = this.store.parentOf(id);
    if (parentId === undefined) throw new Error(`Node '${id}' cannot be removed`);
    const node = requireNode(this.store, id);
    const index = requireNode(this.store, parentId).children.indexOf(node);
    this.#do({ kind: 'remove', place: { parentId, index }, node });
  }

  /** Moves node `id` to child `index` of `parentId` (counted after it left; appended by default). */
  move(id: string, parentId: string, index?: number): void {
    const fromParent = this.store.parentOf(id);
    if (fromParent === undefined) throw new Error(`Node '${id}' cannot be moved`);
    const node = requireNode(this.store, id);
    const from: Place = {
      parentId: fromParent,
      index: requireNode(this.store, fromParent).children.indexOf(node),
    };
    const newParent = requireNode(this.store, parentId);
    const length = newParent.children.length - (parentId === fromParent ? 1 : 0);
    const to: Place = { parentId, index: Math.max(0, Math.min(index ?? length, length)) };
    if (to.parentId === from.parentId && to.index === from.index) return;
    this.#do({ kind: 'move', id, from, to });
  }

  replaceDocument(scene: Scene, sourceName: string | null): void {
    this.#do({
      kind: 'document',
      before: this.scene,
      after: scene,
      sourceBefore: this.store.sourceName,
      sourceAfter: sourceName,
    });
  }

  rollback(): void {
    revertEdits(this.store, this.edits);
    this.edits.length = 0;
  }
}

/**
 * Folds edit list `b` (done right after `a`) into one list equivalent to
 * doing both. When both touch the same targets in the same order — the
 * common case of a run of edits to one field — each pair collapses to one
 * edit (first before, last after), so merging keeps memory flat; otherwise
 * the lists are concatenated.
 */
export function mergeEdits(a: readonly Edit[], b: readonly Edit[]): Edit[] {
  if (a.length === b.length && a.every((edit, i) => sameTarget(edit, b[i]))) {
    return a.map((first, i) => collapse(first, b[i]));
  }
  return [...a, ...b];
}

function sameTarget(a: Edit, b: Edit): boolean {
  if (a.kind === 'keys' && b.kind === 'keys') return a.id === b.id;
  if (a.kind === 'node' && b.kind === 'node') return a.id === b.id;
  return a.kind === 'scene' && b.kind === 'scene';
}

function collapse(first: Edit, second: Edit): Edit {
  if (first.kind === 'keys' && second.kind === 'keys') {
    return { ...first, after: second.after };
  }
  if (first.kind === 'node' && second.kind === 'node') {
    return {
      ...first,
      before: { ...second.before, ...first.before },
      after: { ...first.after, ...second.after },
    };
  }
  if (first.kind === 'scene' && second.kind === 'scene') {
    return {
      kind: 'scene',
      before: { ...second.before, ...first.before },
      after: { ...first.after, ...second.after },
    };
  }
  throw new TypeError('collapse() needs two edits of the same target');
}
