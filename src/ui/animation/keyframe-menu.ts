// Context menus of the animation panel: a keyframe's (keyframe list rows):
// "Go to frame" and "Remove keyframe" (disabled on frame 0, which always
// exists); the dope sheet's key menu uses openActionMenu too. A WAI-ARIA menu: focus moves into it, Up/Down/Home/End move,
// Enter/Space activate, Escape or a click elsewhere closes it and returns
// focus to where it came from. It lives on <body> only while open, so no
// ancestor's overflow can clip it.

import type { Editor } from '../../editor/index.ts';
import { h } from '../kit/index.ts';

export interface MenuAction {
  label: string;
  hint?: string;
  disabled: boolean;
  run(): void;
}

let closeOpenMenu: (() => void) | null = null;

/** Opens the menu for the keyframe at `frame` at viewport point (x, y); returns a function that closes it. */
export function openKeyframeMenu(
  editor: Editor,
  frame: number,
  x: number,
  y: number,
  returnFocus: HTMLElement | null,
): () => void {
  const actions: MenuAction[] = [
    { label: 'Go to frame', disabled: false, run: () => editor.goToFrame(frame) },
    {
      label: 'Remove keyframe',
      hint: 'Del',
      // Frame 0 carries every node's base state and can never be removed.
      disabled: frame === 0,
      run: () => editor.removeKeyframe(frame),
    },
  ];
  return openActionMenu(`Keyframe ${frame}`, actions, x, y, returnFocus);
}

/** Opens a menu named `label` with `actions` at viewport point (x, y); returns a function that closes it. */
export function openActionMenu(
  label: string,
  actions: readonly MenuAction[],
  x: number,
  y: number,
  returnFocus: HTMLElement | null,
): () => void {
  closeOpenMenu?.();
  const menu = h('div', 'ke-menu kf-menu', { role: 'menu', 'aria-label': label });
  const items = actions.map((action) => {
    const item = h(
      'div',
      'ke-menu-item',
      { role: 'menuitem', tabindex: '-1', 'aria-disabled': action.disabled ? 'true' : undefined },
      [
        h('span', 'ke-menu-check', { 'aria-hidden': 'true' }),
        h('span', '', {}, [action.label]),
        h('span', 'ke-menu-hint', { 'aria-hidden': 'true' }, [action.hint ?? '']),
        h('span', 'ke-menu-arrow', { 'aria-hidden': 'true' }),
      ],
    );
    item.addEventListener('click', (e) => {
      e.stopPropagation();
      activate(action);
    });
    item.addEventListener('pointermove', () => {
      if (document.activeElement !== item) item.focus();
    });
    return item;
  });
  menu.append(...items);

  const activate = (action: MenuAction): void => {
    if (action.disabled) return;
    close();
    action.run();
  };

  const focusAt = (index: number): void => {
    const n = items.length;
    items[((index % n) + n) % n].focus();
  };

  const onKey = (e: KeyboardEvent): void => {
    const index = items.indexOf(document.activeElement as HTMLDivElement);
    switch (e.key) {
      case 'ArrowDown':
        focusAt(index + 1);
        break;
      case 'ArrowUp':
        focusAt(index < 0 ? items.length - 1 : index - 1);
        break;
      case 'Home':
        focusAt(0);
        break;
      case 'End':
        focusAt(items.length - 1);
        break;
      case 'Enter':
      case ' ':
        if (index >= 0) activate(actions[index]);
        break;
      case 'Escape':
      case 'Tab':
        close();
        break;
      default:
        return;
    }
    // The menu owns the keyboard while open: no app shortcut may see these.
    e.preventDefault();
    e.stopPropagation();
  };
  menu.addEventListener('keydown', onKey);
  menu.addEventListener('contextmenu', (e) => e.preventDefault());

  const onOutside = (e: Event): void => {
    if (!menu.contains(e.target as Node)) close();
  };
  const onBlurWindow = (): void => close();

  let open = true;
  const close = (): void => {
    if (!open) return;
    open = false;
    document.removeEventListener('pointerdown', onOutside, true);
    window.removeEventListener('blur', onBlurWindow);
    window.removeEventListener('resize', onBlurWindow);
    const hadFocus = menu.contains(document.activeElement);
    menu.remove();
    if (closeOpenMenu === close) closeOpenMenu = null;
    if (hadFocus && returnFocus?.isConnected) returnFocus.focus({ preventScroll: true });
  };

  document.body.append(menu);
  // Keep the menu inside the viewport.
  const rect = menu.getBoundingClientRect();
  const left = Math.min(x, window.innerWidth - rect.width - 4);
  const top = y + rect.height > window.innerHeight - 4 ? y - rect.height : y;
  menu.style.left = `${Math.max(4, left)}px`;
  menu.style.top = `${Math.max(4, top)}px`;
  document.addEventListener('pointerdown', onOutside, true);
  window.addEventListener('blur', onBlurWindow);
  window.addEventListener('resize', onBlurWindow);
  const firstEnabled = actions.findIndex((a) => !a.disabled);
  focusAt(Math.max(0, firstEnabled));
  closeOpenMenu = close;
  return close;
}
