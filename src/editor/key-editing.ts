// The editor's single-key editing (the dope sheet's core): the key selection,
// the key clipboard and the key drag — all ephemeral — plus the key commands
// run through the host as undo steps. The Editor facade forwards to it.
//
// The key selection follows the keys it names: after a move, scale or
// reverse the moved keys are still selected at their new frames; pasted and
// duplicated keys become the selection; after any other document change
// (undo included) refs that no longer name a key are dropped.
//
// A key drag (begin / preview / commit or cancel) previews without touching
// the document: the UI draws the dragged keys `deltaFrames` away (keyDrag
// event), and commit makes ONE move (or duplicate) step, so dragging 10 000
// keys costs one edit, not one per mouse move.

import { type Channel, SCENE_LIMITS, type SceneNode } from '../scene/index.ts';
import { Transaction } from './commands/edits.ts';
import * as keyCommands from './commands/key-commands.ts';
import type { CommandInfo } from './commands/types.ts';
import type { DocumentStore } from './document.ts';
import type { StateEditing } from './editing.ts';
import type { Emitter } from './events.ts';
import {
  isKeyRef,
  type KeyQuery,
  type KeyRef,
  KeySelection,
  queryKeyRefs,
  refExists,
} from './key-refs.ts';
import type { PoseOverlay } from './pose.ts';
import type { SelectMode } from './selection.ts';

export interface KeyDrag {
  readonly refs: readonly KeyRef[];
  /** Whole frames, clamped so that no key would leave [0, maxFrame]. */
  readonly deltaFrames: number;
  /** Commit leaves the originals and moves copies (Shift+D). */
  readonly duplicate: boolean;
}

export interface KeyEditingHost {
  readonly store: DocumentStore;
  readonly overlay: PoseOverlay;
  readonly emitter: Emitter;
  readonly editing: StateEditing;
  frame(): number;
  stopPlayback(): void;
  run(build: (tx: Transaction) => CommandInfo): CommandInfo | null;
  report(error: unknown): void;
  warn(message: string): void;
  /** Whether events are being held back (a batch is open). */
  holding(): boolean;
}

const SELECT_MODES = new Set<SelectMode>(['replace', 'toggle', 'add']);

export class KeyEditing {
  readonly #host: KeyEditingHost;
  readonly #selection = new KeySelection();
  /** The refs of the last keySelection event, to emit only on a change. */
  #announced: readonly KeyRef[] = this.#selection.refs;
  #clip: keyCommands.KeyClip | null = null;
  #drag: (KeyDrag & { lowest: number; highest: number }) | null = null;

  constructor(host: KeyEditingHost) {
    this.#host = host;
  }

  get selection(): readonly KeyRef[] {
    return this.#selection.refs;
  }

  isSelected(nodeId: string, channel: Channel, frame: number): boolean {
    return this.#selection.has(nodeId, channel, frame);
  }

  keyRefs(query?: KeyQuery): KeyRef[] {
    return queryKeyRefs(this.#host.store, query ?? {});
  }

  select(refs: readonly KeyRef[], mode: SelectMode): void {
    if (!SELECT_MODES.has(mode)) {
      this.#host.warn(`Unknown selection mode '${mode}'`);
      return;
    }
    if (!Array.isArray(refs as unknown) || !refs.every(isKeyRef)) {
      this.#host.warn('Keys must be a list of { nodeId, channel, frame }');
      return;
    }
    // Refs to keys that do not exist are ignored, as select() ignores unknown ids.
    const existing = refs.filter((ref) => refExists(this.#host.store, ref));
    if (this.#selection.select(existing, mode)) this.announce();
  }

  // ------------------------------------------------------------ commands

  moveKeys(refs: readonly KeyRef[], deltaFrames: number): void {
    this.#run((tx) => keyCommands.moveKeys(tx, refs, deltaFrames));
  }

  scaleKeys(refs: readonly KeyRef[], factor: number, pivotFrame: number): void {
    this.#run((tx) => keyCommands.scaleKeys(tx, refs, factor, pivotFrame));
  }

  reverseKeys(refs: readonly KeyRef[]): void {
    this.#run((tx) => keyCommands.reverseKeys(tx, refs));
  }

  deleteKeys(refs: readonly KeyRef[]): void {
    this.#run((tx) => keyCommands.deleteKeys(tx, refs));
  }

  copyKeys(refs: readonly KeyRef[]): number {
    try {
      this.#clip = keyCommands.copyKeyClip(new Transaction(this.#host.store), refs);
      return this.#clip.entries.length;
    } catch (error) {
      this.#host.report(error);
      return 0;
    }
  }

  get clipboardSize(): number {
    return this.#clip?.entries.length ?? 0;
  }

  pasteKeys(frame: number, targetNodeIds?: readonly string[]): readonly KeyRef[] {
    const info = this.#run((tx) => keyCommands.pasteKeys(tx, this.#clip, frame, targetNodeIds));
    return info?.keys ?? [];
  }

  keyNodes(ids: readonly string[], channels?: readonly Channel[]): void {
    this.#host.stopPlayback();
    const frame = this.#host.frame();
    const stateOf = (node: SceneNode) => this.#host.editing.displayedState(node);
    const done = this.#run((tx) => keyCommands.keyNodes(tx, ids, channels, frame, stateOf));
    if (done === null) return;
    // What was keyed is no longer pending.
    let dropped = false;
    for (const id of new Set(ids))
      dropped = this.#host.overlay.dropPending(id, channels) || dropped;
    if (dropped) this.#host.emitter.emit('pending', { ids: this.#host.overlay.pendingIds });
  }

  unkeyChannel(id: string, channel: Channel, frame: number): void {
    this.#run((tx) => keyCommands.unkeyChannel(tx, id, channel, frame));
  }

  scaleTime(factor: number): void {
    this.#run((tx) => keyCommands.scaleTime(tx, factor));
  }

  // ------------------------------------------------------------ drag

  get drag(): KeyDrag | null {
    const drag = this.#drag;
    return drag === null
      ? null
      : { refs: drag.refs, deltaFrames: drag.deltaFrames, duplicate: drag.duplicate };
  }

  beginDrag(refs: readonly KeyRef[], options: { duplicate?: boolean } = {}): void {
    this.cancelDrag();
    let checked: KeyRef[];
    try {
      const groups = keyCommands.checkRefs(new Transaction(this.#host.store), refs);
      checked = [...groups.values()].flatMap((g) => g.refs);
    } catch (error) {
      this.#host.report(error);
      return;
    }
    const moving = checked.filter((ref) => ref.frame !== 0);
    const frames = (moving.length > 0 ? moving : checked).map((ref) => ref.frame);
    this.#drag = {
      refs: Object.freeze(checked),
      deltaFrames: 0,
      duplicate: options.duplicate === true,
      lowest: Math.min(...frames),
      highest: Math.max(...frames),
    };
    this.#emitDrag();
  }

  /** Sets the drag's offset (rounded to whole frames, clamped to [0, maxFrame]); returns the offset used. */
  previewDrag(deltaFrames: number): number {
    const drag = this.#drag;
    if (drag === null) return 0;
    if (!Number.isFinite(deltaFrames)) {
      this.#host.warn(`Frames to move by must be a number, got ${deltaFrames}`);
      return drag.deltaFrames;
    }
    const delta =
      Math.min(
        Math.max(Math.round(deltaFrames), -drag.lowest),
        SCENE_LIMITS.maxFrame - drag.highest,
      ) + 0;
    if (delta !== drag.deltaFrames) {
      this.#drag = { ...drag, deltaFrames: delta };
      this.#emitDrag();
    }
    return delta;
  }

  commitDrag(): void {
    const drag = this.#drag;
    if (drag === null) return;
    this.#drag = null;
    this.#emitDrag();
    if (drag.deltaFrames === 0) return;
    const options = { duplicate: drag.duplicate };
    this.#run((tx) => keyCommands.moveKeys(tx, drag.refs, drag.deltaFrames, options));
  }

  cancelDrag(): void {
    if (this.#drag === null) return;
    this.#drag = null;
    this.#emitDrag();
  }

  // ------------------------------------------------------------ for the Editor

  /** Right after a command's edits: the selection follows moved keys, or becomes the new ones. */
  commandDone(info: CommandInfo): void {
    if (info.keys !== undefined) this.#selection.select(info.keys, 'replace');
    else if (info.keyMoves !== undefined && info.keyMoves.size > 0) {
      this.#selection.follow(info.keyMoves, () => true);
    }
  }

  /** After any document change: drop refs to vanished keys, end a drag, and emit what changed. */
  documentChanged(): void {
    this.cancelDrag();
    this.#selection.prune((ref) => refExists(this.#host.store, ref));
    this.announce();
  }

  /** Emits keySelection if it changed since the last one (held back while a batch is open). */
  announce(): void {
    if (this.#host.holding() || this.#announced === this.#selection.refs) return;
    this.#announced = this.#selection.refs;
    this.#host.emitter.emit('keySelection', { refs: this.#announced });
  }

  #run(build: (tx: Transaction) => CommandInfo): CommandInfo | null {
    return this.#host.run(build);
  }

  #emitDrag(): void {
    this.#host.emitter.emit('keyDrag', { drag: this.drag });
  }
}
