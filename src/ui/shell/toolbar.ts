// The viewport's floating toolbar: gizmo mode (Translate / Rotate / Scale,
// shortcuts W / E / R) and the transform space (Local / World). Both are
// preferences, so they go through editor.setPrefs and follow `prefs` events
// (the shortcuts and a restored session change them too).

import './toolbar.css';
import type { Editor, EditorPrefs, Unsubscribe } from '../../editor/index.ts';
import { h, type IconName, icon } from '../kit/index.ts';

type Mode = EditorPrefs['gizmoMode'];
type Space = EditorPrefs['gizmoSpace'];

const MODES: readonly { mode: Mode; label: string; key: string; icon: IconName }[] = [
  { mode: 'translate', label: 'Translate', key: 'W', icon: 'translate' },
  { mode: 'rotate', label: 'Rotate', key: 'E', icon: 'rotate' },
  { mode: 'scale', label: 'Scale', key: 'R', icon: 'scale' },
];

const SPACES: readonly { space: Space; label: string; icon: IconName; hint: string }[] = [
  { space: 'local', label: 'Local', icon: 'local', hint: 'Gizmo axes follow the object' },
  { space: 'world', label: 'World', icon: 'world', hint: 'Gizmo axes follow the world' },
];

export class ViewportToolbar {
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #modeButtons = new Map<Mode, HTMLButtonElement>();
  readonly #spaceButtons = new Map<Space, HTMLButtonElement>();
  readonly #off: Unsubscribe;

  constructor(editor: Editor) {
    this.#editor = editor;
    this.dom = h('div', 'ke-toolbar', { role: 'toolbar', 'aria-label': 'Viewport tools' });
    const modes = h('div', 'ke-toolbar-group', { role: 'group', 'aria-label': 'Transform mode' });
    for (const m of MODES) {
      const b = this.#button(m.label, m.icon, `${m.label} (${m.key})`, m.key);
      b.addEventListener('click', () => {
        if (this.#editor.prefs.gizmoMode !== m.mode) this.#editor.setPrefs({ gizmoMode: m.mode });
      });
      this.#modeButtons.set(m.mode, b);
      modes.append(b);
    }
    const spaces = h('div', 'ke-toolbar-group', { role: 'group', 'aria-label': 'Transform space' });
    for (const s of SPACES) {
      const b = this.#button(s.label, s.icon, `${s.label} space: ${s.hint.toLowerCase()}`);
      b.classList.add('has-text');
      b.append(h('span', '', {}, [s.label]));
      b.addEventListener('click', () => {
        if (this.#editor.prefs.gizmoSpace !== s.space)
          this.#editor.setPrefs({ gizmoSpace: s.space });
      });
      this.#spaceButtons.set(s.space, b);
      spaces.append(b);
    }
    this.dom.append(modes, h('div', 'ke-toolbar-divider', { 'aria-hidden': 'true' }), spaces);
    this.dom.addEventListener('keydown', this.#onKeyDown);
    this.#off = editor.on('prefs', () => this.update());
    this.update();
  }

  update(): void {
    const { gizmoMode, gizmoSpace } = this.#editor.prefs;
    for (const [mode, b] of this.#modeButtons)
      b.setAttribute('aria-pressed', String(mode === gizmoMode));
    for (const [space, b] of this.#spaceButtons) {
      b.setAttribute('aria-pressed', String(space === gizmoSpace));
    }
  }

  /** Left / Right / Home / End move between the buttons (APG toolbar pattern). */
  readonly #onKeyDown = (e: KeyboardEvent): void => {
    const buttons = [...this.#modeButtons.values(), ...this.#spaceButtons.values()];
    const i = buttons.indexOf(e.target as HTMLButtonElement);
    if (i < 0) return;
    const n = buttons.length;
    const to =
      e.key === 'ArrowRight'
        ? (i + 1) % n
        : e.key === 'ArrowLeft'
          ? (i - 1 + n) % n
          : e.key === 'Home'
            ? 0
            : e.key === 'End'
              ? n - 1
              : -1;
    if (to < 0) return;
    e.preventDefault();
    buttons[to].focus();
  };

  dispose(): void {
    this.#off();
    this.dom.remove();
  }

  #button(label: string, iconName: IconName, title: string, key?: string): HTMLButtonElement {
    const b = h('button', 'ke-toolbar-button', {
      type: 'button',
      'aria-label': label,
      title,
      'aria-keyshortcuts': key,
    });
    b.append(icon(iconName, 16));
    // A click must not keep focus on the button: Space would then press it
    // again instead of playing, and Delete would miss the viewport.
    b.addEventListener('pointerdown', (e) => e.preventDefault());
    return b;
  }
}
