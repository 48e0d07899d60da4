// User-facing messages. Every message goes into one log (the "Messages" list,
// View ▸ Messages) and onto a small stack over the viewport: at most
// MAX_VISIBLE cards, newest on top; a message equal to one already shown is
// merged into it with a count (×3) instead of stacking again. Infos and
// warnings fade after a few seconds (not while the pointer rests on them);
// errors (role="alert") stay until dismissed. An error pushed off the stack is
// not lost: "N more in Messages" opens the list.
// The editor core reports through `notice` events; the file handling reports
// load failures through `error()` directly.

import '../kit/overlays.css';
import type { Editor, Unsubscribe } from '../../editor/index.ts';
import { h, type IconName, icon } from '../kit/index.ts';
import { type LoggedMessage, MessageLog, openMessagesDialog } from './messages.ts';

/** How long a toast stays, in milliseconds (warnings get longer: they usually matter). */
const TOAST_MS = { info: 4000, warning: 7000 } as const;
/** The fade-out at the end of a toast's time, ms (matches .ke-fading in overlays.css). */
const FADE_MS = 400;
/** Most cards on the stack at once. */
export const MAX_VISIBLE = 3;

interface Card {
  entry: LoggedMessage;
  box: HTMLElement;
  count: HTMLElement;
  timer: ReturnType<typeof setTimeout> | undefined;
}

export class Alerts {
  readonly dom: HTMLElement;
  readonly log = new MessageLog();
  readonly #stack: HTMLElement;
  readonly #more: HTMLButtonElement;
  /** The cards on the stack, newest first. */
  #cards: Card[] = [];
  /** Errors pushed off the stack before they were dismissed (still in the log). */
  #overflowErrors = 0;
  #unsubscribe: Unsubscribe | null = null;

  constructor() {
    this.dom = h('div', 'ke-messages');
    this.#stack = h('div', 'ke-message-stack');
    this.#more = h('button', 'ke-messages-more', { type: 'button' }) as HTMLButtonElement;
    this.#more.hidden = true;
    this.#more.addEventListener('click', () => this.showLog());
    this.dom.append(this.#stack, this.#more);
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
    return this.#post('error', title, detail);
  }

  /** A transient note that fades by itself. */
  toast(level: 'info' | 'warning', message: string): HTMLElement {
    return this.#post(level, '', message);
  }

  /** Opens the Messages list (every message of the session, newest first). */
  showLog(): void {
    // The errors pushed off the stack are seen now.
    this.#overflowErrors = 0;
    this.#updateMore();
    openMessagesDialog(this.log, () => this.clear());
  }

  /** Removes every card from the stack (the log keeps them). */
  clear(): void {
    for (const card of this.#cards) clearTimeout(card.timer);
    this.#cards = [];
    this.#overflowErrors = 0;
    this.#stack.replaceChildren();
    this.#updateMore();
  }

  dispose(): void {
    this.#unsubscribe?.();
    this.clear();
    this.dom.remove();
  }

  #post(level: LoggedMessage['level'], title: string, text: string): HTMLElement {
    const same = this.#cards.find(
      (c) => c.entry.level === level && c.entry.title === title && c.entry.text === text,
    );
    if (same !== undefined) {
      this.log.repeat(same.entry);
      same.count.textContent = `×${same.entry.count}`;
      same.count.hidden = false;
      same.box.classList.remove('ke-fading');
      this.#toTop(same);
      this.#startTimer(same);
      return same.box;
    }
    const card = this.#build(this.log.add(level, title, text));
    this.#cards.unshift(card);
    this.#stack.prepend(card.box);
    this.#startTimer(card);
    while (this.#cards.length > MAX_VISIBLE) {
      const oldest = this.#cards.pop()!;
      if (oldest.entry.level === 'error') this.#overflowErrors++;
      this.#drop(oldest);
    }
    this.#updateMore();
    return card.box;
  }

  #build(entry: LoggedMessage): Card {
    const isError = entry.level === 'error';
    const box = h('div', isError ? 'ke-alert' : `ke-toast ke-toast-${entry.level}`, {
      role: isError ? 'alert' : 'status',
    });
    const count = h('span', 'ke-message-count', { title: 'Times this message was repeated' });
    count.hidden = true;
    const card: Card = { entry, box, count, timer: undefined };
    if (isError) {
      const dismiss = h('button', 'ke-alert-dismiss', { type: 'button' }, ['Dismiss']);
      dismiss.addEventListener('click', () => this.#remove(card));
      box.append(
        this.#icon('error', 'ke-alert-icon'),
        h('div', 'ke-alert-text', {}, [
          h('p', 'ke-alert-title', {}, [entry.title, ' ', count]),
          h('pre', 'ke-alert-detail', {}, [entry.text]),
        ]),
        dismiss,
      );
    } else {
      const close = h('button', 'ke-icon-button ke-toast-close', {
        type: 'button',
        'aria-label': 'Close notice',
        title: 'Close',
      });
      close.append(icon('close', 12));
      close.addEventListener('click', () => this.#remove(card));
      box.append(
        this.#icon(entry.level === 'info' ? 'info' : 'warning', 'ke-toast-icon'),
        h('p', 'ke-toast-text', {}, [entry.text]),
        count,
        close,
      );
      // Reading a toast keeps it: its time starts again when the pointer leaves.
      box.addEventListener('pointerenter', () => {
        clearTimeout(card.timer);
        box.classList.remove('ke-fading');
      });
      box.addEventListener('pointerleave', () => this.#startTimer(card));
    }
    return card;
  }

  #startTimer(card: Card): void {
    clearTimeout(card.timer);
    if (card.entry.level === 'error') return;
    card.timer = setTimeout(() => {
      card.box.classList.add('ke-fading');
      card.timer = setTimeout(() => this.#remove(card), FADE_MS);
    }, TOAST_MS[card.entry.level] - FADE_MS);
  }

  #toTop(card: Card): void {
    this.#cards = [card, ...this.#cards.filter((c) => c !== card)];
    this.#stack.prepend(card.box);
  }

  #remove(card: Card): void {
    this.#cards = this.#cards.filter((c) => c !== card);
    this.#drop(card);
    this.#updateMore();
  }

  #drop(card: Card): void {
    clearTimeout(card.timer);
    card.box.remove();
  }

  #updateMore(): void {
    const n = this.#overflowErrors;
    this.#more.hidden = n === 0;
    this.#more.textContent = n === 1 ? '1 more error in Messages' : `${n} more errors in Messages`;
  }

  #icon(name: IconName, className: string): HTMLElement {
    const wrap = h('span', className, { 'aria-hidden': 'true' });
    wrap.append(icon(name, 16));
    return wrap;
  }
}
