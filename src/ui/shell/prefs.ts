// Preferences (auto-key, loop, gizmo mode and space) persist in localStorage:
// saved across sessions but never part of undo. Stored values are checked
// field by field, so a stale or hand-edited entry can't break start-up.

import type { Editor, EditorPrefs, Unsubscribe } from '../../editor/index.ts';

export const PREFS_STORAGE_KEY = 'keyframe-editor.prefs';

const GIZMO_MODES: readonly EditorPrefs['gizmoMode'][] = ['translate', 'rotate', 'scale'];
const GIZMO_SPACES: readonly EditorPrefs['gizmoSpace'][] = ['local', 'world'];

/** The valid fields of a stored preferences value (anything else is dropped). */
export function parseStoredPrefs(text: string | null): Partial<EditorPrefs> {
  if (text === null) return {};
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    return {};
  }
  if (typeof raw !== 'object' || raw === null) return {};
  const r = raw as Record<string, unknown>;
  const prefs: Partial<EditorPrefs> = {};
  if (typeof r.autoKey === 'boolean') prefs.autoKey = r.autoKey;
  if (typeof r.loop === 'boolean') prefs.loop = r.loop;
  if (GIZMO_MODES.includes(r.gizmoMode as EditorPrefs['gizmoMode'])) {
    prefs.gizmoMode = r.gizmoMode as EditorPrefs['gizmoMode'];
  }
  if (GIZMO_SPACES.includes(r.gizmoSpace as EditorPrefs['gizmoSpace'])) {
    prefs.gizmoSpace = r.gizmoSpace as EditorPrefs['gizmoSpace'];
  }
  return prefs;
}

/** The preferences saved by an earlier session (only the valid fields); pass them to `new Editor({ prefs })`. */
export function loadStoredPrefs(storage: Storage = localStorage): Partial<EditorPrefs> {
  try {
    return parseStoredPrefs(storage.getItem(PREFS_STORAGE_KEY));
  } catch {
    // Storage can be unavailable (privacy modes): run with the defaults.
    return {};
  }
}

/** Saves the editor's preferences on every change; returns the unsubscribe. */
export function savePrefsOnChange(editor: Editor, storage: Storage = localStorage): Unsubscribe {
  return editor.on('prefs', ({ prefs }) => {
    try {
      storage.setItem(PREFS_STORAGE_KEY, JSON.stringify(prefs));
    } catch {
      // Full or unavailable storage: the preference still applies this session.
    }
  });
}
