// Building blocks of the inspector's layout: collapsible sections and
// label | control rows on a shared grid, so every label lines up.

import { h } from '../kit/index.ts';

export type KeyState = 'keyed' | 'animated' | 'static';

/** Titles of the sections the user closed: they stay closed for the next node shown. */
const closedSections = new Set<string>();
let sectionCounter = 0;

/** A titled section whose header toggles it open / closed (aria-expanded). */
export function section(title: string, content: readonly Node[]): HTMLElement {
  const bodyId = `ins-sec-${title.toLowerCase().replace(/\W+/g, '-')}-${sectionCounter++}`;
  const open = !closedSections.has(title);
  const toggle = h('button', 'ins-section-toggle', {
    type: 'button',
    'aria-expanded': String(open),
    'aria-controls': bodyId,
  });
  toggle.append(h('span', 'ins-chevron', { 'aria-hidden': 'true' }), title);
  const body = h('div', 'ins-section-body', { id: bodyId }, content);
  body.hidden = !open;
  const el = h('section', 'ins-section', { 'aria-label': title }, [toggle, body]);
  toggle.addEventListener('click', () => {
    const nowOpen = toggle.getAttribute('aria-expanded') !== 'true';
    toggle.setAttribute('aria-expanded', String(nowOpen));
    body.hidden = !nowOpen;
    if (nowOpen) closedSections.delete(title);
    else closedSections.add(title);
  });
  return el;
}

/** A row: the label column (text, optional key diamond) and the control column. */
export function row(
  label: string,
  controls: readonly Node[],
  options: { diamond?: HTMLElement; labelEl?: HTMLElement } = {},
): HTMLElement {
  const labelEl = options.labelEl ?? h('span', 'ins-label', {}, [label]);
  labelEl.classList.add('ins-label');
  const head = h('div', 'ins-row-head', {}, [labelEl]);
  if (options.diamond) head.append(options.diamond);
  return h('div', 'ins-row', {}, [head, h('div', 'ins-row-controls', {}, controls)]);
}

/**
 * A channel row's key button (Blender's decorator diamond): filled on a key,
 * hollow when animated elsewhere; pressed = keyed at this frame. `label` is
 * its accessible name ("Key Translation"); a click runs `onClick`.
 */
export function keyDiamond(label: string, onClick: () => void): HTMLButtonElement {
  const el = h('button', 'ins-diamond ins-key-button', { type: 'button', 'aria-label': label });
  el.addEventListener('click', onClick);
  setKeyState(el, 'static');
  return el;
}

export function setKeyState(el: HTMLElement, state: KeyState): void {
  if (el.dataset.state === state) return;
  el.dataset.state = state;
  el.setAttribute('aria-pressed', String(state === 'keyed'));
  el.title =
    state === 'keyed'
      ? 'Keyed at this frame: click to unkey this channel here'
      : state === 'animated'
        ? 'Animated (not keyed at this frame): click to key this channel here'
        : 'Not animated: click to key this channel here';
}
