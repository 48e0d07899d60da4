// The document holder: the current Scene plus caches derived from it (an
// id → node/parent index, the compiled sampler, the keyframe list, each
// node's interpolation tracks), rebuilt lazily after a change. Only Transaction / undo / redo write the scene, and
// they tell the store what kind of change happened, so the caches stay true.

import {
  type CompiledScene,
  compileScene,
  keyframeList,
  type NodeTracks,
  type Scene,
  type SceneNode,
  TrackCache,
} from '../scene/index.ts';

interface IndexEntry {
  node: SceneNode;
  parentId: string | undefined;
}

export class DocumentStore {
  #scene: Scene;
  /** The file the document is in (opened from or last saved as); null for a new scene never saved. */
  sourceName: string | null = null;
  /** Bumped on every change; consumers compare it to know when to rebuild their own caches. */
  #version = 0;
  /** No change but of key lists since the last takeKeysOnly(). */
  #keysOnly = true;
  #index: Map<string, IndexEntry> | null = null;
  #compiled: CompiledScene | null = null;
  #nodeIndex: Map<string, number> | null = null;
  #lightIndex: Map<string, number> | null = null;
  #keyframes: readonly number[] | null = null;
  /**
   * Every node's last tracks with the key list they were built from
   * (src/scene TrackCache), for the compiled sampler and poseOf: kept across
   * changes (key lists are replaced, never edited in place), so a recompile
   * rebuilds only the nodes whose keys changed, from their last build.
   */
  readonly #tracks = new TrackCache();

  constructor(scene: Scene) {
    this.#scene = scene;
  }

  get scene(): Scene {
    return this.#scene;
  }

  get version(): number {
    return this.#version;
  }

  /** Whether every change since the last call replaced key lists only; starts over. */
  takeKeysOnly(): boolean {
    const keysOnly = this.#keysOnly;
    this.#keysOnly = true;
    return keysOnly;
  }

  /** Swaps the whole document (New / Open and their undo). */
  replace(scene: Scene): void {
    this.#scene = scene;
    this.changed('structure');
  }

  /**
   * Call after mutating the scene: 'keys' when only key lists were replaced,
   * 'fields' for node or scene fields, 'structure' when nodes were inserted,
   * removed or moved.
   */
  changed(what: 'keys' | 'fields' | 'structure'): void {
    this.#version++;
    if (what !== 'keys') this.#keysOnly = false;
    if (what === 'structure') this.#index = null;
    this.#compiled = null;
    this.#nodeIndex = null;
    this.#lightIndex = null;
    this.#keyframes = null;
  }

  node(id: string): SceneNode | undefined {
    return this.#ensureIndex().get(id)?.node;
  }

  parentOf(id: string): string | undefined {
    return this.#ensureIndex().get(id)?.parentId;
  }

  has(id: string): boolean {
    return this.#ensureIndex().has(id);
  }

  /** Every node, depth-first pre-order (compileScene's order). */
  nodes(): IterableIterator<SceneNode> {
    const index = this.#ensureIndex();
    return (function* () {
      for (const entry of index.values()) yield entry.node;
    })();
  }

  get nodeCount(): number {
    return this.#ensureIndex().size;
  }

  get compiled(): CompiledScene {
    this.#compiled ??= compileScene(this.#scene, this.#tracks);
    return this.#compiled;
  }

  /** The node's position in compiled.nodeIds (its slot in a sample buffer), or -1. */
  sampleIndex(id: string): number {
    if (this.#nodeIndex === null) {
      const ids = this.compiled.nodeIds;
      this.#nodeIndex = new Map(ids.map((nodeId, i) => [nodeId, i]));
    }
    return this.#nodeIndex.get(id) ?? -1;
  }

  /** The light's position in compiled.lightIds (its slot in a sampleLights buffer), or -1. */
  lightSampleIndex(id: string): number {
    if (this.#lightIndex === null) {
      const ids = this.compiled.lightIds;
      this.#lightIndex = new Map(ids.map((lightId, i) => [lightId, i]));
    }
    return this.#lightIndex.get(id) ?? -1;
  }

  /**
   * The node's interpolation tracks (buildNodeTracks), kept with its key
   * list, so that evaluating one node repeatedly does not rebuild them.
   */
  nodeTracks(node: SceneNode): NodeTracks {
    return this.#tracks.tracks(node);
  }

  keyframes(): readonly number[] {
    this.#keyframes ??= Object.freeze(keyframeList(this.#scene));
    return this.#keyframes;
  }

  #ensureIndex(): Map<string, IndexEntry> {
    if (this.#index !== null) return this.#index;
    // Iterative pre-order walk so insertion order matches walkNodes / compileScene.
    const index = new Map<string, IndexEntry>();
    const stack: IndexEntry[] = [{ node: this.#scene.root, parentId: undefined }];
    while (stack.length > 0) {
      const entry = stack.pop()!;
      index.set(entry.node.id, entry);
      const children = entry.node.children;
      for (let i = children.length - 1; i >= 0; i--) {
        stack.push({ node: children[i], parentId: entry.node.id });
      }
    }
    this.#index = index;
    return index;
  }
}
