// The editor's single-key editing (the dope sheet's core): the key selection,
// the key clipboard and the key drag — all ephemeral — plus the key commands
// run through the host as undo steps. The Editor facade forwards to it.
//
// The key selection follows the keys it names: after a move, scale or
// reverse the moved keys are still selected at their new frames; pasted and
// duplicated keys become the selection; after any other document change
// (undo included) refs that no longer name a key are dropped.
//
// The key drag's rules are in key-drag.ts.

import type { Channel, SceneNode } from '../scene/index.ts';
import { Transaction } from './commands/edits.ts';
import * as keyCommands from './commands/key-commands.ts';
import { Refusal } from './commands/refusal.ts';
import type { CommandInfo } from './commands/types.ts';
import type { DocumentStore } from './document.ts';
import type { StateEditing } from './editing.ts';
import type { Emitter } from './events.ts';
import { draggedFrame, type KeyDrag, type KeyDragMode, KeyDragState } from './key-drag.ts';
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
  #drag: KeyDragState | null = null;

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
    return this.#drag?.drag ?? null;
  }

  /** Where the UI draws a key that sits at `frame` while it is dragged (the frame itself when no drag). */
  draggedFrame(frame: number): number {
    return this.#drag === null ? frame : draggedFrame(this.#drag.drag, frame);
  }

  beginDrag(
    refs: readonly KeyRef[],
    options: { mode?: KeyDragMode; pivotFrame?: number } = {},
  ): void {
    this.cancelDrag();
    const mode = options?.mode ?? 'move';
    const pivotFrame = options?.pivotFrame ?? this.#host.frame();
    let checked: KeyRef[];
    try {
      if (mode !== 'move' && mode !== 'duplicate' && mode !== 'scale') {
        throw new Refusal(`Unknown key drag mode '${mode}'`);
      }
      if (!Number.isFinite(pivotFrame))
        throw new Refusal(`Pivot frame must be a number, got ${pivotFrame}`);
      const groups = keyCommands.checkRefs(new Transaction(this.#host.store), refs);
      checked = [...groups.values()].flatMap((g) => g.refs);
    } catch (error) {
      this.#host.report(error);
      return;
    }
    this.#drag = new KeyDragState(Object.freeze(checked), mode, pivotFrame);
    this.#emitDrag();
  }

  /** Move / duplicate drags: the offset in frames (rounded, clamped); returns the offset used. */
  previewDrag(deltaFrames: number): number {
    const state = this.#drag;
    if (state === null) return 0;
    if (state.drag.mode === 'scale' || !Number.isFinite(deltaFrames)) {
      this.#host.warn(`A ${state.drag.mode} drag cannot move by ${deltaFrames} frames`);
      return state.drag.deltaFrames;
    }
    if (state.offset(deltaFrames)) this.#emitDrag();
    return state.drag.deltaFrames;
  }

  /** Scale drags: the factor (finite, not 0; one that would push a key out of range is ignored); returns the factor used. */
  previewScale(factor: number): number {
    const state = this.#drag;
    if (state === null) return 1;
    if (state.drag.mode !== 'scale' || !Number.isFinite(factor) || factor === 0) {
      this.#host.warn(`A ${state.drag.mode} drag cannot scale by ${factor}`);
      return state.drag.factor;
    }
    if (state.scale(factor)) this.#emitDrag();
    return state.drag.factor;
  }

  commitDrag(): void {
    const drag = this.#drag?.drag;
    if (drag === undefined) return;
    this.#drag = null;
    this.#emitDrag();
    const { refs, mode, deltaFrames, factor, pivotFrame } = drag;
    if (mode === 'scale') {
      if (factor !== 1) this.#run((tx) => keyCommands.scaleKeys(tx, refs, factor, pivotFrame));
    } else if (deltaFrames !== 0) {
      const options = { duplicate: mode === 'duplicate' };
      this.#run((tx) => keyCommands.moveKeys(tx, refs, deltaFrames, options));
    }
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
