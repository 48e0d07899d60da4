// Batches: several commands the user sees as one gesture recorded as ONE undo
// step with one label (tldraw's HistoryManager.batch, three.js editor's
// MultiCmdsCommand). While a batch is open, each command still runs in its own
// Transaction (so a refused command rolls back alone, with its notice), but its
// edits are appended here instead of becoming a history entry; the outermost
// batch pushes them all at the end. Nested batches fold into the outer one.
//
// Each batch level is atomic: an exception thrown by the batch's function
// reverts exactly the edits made since that level began (inner levels included)
// and leaves the enclosing level's earlier edits alone.

import { type Edit, revertEdits } from './commands/edits.ts';
import type { DocumentStore } from './document.ts';

/** What the document change at the end of a batch must also do (the union over its commands). */
export interface ChangeOptions {
  /** Drop every pending edit (undo, redo, New, Open) instead of only those of vanished nodes. */
  discardPending?: boolean;
  /** Clear the selection and go to frame 0 (New, Open). */
  reset?: boolean;
  /** The new state is the saved one (New, Open). */
  markSaved?: boolean;
}

export class BatchRecorder {
  readonly edits: Edit[] = [];
  readonly options: ChangeOptions = {};
  /** A `selection` event was held back until the batch ends (the UI has not seen its document yet). */
  selectionChanged = false;
  /** Something was edited and then reverted (an exception): the store's caches were rebuilt. */
  reverted = false;

  /** Appends one finished command's edits and change options. */
  record(edits: readonly Edit[], options: ChangeOptions): void {
    // A loop, not push(...edits): a command may make 10 000 edits.
    for (const edit of edits) this.edits.push(edit);
    if (edits.length === 0) return;
    if (options.discardPending) this.options.discardPending = true;
    if (options.reset) this.options.reset = true;
    if (options.markSaved) this.options.markSaved = true;
  }

  /** A position to roll back to. */
  mark(): number {
    return this.edits.length;
  }

  /** Reverts and forgets every edit recorded since `mark`. */
  revertTo(store: DocumentStore, mark: number): void {
    const undone = this.edits.splice(mark);
    if (undone.length === 0) return;
    revertEdits(store, undone);
    this.reverted = true;
  }
}
