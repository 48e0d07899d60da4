// The shell's user-level commands, shared by the menus and the keyboard
// shortcuts so that both do exactly the same thing. Document changes go
// through the editor core; view operations through whatever the viewport
// offers (main.ts passes them in — ui never imports view).

import type { Editor, NewNodeKind } from '../../editor/index.ts';
import { type AnimationPanel, adjacentKeyframe } from '../animation/index.ts';
import type { ExportKind } from '../export/index.ts';
import type { Outliner } from '../outliner/index.ts';
import { APP_ACTIONS } from './actions.ts';
import type { SceneFiles } from './files.ts';
import type { GltfFiles } from './gltf-files.ts';
import { showShortcutsDialog } from './shortcuts-help.ts';

/** What the viewport offers the shell (wired in main.ts). Optional parts appear in the View menu only when present. */
export interface ViewControls {
  frameAll(): void;
  frameSelection(): void;
  cameraViews?: readonly { label: string; hint?: string; run(): void }[];
  grid?: { readonly visible: boolean; setVisible(visible: boolean): void };
  /** Four views (Top, Front, Right, Perspective) instead of the one free view. */
  fourViews?: { readonly on: boolean; set(on: boolean): void };
  /** The selected node's motion path with draggable key handles (Blender's motion paths). */
  motionPath?: {
    readonly on: boolean;
    set(on: boolean): void;
    /** 'scene': the whole timeline; a number N: N frames either side of the current frame. */
    readonly range: 'scene' | number;
    setRange(range: 'scene' | number): void;
  };
  /** Translucent copies of the selection at its previous and next keys. */
  onionSkin?: { readonly on: boolean; set(on: boolean): void };
}

export class AppCommands {
  readonly editor: Editor;
  readonly files: SceneFiles;
  readonly outliner: Outliner;
  readonly view: ViewControls;
  /** Opens an export dialog (File ▸ Export…; main.ts wires src/view's renderer in); the items appear only when given. */
  readonly exportFile: ((kind: ExportKind) => void) | undefined;
  /** File ▸ glTF export / import (main.ts wires src/gltf in); the items appear only when given. */
  readonly gltf: GltfFiles | undefined;
  /** The session's message log (View ▸ Messages; alerts.ts); the item appears only when given. */
  readonly messages: { showLog(): void } | undefined;
  /** The animation panel (the dope sheet / graph editor switch, Animation ▸ Graph editor); items appear only when given. */
  readonly animation: AnimationPanel | undefined;

  constructor(
    editor: Editor,
    files: SceneFiles,
    outliner: Outliner,
    view: ViewControls,
    exportFile?: (kind: ExportKind) => void,
    gltf?: GltfFiles,
    messages?: { showLog(): void },
    animation?: AnimationPanel,
  ) {
    this.editor = editor;
    this.files = files;
    this.outliner = outliner;
    this.view = view;
    this.exportFile = exportFile;
    this.gltf = gltf;
    this.messages = messages;
    this.animation = animation;
  }

  /** Ctrl+Tab: the dope sheet <-> the graph editor; the shown one gets the focus. */
  toggleGraphEditor(): void {
    const panel = this.animation;
    if (panel === undefined) return;
    panel.setTimelineMode(panel.timelineMode === 'graph' ? 'dope-sheet' : 'graph');
    if (panel.timelineMode === 'graph') panel.graphEditor.plot.focus({ preventScroll: true });
    else panel.timeline.dom.focus({ preventScroll: true });
  }

  /** The graph editor when it is shown. */
  graph(): AnimationPanel['graphEditor'] | undefined {
    const panel = this.animation;
    return panel?.timelineMode === 'graph' ? panel.graphEditor : undefined;
  }

  /** Help ▸ Keyboard shortcuts: the list generated from the action table. */
  showShortcuts(): void {
    showShortcutsDialog(APP_ACTIONS, this);
  }

  /** The selected nodes that editing commands act on (the root is never deleted, grouped or duplicated). */
  get editable(): readonly string[] {
    const root = this.editor.scene.root.id;
    return this.editor.selection.filter((id) => id !== root);
  }

  get hasEditableSelection(): boolean {
    return this.editable.length > 0;
  }

  add(kind: NewNodeKind): void {
    this.editor.addNode(kind);
  }

  /** "Key selected" (K): keys every channel of the selected nodes at the current frame, one step. */
  keySelected(): void {
    const ids = this.editable;
    if (ids.length > 0) this.editor.keyNodes(ids);
  }

  deleteSelected(): void {
    const ids = this.editable;
    if (ids.length > 0) this.editor.removeNodes(ids);
  }

  duplicateSelected(): void {
    const ids = this.editable;
    if (ids.length > 0) this.editor.duplicateNodes(ids);
  }

  groupSelected(): void {
    const ids = this.editable;
    if (ids.length > 0) this.editor.groupNodes(ids);
  }

  renameSelected(): void {
    const id = this.editable.at(-1);
    if (id !== undefined) this.outliner.startRename(id);
  }

  /** View ▸ Four views / Ctrl+Alt+Q, as Blender's quad view. */
  toggleFourViews(): void {
    const fourViews = this.view.fourViews;
    if (fourViews) fourViews.set(!fourViews.on);
  }

  undo(): void {
    if (this.editor.undoLabel !== null) this.editor.undo();
  }

  redo(): void {
    if (this.editor.redoLabel !== null) this.editor.redo();
  }

  /** Steps the current frame by `delta` (clamped by the core). */
  stepFrame(delta: number): void {
    this.editor.goToFrame(this.editor.displayFrame + delta);
  }

  /** Jumps to the previous (-1) or next (+1) keyframe, if there is one. */
  jumpToKeyframe(direction: -1 | 1): void {
    const target = adjacentKeyframe(this.editor.keyframes(), this.editor.displayFrame, direction);
    if (target !== undefined) this.editor.goToFrame(target);
  }

  /** Goes to frame 0 (start) or the end frame. */
  goToEnd(end: 'start' | 'end'): void {
    this.editor.goToFrame(end === 'start' ? 0 : this.editor.scene.endFrame);
  }
}
