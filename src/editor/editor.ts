// The Editor: the one API the UI, the viewport, scripts and tests drive.
// It is a facade: it wires the parts next door and keeps the ephemeral state
// consistent after each document change. document.ts holds the scene and
// derived caches, history.ts the undo stacks, commands/* what each command
// edits, editing.ts the original's editing rules, pose.ts pending edits, the
// drag preview and display sampling; selection.ts, playback.ts, files.ts,
// prefs.ts and events.ts the rest.
//
// Three kinds of state, kept apart: the document (changed only by commands,
// undoable), the preferences (saved by the UI, not undoable) and the
// ephemeral state (frame, playback, selection, pending edits, drag).

import {
  type Asset,
  type Channel,
  type CompiledScene,
  createScene,
  evaluateNode,
  exportLegacyScene,
  type Interpolation,
  type Key,
  type Lighting,
  type LightParams,
  type Material,
  type NodePose,
  type NodeState,
  type ReadonlyScene,
  type ReadonlySceneNode,
  type RotationMode,
  type Scene,
  type SceneNode,
  serializeScene,
  type Vec3,
} from '../scene/index.ts';
import { BatchRecorder, type ChangeOptions } from './batch.ts';
import { systemClock } from './clock.ts';
import * as curves from './commands/curves.ts';
import { applyEdits, type Edit, mergeEdits, revertEdits, Transaction } from './commands/edits.ts';
import { setFpsKeepTiming } from './commands/key-commands.ts';
import { type KeyValueEdit, setKeyValues } from './commands/key-values.ts';
import { moveKeyframeTo, removeKeyframeAt } from './commands/keys.ts';
import * as nodes from './commands/nodes.ts';
import * as props from './commands/props.ts';
import { Refusal } from './commands/refusal.ts';
import type { CommandInfo } from './commands/types.ts';
import type { PrimitivePatch } from './commands/validate.ts';
import { DocumentStore } from './document.ts';
import { StateEditing } from './editing.ts';
import { Emitter } from './events.ts';
import {
  jsonFileName,
  type LoadedFile,
  loadSceneFile,
  sceneFileName,
  warningSummary,
} from './files.ts';
import { History } from './history.ts';
import type { KeyDrag, KeyDragMode } from './key-drag.ts';
import { KeyEditing } from './key-editing.ts';
import { isKeyRef, type KeyQuery, type KeyRef } from './key-refs.ts';
import { KeyTranslationEditing } from './key-translation.ts';
import { Playback } from './playback.ts';
import { DisplaySampler, overlayPose, PoseOverlay } from './pose.ts';
import { patchPrefs } from './prefs.ts';
import { PreviewBatch } from './preview-batch.ts';
import { Selection, type SelectMode } from './selection.ts';
import {
  type Clock,
  DEFAULT_PREFS,
  type EditorEvents,
  type EditorPrefs,
  type NewNodeKind,
  type NoticeLevel,
  type Unsubscribe,
} from './types.ts';

export interface EditorOptions {
  /** The initial document (the editor takes ownership and edits it in place). Default: an empty scene. */
  scene?: Scene;
  /** Default: performance.now + requestAnimationFrame. */
  clock?: Clock;
  /** Name of the file the initial scene came from (see sourceName). */
  fileName?: string;
  /** Initial preferences (e.g. restored by the UI from localStorage). */
  prefs?: Partial<EditorPrefs>;
  /** Undo steps kept (default 1000). */
  historyLimit?: number;
  /** The initial scene is not saved in any file (e.g. work restored from an autosave): dirty until saved. */
  unsaved?: boolean;
}

const SELECT_MODES = new Set<SelectMode>(['replace', 'toggle', 'add']);

export class Editor {
  readonly #emitter = new Emitter();
  readonly #clock: Clock;
  readonly #store: DocumentStore;
  readonly #history: History<Edit[]>;
  readonly #selection = new Selection();
  readonly #holds: { reason: string }[] = [];
  readonly #overlay = new PoseOverlay();
  readonly #sampler: DisplaySampler;
  readonly #playback: Playback;
  readonly #editing: StateEditing;
  readonly #keys: KeyEditing;
  readonly #keyTranslation: KeyTranslationEditing;
  readonly #preview = new PreviewBatch();
  #prefs: Readonly<EditorPrefs>;
  #frame = 0;
  /** The file the document was opened from or last saved as; null for a new scene never saved. */
  /** The open batch (outermost level), or null. */
  #batch: BatchRecorder | null = null;
  /** The last `file` event's content, so it is only emitted on a change. */
  #lastFile: { name: string; dirty: boolean };

  constructor(options: EditorOptions = {}) {
    this.#clock = options.clock ?? systemClock();
    this.#store = new DocumentStore(options.scene ?? createScene());
    this.#history = new History<Edit[]>({ limit: options.historyLimit, merge: mergeEdits });
    this.#sampler = new DisplaySampler(this.#store, this.#overlay);
    this.#prefs = patchPrefs(DEFAULT_PREFS, options.prefs ?? {}).prefs;
    this.#store.sourceName = options.fileName ?? null;
    if (options.unsaved === true) this.#history.markUnsaved();
    this.#lastFile = { name: this.sourceName, dirty: this.dirty };
    this.#playback = new Playback(this.#clock, {
      fps: () => this.scene.fps,
      endFrame: () => this.scene.endFrame,
      loop: () => this.#prefs.loop,
      advance: (frame) => this.#setFrame(frame),
      finished: () => this.#emitter.emit('playback', { playing: false }),
    });
    this.#editing = new StateEditing({
      store: this.#store,
      overlay: this.#overlay,
      emitter: this.#emitter,
      frame: () => this.displayFrame,
      autoKey: () => this.#prefs.autoKey,
      stopPlayback: () => this.stop(),
      run: (build) => this.#run(build),
      report: (error) => this.#report(error),
    });
    this.#keys = new KeyEditing({
      store: this.#store,
      overlay: this.#overlay,
      emitter: this.#emitter,
      editing: this.#editing,
      frame: () => this.displayFrame,
      stopPlayback: () => this.stop(),
      run: (build) => this.#run(build),
      report: (error) => this.#report(error),
      warn: (message) => this.#notice('warning', message),
      holding: () => this.#batch !== null,
    });
    this.#keyTranslation = new KeyTranslationEditing({
      store: this.#store,
      stopPlayback: () => this.stop(),
      run: (build) => this.#run(build),
      changed: (reason) => this.#documentChanged(reason, {}),
      report: (error) => this.#report(error),
      refusedWhileHeld: () => this.#refusedWhileHeld(),
    });
  }

  on<K extends keyof EditorEvents>(type: K, handler: (e: EditorEvents[K]) => void): Unsubscribe {
    return this.#emitter.on(type, handler);
  }

  // ------------------------------------------------------------ document (read-only views)

  /** Deeply read-only: change the document only through commands (autosave relies on it). */
  get scene(): ReadonlyScene {
    return this.#store.scene;
  }

  get compiled(): CompiledScene {
    return this.#store.compiled;
  }

  node(id: string): ReadonlySceneNode | undefined {
    return this.#store.node(id);
  }

  parentOf(id: string): string | undefined {
    return this.#store.parentOf(id);
  }

  keyframes(): readonly number[] {
    return this.#store.keyframes();
  }

  // ------------------------------------------------------------ frame / display

  get frame(): number {
    return this.#frame;
  }

  get displayFrame(): number {
    return Math.min(Math.max(Math.round(this.#frame), 0), this.scene.endFrame);
  }

  goToFrame(frame: number): void {
    if (!Number.isFinite(frame)) {
      this.#notice('warning', `Frame must be a number, got ${frame}`);
      return;
    }
    this.stop();
    this.cancelDrag();
    this.#setFrame(Math.min(Math.max(Math.round(frame), 0), this.scene.endFrame));
  }

  isKeyframe(frame: number = this.#frame): boolean {
    return this.keyframes().includes(Math.round(frame));
  }

  poseOf(id: string): NodePose {
    const node = this.#store.node(id);
    if (node === undefined) throw new RangeError(`There is no node '${id}'`);
    return overlayPose(
      evaluateNode(node, this.#frame, this.scene.interpolation, this.#store.nodeTracks(node)),
      this.#overlay.overlayOf(id),
    );
  }

  sampleDisplay(out?: Float64Array): Float64Array {
    return this.#sampler.sample(this.#frame, this.scene.interpolation, out);
  }

  /** Lights' colour and intensity (compiled.lightIds order, 4 per light) incl. previews/pending. */
  sampleDisplayLights(out?: Float64Array): Float64Array {
    return this.#sampler.sampleLights(this.#frame, this.scene.interpolation, out);
  }

  get pendingIds(): readonly string[] {
    return this.#overlay.pendingIds;
  }

  // ------------------------------------------------------------ selection

  get selection(): readonly string[] {
    return this.#selection.ids;
  }

  select(ids: string | readonly string[] | null, mode: SelectMode = 'replace'): void {
    if (!SELECT_MODES.has(mode)) {
      this.#notice('warning', `Unknown selection mode '${mode}'`);
      return;
    }
    if (this.#selection.select(ids, mode, (id) => this.#store.has(id))) this.#emitSelection();
  }

  // ------------------------------------------------------------ editing node state (editing.ts)

  editState(id: string, state: Partial<NodeState>, label?: string): void {
    if (this.#refusedWhileHeld()) return;
    this.#editing.editState(id, state, label);
  }

  beginDrag(id: string, label: string): void {
    if (this.#refusedWhileHeld()) return;
    this.#editing.beginDrag(id, label);
  }

  previewDrag(state: Partial<NodeState>): void {
    this.#editing.previewDrag(state);
  }

  commitDrag(): void {
    this.#editing.commitDrag();
  }

  cancelDrag(): void {
    this.#editing.cancelDrag();
    this.#keyTranslation.cancel();
    this.cancelPreview();
  }

  /** The motion path's key handles (key-translation.ts): the translation of `nodeId`'s key at `frame`, in its
   *  parent's space; `preview` shows it live without an undo step, the final call makes one. */
  setKeyTranslation(
    nodeId: string,
    frame: number,
    translation: Vec3,
    options?: { preview?: boolean },
  ): void {
    this.#keyTranslation.set(nodeId, frame, translation, options?.preview === true);
  }

  // ------------------------------------------------------------ key values, previewed batches (graph editor)

  /** 'Edit N keys': single components of keys at any frame (rotation: the key's Euler angle, degrees). */
  setKeyValues(edits: readonly KeyValueEdit[]): void {
    this.stop();
    this.#run((tx) => setKeyValues(tx, edits));
  }

  /** Runs `fn`'s commands as a live preview (preview-batch.ts): the document shows them, no undo step yet;
   *  a later call replaces the preview; commitPreview() makes ONE step, cancelPreview() reverts. */
  previewBatch(label: string, fn: () => void): boolean {
    if (this.#batch !== null) {
      this.#notice('warning', 'A preview cannot start inside a batch');
      return false;
    }
    if (this.#refusedWhileHeld()) return false;
    this.stop();
    const reverted = this.#revertPreview();
    this.#preview.begin(this.keySelection);
    this.#preview.open = true;
    let ok: boolean;
    try {
      ok = this.batch(label, fn);
    } finally {
      this.#preview.open = false;
    }
    if (reverted !== null && this.#preview.held === null) {
      this.#documentChanged(`Cancel ${reverted.label}`, {});
    }
    return ok;
  }

  /** Makes the held preview ONE undo step with its label (nothing held: nothing happens); ends the gesture. */
  commitPreview(): void {
    if (this.#preview.open) return;
    const held = this.#preview.take(true);
    if (held === null) return;
    this.#history.push(held.label, [...held.edits], undefined, this.#clock.now());
    this.#documentChanged(held.label, {});
  }

  /** Reverts the held preview and the key selection it moved; ends the gesture. */
  cancelPreview(): void {
    if (this.#preview.open || !this.#preview.active) return;
    const reverted = this.#revertPreview();
    this.#preview.take(true);
    if (reverted !== null) this.#documentChanged(`Cancel ${reverted.label}`, {});
  }

  /** The label of the preview being shown, or null. */
  get previewing(): string | null {
    return this.#preview.held?.label ?? null;
  }

  /** Undoes the held preview's edits without telling anyone yet; puts back the gesture's first selection. */
  #revertPreview(): { label: string } | null {
    const held = this.#preview.take(false);
    if (held === null) return null;
    revertEdits(this.#store, held.edits);
    this.#keys.documentChanged();
    this.#keys.select(held.keySelection, 'replace');
    return held;
  }

  // ------------------------------------------------------------ keyframe commands

  keyframeIt(): void {
    this.#editing.keyframeIt();
  }

  removeKeyframe(frame: number): void {
    this.#run((tx) => removeKeyframeAt(tx, frame));
  }

  moveKeyframe(from: number, to: number): void {
    this.#run((tx) => moveKeyframeTo(tx, from, to));
  }

  // ------------------------------------------------------------ single keys (key-editing.ts)

  /** The selected keys (ephemeral; follows moved keys; refs to vanished keys are dropped). */
  get keySelection(): readonly KeyRef[] {
    return this.#keys.selection;
  }

  isKeySelected(nodeId: string, channel: Channel, frame: number): boolean {
    return this.#keys.isSelected(nodeId, channel, frame);
  }

  /** Every key matching the query (all keys without one), in document, channel, frame order. */
  keyRefs(query?: KeyQuery): KeyRef[] {
    return this.#keys.keyRefs(query);
  }

  selectKeys(refs: readonly KeyRef[], mode: SelectMode = 'replace'): void {
    this.#keys.select(refs, mode);
  }

  moveKeys(refs: readonly KeyRef[], deltaFrames: number): void {
    this.#keys.moveKeys(refs, deltaFrames);
  }

  scaleKeys(refs: readonly KeyRef[], factor: number, pivotFrame: number): void {
    this.#keys.scaleKeys(refs, factor, pivotFrame);
  }

  reverseKeys(refs: readonly KeyRef[]): void {
    this.#keys.reverseKeys(refs);
  }

  deleteKeys(refs: readonly KeyRef[]): void {
    this.#keys.deleteKeys(refs);
  }

  /** Copies the keys' values (not undoable); returns how many were copied. */
  copyKeys(refs: readonly KeyRef[]): number {
    return this.#keys.copyKeys(refs);
  }

  /** Keys in the key clipboard. */
  get keyClipboardSize(): number {
    return this.#keys.clipboardSize;
  }

  /** Pastes the copied keys with their relative timing, the earliest at `frame`; returns (and selects) them. */
  pasteKeys(frame: number, targetNodeIds?: readonly string[]): readonly KeyRef[] {
    return this.#keys.pasteKeys(frame, targetNodeIds);
  }

  /** "Key selected": keys the nodes' channels (all by default) at the current frame with their displayed state. */
  keyNodes(ids: readonly string[], channels?: readonly Channel[]): void {
    this.cancelDrag();
    this.#keys.keyNodes(ids, channels);
  }

  unkeyChannel(id: string, channel: Channel, frame: number): void {
    this.#keys.unkeyChannel(id, channel, frame);
  }

  /** "Scale time…": every key's frame and the end frame times `factor` (> 0), about frame 0. */
  scaleTime(factor: number): void {
    this.#keys.scaleTime(factor);
  }

  get keyDrag(): KeyDrag | null {
    return this.#keys.drag;
  }

  /** mode 'move' (default) | 'duplicate' (Shift+D) | 'scale' (about pivotFrame, default the current frame). */
  beginKeyDrag(
    refs: readonly KeyRef[],
    options?: { mode?: KeyDragMode; pivotFrame?: number },
  ): void {
    this.#keys.beginDrag(refs, options);
  }

  previewKeyDrag(deltaFrames: number): number {
    return this.#keys.previewDrag(deltaFrames);
  }

  previewKeyScale(factor: number): number {
    return this.#keys.previewScale(factor);
  }

  /** Where to draw a key that sits at `frame` while the key drag moves it (`frame` when no drag). */
  keyDragFrame(frame: number): number {
    return this.#keys.draggedFrame(frame);
  }

  commitKeyDrag(): void {
    this.#keys.commitDrag();
  }

  cancelKeyDrag(): void {
    this.#keys.cancelDrag();
  }

  // ------------------------------------------------------------ per-key curves (commands/curves.ts)

  /** The keys' interpolation, easing and / or handle type (the segment leaving each key): one undo step. */
  setKeyInterpolation(refs: readonly KeyRef[], patch: curves.KeyCurvePatch): void {
    this.#run((tx) => curves.setKeyInterpolation(tx, refs, patch));
  }

  /** How the node's rotation keys interpolate: as quaternions (default) or per Euler angle. */
  setRotationMode(nodeId: string, mode: RotationMode): void {
    this.#run((tx) => curves.setRotationMode(tx, nodeId, mode));
  }

  /**
   * One component's Bezier handles of one key. `preview`: shown at once without an undo step (a handle drag);
   * the next call without it makes ONE step from the state before the first preview (as setKeyTranslation).
   */
  setKeyHandles(
    ref: KeyRef,
    component: number,
    handles: curves.HandlePatch,
    options?: { preview?: boolean },
  ): void {
    if (!isKeyRef(ref)) {
      this.#notice('warning', `Not a key: ${JSON.stringify(ref)} (needs nodeId, channel, frame)`);
      return;
    }
    const build = (node: SceneNode, keys: readonly Key[]) =>
      curves.keyHandlesEdit(node, keys, ref, component, handles);
    this.#keyTranslation.edit(ref.nodeId, ref.frame, build, options?.preview === true);
  }

  // ------------------------------------------------------------ node commands

  addNode(kind: NewNodeKind, parentId?: string): string {
    const parent = parentId ?? this.#selection.primary ?? this.scene.root.id;
    const id = this.#run((tx) => nodes.addNodeUnder(tx, kind, parent))?.ids?.[0];
    if (id === undefined) return '';
    this.select(id);
    return id;
  }

  /**
   * Inserts a copy of a detached subtree (fresh ids given here) under `parentId` ?? root; selects it.
   * `assets`: files its 'model' meshes draw from, added to Scene.assets in the same undo step.
   */
  insertNodes(
    node: ReadonlySceneNode,
    parentId?: string,
    label = `Add ${node.name}`,
    assets?: Readonly<Record<string, Readonly<Asset>>>,
  ): string {
    const parent = parentId ?? this.scene.root.id;
    const id = this.#run((tx) => nodes.insertSubtree(tx, node, parent, label, assets))?.ids?.[0];
    if (id === undefined) return '';
    this.select(id);
    return id;
  }

  removeNodes(ids: readonly string[]): void {
    this.#run((tx) => nodes.removeNodes(tx, ids));
  }

  renameNode(id: string, name: string): void {
    this.#run((tx) => nodes.renameNode(tx, id, name));
  }

  moveNode(id: string, newParentId: string, index?: number): void {
    this.#run((tx) => nodes.reparentNode(tx, id, newParentId, index));
  }

  groupNodes(ids: readonly string[]): string {
    const id = this.#run((tx) => nodes.groupNodes(tx, ids))?.ids?.[0];
    if (id === undefined) return '';
    this.select(id);
    return id;
  }

  duplicateNodes(ids: readonly string[]): readonly string[] {
    const created = this.#run((tx) => nodes.duplicateNodes(tx, ids))?.ids ?? [];
    if (created.length > 0) this.select(created);
    return created;
  }

  /** A kind change starts from that kind's defaults; `{ kind: 'sphere' }` is enough. */
  setPrimitive(id: string, patch: PrimitivePatch): void {
    this.#run((tx) => props.setPrimitive(tx, id, patch));
  }

  setMaterial(id: string, material: Partial<Material>): void {
    this.#run((tx) => props.setMaterial(tx, id, material));
  }

  setLightParams(id: string, params: Partial<LightParams>): void {
    this.#run((tx) => props.setLightParams(tx, id, params));
  }

  setInterpolation(mode: Interpolation): void {
    this.#run((tx) => props.setInterpolation(tx, mode));
  }

  setLighting(mode: Lighting): void {
    this.#run((tx) => props.setLighting(tx, mode));
  }

  /** `keepTiming`: key frames and the end frame scale by new / old (the animation keeps its duration). */
  setFps(fps: number, options: { keepTiming?: boolean } = {}): void {
    if (options?.keepTiming !== true) {
      this.#run((tx) => props.setFps(tx, fps));
      return;
    }
    const ratio = fps / this.scene.fps;
    const before = this.undoDepth;
    const done = this.#run((tx) => setFpsKeepTiming(tx, fps));
    // The playhead stays at the same time too.
    if (done !== null && this.undoDepth !== before && !this.playing && !this.batching) {
      this.#setFrame(Math.min(Math.round(this.#frame * ratio), this.scene.endFrame));
    }
  }

  setEndFrame(frame: number): void {
    this.#run((tx) => props.setEndFrame(tx, frame));
  }

  setSceneName(name: string): void {
    this.#run((tx) => props.setSceneName(tx, name));
  }

  // ------------------------------------------------------------ batches (batch.ts)

  /**
   * Runs `fn` (which calls commands) as ONE undo step labelled `label`, with one
   * `document` and one `history` event at the end. A command refused inside it
   * gives its notice and the others go on; an exception thrown by `fn` reverts
   * everything this batch did, becomes an 'error' notice and makes it return
   * false. Nested batches fold into the outermost one (its label wins). A batch
   * that changed nothing adds no step and emits no document event.
   */
  batch(label: string, fn: () => void): boolean {
    if (typeof label !== 'string' || label.trim() === '') {
      this.#notice('warning', 'A batch needs a label (what Undo will say)');
      return false;
    }
    if (typeof fn !== 'function') {
      this.#notice('warning', `Batch '${label}' needs a function to run`);
      return false;
    }
    const outer = this.#batch;
    const batch = outer ?? new BatchRecorder();
    const mark = batch.mark();
    this.#batch = batch;
    let ok = true;
    try {
      fn();
    } catch (error) {
      ok = false;
      batch.revertTo(this.#store, mark);
      const reason = error instanceof Error ? error.message : String(error);
      this.#notice('error', `${label} failed and was undone: ${reason}`);
    }
    if (outer !== null) return ok;
    this.#batch = null;
    this.#finishBatch(label.trim(), batch);
    return ok;
  }

  /** Whether a batch is open (commands are being gathered into one undo step). */
  get batching(): boolean {
    return this.#batch !== null;
  }

  #finishBatch(label: string, batch: BatchRecorder): void {
    if (this.#preview.open && batch.edits.length > 0) {
      this.#preview.hold(label, batch.edits);
      this.#documentChanged(`Preview ${label}`, batch.options, batch.selectionChanged);
      return;
    }
    if (batch.edits.length > 0) {
      // No merge key: a batch is a gesture of its own, never folded into the previous step.
      this.#history.push(label, batch.edits, undefined, this.#clock.now());
      if (batch.options.markSaved) this.#history.markSaved();
      this.#documentChanged(label, batch.options, batch.selectionChanged);
      return;
    }
    // Nothing to record; a reverted exception may still have left selection on vanished ids.
    const pruned = batch.reverted && this.#selection.prune((id) => this.#store.has(id));
    if (pruned || batch.selectionChanged) this.#emitSelection();
    if (batch.reverted) this.#keys.documentChanged();
    else this.#keys.announce();
  }

  // ------------------------------------------------------------ history

  undo(): void {
    if (this.#refusedWhileHeld()) return;
    if (this.#refuseInBatch('Undo')) return;
    this.cancelDrag();
    const entry = this.#history.undo();
    if (entry === undefined) return;
    revertEdits(this.#store, entry.payload);
    this.#documentChanged(`Undo ${entry.label}`, { discardPending: true });
  }

  redo(): void {
    if (this.#refusedWhileHeld()) return;
    if (this.#refuseInBatch('Redo')) return;
    this.cancelDrag();
    const entry = this.#history.redo();
    if (entry === undefined) return;
    applyEdits(this.#store, entry.payload);
    this.#documentChanged(`Redo ${entry.label}`, { discardPending: true });
  }

  get undoLabel(): string | null {
    return this.#history.undoLabel;
  }

  get redoLabel(): string | null {
    return this.#history.redoLabel;
  }

  /** Steps that undo() can take. */
  get undoDepth(): number {
    return this.#history.undoDepth;
  }

  /** Steps that redo() can take. */
  get redoDepth(): number {
    return this.#history.redoDepth;
  }

  // ------------------------------------------------------------ files

  newScene(): void {
    this.#replaceDocument(createScene(), 'New scene', null);
  }

  openFile(name: string, text: string): void {
    // Throws SceneFormatError before anything changes.
    this.openLoaded(name, loadSceneFile(name, text));
  }

  /**
   * Replaces the document with a file already read by `loadSceneFile` (one
   * undoable step). Lets the UI read a file first and ask about unsaved
   * changes only when the file is good.
   */
  openLoaded(name: string, loaded: LoadedFile): void {
    // The name is part of the step: listeners see it with the new scene, and undo brings the old one back.
    this.#replaceDocument(structuredClone(loaded.scene), `Open ${name}`, name);
    const summary = warningSummary(name, loaded.warnings);
    if (summary !== null) this.#notice('warning', summary);
  }

  /**
   * Serializes the document and marks it saved under `fileName` (Save As), or
   * else under the file it came from (a legacy `.txt` becomes `.json`), or for
   * a scene never saved, under `<scene name>.json`.
   */
  save(fileName?: string): { fileName: string; text: string } {
    const text = serializeScene(this.scene);
    const name = jsonFileName(fileName ?? this.#store.sourceName ?? this.fileName);
    this.#store.sourceName = name;
    this.#history.markSaved();
    this.#emitFile();
    return { fileName: name, text };
  }

  /**
   * The document in the CS 4621 modeler's format (`<scene name>.txt`), for the
   * course's Java program. Not a save (dirty stays). One notice: what the
   * format could not express, or that nothing was lost.
   */
  exportLegacy(): { fileName: string; text: string; dropped: readonly string[] } {
    // The store's scene: exportLegacyScene reads only, but is not typed for a ReadonlyScene yet.
    const { text, dropped } = exportLegacyScene(this.#store.scene);
    const fileName = this.fileName.replace(/\.json$/, '.txt');
    if (dropped.length === 0) this.#notice('info', `Exported ${fileName} for the CS 4621 modeler`);
    else {
      this.#notice(
        'warning',
        `Exported ${fileName} for the CS 4621 modeler; its format could not hold everything: ${dropped.join('; ')}`,
      );
    }
    return { fileName, text, dropped };
  }

  get fileName(): string {
    return sceneFileName(this.scene.name);
  }

  /** The file last opened or saved (or given to the constructor); fileName for a new scene never saved. */
  get sourceName(): string {
    return this.#store.sourceName ?? this.fileName;
  }

  get dirty(): boolean {
    return this.#history.dirty;
  }

  #replaceDocument(scene: Scene, label: string, sourceName: string | null): void {
    this.stop();
    this.cancelDrag();
    this.#run(
      (tx) => {
        tx.replaceDocument(scene, sourceName);
        return { label };
      },
      { discardPending: true, reset: true, markSaved: true },
    );
  }

  // ------------------------------------------------------------ playback

  get playing(): boolean {
    return this.#playback.playing;
  }

  play(): void {
    if (this.playing) return;
    this.cancelDrag();
    const start = this.displayFrame >= this.scene.endFrame ? 0 : this.#frame;
    this.#setFrame(start);
    // Playing discards pending edits even before the first frame moves.
    if (this.#overlay.clearPending().length > 0) {
      this.#emitter.emit('pending', { ids: this.pendingIds });
      this.#emitter.emit('pose', { ids: 'all' });
    }
    this.#playback.start(start);
    this.#emitter.emit('playback', { playing: true });
  }

  stop(): void {
    if (!this.playing) return;
    this.#playback.stop();
    this.#setFrame(this.displayFrame);
    this.#emitter.emit('playback', { playing: false });
  }

  togglePlay(): void {
    if (this.playing) this.stop();
    else this.play();
  }

  // ------------------------------------------------------------ preferences

  get prefs(): Readonly<EditorPrefs> {
    return this.#prefs;
  }

  setPrefs(patch: Partial<EditorPrefs>): void {
    const { prefs, changed, invalid } = patchPrefs(this.#prefs, patch ?? {});
    for (const message of invalid) this.#notice('warning', message);
    if (!changed) return;
    this.#prefs = prefs;
    this.#emitter.emit('prefs', { prefs });
  }

  // ------------------------------------------------------------ holding edits (e.g. during an export)

  /**
   * Until the returned release is called, every change to the document
   * (commands, state edits, drags, undo, redo, New, Open) is refused with a
   * warning notice naming `reason` ("Exporting video"); viewing, selecting,
   * scrubbing and playback go on. Holds nest; releasing twice is harmless.
   */
  holdEdits(reason: string): () => void {
    const hold = { reason };
    this.#holds.push(hold);
    return () => {
      const index = this.#holds.indexOf(hold);
      if (index >= 0) this.#holds.splice(index, 1);
    };
  }

  /** The reason of the latest hold on edits, or null when edits go through. */
  get editsHeld(): string | null {
    return this.#holds.at(-1)?.reason ?? null;
  }

  #refusedWhileHeld(): boolean {
    const reason = this.editsHeld;
    if (reason === null) return false;
    this.#notice('warning', `${reason}: document edits wait until it ends (or cancel it)`);
    return true;
  }

  dispose(): void {
    this.#playback.stop();
    this.#emitter.clear();
  }

  // ------------------------------------------------------------ internals

  /**
   * Runs a command builder in a transaction. A refusal (bad arguments) or any
   * error rolls back and becomes a notice; a builder that changed nothing
   * leaves no undo step. Returns the builder's info, or null if it failed.
   */
  #run(build: (tx: Transaction) => CommandInfo, options: ChangeOptions = {}): CommandInfo | null {
    if (this.#refusedWhileHeld()) return null;
    this.#keyTranslation.cancel();
    this.cancelPreview();
    const tx = new Transaction(this.#store);
    let info: CommandInfo;
    try {
      info = build(tx);
    } catch (error) {
      tx.rollback();
      this.#report(error);
      return null;
    }
    if (info.keys !== undefined || info.keyMoves !== undefined) this.#keys.commandDone(info);
    if (this.#batch !== null) {
      this.#batch.record(tx.edits, options);
    } else if (tx.edits.length > 0) {
      this.#history.push(info.label, tx.edits, info.mergeKey, this.#clock.now());
      if (options.markSaved) this.#history.markSaved();
      this.#documentChanged(info.label, options);
    }
    if (info.warning !== undefined) this.#notice('warning', info.warning);
    return info;
  }

  /** After the document changed: keep the ephemeral state consistent with it, then tell everyone. */
  #documentChanged(reason: string, options: ChangeOptions, selectionHeld = false): void {
    const exists = (id: string) => this.#store.has(id);
    const drag = this.#overlay.drag;
    if (drag !== null && !exists(drag.id)) this.#overlay.endDrag();
    const pendingBefore = this.pendingIds.length;
    if (options.discardPending) this.#overlay.clearPending();
    else this.#overlay.prunePending(exists);
    const selectionChanged =
      (options.reset
        ? this.#selection.select(null, 'replace', exists)
        : this.#selection.prune(exists)) || selectionHeld;
    const frame = options.reset ? 0 : Math.min(this.#frame, this.scene.endFrame);
    const frameChanged = frame !== this.#frame;
    this.#frame = frame;
    if (this.playing) this.#playback.rebase(frame);

    this.#emitter.emit('document', { reason, keysOnly: this.#store.takeKeysOnly() });
    if (selectionChanged) this.#emitSelection();
    this.#keys.documentChanged();
    if (this.pendingIds.length !== pendingBefore) {
      this.#emitter.emit('pending', { ids: this.pendingIds });
    }
    if (frameChanged) this.#emitter.emit('frame', { frame });
    this.#emitter.emit('history', { undoLabel: this.undoLabel, redoLabel: this.redoLabel });
    this.#emitFile();
  }

  /** Moves the current frame; a move to another frame discards pending edits (the original's rule). */
  #setFrame(frame: number): void {
    if (frame === this.#frame) return;
    this.#frame = frame;
    const discarded = this.#overlay.clearPending();
    this.#emitter.emit('frame', { frame });
    if (discarded.length > 0) this.#emitter.emit('pending', { ids: this.pendingIds });
    this.#emitter.emit('pose', { ids: 'all' });
  }

  #emitSelection(): void {
    // Inside a batch the UI has not seen the new document yet: say it once, at the end.
    if (this.#batch !== null) {
      this.#batch.selectionChanged = true;
      return;
    }
    this.#emitter.emit('selection', { ids: this.#selection.ids });
  }

  #emitFile(): void {
    const file = { name: this.sourceName, dirty: this.dirty };
    if (file.name === this.#lastFile.name && file.dirty === this.#lastFile.dirty) return;
    this.#lastFile = file;
    this.#emitter.emit('file', file);
  }

  #refuseInBatch(what: string): boolean {
    if (this.#batch === null) return false;
    this.#notice('warning', `${what} is not possible inside a batch`);
    return true;
  }

  #notice(level: NoticeLevel, message: string): void {
    this.#emitter.emit('notice', { level, message });
  }

  #report(error: unknown): void {
    if (error instanceof Refusal) this.#notice('warning', error.message);
    else this.#notice('error', error instanceof Error ? error.message : String(error));
  }
}
