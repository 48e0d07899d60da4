// A menu bar with drop-down menus and submenus, following the WAI-ARIA menubar
// pattern (https://www.w3.org/WAI/ARIA/apg/patterns/menubar/): Left/Right
// move along the bar, Down/Enter/Space open a menu, Up/Down/Home/End move in
// it, Right/Left open/close submenus, Escape closes one level, a printable
// key jumps to the next item starting with it. Click opens; hovering another
// top menu while one is open switches to it.
//
// Menu contents are functions evaluated each time a menu opens, so labels
// ("Undo Move UpperArm"), enabled and checked states are always current
// without the menu bar having to listen to anything.

import { h, icon } from '../kit/index.ts';

export type MenuEntry =
  | {
      kind: 'item';
      label: string;
      run: () => void;
      enabled?: boolean;
      /** Shown right-aligned, e.g. 'Ctrl+Z'. */
      hint?: string;
      /** aria-keyshortcuts, e.g. 'Control+Z'. */
      keys?: string;
    }
  | {
      kind: 'check';
      label: string;
      checked: boolean;
      run: () => void;
      enabled?: boolean;
      hint?: string;
    }
  | { kind: 'submenu'; label: string; items: () => MenuEntry[]; enabled?: boolean }
  | { kind: 'separator' };

export interface MenuSpec {
  label: string;
  items: () => MenuEntry[];
}

/** A popup menu (top-level or submenu) while it is open. */
interface OpenMenu {
  el: HTMLElement;
  items: HTMLElement[];
  entries: MenuEntry[];
  /** The submenu opened from one of this menu's items, if any. */
  child: OpenMenu | null;
  /** The item that opened this menu (a menubar button or a submenu item). */
  owner: HTMLElement;
}

let menuIds = 0;

export class MenuBar {
  readonly dom: HTMLElement;
  readonly #specs: readonly MenuSpec[];
  readonly #buttons: HTMLButtonElement[];
  #openIndex = -1;
  #open: OpenMenu | null = null;
  /** Focus to give back when a menu closes, so a shortcut-free round trip leaves focus where it was. */
  #returnFocus: HTMLElement | null = null;

  constructor(specs: readonly MenuSpec[]) {
    this.#specs = specs;
    this.dom = h('div', 'ke-menubar', { role: 'menubar', 'aria-label': 'Main menu' });
    this.#buttons = specs.map((spec, index) => {
      const button = h(
        'button',
        'ke-menubar-button',
        {
          type: 'button',
          role: 'menuitem',
          'aria-haspopup': 'menu',
          'aria-expanded': 'false',
          tabindex: index === 0 ? 0 : -1,
          id: `ke-menubar-${++menuIds}`,
        },
        [spec.label],
      );
      // A mouse press must not move focus: after a menu command, keys like
      // Delete should still go to the tree or viewport that had focus.
      button.addEventListener('pointerdown', (e) => {
        if (e.button === 0) e.preventDefault();
      });
      button.addEventListener('click', () => {
        if (this.#openIndex === index) this.close(true);
        else this.#openTop(index, 'none');
      });
      button.addEventListener('pointerenter', () => {
        if (this.#open !== null && this.#openIndex !== index) this.#openTop(index, 'none');
      });
      button.addEventListener('keydown', (e) => this.#onBarKey(e, index));
      return button;
    });
    this.dom.append(...this.#buttons);
  }

  /** Closes any open menu; `restoreFocus` gives focus back to where it was before it opened. */
  close(restoreFocus = false): void {
    if (this.#open === null) return;
    const button = this.#buttons[this.#openIndex];
    this.#closeFrom(this.#open);
    this.#open = null;
    this.#openIndex = -1;
    button.setAttribute('aria-expanded', 'false');
    button.classList.remove('is-open');
    document.removeEventListener('pointerdown', this.#onDocumentPointerDown, true);
    window.removeEventListener('blur', this.#onWindowBlur);
    window.removeEventListener('resize', this.#onWindowBlur);
    if (restoreFocus) {
      // null: the menu was opened from the keyboard on the bar itself.
      const target = this.#returnFocus;
      if (target === null || !target.isConnected) button.focus();
      else if (target === document.body) (document.activeElement as HTMLElement | null)?.blur();
      else target.focus();
    }
    this.#returnFocus = null;
  }

  get isOpen(): boolean {
    return this.#open !== null;
  }

  dispose(): void {
    this.close();
    this.dom.remove();
  }

  // ---- top level ----

  #openTop(index: number, focus: 'first' | 'last' | 'none'): void {
    const wasOpen = this.#open !== null;
    const active = document.activeElement instanceof HTMLElement ? document.activeElement : null;
    const returnFocus = wasOpen
      ? this.#returnFocus
      : active && !this.dom.contains(active)
        ? active
        : null;
    this.close();
    this.#returnFocus = returnFocus;
    const button = this.#buttons[index];
    this.#setRoving(index);
    button.setAttribute('aria-expanded', 'true');
    button.classList.add('is-open');
    const menu = this.#buildMenu(this.#specs[index].items(), button);
    this.#open = menu;
    this.#openIndex = index;
    const r = button.getBoundingClientRect();
    this.#place(menu.el, r.left, r.bottom + 2, null);
    // Opened by mouse: focus stays put until a key moves into the menu (the
    // popup listens); opened by keyboard: the first/last item takes focus.
    if (focus === 'none') menu.el.focus({ preventScroll: true });
    else this.#focusItem(menu, focus === 'first' ? 0 : -1);
    document.addEventListener('pointerdown', this.#onDocumentPointerDown, true);
    window.addEventListener('blur', this.#onWindowBlur);
    window.addEventListener('resize', this.#onWindowBlur);
  }

  #setRoving(index: number): void {
    this.#buttons.forEach((b, i) => {
      b.tabIndex = i === index ? 0 : -1;
    });
  }

  #onBarKey(e: KeyboardEvent, index: number): void {
    const n = this.#buttons.length;
    const move = (to: number) => {
      const next = (to + n) % n;
      if (this.#open !== null) this.#openTop(next, 'none');
      this.#setRoving(next);
      this.#buttons[next].focus();
    };
    switch (e.key) {
      case 'ArrowRight':
        move(index + 1);
        break;
      case 'ArrowLeft':
        move(index - 1);
        break;
      case 'Home':
        move(0);
        break;
      case 'End':
        move(n - 1);
        break;
      case 'ArrowDown':
      case 'Enter':
      case ' ':
        this.#openTop(index, 'first');
        break;
      case 'ArrowUp':
        this.#openTop(index, 'last');
        break;
      case 'Escape':
        if (this.#open === null) return;
        this.close(true);
        break;
      default:
        return;
    }
    e.preventDefault();
    e.stopPropagation();
  }

  // ---- popups ----

  #buildMenu(entries: MenuEntry[], owner: HTMLElement): OpenMenu {
    const el = h('div', 'ke-menu', { role: 'menu', 'aria-labelledby': owner.id, tabindex: -1 });
    const menu: OpenMenu = { el, items: [], entries: [], child: null, owner };
    for (const entry of entries) {
      if (entry.kind === 'separator') {
        el.append(h('div', 'ke-menu-separator', { role: 'separator' }));
        continue;
      }
      const enabled = entry.enabled ?? true;
      const item = h('div', 'ke-menu-item', {
        role: entry.kind === 'check' ? 'menuitemcheckbox' : 'menuitem',
        tabindex: -1,
        id: `ke-menuitem-${++menuIds}`,
        'aria-disabled': enabled ? undefined : 'true',
        'aria-checked': entry.kind === 'check' ? String(entry.checked) : undefined,
        'aria-haspopup': entry.kind === 'submenu' ? 'menu' : undefined,
        'aria-expanded': entry.kind === 'submenu' ? 'false' : undefined,
        'aria-keyshortcuts': entry.kind === 'item' ? entry.keys : undefined,
      });
      const check = h('span', 'ke-menu-check', { 'aria-hidden': 'true' });
      if (entry.kind === 'check' && entry.checked) check.append(icon('check', 12));
      const label = h('span', 'ke-menu-label', {}, [entry.label]);
      // Hints are decoration (aria-keyshortcuts carries them), so the item's
      // accessible name is exactly its label.
      const hint = h('span', 'ke-menu-hint', { 'aria-hidden': 'true' }, [
        entry.kind !== 'submenu' ? (entry.hint ?? '') : '',
      ]);
      const arrow = h('span', 'ke-menu-arrow', { 'aria-hidden': 'true' });
      if (entry.kind === 'submenu') arrow.append(icon('chevronRight', 12));
      item.append(check, label, hint, arrow);
      const index = menu.items.length;
      item.addEventListener('click', (e) => {
        e.stopPropagation();
        this.#activate(menu, index, 'click');
      });
      // Hover follows the pointer only when it really moves (pointermove, not
      // pointerenter): a menu opened from the keyboard under a resting mouse
      // must not have its focus taken by the item that appears under it.
      item.addEventListener('pointermove', () => {
        if (document.activeElement === item) return;
        item.focus();
        if (entry.kind === 'submenu' && enabled) this.#openSubmenu(menu, index, false);
        else this.#closeChild(menu);
      });
      menu.items.push(item);
      menu.entries.push(entry);
      el.append(item);
    }
    el.addEventListener('keydown', (e) => this.#onMenuKey(e, menu));
    this.dom.append(el);
    return menu;
  }

  /** Positions a popup at (x, y) inside the window; `flipX` is the left edge to flip to when it overflows right. */
  #place(el: HTMLElement, x: number, y: number, flipX: number | null): void {
    el.style.left = `${x}px`;
    el.style.top = `${y}px`;
    const r = el.getBoundingClientRect();
    const margin = 4;
    if (r.right > window.innerWidth - margin) {
      el.style.left = `${Math.max(margin, flipX !== null ? flipX - r.width : window.innerWidth - margin - r.width)}px`;
    }
    if (r.bottom > window.innerHeight - margin) {
      el.style.top = `${Math.max(margin, window.innerHeight - margin - r.height)}px`;
    }
  }

  /** Focuses item `index` (wrapping). Disabled items stay focusable (APG): keyboard users can discover them. */
  #focusItem(menu: OpenMenu, index: number): void {
    const n = menu.items.length;
    if (n > 0) menu.items[((index % n) + n) % n].focus();
  }

  #currentIndex(menu: OpenMenu): number {
    return menu.items.indexOf(document.activeElement as HTMLElement);
  }

  #onMenuKey(e: KeyboardEvent, menu: OpenMenu): void {
    // Keys belong to the innermost open menu; its parents ignore the bubbled event.
    if (e.target !== menu.el && !menu.items.includes(e.target as HTMLElement)) return;
    const i = this.#currentIndex(menu);
    const isTop = menu === this.#open;
    switch (e.key) {
      case 'ArrowDown':
        this.#focusItem(menu, i + 1);
        break;
      case 'ArrowUp':
        this.#focusItem(menu, i < 0 ? -1 : i - 1);
        break;
      case 'Home':
        this.#focusItem(menu, 0);
        break;
      case 'End':
        this.#focusItem(menu, -1);
        break;
      case 'Enter':
      case ' ':
        if (i >= 0) this.#activate(menu, i, 'key');
        break;
      case 'ArrowRight':
        if (i >= 0 && menu.entries[i].kind === 'submenu') this.#activate(menu, i, 'key');
        else this.#stepTop(1);
        break;
      case 'ArrowLeft':
        if (!isTop) this.#closeSubmenuOf(menu);
        else this.#stepTop(-1);
        break;
      case 'Escape':
        if (!isTop) this.#closeSubmenuOf(menu);
        else this.close(true);
        break;
      case 'Tab':
        this.close(false);
        return;
      default:
        if (e.key.length === 1 && !e.ctrlKey && !e.metaKey && !e.altKey) {
          this.#typeAhead(menu, i, e.key.toLowerCase());
          break;
        }
        return;
    }
    e.preventDefault();
    e.stopPropagation();
  }

  #typeAhead(menu: OpenMenu, from: number, char: string): void {
    const n = menu.items.length;
    for (let k = 1; k <= n; k++) {
      const j = (from + k) % n;
      const entry = menu.entries[j];
      if (entry.kind !== 'separator' && entry.label.toLowerCase().startsWith(char)) {
        menu.items[j].focus();
        return;
      }
    }
  }

  /** Left/Right at the edge of a menu: open the neighbouring top-level menu. */
  #stepTop(delta: number): void {
    const n = this.#buttons.length;
    this.#openTop((this.#openIndex + delta + n) % n, 'first');
  }

  #activate(menu: OpenMenu, index: number, via: 'click' | 'key'): void {
    const entry = menu.entries[index];
    if (entry.kind === 'separator' || entry.enabled === false) return;
    if (entry.kind === 'submenu') {
      this.#openSubmenu(menu, index, via === 'key');
      return;
    }
    // Close first (focus goes back where it was), then act: the action may
    // move focus itself (e.g. into a rename field or a dialog).
    this.close(true);
    entry.run();
  }

  #openSubmenu(menu: OpenMenu, index: number, focusFirst: boolean): void {
    const entry = menu.entries[index];
    if (entry.kind !== 'submenu') return;
    const owner = menu.items[index];
    if (menu.child?.owner === owner) {
      if (focusFirst) this.#focusItem(menu.child, 0);
      return;
    }
    this.#closeChild(menu);
    const child = this.#buildMenu(entry.items(), owner);
    menu.child = child;
    owner.setAttribute('aria-expanded', 'true');
    owner.classList.add('is-open');
    const r = owner.getBoundingClientRect();
    this.#place(child.el, r.right + 2, r.top - 5, r.left - 2);
    if (focusFirst) this.#focusItem(child, 0);
  }

  #closeChild(menu: OpenMenu): void {
    if (menu.child === null) return;
    this.#closeFrom(menu.child);
    menu.child = null;
  }

  #closeSubmenuOf(menu: OpenMenu): void {
    // `menu` is a submenu: find its parent, close it, focus the owner item.
    let parent = this.#open;
    while (parent !== null && parent.child !== menu) parent = parent.child;
    if (parent === null) return;
    this.#closeChild(parent);
    menu.owner.focus();
  }

  #closeFrom(menu: OpenMenu): void {
    if (menu.child !== null) this.#closeFrom(menu.child);
    menu.child = null;
    menu.owner.setAttribute('aria-expanded', 'false');
    menu.owner.classList.remove('is-open');
    menu.el.remove();
  }

  readonly #onDocumentPointerDown = (e: PointerEvent): void => {
    if (e.target instanceof Node && this.dom.contains(e.target)) return;
    this.close(false);
  };

  readonly #onWindowBlur = (): void => {
    this.close(false);
  };
}
