// Editing one node's key at any frame (not only the current one), with a
// live preview: the motion path's key handles (its translation) and the
// graph editor's Bezier handles (commands/curves.ts). A drag previews live —
// the document itself shows the dragged value, so everything derived from it
// (the compiled scene, the path, the inspector) follows — and the final call
// makes ONE undo step from the key list before the first preview (tldraw's
// mark / bail-to-mark). Anything else that touches the document (a command,
// undo, redo, a frame change, playback) first reverts a preview. `edit` is
// the one temporary-edit path; `set` is the translation's use of it.

import type { Key, SceneNode, Vec3 } from '../scene/index.ts';
import type { Transaction } from './commands/edits.ts';
import { refuse } from './commands/refusal.ts';
import type { CommandInfo } from './commands/types.ts';
import type { DocumentStore } from './document.ts';

export interface KeyTranslationHost {
  readonly store: DocumentStore;
  stopPlayback(): void;
  run(build: (tx: Transaction) => CommandInfo): CommandInfo | null;
  /** Tells everyone the document changed outside the history (a preview or its revert). */
  changed(reason: string): void;
  report(error: unknown): void;
  /** Whether document edits are held (an export is running); gives the notice itself. */
  refusedWhileHeld(): boolean;
}

interface Preview {
  readonly nodeId: string;
  readonly frame: number;
  /** What is previewed (the commit's label): another edit of the same key reverts this one first. */
  readonly label: string;
  /** The node's key list before the first preview (stored lists are never mutated). */
  readonly before: Key[];
}

/** What a key edit makes of a node's key list (from the list before any preview). */
export interface KeyListEdit {
  keys: Key[];
  /** The undo label, e.g. 'Move Box key 12'. */
  label: string;
  /** Calls without preview with the same key in quick succession merge into one step. */
  mergeKey?: string;
}

/** `keys` with the translation of the key at `frame` replaced (a new list; the others shared). */
function withTranslation(keys: readonly Key[], frame: number, translation: Vec3): Key[] {
  return keys.map((key) =>
    key.frame === frame ? { ...key, translation: [...translation] as Vec3 } : key,
  );
}

function label(node: SceneNode, frame: number): string {
  return `Move ${node.name} key ${frame}`;
}

export class KeyTranslationEditing {
  readonly #host: KeyTranslationHost;
  #preview: Preview | null = null;

  constructor(host: KeyTranslationHost) {
    this.#host = host;
  }

  /** The key being previewed, or null. */
  get previewing(): { readonly nodeId: string; readonly frame: number } | null {
    const preview = this.#preview;
    return preview === null ? null : { nodeId: preview.nodeId, frame: preview.frame };
  }

  set(nodeId: string, frame: number, translation: Vec3, preview: boolean): void {
    this.edit(
      nodeId,
      frame,
      (node, keys) => {
        this.#check(node, frame, translation);
        return { keys: withTranslation(keys, frame, translation), label: label(node, frame) };
      },
      preview,
    );
  }

  /**
   * The key list `build` makes of `nodeId`'s keys (as they were before any
   * preview of the same edit), shown as a preview or committed as one step
   * (none when it equals the list before). `build` refuses bad input (a
   * Refusal, reported as a notice; nothing changes).
   */
  edit(
    nodeId: string,
    frame: number,
    build: (node: SceneNode, keys: readonly Key[]) => KeyListEdit,
    preview: boolean,
  ): void {
    if (this.#host.refusedWhileHeld()) return;
    this.#host.stopPlayback();
    const current = this.#preview;
    const sameKey = current !== null && current.nodeId === nodeId && current.frame === frame;
    if (current !== null && !sameKey) this.cancel();
    const node = this.#host.store.node(nodeId);
    let result: KeyListEdit;
    try {
      if (node === undefined) refuse(`There is no node '${nodeId}'`);
      result = build(node, sameKey ? current.before : node.keys);
    } catch (error) {
      this.#host.report(error);
      return;
    }
    // Another kind of edit of the same key: the first preview goes (the result was built without it).
    if (sameKey && current.label !== result.label) this.cancel();
    if (preview) {
      const before = this.#preview?.before ?? node.keys;
      node.keys = result.keys;
      this.#host.store.changed('keys');
      this.#preview = { nodeId, frame, label: result.label, before };
      this.#host.changed(`Preview ${result.label}`);
      return;
    }
    // Back to the state before the preview (the command below announces the change), then one step.
    const before = this.#preview?.before ?? node.keys;
    if (this.#preview !== null) {
      node.keys = before;
      this.#preview = null;
      this.#host.store.changed('keys');
    }
    this.#host.run((tx) => {
      if (JSON.stringify(result.keys) !== JSON.stringify(before)) tx.replaceKeys(node, result.keys);
      return { label: result.label, mergeKey: result.mergeKey };
    });
  }

  /** Reverts a preview, if any (the document is as before the first preview). */
  cancel(): void {
    const preview = this.#preview;
    if (preview === null) return;
    this.#preview = null;
    const node = this.#host.store.node(preview.nodeId);
    if (node === undefined) return;
    node.keys = preview.before;
    this.#host.store.changed('keys');
    this.#host.changed(`Cancel ${preview.label}`);
  }

  #check(node: SceneNode, frame: number, translation: Vec3): void {
    if (
      !Array.isArray(translation) ||
      translation.length !== 3 ||
      !translation.every((v) => typeof v === 'number' && Number.isFinite(v))
    ) {
      refuse(`A translation is three finite numbers, got ${JSON.stringify(translation)}`);
    }
    const key = node.keys.find((k) => k.frame === frame);
    if (key?.translation === undefined) {
      refuse(`${node.name} has no translation key at frame ${frame}`);
    }
  }
}
