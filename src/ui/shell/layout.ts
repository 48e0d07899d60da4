// The application frame: a CSS grid with the menu bar on top, the outliner
// on the left, the viewport in the middle, the inspector on the right and the
// animation panel along the bottom. The side panels and the bottom panel can
// be resized with splitters (pointer or arrow keys); their sizes persist.
//
// The layout knows nothing about the editor: it only offers empty slots that
// main.ts fills with widgets.

import './layout.css';
import { beginPointerDrag, h, icon } from '../kit/index.ts';

export const LAYOUT_STORAGE_KEY = 'keyframe-editor.layout';

/** Panel sizes in CSS pixels. */
interface PanelSizes {
  left: number;
  right: number;
  bottom: number;
}

const DEFAULT_SIZES: PanelSizes = { left: 232, right: 300, bottom: 210 };
const LIMITS: Record<keyof PanelSizes, [min: number, max: number]> = {
  left: [160, 480],
  right: [220, 560],
  bottom: [120, 520],
};
/** Arrow-key step for a focused splitter, px (Shift: 4×). */
const KEY_STEP = 16;
/** The viewport never gets narrower / lower than this, px. */
const MIN_VIEWPORT = 240;

function loadSizes(): PanelSizes {
  try {
    const raw = JSON.parse(localStorage.getItem(LAYOUT_STORAGE_KEY) ?? 'null') as unknown;
    if (typeof raw === 'object' && raw !== null) {
      const r = raw as Record<string, unknown>;
      const sizes = { ...DEFAULT_SIZES };
      for (const k of ['left', 'right', 'bottom'] as const) {
        if (typeof r[k] === 'number' && Number.isFinite(r[k])) sizes[k] = r[k] as number;
      }
      return sizes;
    }
  } catch {
    // Unreadable or unavailable storage: defaults.
  }
  return { ...DEFAULT_SIZES };
}

export class AppLayout {
  readonly dom: HTMLElement;
  /** Header slots: the brand, the menu bar, and a spot for the document title. */
  readonly menubar: HTMLElement;
  readonly title: HTMLElement;
  readonly outliner: HTMLElement;
  /** Positioned (relative): the viewport's canvas and floating toolbar go here. */
  readonly viewport: HTMLElement;
  readonly inspector: HTMLElement;
  readonly animation: HTMLElement;
  /** Overlays (alerts, drop target): fixed above everything. */
  readonly overlays: HTMLElement;
  readonly #sizes: PanelSizes;

  constructor() {
    this.#sizes = loadSizes();
    this.dom = h('div', 'ke-app');
    const brand = h('div', 'ke-brand', { 'aria-hidden': 'true' });
    brand.append(icon('logo', 12), h('span', '', {}, ['Keyframe']));
    this.menubar = h('nav', 'ke-slot-menubar', { 'aria-label': 'Menu' });
    this.title = h('div', 'ke-slot-title');
    const header = h('header', 'ke-header', {}, [brand, this.menubar, this.title]);
    this.outliner = h('div', 'ke-slot ke-slot-outliner');
    this.viewport = h('main', 'ke-slot ke-slot-viewport');
    this.inspector = h('div', 'ke-slot ke-slot-inspector');
    this.animation = h('div', 'ke-slot ke-slot-animation');
    this.overlays = h('div', 'ke-slot-overlays');
    this.outliner.append(this.#splitter('left', 'Resize outliner'));
    this.inspector.append(this.#splitter('right', 'Resize inspector'));
    this.animation.append(this.#splitter('bottom', 'Resize animation panel'));
    this.dom.append(
      header,
      this.outliner,
      this.viewport,
      this.inspector,
      this.animation,
      this.overlays,
    );
    this.#apply();
    window.addEventListener('resize', this.#onWindowResize);
  }

  /** Puts `widget` into a slot, replacing what was there (the splitter stays). */
  fill(slot: HTMLElement, widget: HTMLElement): void {
    for (const child of [...slot.children]) {
      if (!child.classList.contains('ke-splitter')) child.remove();
    }
    slot.prepend(widget);
  }

  dispose(): void {
    window.removeEventListener('resize', this.#onWindowResize);
    this.dom.remove();
  }

  readonly #onWindowResize = (): void => this.#apply();

  /** Clamps the sizes to their limits and to what the window leaves for the viewport, then sets the grid. */
  #apply(): void {
    const s = this.#sizes;
    for (const k of ['left', 'right', 'bottom'] as const) {
      s[k] = Math.round(Math.min(LIMITS[k][1], Math.max(LIMITS[k][0], s[k])));
    }
    const w = window.innerWidth;
    const hgt = window.innerHeight;
    const over = s.left + s.right + MIN_VIEWPORT - w;
    if (over > 0) {
      s.right = Math.max(LIMITS.right[0], s.right - over);
      s.left = Math.max(LIMITS.left[0], s.left - Math.max(0, s.left + s.right + MIN_VIEWPORT - w));
    }
    s.bottom = Math.max(LIMITS.bottom[0], Math.min(s.bottom, hgt - 30 - MIN_VIEWPORT));
    this.dom.style.setProperty('--left-w', `${s.left}px`);
    this.dom.style.setProperty('--right-w', `${s.right}px`);
    this.dom.style.setProperty('--bottom-h', `${s.bottom}px`);
    for (const sep of this.dom.querySelectorAll<HTMLElement>('.ke-splitter')) {
      const k = sep.dataset.panel as keyof PanelSizes;
      sep.setAttribute('aria-valuenow', String(s[k]));
    }
  }

  #save(): void {
    try {
      localStorage.setItem(LAYOUT_STORAGE_KEY, JSON.stringify(this.#sizes));
    } catch {
      // The size still applies this session.
    }
  }

  #splitter(panel: keyof PanelSizes, label: string): HTMLElement {
    const vertical = panel !== 'bottom';
    const sep = h('div', `ke-splitter ke-splitter-${panel}`, {
      role: 'separator',
      'aria-label': label,
      'aria-orientation': vertical ? 'vertical' : 'horizontal',
      'aria-valuemin': LIMITS[panel][0],
      'aria-valuemax': LIMITS[panel][1],
      tabindex: 0,
      'data-panel': panel,
    });
    // Growing direction: the left panel grows rightwards, the others towards the viewport.
    const sign = panel === 'left' ? 1 : -1;
    const resizeBy = (delta: number) => {
      this.#sizes[panel] += sign * delta;
      this.#apply();
    };
    sep.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      e.preventDefault();
      let last = vertical ? e.clientX : e.clientY;
      sep.classList.add('is-active');
      document.body.classList.add(vertical ? 'ke-resizing-x' : 'ke-resizing-y');
      beginPointerDrag(
        e,
        {
          onMove: (m) => {
            const now = vertical ? m.clientX : m.clientY;
            resizeBy(now - last);
            last = now;
          },
          onEnd: () => {
            sep.classList.remove('is-active');
            document.body.classList.remove('ke-resizing-x', 'ke-resizing-y');
            this.#save();
          },
        },
        { threshold: 'none', escapeCancels: false },
      );
    });
    sep.addEventListener('dblclick', () => {
      this.#sizes[panel] = DEFAULT_SIZES[panel];
      this.#apply();
      this.#save();
    });
    sep.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? KEY_STEP * 4 : KEY_STEP;
      const keys = vertical ? ['ArrowLeft', 'ArrowRight'] : ['ArrowUp', 'ArrowDown'];
      const i = keys.indexOf(e.key);
      if (i < 0) return;
      e.preventDefault();
      e.stopPropagation();
      resizeBy(i === 0 ? -step : step);
      this.#save();
    });
    return sep;
  }
}
