// Preference values: checked one by one, so a bad value (e.g. from an old
// localStorage entry) is reported and skipped without losing the good ones.

import type { EditorPrefs } from './types.ts';

const VALID: { [K in keyof EditorPrefs]: (value: unknown) => boolean } = {
  autoKey: (v) => typeof v === 'boolean',
  loop: (v) => typeof v === 'boolean',
  gizmoMode: (v) => v === 'translate' || v === 'rotate' || v === 'scale',
  gizmoSpace: (v) => v === 'local' || v === 'world',
};

/** `current` with the valid values of `patch`; `invalid` lists the rejected ones for a notice. */
export function patchPrefs(
  current: Readonly<EditorPrefs>,
  patch: Partial<EditorPrefs>,
): { prefs: Readonly<EditorPrefs>; changed: boolean; invalid: string[] } {
  const next: Record<string, unknown> = { ...current };
  const invalid: string[] = [];
  let changed = false;
  for (const key of Object.keys(VALID) as (keyof EditorPrefs)[]) {
    const value = patch[key];
    if (value === undefined) continue;
    if (!VALID[key](value)) {
      invalid.push(`Invalid preference ${key}: ${JSON.stringify(value)}`);
    } else if (value !== current[key]) {
      next[key] = value;
      changed = true;
    }
  }
  return {
    prefs: changed ? Object.freeze(next as unknown as EditorPrefs) : current,
    changed,
    invalid,
  };
}
