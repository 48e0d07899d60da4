// Fakes for the autosave tests: a key-value store (structured clones, like
// IndexedDB, and able to fail), timers on a manual clock, a tab registry, and
// "tabs" (startAutosave + an Editor + its Autosave) on them.

import { Editor, ManualClock } from '../../../src/editor/index.ts';
import {
  Autosave,
  type AutosaveManifest,
  type AutosaveOptions,
  type AutosaveProblem,
  type AutosaveStart,
  type AutosaveStore,
  type AutosaveTimers,
  startAutosave,
  type TabPresence,
} from '../../../src/persist/index.ts';
import type { Scene } from '../../../src/scene/index.ts';
import { sampleScene } from '../editor/helpers.ts';

/** An in-memory store that clones on the way in and out, logs transactions and can be made to fail. */
export class FakeStore implements AutosaveStore {
  readonly data = new Map<string, unknown>();
  readonly transactions: { puts: string[]; deletes: string[]; committed: boolean }[] = [];
  /** Thrown by the next writes (and by keys() when `unreadable`). */
  failWith: Error | null = null;
  unreadable = false;
  /** Fail only the write with this 0-based transaction number. */
  failAt: number | null = null;

  async keys(): Promise<string[]> {
    if (this.unreadable) throw new Error('The operation is insecure.');
    return [...this.data.keys()];
  }

  async getMany(keys: readonly string[]): Promise<unknown[]> {
    return keys.map((k) => structuredClone(this.data.get(k)));
  }

  async write(
    puts: ReadonlyArray<readonly [string, unknown]>,
    deletes: readonly string[],
  ): Promise<void> {
    const n = this.transactions.length;
    const failed = this.failWith !== null || this.failAt === n;
    this.transactions.push({
      puts: puts.map(([k]) => k),
      deletes: [...deletes],
      committed: !failed,
    });
    if (failed) throw this.failWith ?? new Error('transaction aborted');
    const cloned = puts.map(([k, v]) => [k, structuredClone(v)] as const);
    for (const [k, v] of cloned) this.data.set(k, v);
    for (const k of deletes) this.data.delete(k);
  }

  manifests(): AutosaveManifest[] {
    return [...this.data]
      .filter(([k]) => k.endsWith('/manifest'))
      .map(([, v]) => v as AutosaveManifest);
  }

  /** Writes that committed a manifest. */
  get saves(): number {
    return this.transactions.filter(
      (t) => t.committed && t.puts.some((k) => k.endsWith('/manifest')),
    ).length;
  }
}

/** setTimeout on a manual clock: advance(ms) runs what falls due, in order. */
export class FakeTimers implements AutosaveTimers {
  #time = 0;
  #next = 1;
  readonly #due = new Map<number, { at: number; cb: () => void }>();

  now(): number {
    return this.#time;
  }

  setTimeout(cb: () => void, ms: number): unknown {
    const handle = this.#next++;
    this.#due.set(handle, { at: this.#time + ms, cb });
    return handle;
  }

  clearTimeout(handle: unknown): void {
    this.#due.delete(handle as number);
  }

  get waiting(): number {
    return this.#due.size;
  }

  /** Moves time on by `ms`, running timers as they fall due and letting promises settle between them. */
  async advance(ms: number): Promise<void> {
    const end = this.#time + ms;
    for (;;) {
      await settle();
      const next = [...this.#due].sort((a, b) => a[1].at - b[1].at)[0];
      if (next === undefined || next[1].at > end) break;
      this.#due.delete(next[0]);
      this.#time = Math.max(this.#time, next[1].at);
      next[1].cb();
    }
    this.#time = end;
    await settle();
  }
}

export async function settle(): Promise<void> {
  for (let i = 0; i < 20; i++) await Promise.resolve();
}

/** Tabs as a set of held slots, shared by the "tabs" of one test. */
export class FakeTabs {
  readonly held = new Map<string, string>(); // slot -> tab

  presence(tab: string): TabPresence {
    return {
      heldSlots: async () =>
        new Set([...this.held].filter(([, owner]) => owner !== tab).map(([slot]) => slot)),
      claim: async (slot) => {
        const owner = this.held.get(slot);
        if (owner !== undefined && owner !== tab) return false;
        this.held.set(slot, tab);
        return true;
      },
      release: (slot) => {
        if (this.held.get(slot) === tab) this.held.delete(slot);
      },
    };
  }

  close(tab: string): void {
    for (const [slot, owner] of this.held) if (owner === tab) this.held.delete(slot);
  }
}

export interface Tab {
  editor: Editor;
  autosave: Autosave;
  start: AutosaveStart;
  problems: AutosaveProblem[];
}

let slotCounter = 0;

/** Starts a "tab": startAutosave, an editor on the restored work (or `scene`), and its Autosave. */
export async function openTab(
  store: AutosaveStore | null,
  tabs: FakeTabs,
  timers: FakeTimers,
  name: string,
  options: { scene?: Scene; autosave?: AutosaveOptions } = {},
): Promise<Tab> {
  const start = await startAutosave({
    store,
    presence: tabs.presence(name),
    newSlot: () => `slot-${name}-${++slotCounter}`,
  });
  const editor = new Editor({
    scene: start.restored?.scene ?? options.scene ?? sampleScene(),
    fileName: start.restored?.fileName,
    unsaved: start.restored?.dirty,
    clock: new ManualClock(1000),
  });
  const problems: AutosaveProblem[] = [];
  const autosave = new Autosave(editor, start, {
    timers,
    wallClock: () => 1_700_000_000_000 + timers.now(),
    onProblem: (p) => problems.push(p),
    ...options.autosave,
  });
  return { editor, autosave, start, problems };
}

export async function setup(options: { scene?: Scene; autosave?: AutosaveOptions } = {}) {
  const store = new FakeStore();
  const tabs = new FakeTabs();
  const timers = new FakeTimers();
  const tab = await openTab(store, tabs, timers, 'A', options);
  return { store, tabs, timers, ...tab };
}
