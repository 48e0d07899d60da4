// Help ▸ "Keyboard shortcuts" (and the ? key): every shortcut of the action
// table (actions.ts), grouped by menu, generated from the same entries the
// menus and the key handler use, so the list cannot drift from what the keys do.

import { buildDialog, h, showDialog } from '../kit/index.ts';
import { type AppAction, actionLabel, MENU_ORDER } from './actions.ts';
import type { AppCommands } from './app-commands.ts';
import { keyLabel } from './keymap.ts';

/** Keys spelled as on the keycaps. */
const KEY_NAMES: Record<string, string> = {
  ArrowLeft: '←',
  ArrowRight: '→',
  ArrowUp: '↑',
  ArrowDown: '↓',
  Space: 'Space',
  Escape: 'Esc',
  Backspace: '⌫',
};

/** 'Shift+ArrowLeft' → 'Shift+←', 'Mod+S' → 'Ctrl+S'. */
export function keyCaption(notation: string): string {
  return keyLabel(notation)
    .split('+')
    .map((part) => KEY_NAMES[part] ?? part)
    .join('+');
}

export interface ShortcutRow {
  group: string;
  label: string;
  keys: string[];
}

/** The rows of the list: each action with keys, under its menu's name ('General' for shortcut-only actions). */
export function shortcutRows(actions: readonly AppAction[], app: AppCommands): ShortcutRow[] {
  const rows: ShortcutRow[] = [];
  for (const action of actions) {
    if (!('run' in action) || action.keys === undefined || action.keys.length === 0) continue;
    if (action.visible !== undefined && !action.visible(app)) continue;
    rows.push({
      group: action.menu ?? 'General',
      label: actionLabel(action, app),
      keys: action.keys.map(keyCaption),
    });
  }
  const order = [...MENU_ORDER, 'General'];
  return rows.sort((a, b) => order.indexOf(a.group) - order.indexOf(b.group));
}

/** Opens the modal list of shortcuts. */
export function showShortcutsDialog(actions: readonly AppAction[], app: AppCommands): void {
  const { dialog, body, actions: buttons } = buildDialog('Keyboard shortcuts', undefined);
  dialog.classList.add('ke-shortcuts-dialog');
  const rows = shortcutRows(actions, app);
  for (const group of new Set(rows.map((r) => r.group))) {
    const headingId = `ke-shortcuts-${group.toLowerCase()}`;
    const table = h('table', 'ke-shortcuts-table', { 'aria-labelledby': headingId });
    for (const row of rows.filter((r) => r.group === group)) {
      const keys = h('td', 'ke-shortcuts-keys');
      row.keys.forEach((key, i) => {
        if (i > 0) keys.append(' or ');
        keys.append(h('kbd', '', {}, [key]));
      });
      table.append(h('tr', '', {}, [h('th', '', { scope: 'row' }, [row.label]), keys]));
    }
    body.append(h('h3', 'ke-shortcuts-group', { id: headingId }, [group]), table);
  }
  const close = h('button', 'primary', { type: 'button' }, ['Close']);
  close.addEventListener('click', () => dialog.close());
  buttons.append(close);
  showDialog(dialog, () => {});
  close.focus();
}
