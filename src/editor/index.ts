// Public face of the headless editor core (src/editor): see CONTRACT.md.
export { ManualClock, systemClock } from './clock.ts';
export {
  EASING_NAMES,
  HANDLE_TYPE_NAMES,
  type HandlePatch,
  INTERPOLATION_NAMES,
  type KeyCurvePatch,
} from './commands/curves.ts';
export type { KeyValueEdit } from './commands/key-values.ts';
export type { PrimitivePatch } from './commands/validate.ts';
export { Editor, type EditorOptions } from './editor.ts';
export { type LoadedFile, loadSceneFile } from './files.ts';
export type { KeyDrag, KeyDragMode } from './key-drag.ts';
export { CHANNEL_NAMES, KEY_CHANNELS, type KeyQuery, type KeyRef, keyRefId } from './key-refs.ts';
export type { SelectMode } from './selection.ts';
export {
  type Clock,
  DEFAULT_PREFS,
  type EditorEvents,
  type EditorPrefs,
  type NewNodeKind,
  type NoticeLevel,
  type Unsubscribe,
} from './types.ts';
