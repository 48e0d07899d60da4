// Autosave ("never lose work"): the document goes to a key-value store
// (IndexedDB in the browser, injected here) about half a second after the
// last change, and comes back on the next start.
//
// Two tabs. Every tab autosaves into its own slot and holds that slot while
// it is open (TabPresence: Web Locks in the browser), so two tabs never write
// the same records. On start, a tab restores the most recent slot that no
// live tab holds — the work of a tab that was closed or crashed — and takes
// it over; the slots of open tabs are never read, restored or deleted. A tab
// that finds none starts fresh in a new slot (created at its first change).
//
// Timing. A change schedules a save `delayMs` after the last change, but no
// later than `maxWaitMs` after the first unsaved one, so a crash loses at most
// about a second of work. The save runs in a timer task, never inside the
// edit. flush({ urgent: true }) (page hidden / closing) saves at once in one
// transaction. Only what changed is cloned into the store (autosave-records.ts);
// a large change (New, Open, the first save of a big scene) is written in
// slices of about `sliceCost` keys, one short task each.
//
// Failure. If the store is missing or a write fails (private mode, quota
// full), onProblem is called ONCE; editing goes on and the in-memory
// document is untouched; later changes keep trying quietly.

import type { Editor, Unsubscribe } from '../editor/index.ts';
import type { Asset, ReadonlySceneNode, Scene } from '../scene/index.ts';
import {
  type AutosaveManifest,
  assetKey,
  decodeSnapshot,
  isManifest,
  manifestKey,
  type PlannedRecord,
  readAssetRecord,
  type SnapshotPlan,
  SnapshotWriter,
  slotOfKey,
} from './autosave-records.ts';

export type { AutosaveManifest } from './autosave-records.ts';

/** A key-value store (the browser passes an IndexedDB adapter). Keys are strings; values are structured-cloned. */
export interface AutosaveStore {
  keys(): Promise<string[]>;
  /** Values in the order of `keys` (undefined for a missing key). */
  getMany(keys: readonly string[]): Promise<unknown[]>;
  /** One atomic transaction: all puts and deletes commit, or none. */
  write(puts: ReadonlyArray<readonly [string, unknown]>, deletes: readonly string[]): Promise<void>;
}

/** Which slots live tabs hold (the browser uses Web Locks, released when a tab closes or crashes). */
export interface TabPresence {
  /** Slots held right now by the other open tabs. */
  heldSlots(): Promise<ReadonlySet<string>>;
  /** Takes `slot` for this tab unless another tab holds it; resolves whether it did. */
  claim(slot: string): Promise<boolean>;
  release(slot: string): void;
}

/** Timers for the debounce; the default is setTimeout and performance.now. */
export interface AutosaveTimers {
  now(): number;
  setTimeout(cb: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

export type AutosaveProblemKind = 'unavailable' | 'full' | 'failed';

export interface AutosaveProblem {
  kind: AutosaveProblemKind;
  message: string;
}

/** Work found in the store at start. */
export interface RestoredWork {
  /** Validated by parseScene; hand it to the Editor (with fileName and unsaved = dirty). */
  scene: Scene;
  /** The file the document was last opened from (Editor.sourceName). */
  fileName: string;
  /** It had changes that were never saved to a file. */
  dirty: boolean;
  /** Wall-clock ms of the autosave. */
  savedAt: number;
}

export interface AutosaveStart {
  /** null when the store is unusable. */
  store: AutosaveStore | null;
  /** This tab's slot (null without a store). */
  slot: string | null;
  restored: RestoredWork | null;
  /** Other tabs holding a slot now. */
  otherTabs: number;
  /** Set when the store could not be read (then nothing is autosaved). */
  problem: AutosaveProblem | null;
  /** Internal: what the slot holds, to continue it. */
  readonly resume: { rev: number; keys: string[]; manifest: AutosaveManifest | null };
}

/** A slot's manifest as seen at start. */
export interface SlotSummary {
  slot: string;
  savedAt: number;
  dirty: boolean;
}

/** The slots a starting tab may restore, best first: those no live tab holds, newest first. */
export function restoreCandidates<T extends SlotSummary>(
  slots: readonly T[],
  held: ReadonlySet<string>,
): T[] {
  return slots.filter((s) => !held.has(s.slot)).sort((a, b) => b.savedAt - a.savedAt);
}

function errorText(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** 'full' for a QuotaExceededError (a DOMException in browsers), else 'failed'. */
export function problemOf(error: unknown): AutosaveProblem {
  const name = (error as { name?: unknown } | null)?.name;
  if (name === 'QuotaExceededError') {
    return { kind: 'full', message: 'Browser storage is full, so autosave has stopped.' };
  }
  return { kind: 'failed', message: `Autosave failed: ${errorText(error)}` };
}

export interface StartOptions {
  /** null when the environment has no usable store (e.g. no IndexedDB). */
  store: AutosaveStore | null;
  presence: TabPresence;
  /** A new, unique slot id. */
  newSlot: () => string;
  /** Told about a slot that could not be restored (it is left untouched). */
  onUnreadable?: (slot: string, error: unknown) => void;
}

/**
 * At page start: finds this tab's slot and the work to restore. Never throws;
 * a store that cannot be read gives `problem` and no slot.
 */
export async function startAutosave(options: StartOptions): Promise<AutosaveStart> {
  const { store, presence } = options;
  const none = { rev: 0, keys: [], manifest: null };
  if (store === null) {
    return {
      store: null,
      slot: null,
      restored: null,
      otherTabs: 0,
      problem: { kind: 'unavailable', message: 'Browser storage is not available here.' },
      resume: none,
    };
  }
  let keys: string[];
  let manifests: AutosaveManifest[];
  let held: ReadonlySet<string>;
  try {
    keys = await store.keys();
    const manifestKeys = keys.filter((k) => k.endsWith('/manifest'));
    manifests = (await store.getMany(manifestKeys)).filter(isManifest);
    held = await presence.heldSlots();
  } catch (error) {
    return {
      store: null,
      slot: null,
      restored: null,
      otherTabs: 0,
      problem: {
        kind: 'unavailable',
        message: `Browser storage cannot be used: ${errorText(error)}`,
      },
      resume: none,
    };
  }
  const otherTabs = held.size;
  for (const manifest of restoreCandidates(manifests, held)) {
    if (!(await presence.claim(manifest.slot))) continue;
    try {
      const scene = decodeSnapshot(
        manifest,
        await store.getMany(manifest.records),
        await readAssets(store, manifest),
      );
      return {
        store,
        slot: manifest.slot,
        restored: {
          scene,
          fileName: manifest.sourceName,
          dirty: manifest.dirty,
          savedAt: manifest.savedAt,
        },
        otherTabs,
        problem: null,
        resume: { rev: manifest.rev, keys: keysOfSlot(keys, manifest.slot), manifest },
      };
    } catch (error) {
      // Leave it as it is (a later version may read it); this tab takes a new slot.
      presence.release(manifest.slot);
      options.onUnreadable?.(manifest.slot, error);
    }
  }
  let slot = options.newSlot();
  while (!(await presence.claim(slot))) slot = options.newSlot();
  return { store, slot, restored: null, otherTabs, problem: null, resume: none };
}

/** The assets a manifest names, as Scene.assets holds them (a missing one is left out: its meshes load as placeholders). */
async function readAssets(
  store: AutosaveStore,
  manifest: AutosaveManifest,
): Promise<Record<string, Asset>> {
  const hashes = manifest.assets ?? [];
  const values = await store.getMany(hashes.map((hash) => assetKey(manifest.slot, hash)));
  const assets: Record<string, Asset> = {};
  for (let i = 0; i < hashes.length; i++) {
    const asset = await readAssetRecord(values[i]);
    if (asset !== undefined) assets[hashes[i]] = asset;
  }
  return assets;
}

function keysOfSlot(keys: readonly string[], slot: string): string[] {
  return keys.filter((k) => slotOfKey(k) === slot);
}

function systemTimers(): AutosaveTimers {
  return {
    now: () => performance.now(),
    setTimeout: (cb, ms) => globalThis.setTimeout(cb, ms),
    clearTimeout: (handle) => globalThis.clearTimeout(handle as ReturnType<typeof setTimeout>),
  };
}

export interface AutosaveOptions {
  timers?: AutosaveTimers;
  /** Wall clock for savedAt; default Date.now. */
  wallClock?: () => number;
  /** Quiet time after the last change before saving. */
  delayMs?: number;
  /** Longest a change waits, however busy the editing. */
  maxWaitMs?: number;
  /** Keys (plus one per node) per transaction of a sliced save. */
  sliceCost?: number;
  /** Called once, on the first problem (or at once for a start without a store). */
  onProblem?: (problem: AutosaveProblem) => void;
  /** Called after each committed save (for tests and diagnostics). */
  onSaved?: (manifest: AutosaveManifest) => void;
}

export const AUTOSAVE_DELAY_MS = 600;
export const AUTOSAVE_MAX_WAIT_MS = 1000;
const SLICE_COST = 2000;

/** Keeps one editor's document saved in its tab's slot. */
export class Autosave {
  readonly #editor: Editor;
  readonly #store: AutosaveStore | null;
  readonly #writer: SnapshotWriter | null;
  readonly #timers: AutosaveTimers;
  readonly #wallClock: () => number;
  readonly #delayMs: number;
  readonly #maxWaitMs: number;
  readonly #sliceCost: number;
  readonly #onProblem: (problem: AutosaveProblem) => void;
  readonly #onSaved: (manifest: AutosaveManifest) => void;
  readonly #offs: Unsubscribe[];
  #reported = false;
  /** There are changes not captured by a plan yet, since this time (timers.now). */
  #unsavedSince: number | null = null;
  #timer: unknown = null;
  /** The next snapshot to write (a newer capture replaces one not started). */
  #queued: { plan: SnapshotPlan; urgent: boolean } | null = null;
  #running: Promise<void> | null = null;
  #ignoring = false;
  #disposed = false;

  constructor(editor: Editor, start: AutosaveStart, options: AutosaveOptions = {}) {
    this.#editor = editor;
    this.#store = start.store;
    this.#timers = options.timers ?? systemTimers();
    this.#wallClock = options.wallClock ?? Date.now;
    this.#delayMs = options.delayMs ?? AUTOSAVE_DELAY_MS;
    this.#maxWaitMs = options.maxWaitMs ?? AUTOSAVE_MAX_WAIT_MS;
    this.#sliceCost = options.sliceCost ?? SLICE_COST;
    this.#onProblem = options.onProblem ?? (() => {});
    this.#onSaved = options.onSaved ?? (() => {});
    if (start.store === null || start.slot === null) {
      this.#writer = null;
      this.#report(start.problem ?? { kind: 'unavailable', message: 'No storage.' });
    } else {
      const { rev, keys, manifest } = start.resume;
      this.#writer = new SnapshotWriter(start.slot, rev, keys);
      if (manifest !== null && start.restored !== null && editor.scene === start.restored.scene) {
        this.#adoptRestored(manifest);
      }
    }
    this.#offs = [
      editor.on('document', () => this.#changed()),
      // Save / Save As mark the document clean without a document change.
      editor.on('file', () => this.#changed()),
    ];
  }

  /** Whether changes are waiting to be written (or being written). */
  get pending(): boolean {
    return this.#unsavedSince !== null || this.#queued !== null || this.#running !== null;
  }

  /**
   * Saves now whatever is unsaved; resolves when the store has it (or failed).
   * `urgent` (the page is being hidden or closed): one transaction, no slices.
   */
  flush(options: { urgent?: boolean } = {}): Promise<void> {
    this.#clearTimer();
    if (this.#unsavedSince !== null) this.#capture(options.urgent === true);
    return this.#running ?? Promise.resolve();
  }

  /**
   * Runs `change` (e.g. "Start fresh") without autosaving the document change
   * it makes: the store keeps the work from before it until the next change.
   * Anything unsaved before it is captured first.
   */
  withoutSaving(change: () => void): void {
    void this.flush();
    this.#ignoring = true;
    try {
      change();
    } finally {
      this.#ignoring = false;
    }
  }

  dispose(): void {
    this.#disposed = true;
    this.#clearTimer();
    for (const off of this.#offs) off();
  }

  #adoptRestored(manifest: AutosaveManifest): void {
    const writer = this.#writer!;
    const recordOf = new Map<string, string>();
    for (let i = 0; i < manifest.ids.length; i++)
      recordOf.set(manifest.ids[i], manifest.records[i]);
    const visit = (node: ReadonlySceneNode) => {
      const record = recordOf.get(node.id);
      if (record !== undefined) writer.adopt(node, record);
      for (const child of node.children) visit(child);
    };
    visit(this.#editor.scene.root);
  }

  #changed(): void {
    if (this.#ignoring || this.#disposed || this.#writer === null) return;
    const now = this.#timers.now();
    this.#unsavedSince ??= now;
    this.#clearTimer();
    const wait = Math.max(0, Math.min(this.#delayMs, this.#unsavedSince + this.#maxWaitMs - now));
    this.#timer = this.#timers.setTimeout(() => {
      this.#timer = null;
      void this.flush();
    }, wait);
  }

  #clearTimer(): void {
    if (this.#timer === null) return;
    this.#timers.clearTimeout(this.#timer);
    this.#timer = null;
  }

  /** Plans a snapshot of the document as it is now and makes sure the queue runs. */
  #capture(urgent: boolean): void {
    const writer = this.#writer;
    if (writer === null) return;
    const editor = this.#editor;
    const plan = writer.plan(editor.scene, {
      savedAt: this.#wallClock(),
      fileName: editor.fileName,
      sourceName: editor.sourceName,
      dirty: editor.dirty,
    });
    this.#unsavedSince = null;
    this.#queued = { plan, urgent };
    this.#running ??= this.#drain();
  }

  async #drain(): Promise<void> {
    try {
      while (this.#queued !== null) {
        const { plan, urgent } = this.#queued;
        this.#queued = null;
        try {
          await this.#write(plan, urgent);
          this.#onSaved(plan.manifest);
        } catch (error) {
          this.#report(problemOf(error));
          // Retried with the next change; no automatic retry (a full disk stays full).
          if (this.#queued === null) this.#unsavedSince ??= this.#timers.now();
        }
      }
    } finally {
      // In the same step as the last look at the queue: a capture right after
      // this starts a new drain instead of queueing behind one that has ended.
      this.#running = null;
    }
  }

  async #write(plan: SnapshotPlan, urgent: boolean): Promise<void> {
    const store = this.#store!;
    const writer = this.#writer!;
    const slices = urgent ? [plan.records] : this.#slices(plan.records);
    for (let i = 0; i < slices.length - 1; i++) {
      await store.write(entries(slices[i]), []);
      writer.committed(slices[i]);
      // One slice per task: let input and rendering run in between.
      await new Promise<void>((resolve) => this.#timers.setTimeout(resolve, 0));
    }
    const last = slices.at(-1) ?? [];
    // Computed now, not at planning: earlier saves may have committed records since.
    const garbage = writer.garbage(plan.manifest);
    // New assets commit with the first manifest that names them.
    const assets = plan.assets.map((a) => [a.key, a.value] as [string, unknown]);
    await store.write(
      [...entries(last), ...assets, [manifestKey(writer.slot), plan.manifest]],
      garbage,
    );
    writer.committed(
      last,
      garbage,
      plan.assets.map((a) => a.key),
    );
  }

  #slices(records: readonly PlannedRecord[]): PlannedRecord[][] {
    const slices: PlannedRecord[][] = [[]];
    let cost = 0;
    for (const record of records) {
      if (cost > 0 && cost + record.cost > this.#sliceCost) {
        slices.push([]);
        cost = 0;
      }
      slices.at(-1)!.push(record);
      cost += record.cost;
    }
    return slices;
  }

  #report(problem: AutosaveProblem): void {
    if (this.#reported) return;
    this.#reported = true;
    this.#onProblem(problem);
  }
}

function entries(records: readonly PlannedRecord[]): [string, unknown][] {
  return records.map((r) => [r.key, r.value]);
}
