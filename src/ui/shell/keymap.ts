// The global keyboard shortcuts, generated from the action table
// (actions.ts): key notation, labels for menus, and the one keydown handler
// on `window`. Widgets that use a key themselves (the tree's arrows, the
// keyframe list's Delete, a slider's arrows, a text field's everything)
// either call preventDefault — which is respected — or are recognised from
// the event target (KeyScope). Modal dialogs and open menus own the keyboard
// while they are up.

import { isTextEntry } from '../kit/index.ts';
import { APP_ACTIONS, type AppAction, type CommandAction, type KeyScope } from './actions.ts';
import type { AppCommands } from './app-commands.ts';

export interface ShortcutScopes {
  /** Where Delete / Backspace delete the selected nodes: the tree and the viewport (plus no focus at all). */
  deleteScopes: readonly HTMLElement[];
}

/** Controls that use arrow keys themselves (ARIA composite widgets and native inputs). */
const ARROW_OWNERS =
  'input, select, textarea, [contenteditable], [role="slider"], [role="spinbutton"], [role="listbox"], ' +
  '[role="tree"], [role="grid"], [role="menu"], [role="menubar"], [role="separator"], ' +
  '[role="radiogroup"], [role="tablist"], [role="toolbar"]';

/** Controls that Space activates (pressing Space there must not also play). */
const SPACE_OWNERS =
  'input, select, textarea, [contenteditable], [role="checkbox"], [role="switch"], [role="menu"], [role="menubar"]';

interface KeyChord {
  /** KeyboardEvent.key, lower-cased when it is one character. */
  key: string;
  mod: boolean;
  shift: boolean;
  alt: boolean;
}

/** Parses 'Mod+Shift+S', 'F2', 'Space', 'W' (see actions.ts). */
function parseKey(notation: string): KeyChord {
  const parts = notation.split('+');
  const last = parts[parts.length - 1];
  const key = last === 'Space' ? ' ' : last.length === 1 ? last.toLowerCase() : last;
  return {
    key,
    mod: parts.includes('Mod'),
    shift: parts.includes('Shift'),
    alt: parts.includes('Alt'),
  };
}

const chordId = (c: KeyChord): string =>
  `${c.mod ? 'M' : ''}${c.shift ? 'S' : ''}${c.alt ? 'A' : ''}+${c.key}`;

/** The key as a menu shows it: 'Ctrl+Shift+S', 'Del', 'F2'. */
export function keyLabel(notation: string): string {
  return notation.replace('Mod', 'Ctrl').replace(/^Delete$/, 'Del');
}

/** The key as aria-keyshortcuts says it: 'Control+Shift+S'. */
export function keyAria(notation: string): string {
  return notation.replace('Mod', 'Control');
}

/** Where the 'graph' scope's keys work: inside the graph editor (it marks its root so). */
const GRAPH_SCOPE = '[data-shortcut-scope="graph"]';

/**
 * The command actions by chord, checking that no chord is bound twice.
 * `graph`: only the actions of scope 'graph' (the graph editor's own keys,
 * which win over the app's while it has focus), else all the others.
 */
export function bindings(actions: readonly AppAction[], graph = false): Map<string, CommandAction> {
  const map = new Map<string, CommandAction>();
  for (const action of actions) {
    if (!('run' in action)) continue;
    if ((action.scope === 'graph') !== graph) continue;
    for (const notation of action.keys ?? []) {
      const id = chordId(parseKey(notation));
      const other = map.get(id);
      if (other !== undefined)
        throw new Error(`${notation} is bound to both ${other.id} and ${action.id}`);
      map.set(id, action);
    }
  }
  return map;
}

function within(target: EventTarget | null, selector: string): boolean {
  return target instanceof Element && target.closest(selector) !== null;
}

/** Installs the shortcuts of `actions` (default: the app's table) on `window`; returns the uninstaller. */
export function installShortcuts(
  app: AppCommands,
  scopes: ShortcutScopes,
  actions: readonly AppAction[] = APP_ACTIONS,
): () => void {
  const byChord = bindings(actions);
  const graphByChord = bindings(actions, true);

  const inDeleteScope = (target: EventTarget | null): boolean => {
    if (target === document.body || target === document.documentElement || target === null)
      return true;
    return target instanceof Node && scopes.deleteScopes.some((el) => el.contains(target));
  };
  const inScope = (scope: KeyScope, target: EventTarget | null): boolean => {
    switch (scope) {
      case 'app':
      case 'text-too':
        return true;
      case 'not-in-arrow-widget':
        return !within(target, ARROW_OWNERS);
      case 'not-in-space-widget':
        return !within(target, SPACE_OWNERS);
      case 'delete':
        return inDeleteScope(target);
      case 'graph':
        return within(target, GRAPH_SCOPE);
    }
  };

  const onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing) return;
    // Modal dialogs own the keyboard; a non-modal one (an export's progress panel) does not.
    if (document.querySelector('dialog:modal') !== null) return;
    const target = e.target;
    const chord: KeyChord = {
      key: e.key.length === 1 ? e.key.toLowerCase() : e.key,
      mod: e.ctrlKey || e.metaKey,
      shift: e.shiftKey,
      alt: e.altKey,
    };
    // Shift+key falls back to key when Shift+key itself is not bound; in the graph editor its own keys first.
    const find = (map: Map<string, CommandAction>) =>
      map.get(chordId(chord)) ??
      (chord.shift ? map.get(chordId({ ...chord, shift: false })) : undefined);
    const action = (within(target, GRAPH_SCOPE) ? find(graphByChord) : undefined) ?? find(byChord);
    if (action === undefined) return;
    const scope = action.scope ?? 'app';
    if (isTextEntry(target)) {
      // Text fields keep their own undo and editing keys; Save and Open
      // still work (and never the browser's "Save page"), after the field
      // has committed its value by losing focus.
      if (scope !== 'text-too' || !chord.mod) return;
      (target as HTMLElement).blur();
    } else if (!inScope(scope, target)) {
      return;
    }
    // preventDefault also stops a focused button from being pressed by Space.
    e.preventDefault();
    if (!e.repeat || action.repeat) action.run(app);
  };

  window.addEventListener('keydown', onKeyDown);
  return () => window.removeEventListener('keydown', onKeyDown);
}
