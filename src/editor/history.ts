// Undo/redo stacks (after tldraw's HistoryManager and three.js editor's
// History): a new entry clears redo; a run of entries with the same merge
// key, each within `mergeWindowMs` of the previous, folds into one; the
// oldest entries are dropped past `limit`. The payload is opaque here — the
// editor stores edit lists and knows how to apply and revert them.
//
// Dirty tracking: every entry gets a unique serial; the document is clean
// when the serial of the state we are at equals the one recorded at the last
// save/open. Undoing back to that point makes it clean again; a new entry
// after undoing past it makes it unreachable (dirty until the next save).

export interface HistoryEntry<T> {
  readonly label: string;
  readonly payload: T;
  readonly mergeKey: string | undefined;
  /** Clock time (ms) of the last change folded into this entry. */
  readonly time: number;
  readonly serial: number;
}

export interface HistoryOptions<T> {
  /** Entries kept; the oldest are dropped beyond it. */
  limit?: number;
  mergeWindowMs?: number;
  /** Combines the payload of an entry with that of a following one. */
  merge: (first: T, second: T) => T;
}

export class History<T> {
  readonly limit: number;
  readonly mergeWindowMs: number;
  readonly #merge: (first: T, second: T) => T;
  #undo: HistoryEntry<T>[] = [];
  #redo: HistoryEntry<T>[] = [];
  #nextSerial = 1;
  /** Serial of the state below the oldest kept entry (0 = the initial document). */
  #baseSerial = 0;
  #savedSerial: number | null = 0;

  constructor(options: HistoryOptions<T>) {
    this.limit = options.limit ?? 1000;
    this.mergeWindowMs = options.mergeWindowMs ?? 1000;
    this.#merge = options.merge;
  }

  get undoLabel(): string | null {
    return this.#undo.at(-1)?.label ?? null;
  }

  get redoLabel(): string | null {
    return this.#redo.at(-1)?.label ?? null;
  }

  get undoDepth(): number {
    return this.#undo.length;
  }

  get redoDepth(): number {
    return this.#redo.length;
  }

  get dirty(): boolean {
    return this.#currentSerial() !== this.#savedSerial;
  }

  /** Records a step that has already been applied. Returns whether it merged into the previous one. */
  push(label: string, payload: T, mergeKey: string | undefined, now: number): boolean {
    this.#redo.length = 0;
    const top = this.#undo.at(-1);
    const canMerge =
      top !== undefined &&
      mergeKey !== undefined &&
      top.mergeKey === mergeKey &&
      now - top.time <= this.mergeWindowMs &&
      // Never fold into the saved state: it must stay reachable by undo.
      top.serial !== this.#savedSerial;
    if (canMerge) {
      this.#undo[this.#undo.length - 1] = {
        ...top,
        label,
        payload: this.#merge(top.payload, payload),
        time: now,
      };
      return true;
    }
    this.#undo.push({ label, payload, mergeKey, time: now, serial: this.#nextSerial++ });
    if (this.#undo.length > this.limit) {
      const dropped = this.#undo.splice(0, this.#undo.length - this.limit);
      this.#baseSerial = dropped.at(-1)!.serial;
    }
    return false;
  }

  /** Moves the newest step to the redo stack and returns it (the caller reverts it). */
  undo(): HistoryEntry<T> | undefined {
    const entry = this.#undo.pop();
    if (entry !== undefined) this.#redo.push(entry);
    return entry;
  }

  /** Moves the newest undone step back and returns it (the caller re-applies it). */
  redo(): HistoryEntry<T> | undefined {
    const entry = this.#redo.pop();
    if (entry !== undefined) this.#undo.push(entry);
    return entry;
  }

  /** Ends merging into the newest step (e.g. after a save or a frame change). */
  seal(): void {
    const top = this.#undo.at(-1);
    if (top !== undefined) this.#undo[this.#undo.length - 1] = { ...top, mergeKey: undefined };
  }

  /** The current state is what is on disk. */
  markSaved(): void {
    this.#savedSerial = this.#currentSerial();
  }

  /** No state in the history is on disk (e.g. work restored from an autosave): dirty until markSaved. */
  markUnsaved(): void {
    this.#savedSerial = null;
  }

  #currentSerial(): number {
    return this.#undo.at(-1)?.serial ?? this.#baseSerial;
  }
}
