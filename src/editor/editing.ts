// The original modeler's editing rules for node state (translation,
// rotation, scale, light colour / intensity), shared by inspector edits,
// gizmo drags and Keyframe It:
// - on a keyframe (scene-wide list), an edit goes into that node's key there;
// - off a keyframe, with auto-key the node is keyed there with its whole
//   displayed state; otherwise the edit stays pending (shown, not in the
//   document) until Keyframe It keys every node, or a frame change drops it.

import { type NodeState, type SceneNode, stateAt } from '../scene/index.ts';
import type { Transaction } from './commands/edits.ts';
import { keyEveryNode, keyNodeState, stateLabel } from './commands/keys.ts';
import { Refusal, refuse } from './commands/refusal.ts';
import type { CommandInfo } from './commands/types.ts';
import { checkState, pickState, stateChannels } from './commands/validate.ts';
import type { DocumentStore } from './document.ts';
import type { Emitter } from './events.ts';
import type { PoseOverlay } from './pose.ts';

export interface EditingHost {
  readonly store: DocumentStore;
  readonly overlay: PoseOverlay;
  readonly emitter: Emitter;
  /** The current frame as an integer (displayFrame). */
  frame(): number;
  autoKey(): boolean;
  /** Editing while playing stops playback first (frame becomes an integer). */
  stopPlayback(): void;
  /** Runs a command builder as one undo step (see Editor); null if it was refused. */
  run(build: (tx: Transaction) => CommandInfo): CommandInfo | null;
  /** Tells the user about a refusal or failure. */
  report(error: unknown): void;
}

export class StateEditing {
  readonly #host: EditingHost;

  constructor(host: EditingHost) {
    this.#host = host;
  }

  editState(id: string, edit: Partial<NodeState>, label?: string): void {
    this.#host.stopPlayback();
    const state = pickState(edit);
    const node = this.#checkedState(id, state);
    if (node === undefined) return;
    // One undo step per run of edits to the same channels of one node at one frame.
    const mergeKey = `state:${id}:${stateChannels(state).join(',')}:${this.#host.frame()}`;
    this.#apply(node, state, label ?? stateLabel(node, state), mergeKey);
  }

  beginDrag(id: string, label: string): void {
    this.#host.stopPlayback();
    this.cancelDrag();
    if (this.#host.store.node(id) === undefined) {
      this.#host.report(new Refusal(`There is no node '${id}'`));
      return;
    }
    this.#host.overlay.beginDrag(id, label);
  }

  previewDrag(edit: Partial<NodeState>): void {
    const state = pickState(edit);
    const drag = this.#host.overlay.drag;
    if (drag === null || this.#checkedState(drag.id, state) === undefined) return;
    this.#host.overlay.previewDrag(state);
    this.#host.emitter.emit('pose', { ids: [drag.id] });
  }

  commitDrag(): void {
    const drag = this.#host.overlay.endDrag();
    if (drag === null) return;
    const node = this.#host.store.node(drag.id);
    if (node === undefined || stateChannels(drag.state).length === 0) return;
    // No merge key: every drag is its own undo step.
    this.#apply(node, drag.state, drag.label || stateLabel(node, drag.state), undefined);
  }

  cancelDrag(): void {
    const drag = this.#host.overlay.endDrag();
    if (drag !== null && stateChannels(drag.state).length > 0) {
      this.#host.emitter.emit('pose', { ids: [drag.id] });
    }
  }

  /** Keys every node at the current frame with its displayed state (pending included); clears pending. */
  keyframeIt(): void {
    this.#host.stopPlayback();
    this.cancelDrag();
    const frame = this.#host.frame();
    const done = this.#host.run((tx) =>
      keyEveryNode(tx, frame, (node) => this.displayedState(node)),
    );
    if (done !== null) this.#dropPending(() => this.#host.overlay.clearPending().length > 0);
  }

  /** The node, if it exists and `state` is a valid edit of it; otherwise a notice and undefined. */
  #checkedState(id: string, state: Partial<NodeState>): SceneNode | undefined {
    const node = this.#host.store.node(id);
    try {
      if (node === undefined) refuse(`There is no node '${id}'`);
      checkState(node, state);
    } catch (error) {
      this.#host.report(error);
      return undefined;
    }
    return node;
  }

  #apply(
    node: SceneNode,
    state: Partial<NodeState>,
    label: string,
    mergeKey: string | undefined,
  ): void {
    const { overlay, emitter, store } = this.#host;
    const frame = this.#host.frame();
    const onKeyframe = store.keyframes().includes(frame);
    if (!onKeyframe && !this.#host.autoKey()) {
      overlay.addPending(node.id, state);
      emitter.emit('pending', { ids: overlay.pendingIds });
      emitter.emit('pose', { ids: [node.id] });
      return;
    }
    // On a keyframe only the edited channels (and pending ones) are keyed, so
    // the node's other channels keep interpolating; auto-key snapshots them all.
    const keyed = onKeyframe
      ? { ...overlay.pendingOf(node.id), ...state }
      : { ...this.displayedState(node), ...state };
    const done = this.#host.run((tx) => {
      keyNodeState(tx, node, frame, keyed);
      return { label, mergeKey };
    });
    if (done !== null) this.#dropPending(() => overlay.takePending(node.id) !== undefined);
  }

  #dropPending(drop: () => boolean): void {
    if (drop()) this.#host.emitter.emit('pending', { ids: this.#host.overlay.pendingIds });
  }

  /** Evaluated state at the current frame with the pending edit and drag preview on top. */
  displayedState(node: SceneNode): NodeState {
    const { store, overlay } = this.#host;
    return {
      ...stateAt(node, this.#host.frame(), store.scene.interpolation),
      ...overlay.overlayOf(node.id),
    };
  }
}
