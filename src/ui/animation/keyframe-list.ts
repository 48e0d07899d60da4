// The keyframe list (role="listbox", name "Keyframes"): one option "Frame N"
// per keyframe of the scene, sorted. Single selection that follows the
// current frame: an option is selected exactly when the current frame is that
// keyframe, so click = go to the frame, Up/Down = previous / next keyframe,
// Delete/Backspace = remove it (frame 0 is refused by the core with a
// notice), right-click or Shift+F10 = its context menu.
//
// Virtualised for long lists (kit/virtual-rows.ts): only the rows in view
// (plus a margin, plus the selected one, which aria-activedescendant points
// at) are in the DOM. Lists up to VIRTUALISE_ABOVE rows are rendered whole.

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import { formatTrimmed, h, VirtualRows } from '../kit/index.ts';
import { openKeyframeMenu } from './keyframe-menu.ts';
import { lowerBound } from './timeline-draw.ts';

const VIRTUALISE_ABOVE = 200;

export class KeyframeList {
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #list: HTMLElement;
  readonly #spacer: HTMLElement;
  readonly #count: HTMLElement;
  readonly #unsubscribes: Unsubscribe[] = [];
  /** The rendered options, keyed by frame. */
  readonly #rows: VirtualRows<number>;
  #frames: readonly number[] = [];
  #fps = 0;
  /** The selected keyframe (the current frame when it is a keyframe), else null. */
  #selected: number | null = null;
  #renderHandle = 0;
  /** A row index to scroll into view at the next render (the newly selected keyframe). */
  #scrollTarget: number | null = null;

  constructor(editor: Editor) {
    this.#editor = editor;
    this.#count = h('span', 'kfl-count');
    this.#spacer = h('div', 'kfl-spacer');
    this.#list = h(
      'div',
      'kfl-list',
      { role: 'listbox', tabindex: '0', 'aria-label': 'Keyframes' },
      [this.#spacer],
    );
    this.dom = h('div', 'kfl', {}, [
      h('div', 'kfl-header', { 'aria-hidden': 'true' }, [
        h('span', '', {}, ['Keyframes']),
        this.#count,
      ]),
      this.#list,
    ]);

    this.#rows = new VirtualRows(
      this.#list,
      this.#spacer,
      {
        count: () => this.#frames.length,
        key: (i) => this.#frames[i],
        create: (i) => this.#createRow(this.#frames[i], i),
        update: (el, i) => {
          const selected = this.#frames[i] === this.#selected;
          if ((el.getAttribute('aria-selected') === 'true') !== selected) {
            el.setAttribute('aria-selected', String(selected));
          }
        },
        pinned: () => [
          this.#selected === null ? undefined : lowerBound(this.#frames, this.#selected),
        ],
      },
      { renderAllUpTo: VIRTUALISE_ABOVE },
    );
    this.#list.addEventListener('click', this.#onClick);
    this.#list.addEventListener('contextmenu', this.#onContextMenu);
    this.#list.addEventListener('keydown', this.#onKeyDown);

    this.#unsubscribes.push(
      editor.on('document', () => this.update()),
      editor.on('frame', () => this.update()),
    );
    this.update();
  }

  /** Re-reads keyframes and the current frame; re-renders only what changed. */
  update(): void {
    const editor = this.#editor;
    const frames = editor.keyframes();
    const fps = editor.scene.fps;
    let rebuild = false;
    if (frames !== this.#frames || fps !== this.#fps) {
      // A different list (or timing): every row's text / position may differ.
      rebuild =
        frames.length !== this.#frames.length ||
        fps !== this.#fps ||
        !sameFrames(frames, this.#frames);
      this.#frames = frames;
      this.#fps = fps;
      this.#rows.setCount();
      const n = String(frames.length);
      if (this.#count.textContent !== n) this.#count.textContent = n;
    }
    const frame = editor.displayFrame;
    const i = lowerBound(frames, frame);
    const selected = frames[i] === frame ? frame : null;
    const selectionChanged = selected !== this.#selected;
    this.#selected = selected;
    if (rebuild) this.#rows.clear();
    if (selectionChanged && selected !== null) this.#scrollTarget = i;
    // Rendered in the next animation frame: during playback the frame changes
    // every tick, and reading the scroll position right after other widgets
    // wrote the DOM would force a layout each time.
    if (rebuild || selectionChanged) this.#requestRender();
  }

  dispose(): void {
    for (const off of this.#unsubscribes) off();
    this.#unsubscribes.length = 0;
    this.#rows.dispose();
    cancelAnimationFrame(this.#renderHandle);
    this.dom.remove();
  }

  #requestRender(): void {
    if (this.#renderHandle !== 0) return;
    this.#renderHandle = requestAnimationFrame(() => {
      this.#renderHandle = 0;
      this.#render();
    });
  }

  #render(): void {
    const reveal = this.#scrollTarget ?? undefined;
    this.#scrollTarget = null;
    this.#rows.render(reveal);
    const active = this.#selected === null ? null : optionId(this.#selected);
    if (active === null) this.#list.removeAttribute('aria-activedescendant');
    else if (this.#list.getAttribute('aria-activedescendant') !== active) {
      this.#list.setAttribute('aria-activedescendant', active);
    }
  }

  #createRow(frame: number, index: number): HTMLElement {
    const seconds = this.#fps > 0 ? `${formatTrimmed(frame / this.#fps, 2)} s` : '';
    const el = h(
      'div',
      'kfl-option',
      {
        role: 'option',
        id: optionId(frame),
        'aria-label': `Frame ${frame}`,
        'aria-selected': 'false',
        'aria-setsize': this.#frames.length,
        'aria-posinset': index + 1,
      },
      [
        h('span', 'kfl-diamond', { 'aria-hidden': 'true' }),
        h('span', 'kfl-frame', {}, [`Frame ${frame}`]),
        h('span', 'kfl-time', { 'aria-hidden': 'true' }, [seconds]),
      ],
    );
    el.dataset.frame = String(frame);
    return el;
  }

  #frameOf(target: EventTarget | null): number | undefined {
    const option = (target as HTMLElement | null)?.closest?.('.kfl-option') as HTMLElement | null;
    return option?.dataset.frame === undefined ? undefined : Number(option.dataset.frame);
  }

  readonly #onClick = (e: MouseEvent): void => {
    const frame = this.#frameOf(e.target);
    if (frame === undefined) return;
    this.#list.focus({ preventScroll: true });
    this.#editor.goToFrame(frame);
  };

  readonly #onContextMenu = (e: MouseEvent): void => {
    const frame = this.#frameOf(e.target);
    if (frame === undefined) return;
    e.preventDefault();
    this.#list.focus({ preventScroll: true });
    openKeyframeMenu(this.#editor, frame, e.clientX, e.clientY, this.#list);
  };

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const editor = this.#editor;
    const frames = this.#frames;
    const current = editor.displayFrame;
    let target: number | undefined;
    switch (e.key) {
      case 'ArrowUp': {
        // The keyframe before the current frame (or the selected one's predecessor).
        const i = lowerBound(frames, current) - 1;
        target = frames[Math.max(0, i)];
        break;
      }
      case 'ArrowDown': {
        const i = lowerBound(frames, current + 1);
        target = frames[Math.min(frames.length - 1, i)];
        break;
      }
      case 'Home':
        target = frames[0];
        break;
      case 'End':
        target = frames[frames.length - 1];
        break;
      case 'PageUp':
      case 'PageDown': {
        const page = this.#rows.pageRows();
        const i = lowerBound(frames, current) + (e.key === 'PageUp' ? -page : page);
        target = frames[Math.min(frames.length - 1, Math.max(0, i))];
        break;
      }
      case 'Delete':
      case 'Backspace':
        if (this.#selected !== null) editor.removeKeyframe(this.#selected);
        break;
      case 'ContextMenu':
      case 'F10': {
        if (e.key === 'F10' && !e.shiftKey) return;
        if (this.#selected === null) break;
        const el = this.#rows.element(this.#selected);
        const rect = (el ?? this.#list).getBoundingClientRect();
        openKeyframeMenu(editor, this.#selected, rect.left + 24, rect.bottom, this.#list);
        break;
      }
      default:
        return;
    }
    // These keys belong to the list (the app maps Up/Down and Delete to other things).
    e.preventDefault();
    e.stopPropagation();
    if (target !== undefined && target !== current) editor.goToFrame(target);
  };
}

function optionId(frame: number): string {
  return `kfl-frame-${frame}`;
}

function sameFrames(a: readonly number[], b: readonly number[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
