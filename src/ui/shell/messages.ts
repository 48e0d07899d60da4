// The session's message log and its dialog (View ▸ Messages): every notice,
// warning and error shown since the page opened, newest first, with how
// often it repeated — what faded off the screen can still be read here.

import { buildDialog, h, showDialog } from '../kit/index.ts';

export type MessageLevel = 'info' | 'warning' | 'error';

export interface LoggedMessage {
  readonly level: MessageLevel;
  /** Errors have a title ("Could not open …"); notices do not (''). */
  readonly title: string;
  readonly text: string;
  /** Times it was posted in a row while on screen (1 = once). */
  count: number;
  /** When it was last posted (Date.now()). */
  time: number;
}

/** Older entries are forgotten beyond this, so a loop of errors cannot grow memory without bound. */
const MAX_ENTRIES = 500;

const LEVEL_NAME: Record<MessageLevel, string> = {
  info: 'Info',
  warning: 'Warning',
  error: 'Error',
};

export class MessageLog {
  readonly #entries: LoggedMessage[] = [];

  /** Oldest first. */
  get entries(): readonly LoggedMessage[] {
    return this.#entries;
  }

  add(level: MessageLevel, title: string, text: string): LoggedMessage {
    const entry: LoggedMessage = { level, title, text, count: 1, time: Date.now() };
    this.#entries.push(entry);
    if (this.#entries.length > MAX_ENTRIES) this.#entries.shift();
    return entry;
  }

  /** Counts another posting of `entry` (merged rather than logged twice). */
  repeat(entry: LoggedMessage): void {
    entry.count++;
    entry.time = Date.now();
  }

  clear(): void {
    this.#entries.length = 0;
  }
}

function clockTime(time: number): string {
  return new Date(time).toLocaleTimeString([], { hour12: false });
}

function row(entry: LoggedMessage): HTMLElement {
  const text = entry.title === '' ? entry.text : `${entry.title}: ${entry.text}`;
  const item = h('li', `ke-log-item ke-log-${entry.level}`);
  item.append(
    h('span', 'ke-log-level', {}, [LEVEL_NAME[entry.level]]),
    h('time', 'ke-log-time', { datetime: new Date(entry.time).toISOString() }, [
      clockTime(entry.time),
    ]),
    h('span', 'ke-log-text', {}, [text]),
  );
  if (entry.count > 1) item.append(h('span', 'ke-message-count', {}, [`×${entry.count}`]));
  return item;
}

/** Opens the modal "Messages" dialog over `log`; Clear empties the log (and `onClear` the screen). */
export function openMessagesDialog(log: MessageLog, onClear: () => void): void {
  const { dialog, body, actions } = buildDialog('Messages', undefined);
  dialog.classList.add('ke-log-dialog');
  const list = h('ol', 'ke-log-list', { 'aria-label': 'Messages' });
  const empty = h('p', 'ke-log-empty', {}, ['No messages yet.']);
  const fill = () => {
    list.replaceChildren(...[...log.entries].reverse().map(row));
    empty.hidden = log.entries.length > 0;
    list.hidden = log.entries.length === 0;
  };
  fill();
  body.append(empty, list);
  const clear = h('button', '', { type: 'button' }, ['Clear']);
  const close = h('button', 'primary', { type: 'button' }, ['Close']);
  clear.addEventListener('click', () => {
    log.clear();
    onClear();
    fill();
  });
  close.addEventListener('click', () => dialog.close());
  actions.append(clear, close);
  showDialog(dialog, () => {});
  close.focus();
}
