// Global keyboard shortcuts. Widgets that use a key themselves (the tree's
// arrows, the keyframe list's Delete, a slider's arrows, a text field's
// everything) either call preventDefault — which we respect — or are
// recognised from the event target below. Modal dialogs and open menus own
// the keyboard while they are up.

import { isTextEntry } from '../kit/index.ts';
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

function within(target: EventTarget | null, selector: string): boolean {
  return target instanceof Element && target.closest(selector) !== null;
}

/** Installs the shortcuts on `window`; returns the uninstaller. */
export function installShortcuts(app: AppCommands, scopes: ShortcutScopes): () => void {
  const { editor } = app;

  const inDeleteScope = (target: EventTarget | null): boolean => {
    if (target === document.body || target === document.documentElement || target === null)
      return true;
    return target instanceof Node && scopes.deleteScopes.some((el) => el.contains(target));
  };

  const onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing) return;
    if (document.querySelector('dialog[open]') !== null) return;
    const target = e.target;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    const mod = e.ctrlKey || e.metaKey;

    if (mod && e.altKey && !e.shiftKey && e.code === 'KeyQ') {
      // Ctrl+Alt+Q: Four views (Blender's quad view); by code, as Alt changes e.key on some layouts.
      e.preventDefault();
      if (!e.repeat) app.toggleFourViews();
      return;
    }

    if (mod && !e.altKey) {
      let run: (() => void) | null = null;
      switch (key) {
        case 's':
          run = e.shiftKey ? () => void app.files.saveAs() : () => app.files.save();
          break;
        case 'o':
          run = () => app.files.chooseFile();
          break;
        case 'z':
          run = e.shiftKey ? () => app.redo() : () => app.undo();
          break;
        case 'y':
          run = () => app.redo();
          break;
        case 'd':
          run = () => app.duplicateSelected();
          break;
        case 'g':
          run = () => app.groupSelected();
          break;
      }
      if (run === null) return;
      if (isTextEntry(target)) {
        // Text fields keep their own undo and editing keys; Save and Open
        // still work (and never the browser's "Save page"), after the field
        // has committed its value by losing focus.
        if (key !== 's' && key !== 'o') return;
        (target as HTMLElement).blur();
      }
      e.preventDefault();
      if (!e.repeat || key === 'z' || key === 'y') run();
      return;
    }

    if (e.altKey || mod || isTextEntry(target)) return;

    switch (key) {
      case ' ':
        if (within(target, SPACE_OWNERS)) return;
        // preventDefault also stops a focused button from being pressed.
        e.preventDefault();
        if (!e.repeat) editor.togglePlay();
        return;
      case 'i':
        if (!e.repeat) editor.keyframeIt();
        break;
      case 'w':
        editor.setPrefs({ gizmoMode: 'translate' });
        break;
      case 'e':
        editor.setPrefs({ gizmoMode: 'rotate' });
        break;
      case 'r':
        editor.setPrefs({ gizmoMode: 'scale' });
        break;
      case 'f':
        app.view.frameSelection();
        break;
      case 'Home':
        if (within(target, ARROW_OWNERS)) return;
        app.view.frameAll();
        break;
      case 'F2':
        app.renameSelected();
        break;
      case 'Delete':
      case 'Backspace':
        if (!inDeleteScope(target)) return;
        app.deleteSelected();
        break;
      case 'ArrowLeft':
      case 'ArrowRight':
        if (within(target, ARROW_OWNERS)) return;
        app.stepFrame(key === 'ArrowLeft' ? -1 : 1);
        break;
      case 'ArrowUp':
      case 'ArrowDown':
        if (within(target, ARROW_OWNERS)) return;
        app.jumpToKeyframe(key === 'ArrowUp' ? -1 : 1);
        break;
      default:
        return;
    }
    e.preventDefault();
  };

  window.addEventListener('keydown', onKeyDown);
  return () => window.removeEventListener('keydown', onKeyDown);
}
