// One virtualised list for the panels' long lists (the outliner's tree rows,
// the keyframe list's options): rows of ROW_HEIGHT_PX each sit absolutely in
// a spacer as tall as the whole list, and only the rows in the scroll
// viewport (plus OVERSCAN above and below, plus pinned rows such as the
// focused or selected one) are in the DOM. So 1000 rows cost a few dozen
// elements, and scrolling only moves rows. The DOM order of the rendered rows
// follows the list order, which is what screen readers read.
//
//   const rows = new VirtualRows(scroller, spacer, {
//     count: () => items.length,
//     key: (i) => items[i].id,          // a row element is kept while its key is rendered
//     create: (i) => h('div', …),       // a new row element (positioned here)
//     update: (el, i) => …,             // brings a rendered row up to date, every render
//   });
//   rows.setCount();                    // after the list changed length (spacer height)
//   rows.render(selectedIndex);         // after the data changed; scrolls that row into view
//
// It renders by itself on scroll and when the viewport is resized; the owner
// renders when its data changes. render() never reads layout: the scroll
// position and the viewport height are remembered from the scroll events and
// the ResizeObserver, and a scroll to reveal a row is written in the next
// animation frame. So a keypress that changes the selection (and with it
// other panels' DOM) does not force the browser to lay the page out in the
// middle of the handler (issue 9 §4: ArrowDown in a 1000-node outliner).

import { ROW_HEIGHT_PX } from './metrics.ts';

/** Rows rendered above and below the viewport, so fast scrolling shows no gaps. */
const OVERSCAN = 8;
/** The viewport height assumed before the first layout (clientHeight 0): render a screenful anyway. */
const UNLAID_VIEW_HEIGHT_PX = 800;

export interface VirtualRowsSource<K> {
  /** How many rows the list has. */
  count(): number;
  /** The identity of row `index`: its element is kept (and updated) while the key stays rendered. */
  key(index: number): K;
  /** A new element for row `index`; VirtualRows positions it. */
  create(index: number): HTMLElement;
  /** Brings the rendered element of row `index` up to date (called for every rendered row on each render). */
  update?(el: HTMLElement, index: number): void;
  /** Rows to keep in the DOM even when scrolled out (the focused row, a row being renamed…). */
  pinned?(): readonly (number | undefined)[];
  /**
   * Given, a row that leaves gives its element to a row that comes, instead
   * of a new one: `recycle` re-keys it for row `index` (what `create` puts
   * on it for that row alone, such as an id), and `update` must then write
   * everything else. A row replaced in place (the dope sheet's node row when
   * the selection moves on) is then only updated: no new elements to style.
   */
  recycle?(el: HTMLElement, index: number): void;
}

export interface VirtualRowsOptions {
  /** Lists up to this many rows are rendered whole (no windowing). Default 0: always windowed. */
  renderAllUpTo?: number;
  /** Rendered rows go after this child of the spacer (e.g. an indicator that must stay first). */
  after?: Element;
}

export class VirtualRows<K> {
  readonly #viewport: HTMLElement;
  readonly #spacer: HTMLElement;
  readonly #source: VirtualRowsSource<K>;
  readonly #renderAllUpTo: number;
  readonly #after: Element | null;
  readonly #rendered = new Map<K, HTMLElement>();
  /** The translateY each rendered element was given, so an unmoved row is not written. */
  readonly #offsets = new Map<HTMLElement, number>();
  readonly #resizeObserver: ResizeObserver;
  /** The viewport's scroll position as last seen (scroll event) or set (reveal), CSS px. */
  #scrollTop = 0;
  /** The viewport's height at the last resize, CSS px; 0 before the first layout. */
  #viewHeight = 0;
  /** The animation frame that writes #scrollTop to the viewport, if one is pending. */
  #scrollHandle = 0;
  /** A row asked to be revealed before the viewport had a height: revealed at the first resize. */
  #pendingReveal: number | undefined;

  constructor(
    viewport: HTMLElement,
    spacer: HTMLElement,
    source: VirtualRowsSource<K>,
    options: VirtualRowsOptions = {},
  ) {
    this.#viewport = viewport;
    this.#spacer = spacer;
    this.#source = source;
    this.#renderAllUpTo = options.renderAllUpTo ?? 0;
    this.#after = options.after ?? null;
    viewport.addEventListener(
      'scroll',
      () => {
        if (this.#scrollHandle !== 0) return; // our own write is on its way
        const top = viewport.scrollTop;
        // Our own write arrives here in a later frame, when it is long rendered.
        if (top === this.#scrollTop) return;
        this.#scrollTop = top;
        this.render();
      },
      { passive: true },
    );
    this.#resizeObserver = new ResizeObserver(() => {
      this.#viewHeight = viewport.clientHeight;
      const reveal = this.#pendingReveal;
      this.#pendingReveal = undefined;
      this.render(reveal);
    });
    this.#resizeObserver.observe(viewport);
  }

  dispose(): void {
    this.#resizeObserver.disconnect();
    cancelAnimationFrame(this.#scrollHandle);
    this.#scrollHandle = 0;
  }

  /** The element of the row with `key`, if it is in the DOM. */
  element(key: K): HTMLElement | undefined {
    return this.#rendered.get(key);
  }

  /** The rendered rows by key. */
  get rendered(): ReadonlyMap<K, HTMLElement> {
    return this.#rendered;
  }

  /** Sizes the spacer for the current row count. */
  setCount(): void {
    this.#spacer.style.height = `${this.#source.count() * ROW_HEIGHT_PX}px`;
  }

  /** Rows one PageUp / PageDown moves: a viewport less one row, at least one. */
  pageRows(): number {
    return Math.max(1, Math.floor(this.#viewHeight / ROW_HEIGHT_PX) - 1);
  }

  /** The row under `y` CSS px from the top of the list (may be out of range). */
  indexAt(y: number): number {
    return Math.floor(y / ROW_HEIGHT_PX);
  }

  /** Removes every rendered row (their content is stale); the next render creates them again. */
  clear(): void {
    for (const el of this.#rendered.values()) el.remove();
    this.#rendered.clear();
    this.#offsets.clear();
  }

  /**
   * Puts the rows in view (and the pinned ones) in the DOM, creating,
   * updating and removing as needed; first scrolls row `reveal` into view
   * with the least movement, if given.
   */
  render(reveal?: number): void {
    const source = this.#source;
    const n = source.count();
    const height = this.#viewHeight || UNLAID_VIEW_HEIGHT_PX;
    if (reveal !== undefined && this.#viewHeight === 0) {
      // Not laid out yet: how far to scroll is unknown until the first resize.
      this.#pendingReveal = reveal;
    } else if (reveal !== undefined && reveal >= 0 && reveal < n) {
      const revealed = scrolledTo(this.#scrollTop, this.#viewHeight, reveal * ROW_HEIGHT_PX);
      if (revealed !== this.#scrollTop) this.#scrollTo(revealed);
    }
    const top = this.#scrollTop;
    let first = 0;
    let last = n - 1;
    if (n > this.#renderAllUpTo) {
      first = Math.max(0, Math.floor(top / ROW_HEIGHT_PX) - OVERSCAN);
      last = Math.min(n - 1, Math.ceil((top + height) / ROW_HEIGHT_PX) + OVERSCAN);
    }
    const wanted: number[] = [];
    for (const i of source.pinned?.() ?? []) {
      if (i !== undefined && i >= 0 && i < n && (i < first || i > last)) wanted.push(i);
    }
    const pinnedCount = wanted.length;
    for (let i = first; i <= last; i++) wanted.push(i);
    if (pinnedCount > 0) wanted.sort((a, b) => a - b);

    const active = document.activeElement;
    // The rows that leave: their elements go to rows that come (recycle) or out of the DOM.
    const wantedKeys = new Set<K>();
    for (const i of wanted) wantedKeys.add(source.key(i));
    const leaving = new Set<HTMLElement>();
    for (const [key, el] of this.#rendered) {
      if (wantedKeys.has(key)) continue;
      this.#rendered.delete(key);
      leaving.add(el);
    }
    // Not the focused one: it is removed, and focus leaves with it.
    const free =
      source.recycle === undefined ? [] : [...leaving].filter((el) => !el.contains(active));
    const keep = new Set<K>();
    let previous: Element | null = this.#after;
    for (const i of wanted) {
      const key = source.key(i);
      if (keep.has(key)) continue;
      keep.add(key);
      let el = this.#rendered.get(key);
      if (el === undefined) {
        el = free.pop();
        if (el === undefined) {
          el = source.create(i);
        } else {
          leaving.delete(el);
          source.recycle?.(el, i);
        }
        this.#rendered.set(key, el);
      }
      const offset = i * ROW_HEIGHT_PX;
      if (this.#offsets.get(el) !== offset) {
        this.#offsets.set(el, offset);
        el.style.transform = `translateY(${offset}px)`;
      }
      source.update?.(el, i);
      // Move an element only when it is out of place: a move drops its focus,
      // and the browser builds its boxes again. A leaving row in the way is
      // taken out first (one scrolled off the top would otherwise put every
      // row after it out of place); a recycled one comes back at its new row.
      let next = previous === null ? this.#spacer.firstElementChild : previous.nextElementSibling;
      while (next !== null && next !== el && leaving.has(next as HTMLElement)) {
        const after = next.nextElementSibling;
        next.remove();
        next = after;
      }
      if (next !== el) {
        if (previous === null) this.#spacer.prepend(el);
        else previous.after(el);
      }
      previous = el;
    }
    for (const el of leaving) {
      el.remove();
      this.#offsets.delete(el);
    }
    // Moving an element in the DOM drops its focus: give it back.
    if (active instanceof HTMLElement && active !== document.activeElement && active.isConnected) {
      active.focus({ preventScroll: true });
    }
  }

  /** Scrolls to `top` (CSS px): remembered now, written to the viewport in the next animation frame. */
  #scrollTo(top: number): void {
    const max = Math.max(0, this.#source.count() * ROW_HEIGHT_PX - this.#viewHeight);
    this.#scrollTop = Math.min(max, Math.max(0, top));
    if (this.#scrollHandle !== 0) return;
    this.#scrollHandle = requestAnimationFrame(() => {
      this.#scrollHandle = 0;
      if (this.#viewport.scrollTop !== this.#scrollTop) this.#viewport.scrollTop = this.#scrollTop;
    });
  }
}

/** The scroll position that shows a row at `rowTop` with the least movement. */
function scrolledTo(scrollTop: number, viewHeight: number, rowTop: number): number {
  if (rowTop < scrollTop) return rowTop;
  if (rowTop + ROW_HEIGHT_PX > scrollTop + viewHeight) return rowTop + ROW_HEIGHT_PX - viewHeight;
  return scrollTop;
}
