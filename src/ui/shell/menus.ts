// The menu bar's menus, generated from the action table (actions.ts). Built
// fresh each time a menu opens (see MenuBar), so Undo/Redo labels and
// enabled states are always current.

import { APP_ACTIONS, type AppAction, actionLabel, MENU_ORDER } from './actions.ts';
import type { AppCommands } from './app-commands.ts';
import { keyAria, keyLabel } from './keymap.ts';
import type { MenuEntry, MenuSpec } from './menubar.ts';

const SEPARATOR: MenuEntry = { kind: 'separator' };

/** The menus of `actions` (default: the app's table), in MENU_ORDER. */
export function appMenus(
  app: AppCommands,
  actions: readonly AppAction[] = APP_ACTIONS,
): MenuSpec[] {
  return MENU_ORDER.flatMap((menu) => {
    const entries = actions.filter((a) => a.menu === menu);
    if (entries.length === 0) return [];
    return [{ label: menu, items: () => menuItems(app, entries) }];
  });
}

function menuItems(app: AppCommands, actions: readonly AppAction[]): MenuEntry[] {
  const items: MenuEntry[] = [];
  let group: string | undefined;
  for (const action of actions) {
    if (action.visible && !action.visible(app)) continue;
    if (items.length > 0 && action.group !== group) items.push(SEPARATOR);
    group = action.group;
    items.push(menuEntry(app, action));
  }
  return items;
}

function menuEntry(app: AppCommands, action: AppAction): MenuEntry {
  const label = actionLabel(action, app);
  const enabled = action.enabled?.(app);
  if ('submenu' in action) {
    return { kind: 'submenu', label, enabled, items: () => action.submenu(app) };
  }
  const run = () => action.run(app);
  const key = action.keys?.[0];
  if (action.checked) {
    const hint = key === undefined ? undefined : keyLabel(key);
    return { kind: 'check', label, checked: action.checked(app), enabled, hint, run };
  }
  return {
    kind: 'item',
    label,
    enabled,
    hint: key === undefined ? undefined : keyLabel(key),
    keys: key === undefined ? undefined : keyAria(key),
    run,
  };
}
