// The dope sheet's row headers: a DOM column (a treegrid "Dope sheet rows",
// one row with one rowheader per dope-sheet row) over the track's header
// column, so each row's name sits in the same 22 px band as its diamonds. It
// is the rows' vertical scroll container: the track draws its rows at this
// column's scrollTop. Virtualised (kit/virtual-rows.ts): 1000 node rows cost
// a few dozen elements.
//
// Pointer: click a header selects its node (Ctrl / Shift: toggle), the
// triangle expands or collapses it. Keyboard (treegrid): Up / Down / Home /
// End move, Right expands (or goes to the first channel), Left collapses (or
// goes to the node row), Enter / Space selects the node.

import { h, hasCommandModifier, icon, ROW_HEIGHT_PX, VirtualRows } from '../../kit/index.ts';
import type { DopeRow } from './rows.ts';

/** Indentation per tree level, CSS px. */
const INDENT_PX = 8;

export interface HeaderActions {
  /** The header of `row` was clicked or activated (select its node). */
  activate(row: DopeRow, e: MouseEvent | KeyboardEvent): void;
  setExpanded(row: DopeRow, expanded: boolean): void;
  /** Double-click: select every key on the row. */
  selectRowKeys(row: DopeRow): void;
  /** The rows scrolled (repaint the track). */
  scrolled(): void;
}

export class RowHeaders {
  /** The scroll container (role="treegrid"). */
  readonly dom: HTMLElement;
  readonly #spacer: HTMLElement;
  readonly #list: VirtualRows<string>;
  readonly #actions: HeaderActions;
  readonly #resizeObserver: ResizeObserver;
  #rows: readonly DopeRow[] = [];
  /** See the scrollTop getter. */
  #scrollTop = 0;
  /** The scroll container's height at the last resize, CSS px. */
  #viewHeight = 0;
  #indexOf = new Map<string, number>();
  #selectedNodes: ReadonlySet<string> = new Set();
  /** The row with tabindex 0 (roving tabindex). */
  #focusKey: string | null = null;

  constructor(actions: HeaderActions) {
    this.#actions = actions;
    this.dom = h('div', 'ds-headers', {
      role: 'treegrid',
      'aria-label': 'Dope sheet rows',
      'aria-multiselectable': 'true',
      'aria-readonly': 'true',
    });
    this.#spacer = h('div', 'ds-spacer');
    this.dom.append(this.#spacer);
    // Before VirtualRows' own listener: it changes the DOM, and a read after that would lay the page out.
    this.dom.addEventListener(
      'scroll',
      () => {
        this.#scrollTop = this.dom.scrollTop;
        this.#actions.scrolled();
      },
      { passive: true },
    );
    this.#resizeObserver = new ResizeObserver(() => {
      this.#viewHeight = this.dom.clientHeight;
    });
    this.#resizeObserver.observe(this.dom);
    this.#list = new VirtualRows(this.dom, this.#spacer, {
      count: () => this.#rows.length,
      key: (i) => this.#rows[i].key,
      create: () => createHeader(),
      // A header is the same for every row until #update writes it: nothing to re-key.
      recycle: () => {},
      update: (el, i) => this.#update(el, this.#rows[i]),
      pinned: () => [this.#focusKey === null ? undefined : this.#indexOf.get(this.#focusKey)],
    });
    this.dom.addEventListener('pointerdown', this.#onPointerDown);
    this.dom.addEventListener('dblclick', this.#onDoubleClick);
    this.dom.addEventListener('keydown', this.#onKeyDown);
    this.dom.addEventListener('focusin', (e) => {
      const key = (e.target as HTMLElement).closest<HTMLElement>('.ds-row')?.dataset.key;
      if (key !== undefined) this.#focusKey = key;
    });
  }

  dispose(): void {
    this.#resizeObserver.disconnect();
    this.#list.dispose();
  }

  /** Shows `rows`; `selectedNodes` are drawn as selected. */
  setRows(rows: readonly DopeRow[], selectedNodes: ReadonlySet<string>): void {
    this.#rows = rows;
    this.#selectedNodes = selectedNodes;
    this.#indexOf = new Map(rows.map((row, i) => [row.key, i]));
    if (this.#focusKey !== null && !this.#indexOf.has(this.#focusKey)) this.#focusKey = null;
    this.#list.setCount();
    this.#render();
  }

  /** Marks `selectedNodes` as selected on the rows as they are. */
  setSelectedNodes(selectedNodes: ReadonlySet<string>): void {
    this.#selectedNodes = selectedNodes;
    this.#render();
  }

  /**
   * Vertical scroll of the rows, CSS px, as last seen in a scroll event or
   * set by scrollBy: the track reads it in every paint, and reading the
   * element's would make the browser lay the page out first.
   */
  get scrollTop(): number {
    return this.#scrollTop;
  }

  /** Scrolls the rows by `dy` CSS px; false when they all fit (nothing to scroll: the wheel zooms instead). */
  scrollBy(dy: number): boolean {
    // The spacer is rows × ROW_HEIGHT_PX tall (VirtualRows.setCount); no layout read needed.
    const max = this.#rows.length * ROW_HEIGHT_PX - this.#viewHeight;
    if (max <= 0) return false;
    const next = Math.min(max, Math.max(0, this.#scrollTop + dy));
    if (next !== this.#scrollTop) {
      this.dom.scrollTop = next;
      this.#scrollTop = next;
    }
    return true;
  }

  /** Puts keyboard focus on the row with `key` (scrolled into view). */
  focusRow(key: string): void {
    const index = this.#indexOf.get(key);
    if (index === undefined) return;
    this.#focusKey = key;
    this.#render(index);
    this.#list.element(key)?.querySelector<HTMLElement>('[role="rowheader"]')?.focus();
  }

  #render(reveal?: number): void {
    this.#list.render(reveal);
  }

  #update(el: HTMLElement, row: DopeRow): void {
    const head = el.firstElementChild as HTMLElement;
    const [, name] = head.children as unknown as HTMLElement[];
    el.dataset.key = row.key;
    el.dataset.kind = row.kind;
    setAttr(el, 'aria-level', String(row.level + 1));
    setAttr(head, 'aria-label', row.name);
    setAttr(head, 'aria-expanded', row.expanded === null ? null : String(row.expanded));
    const selected = row.kind === 'node' && this.#selectedNodes.has(row.nodeId);
    setAttr(head, 'aria-selected', row.kind === 'summary' ? null : String(selected));
    head.tabIndex = row.key === (this.#focusKey ?? this.#rows[0]?.key) ? 0 : -1;
    el.style.setProperty('--indent', `${Math.max(0, row.level - 1) * INDENT_PX}px`);
    if (name.textContent !== row.label) name.textContent = row.label;
    head.title = row.name;
  }

  #rowOf(e: Event): DopeRow | undefined {
    const key = (e.target as HTMLElement).closest<HTMLElement>('.ds-row')?.dataset.key;
    const index = key === undefined ? undefined : this.#indexOf.get(key);
    return index === undefined ? undefined : this.#rows[index];
  }

  readonly #onPointerDown = (e: PointerEvent): void => {
    if (e.button !== 0) return;
    const row = this.#rowOf(e);
    if (row === undefined) return;
    this.#focusKey = row.key;
    if ((e.target as HTMLElement).closest('.ds-toggle') && row.expanded !== null) {
      e.preventDefault();
      this.#actions.setExpanded(row, !row.expanded);
      this.focusRow(row.key);
      return;
    }
    this.#actions.activate(row, e);
  };

  readonly #onDoubleClick = (e: MouseEvent): void => {
    const row = this.#rowOf(e);
    if (row === undefined || (e.target as HTMLElement).closest('.ds-toggle')) return;
    this.#actions.selectRowKeys(row);
  };

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    const row = this.#rowOf(e);
    if (row === undefined || e.altKey || hasCommandModifier(e)) return;
    const index = this.#indexOf.get(row.key)!;
    const go = (i: number) => {
      const next = this.#rows[Math.max(0, Math.min(this.#rows.length - 1, i))];
      if (next !== undefined) this.focusRow(next.key);
    };
    const page = Math.max(1, Math.floor(this.dom.clientHeight / ROW_HEIGHT_PX) - 1);
    switch (e.key) {
      case 'ArrowDown':
        go(index + 1);
        break;
      case 'ArrowUp':
        go(index - 1);
        break;
      case 'PageDown':
        go(index + page);
        break;
      case 'PageUp':
        go(index - page);
        break;
      case 'Home':
        go(0);
        break;
      case 'End':
        go(this.#rows.length - 1);
        break;
      case 'ArrowRight':
        if (row.expanded === false) this.#actions.setExpanded(row, true);
        else if (row.expanded === true) go(index + 1);
        break;
      case 'ArrowLeft':
        if (row.expanded === true) this.#actions.setExpanded(row, false);
        else if (row.kind === 'channel') this.focusRow(row.nodeId);
        break;
      case 'Enter':
      case ' ':
        this.#actions.activate(row, e);
        break;
      default:
        return;
    }
    // Handled here: the app's global shortcuts skip prevented events.
    e.preventDefault();
    e.stopPropagation();
  };
}

function createHeader(): HTMLElement {
  const toggle = h('span', 'ds-toggle', { 'aria-hidden': 'true' }, [icon('caret', 10)]);
  const head = h('div', 'ds-head', { role: 'rowheader', tabindex: -1 }, [
    toggle,
    h('span', 'ds-name'),
  ]);
  return h('div', 'ds-row', { role: 'row' }, [head]);
}

function setAttr(el: HTMLElement, name: string, value: string | null): void {
  if (value === null) {
    if (el.hasAttribute(name)) el.removeAttribute(name);
  } else if (el.getAttribute(name) !== value) {
    el.setAttribute(name, value);
  }
}
