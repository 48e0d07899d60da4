// A small typed event emitter over EditorEvents: one map for the whole app,
// on() returns its unsubscribe function.

import type { EditorEvents, Unsubscribe } from './types.ts';

type Handler<K extends keyof EditorEvents> = (e: EditorEvents[K]) => void;
type HandlerSets = { [K in keyof EditorEvents]?: Set<Handler<K>> };

export class Emitter {
  #handlers: HandlerSets = {};

  on<K extends keyof EditorEvents>(type: K, handler: Handler<K>): Unsubscribe {
    let set = this.#handlers[type] as Set<Handler<K>> | undefined;
    if (set === undefined) {
      set = new Set();
      (this.#handlers as Record<K, Set<Handler<K>>>)[type] = set;
    }
    set.add(handler);
    return () => {
      set.delete(handler);
    };
  }

  emit<K extends keyof EditorEvents>(type: K, event: EditorEvents[K]): void {
    const set = this.#handlers[type] as Set<Handler<K>> | undefined;
    if (set === undefined) return;
    // Copy: a handler may unsubscribe (or subscribe) while we iterate.
    for (const handler of [...set]) handler(event);
  }

  clear(): void {
    this.#handlers = {};
  }
}
