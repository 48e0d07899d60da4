// A previewed batch: the graph editor's drags (keys in time and value, Bezier
// handles) show their result live — the document itself changes, so the
// curves, the viewport and the inspector all follow — and end as ONE undo
// step or as nothing (tldraw's mark / bail-to-mark, Theatre.js's temporary
// transaction). Each preview is a batch of ordinary commands whose edits are
// held here instead of entering the history; the next preview first reverts
// the previous one, so every preview starts from the document as it was
// before the gesture. commitPreview() turns the held edits into the step;
// cancelPreview(), and any other document change (a command, undo, redo,
// goToFrame, play, cancelDrag), reverts them first.
//
// The key selection is part of it: a preview that moves keys moves their
// selection with them (as moveKeys does), and a revert puts back the
// selection the gesture started from.

import type { Edit } from './commands/edits.ts';
import type { KeyRef } from './key-refs.ts';

export interface HeldPreview {
  /** The label of the latest preview (what Undo will say after a commit). */
  readonly label: string;
  /** The edits the preview made, in order (applied to the live document). */
  readonly edits: readonly Edit[];
  /** The key selection when the gesture's first preview began. */
  readonly keySelection: readonly KeyRef[];
}

export class PreviewBatch {
  #held: HeldPreview | null = null;
  /** The key selection before the gesture's first preview, kept across its previews. */
  #startSelection: readonly KeyRef[] | null = null;
  /** A previewBatch call is running (its commands must not cancel it). */
  open = false;

  get held(): HeldPreview | null {
    return this.#held;
  }

  /** Whether a gesture is under way (something is held, or a preview began). */
  get active(): boolean {
    return this.#startSelection !== null;
  }

  /** The start of a preview: remembers the selection the gesture began with (the first time only). */
  begin(keySelection: readonly KeyRef[]): void {
    if (this.#startSelection === null) this.#startSelection = keySelection;
  }

  hold(label: string, edits: readonly Edit[]): void {
    this.#held = { label, edits, keySelection: this.#startSelection ?? [] };
  }

  /** Forgets the held edits (reverted by the caller, or committed); ends the gesture when `end`. */
  take(end: boolean): HeldPreview | null {
    const held = this.#held;
    this.#held = null;
    if (end) this.#startSelection = null;
    return held;
  }

  /** The selection to restore after a revert. */
  get startSelection(): readonly KeyRef[] | null {
    return this.#startSelection;
  }
}
