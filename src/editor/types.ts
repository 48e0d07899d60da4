// The editor core's public types: the event map, preferences and the injected clock.

import type { LightKind, PrimitiveKind } from '../scene/index.ts';
import type { KeyDrag } from './key-drag.ts';
import type { KeyRef } from './key-refs.ts';

/** Preferences: saved by the UI (e.g. in localStorage) but never part of undo. */
export interface EditorPrefs {
  /** Off a keyframe, an edit keys the node at once instead of staying pending. */
  autoKey: boolean;
  /** Playback wraps from endFrame back to 0 instead of stopping. */
  loop: boolean;
  gizmoMode: 'translate' | 'rotate' | 'scale';
  gizmoSpace: 'local' | 'world';
}

export const DEFAULT_PREFS: Readonly<EditorPrefs> = Object.freeze({
  autoKey: false,
  loop: false,
  gizmoMode: 'translate',
  gizmoSpace: 'local',
});

export type NoticeLevel = 'info' | 'warning' | 'error';

export interface EditorEvents {
  /**
   * The document changed (any command, undo, redo, open, new). `reason` is the
   * command label. `keysOnly`: nothing but key lists changed (no node added,
   * removed, moved or otherwise edited, no scene setting): panels that show
   * the tree or node fields have nothing to rebuild.
   */
  document: { reason: string; keysOnly: boolean };
  /** Selection changed. */
  selection: { ids: readonly string[] };
  /** The current frame changed (scrub, playback tick, goTo). */
  frame: { frame: number };
  /** Playback started/stopped. */
  playback: { playing: boolean };
  /** Undo/redo availability or labels changed. */
  history: { undoLabel: string | null; redoLabel: string | null };
  /** The displayed pose of some nodes changed without a document change (pending edit, drag preview, frame change). */
  pose: { ids: readonly string[] | 'all' };
  /** Pending (unkeyed) edits appeared or were discarded. */
  pending: { ids: readonly string[] };
  /** File name / dirty state changed. */
  file: { name: string; dirty: boolean };
  /** Preferences changed (autoKey, loop, gizmo). */
  prefs: { prefs: EditorPrefs };
  /** The key selection changed (ephemeral; also when a command or undo dropped or moved selected keys). */
  keySelection: { refs: readonly KeyRef[] };
  /** A key drag began, moved to another whole-frame offset, or ended (`drag` null: committed or cancelled). */
  keyDrag: { drag: KeyDrag | null };
  /** A non-fatal message for the user (e.g. "Frame 0 cannot be removed", import warnings). */
  notice: { level: NoticeLevel; message: string };
}

export type Unsubscribe = () => void;

/** Time source and frame scheduler; the browser passes performance.now + requestAnimationFrame. */
export interface Clock {
  /** Milliseconds, monotonic. */
  now(): number;
  requestFrame(cb: () => void): number;
  cancelFrame(handle: number): void;
}

/** What Editor.addNode creates. */
export type NewNodeKind =
  | { type: 'group' }
  | { type: 'mesh'; primitive: PrimitiveKind }
  | { type: 'light'; light: LightKind };
