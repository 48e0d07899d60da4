// Which autosave slots open tabs hold, and news of other tabs.
//
// A tab holds its slot as a Web Lock ('keyframe-editor:slot:<id>') for as
// long as it lives; the browser drops the lock when the tab closes or
// crashes, so a lock that is held means a live tab, and taking a slot over is
// atomic (`ifAvailable`). Where Web Locks are missing, tabs answer a roll call
// on the BroadcastChannel instead (not atomic, but two tabs starting in the
// same instant is the only gap). The same channel carries a 'hello' when a tab
// starts, so tabs already open can say that another one appeared.

import type { Unsubscribe } from '../editor/index.ts';
import type { TabPresence } from './autosave.ts';

export const TAB_CHANNEL_NAME = 'keyframe-editor';
const LOCK_PREFIX = 'keyframe-editor:slot:';
/** How long a roll call waits for answers (fallback without Web Locks). */
const ROLL_CALL_MS = 250;

type TabMessage =
  | { type: 'hello'; tab: string }
  | { type: 'roll-call'; tab: string }
  | { type: 'present'; tab: string; slots: string[] };

function openChannel(): BroadcastChannel | null {
  return typeof BroadcastChannel === 'undefined' ? null : new BroadcastChannel(TAB_CHANNEL_NAME);
}

/** Tab presence for this browser tab. `tabId` identifies it on the channel. */
export class BrowserTabPresence implements TabPresence {
  readonly tabId: string;
  readonly #locks: LockManager | null;
  readonly #channel: BroadcastChannel | null;
  /** Slots this tab holds, with what releases each. */
  readonly #mine = new Map<string, () => void>();

  constructor(tabId: string) {
    this.tabId = tabId;
    this.#locks = typeof navigator !== 'undefined' && navigator.locks ? navigator.locks : null;
    this.#channel = openChannel();
    this.#channel?.addEventListener('message', this.#answer);
  }

  async heldSlots(): Promise<ReadonlySet<string>> {
    if (this.#locks !== null) {
      const { held = [] } = await this.#locks.query();
      const slots = held
        .map((lock) => lock.name ?? '')
        .filter((name) => name.startsWith(LOCK_PREFIX))
        .map((name) => name.slice(LOCK_PREFIX.length))
        .filter((slot) => !this.#mine.has(slot));
      return new Set(slots);
    }
    return this.#rollCall();
  }

  claim(slot: string): Promise<boolean> {
    if (this.#mine.has(slot)) return Promise.resolve(true);
    const locks = this.#locks;
    if (locks === null) {
      this.#mine.set(slot, () => {});
      return Promise.resolve(true);
    }
    return new Promise<boolean>((resolve, reject) => {
      locks
        .request(`${LOCK_PREFIX}${slot}`, { ifAvailable: true }, (lock) => {
          if (lock === null) {
            resolve(false);
            return undefined;
          }
          // Held until release() (or until the tab goes away).
          return new Promise<void>((release) => {
            this.#mine.set(slot, release);
            resolve(true);
          });
        })
        .catch(reject);
    });
  }

  release(slot: string): void {
    this.#mine.get(slot)?.();
    this.#mine.delete(slot);
  }

  /** Tells the other tabs this one started. */
  announce(): void {
    this.#post({ type: 'hello', tab: this.tabId });
  }

  /** Calls `handler` when another tab of the editor starts. */
  onOtherTab(handler: () => void): Unsubscribe {
    const channel = this.#channel;
    if (channel === null) return () => {};
    const listener = (e: MessageEvent<TabMessage>) => {
      if (e.data?.type === 'hello' && e.data.tab !== this.tabId) handler();
    };
    channel.addEventListener('message', listener);
    return () => channel.removeEventListener('message', listener);
  }

  /** Lets go of every slot (the page is going away for good). */
  releaseAll(): void {
    for (const slot of [...this.#mine.keys()]) this.release(slot);
  }

  #post(message: TabMessage): void {
    this.#channel?.postMessage(message);
  }

  readonly #answer = (e: MessageEvent<TabMessage>): void => {
    if (e.data?.type !== 'roll-call' || e.data.tab === this.tabId) return;
    this.#post({ type: 'present', tab: this.tabId, slots: [...this.#mine.keys()] });
  };

  #rollCall(): Promise<ReadonlySet<string>> {
    const channel = this.#channel;
    if (channel === null) return Promise.resolve(new Set());
    const slots = new Set<string>();
    const listener = (e: MessageEvent<TabMessage>) => {
      if (e.data?.type === 'present' && e.data.tab !== this.tabId) {
        for (const slot of e.data.slots) slots.add(slot);
      }
    };
    channel.addEventListener('message', listener);
    this.#post({ type: 'roll-call', tab: this.tabId });
    return new Promise((resolve) =>
      setTimeout(() => {
        channel.removeEventListener('message', listener);
        resolve(slots);
      }, ROLL_CALL_MS),
    );
  }
}
