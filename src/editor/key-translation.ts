// Editing the translation of one node's key at any frame (not only the
// current one): the motion path's key handles. A handle drag previews live —
// the document itself shows the dragged value, so everything derived from it
// (the compiled scene, the path, the inspector) follows — and the final call
// makes ONE undo step from the value the key had before the first preview
// (tldraw's mark / bail-to-mark). Anything else that touches the document
// (a command, undo, redo, a frame change, playback) first reverts a preview.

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
  /** The node's key list before the first preview (stored lists are never mutated). */
  readonly before: Key[];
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
    if (this.#host.refusedWhileHeld()) return;
    this.#host.stopPlayback();
    const current = this.#preview;
    const sameKey = current !== null && current.nodeId === nodeId && current.frame === frame;
    if (current !== null && !sameKey) this.cancel();
    let node: SceneNode;
    try {
      node = this.#checked(nodeId, frame, translation);
    } catch (error) {
      this.#host.report(error);
      return;
    }
    if (preview) {
      const before = this.#preview?.before ?? node.keys;
      node.keys = withTranslation(before, frame, translation);
      this.#host.store.changed(false);
      this.#preview = { nodeId, frame, before };
      this.#host.changed(`Preview ${label(node, frame)}`);
      return;
    }
    // Back to the state before the preview (the command below announces the change), then one step.
    if (this.#preview !== null) {
      node.keys = this.#preview.before;
      this.#preview = null;
      this.#host.store.changed(false);
    }
    this.#host.run((tx) => {
      tx.editKeys(node, (scratch) => {
        scratch.keys = withTranslation(scratch.keys, frame, translation);
      });
      return { label: label(node, frame) };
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
    this.#host.store.changed(false);
    this.#host.changed(`Cancel ${label(node, preview.frame)}`);
  }

  #checked(nodeId: string, frame: number, translation: Vec3): SceneNode {
    const node = this.#host.store.node(nodeId);
    if (node === undefined) refuse(`There is no node '${nodeId}'`);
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
    return node;
  }
}
