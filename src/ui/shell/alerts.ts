// User-facing messages: errors as dismissible alerts (role="alert", stay until
// dismissed), info and warnings as transient toasts (role="status").
// The editor core reports through `notice` events; the file handling reports
// load failures through `error()` directly.

import '../kit/overlays.css';
import type { Editor, Unsubscribe } from '../../editor/index.ts';
import { h, type IconName, icon } from '../kit/index.ts';

/** How long a toast stays, in milliseconds (warnings get longer: they usually matter). */
const TOAST_MS = { info: 3500, warning: 7000 } as const;
/** Older toasts / alerts are dropped beyond these counts, so a burst can't fill the screen. */
const MAX_TOASTS = 4;
const MAX_ALERTS = 3;

export class Alerts {
  readonly dom: HTMLElement;
  readonly #alerts: HTMLElement;
  readonly #toasts: HTMLElement;
  readonly #timers = new Set<ReturnType<typeof setTimeout>>();
  #unsubscribe: Unsubscribe | null = null;

  constructor() {
    this.dom = h('div', 'ke-messages');
    this.#alerts = h('div', 'ke-alerts');
    this.#toasts = h('div', 'ke-toasts');
    this.dom.append(this.#alerts, this.#toasts);
  }

  /** Shows core notices: info/warning as toasts, errors as alerts. */
  bind(editor: Editor): void {
    this.#unsubscribe?.();
    this.#unsubscribe = editor.on('notice', ({ level, message }) => {
      if (level === 'error') this.error('Error', message);
      else this.toast(level, message);
    });
  }

  /** A dismissible error. `detail` is shown as preformatted text (loader messages list problems one per line). */
  error(title: string, detail: string): HTMLElement {
    const box = h('div', 'ke-alert', { role: 'alert' });
    const dismiss = h('button', 'ke-alert-dismiss', { type: 'button' }, ['Dismiss']);
    dismiss.addEventListener('click', () => {
      box.remove();
    });
    box.append(
      this.#icon('error', 'ke-alert-icon'),
      h('div', 'ke-alert-text', {}, [
        h('p', 'ke-alert-title', {}, [title]),
        h('pre', 'ke-alert-detail', {}, [detail]),
      ]),
      dismiss,
    );
    this.#alerts.append(box);
    while (this.#alerts.childElementCount > MAX_ALERTS) this.#alerts.firstElementChild?.remove();
    return box;
  }

  /** A transient note that removes itself. */
  toast(level: 'info' | 'warning', message: string): HTMLElement {
    const box = h('div', `ke-toast ke-toast-${level}`, { role: 'status' });
    const close = h('button', 'ke-icon-button ke-toast-close', {
      type: 'button',
      'aria-label': 'Close notice',
      title: 'Close',
    });
    close.append(icon('close', 12));
    const remove = () => box.remove();
    close.addEventListener('click', remove);
    box.append(
      this.#icon(level === 'info' ? 'info' : 'warning', 'ke-toast-icon'),
      h('p', 'ke-toast-text', {}, [message]),
      close,
    );
    this.#toasts.append(box);
    while (this.#toasts.childElementCount > MAX_TOASTS) this.#toasts.firstElementChild?.remove();
    const timer = setTimeout(() => {
      this.#timers.delete(timer);
      remove();
    }, TOAST_MS[level]);
    this.#timers.add(timer);
    return box;
  }

  /** Removes every alert and toast. */
  clear(): void {
    this.#alerts.replaceChildren();
    this.#toasts.replaceChildren();
  }

  dispose(): void {
    this.#unsubscribe?.();
    for (const timer of this.#timers) clearTimeout(timer);
    this.#timers.clear();
    this.dom.remove();
  }

  #icon(name: IconName, className: string): HTMLElement {
    const wrap = h('span', className, { 'aria-hidden': 'true' });
    wrap.append(icon(name, 16));
    return wrap;
  }
}
