// A key drag: the dope sheet's live move, duplicate (Shift+D) or time scale
// (S / Alt+drag) of some keys. It previews without touching the document —
// the UI draws each dragged key at keyDragFrame(frame) — and commit makes ONE
// undo step (tldraw's mark / bail-to-mark, Theatre.js's temp transaction), so
// dragging 10 000 keys costs one edit, not one per mouse move.

import { SCENE_LIMITS } from '../scene/index.ts';
import { scaledFrame } from './commands/key-commands.ts';
import type { KeyRef } from './key-refs.ts';

export type KeyDragMode = 'move' | 'duplicate' | 'scale';

export interface KeyDrag {
  readonly refs: readonly KeyRef[];
  readonly mode: KeyDragMode;
  /** move / duplicate: whole frames, clamped so that no key would leave [0, maxFrame]. */
  readonly deltaFrames: number;
  /** scale: the factor (1 until previewed), never one that would put a key outside [0, maxFrame]. */
  readonly factor: number;
  /** scale: the frame the keys scale about (the playhead by default). */
  readonly pivotFrame: number;
}

/** Where a dragged key that sits at `frame` is shown now; frame-0 keys never move (their duplicates do). */
export function draggedFrame(drag: KeyDrag, frame: number): number {
  if (frame === 0 && drag.mode !== 'duplicate') return 0;
  return drag.mode === 'scale'
    ? scaledFrame(frame, drag.factor, drag.pivotFrame)
    : frame + drag.deltaFrames;
}

/** The drag state with the frame span of its movable keys, for clamping. */
export class KeyDragState {
  drag: KeyDrag;
  readonly #lowest: number;
  readonly #highest: number;

  constructor(refs: readonly KeyRef[], mode: KeyDragMode, pivotFrame: number) {
    this.drag = Object.freeze({ refs, mode, deltaFrames: 0, factor: 1, pivotFrame });
    const movable = refs
      .filter((ref) => ref.frame !== 0 || mode === 'duplicate')
      .map((ref) => ref.frame);
    this.#lowest = movable.length > 0 ? Math.min(...movable) : 0;
    this.#highest = movable.length > 0 ? Math.max(...movable) : 0;
  }

  /** Sets a move offset; returns whether it changed. */
  offset(deltaFrames: number): boolean {
    const delta =
      Math.min(
        Math.max(Math.round(deltaFrames), -this.#lowest),
        SCENE_LIMITS.maxFrame - this.#highest,
      ) + 0;
    if (delta === this.drag.deltaFrames) return false;
    this.drag = Object.freeze({ ...this.drag, deltaFrames: delta });
    return true;
  }

  /** Sets a scale factor unless it would put a key outside [0, maxFrame]; returns whether it changed. */
  scale(factor: number): boolean {
    const { pivotFrame } = this.drag;
    const ends = [
      scaledFrame(this.#lowest, factor, pivotFrame),
      scaledFrame(this.#highest, factor, pivotFrame),
    ];
    if (ends.some((f) => f < 0 || f > SCENE_LIMITS.maxFrame)) return false;
    if (factor === this.drag.factor) return false;
    this.drag = Object.freeze({ ...this.drag, factor });
    return true;
  }
}
