// The keyframe list (role="listbox", name "Keyframes"): one option "Frame N"
// per keyframe of the scene, sorted. Single selection that follows the
// current frame: an option is selected exactly when the current frame is that
// keyframe, so click = go to the frame, Up/Down = previous / next keyframe,
// Delete/Backspace = remove it (frame 0 is refused by the core with a
// notice), right-click or Shift+F10 = its context menu.
//
// Virtualised for long lists: rows have a fixed height and sit absolutely in
// a spacer as tall as the whole list; only the rows in view (plus a margin,
// plus the selected one, which aria-activedescendant points at) are in the
// DOM. Lists up to VIRTUALISE_ABOVE rows are rendered whole.

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import { formatTrimmed, h, ROW_HEIGHT_PX } from '../kit/index.ts';
import { openKeyframeMenu } from './keyframe-menu.ts';
import { lowerBound } from './timeline-draw.ts';

const VIRTUALISE_ABOVE = 200;
/** Rows rendered above and below the visible window. */
const OVERSCAN = 8;

export class KeyframeList {
  readonly dom: HTMLElement;
  private readonly editor: Editor;
  private readonly list: HTMLElement;
  private readonly spacer: HTMLElement;
  private readonly count: HTMLElement;
  private readonly unsubscribes: Unsubscribe[] = [];
  /** Rendered option elements by frame. */
  private readonly rows = new Map<number, HTMLElement>();
  private frames: readonly number[] = [];
  private fps = 0;
  /** The selected keyframe (the current frame when it is a keyframe), else null. */
  private selected: number | null = null;
  private renderHandle = 0;
  /** A row index to scroll into view at the next render (the newly selected keyframe). */
  private scrollTarget: number | null = null;
  // The visible window changes with the panel's height.
  private readonly resizeObserver = new ResizeObserver(() => this.requestRender());

  constructor(editor: Editor) {
    this.editor = editor;
    this.count = h('span', 'kfl-count');
    this.spacer = h('div', 'kfl-spacer');
    this.list = h(
      'div',
      'kfl-list',
      { role: 'listbox', tabindex: '0', 'aria-label': 'Keyframes' },
      [this.spacer],
    );
    this.dom = h('div', 'kfl', {}, [
      h('div', 'kfl-header', { 'aria-hidden': 'true' }, [
        h('span', '', {}, ['Keyframes']),
        this.count,
      ]),
      this.list,
    ]);

    this.list.addEventListener('click', this.onClick);
    this.list.addEventListener('contextmenu', this.onContextMenu);
    this.list.addEventListener('keydown', this.onKeyDown);
    this.list.addEventListener('scroll', () => this.requestRender());
    this.resizeObserver.observe(this.list);

    this.unsubscribes.push(
      editor.on('document', () => this.update()),
      editor.on('frame', () => this.update()),
    );
    this.update();
  }

  /** Re-reads keyframes and the current frame; re-renders only what changed. */
  update(): void {
    const { editor } = this;
    const frames = editor.keyframes();
    const fps = editor.scene.fps;
    let rebuild = false;
    if (frames !== this.frames || fps !== this.fps) {
      // A different list (or timing): every row's text / position may differ.
      rebuild =
        frames.length !== this.frames.length ||
        fps !== this.fps ||
        !sameFrames(frames, this.frames);
      this.frames = frames;
      this.fps = fps;
      this.spacer.style.height = `${frames.length * ROW_HEIGHT_PX}px`;
      const n = String(frames.length);
      if (this.count.textContent !== n) this.count.textContent = n;
    }
    const frame = editor.displayFrame;
    const i = lowerBound(frames, frame);
    const selected = frames[i] === frame ? frame : null;
    const selectionChanged = selected !== this.selected;
    this.selected = selected;
    if (rebuild) {
      for (const el of this.rows.values()) el.remove();
      this.rows.clear();
    }
    if (selectionChanged && selected !== null) this.scrollTarget = i;
    // Rendered in the next animation frame: during playback the frame changes
    // every tick, and reading the scroll position right after other widgets
    // wrote the DOM would force a layout each time.
    if (rebuild || selectionChanged) this.requestRender();
  }

  dispose(): void {
    for (const off of this.unsubscribes) off();
    this.unsubscribes.length = 0;
    this.resizeObserver.disconnect();
    cancelAnimationFrame(this.renderHandle);
    this.dom.remove();
  }

  private requestRender(): void {
    if (this.renderHandle !== 0) return;
    this.renderHandle = requestAnimationFrame(() => {
      this.renderHandle = 0;
      this.render();
    });
  }

  /** Which indices are in the DOM: all of a short list, else the visible window. */
  private windowRange(top: number, height: number): [number, number] {
    const n = this.frames.length;
    if (n <= VIRTUALISE_ABOVE) return [0, n];
    const first = Math.max(0, Math.floor(top / ROW_HEIGHT_PX) - OVERSCAN);
    const last = Math.min(
      n,
      Math.ceil((top + (height || ROW_HEIGHT_PX * 10)) / ROW_HEIGHT_PX) + OVERSCAN,
    );
    return [first, last];
  }

  private render(): void {
    const frames = this.frames;
    // Layout reads first, then only writes.
    let top = this.list.scrollTop;
    const height = this.list.clientHeight;
    if (this.scrollTarget !== null) {
      top = scrolledTo(top, height, this.scrollTarget * ROW_HEIGHT_PX);
      this.scrollTarget = null;
      if (top !== this.list.scrollTop) this.list.scrollTop = top;
    }
    const [first, last] = this.windowRange(top, height);
    const wanted = new Set<number>();
    for (let i = first; i < last; i++) wanted.add(frames[i]);
    if (this.selected !== null) wanted.add(this.selected);
    for (const [frame, el] of this.rows) {
      if (!wanted.has(frame)) {
        el.remove();
        this.rows.delete(frame);
      }
    }
    for (const frame of wanted) {
      let el = this.rows.get(frame);
      if (el === undefined) {
        el = this.createRow(frame, lowerBound(frames, frame));
        this.rows.set(frame, el);
        this.spacer.append(el);
      }
      const selected = frame === this.selected;
      if ((el.getAttribute('aria-selected') === 'true') !== selected) {
        el.setAttribute('aria-selected', String(selected));
      }
    }
    const active = this.selected === null ? null : optionId(this.selected);
    if (active === null) this.list.removeAttribute('aria-activedescendant');
    else if (this.list.getAttribute('aria-activedescendant') !== active) {
      this.list.setAttribute('aria-activedescendant', active);
    }
  }

  private createRow(frame: number, index: number): HTMLElement {
    const seconds = this.fps > 0 ? `${formatTrimmed(frame / this.fps, 2)} s` : '';
    const el = h(
      'div',
      'kfl-option',
      {
        role: 'option',
        id: optionId(frame),
        'aria-label': `Frame ${frame}`,
        'aria-selected': 'false',
        'aria-setsize': this.frames.length,
        'aria-posinset': index + 1,
      },
      [
        h('span', 'kfl-diamond', { 'aria-hidden': 'true' }),
        h('span', 'kfl-frame', {}, [`Frame ${frame}`]),
        h('span', 'kfl-time', { 'aria-hidden': 'true' }, [seconds]),
      ],
    );
    el.dataset.frame = String(frame);
    el.style.transform = `translateY(${index * ROW_HEIGHT_PX}px)`;
    return el;
  }

  private frameOf(target: EventTarget | null): number | undefined {
    const option = (target as HTMLElement | null)?.closest?.('.kfl-option') as HTMLElement | null;
    return option?.dataset.frame === undefined ? undefined : Number(option.dataset.frame);
  }

  private readonly onClick = (e: MouseEvent): void => {
    const frame = this.frameOf(e.target);
    if (frame === undefined) return;
    this.list.focus({ preventScroll: true });
    this.editor.goToFrame(frame);
  };

  private readonly onContextMenu = (e: MouseEvent): void => {
    const frame = this.frameOf(e.target);
    if (frame === undefined) return;
    e.preventDefault();
    this.list.focus({ preventScroll: true });
    openKeyframeMenu(this.editor, frame, e.clientX, e.clientY, this.list);
  };

  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const { editor, frames } = this;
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
        const page = Math.max(1, Math.floor(this.list.clientHeight / ROW_HEIGHT_PX) - 1);
        const i = lowerBound(frames, current) + (e.key === 'PageUp' ? -page : page);
        target = frames[Math.min(frames.length - 1, Math.max(0, i))];
        break;
      }
      case 'Delete':
      case 'Backspace':
        if (this.selected !== null) editor.removeKeyframe(this.selected);
        break;
      case 'ContextMenu':
      case 'F10': {
        if (e.key === 'F10' && !e.shiftKey) return;
        if (this.selected === null) break;
        const el = this.rows.get(this.selected);
        const rect = (el ?? this.list).getBoundingClientRect();
        openKeyframeMenu(editor, this.selected, rect.left + 24, rect.bottom, this.list);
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

/** The scroll position that shows a row at `rowTop` with the least movement. */
function scrolledTo(scrollTop: number, viewHeight: number, rowTop: number): number {
  if (rowTop < scrollTop) return rowTop;
  if (rowTop + ROW_HEIGHT_PX > scrollTop + viewHeight) return rowTop + ROW_HEIGHT_PX - viewHeight;
  return scrollTop;
}

function optionId(frame: number): string {
  return `kfl-frame-${frame}`;
}

function sameFrames(a: readonly number[], b: readonly number[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
