// Dragging the graph editor's selected keys in time and value: one
// previewBatch per pointer move (setKeyValues + moveKeys on the document as
// it was before the drag), committed by the gesture as ONE undo step.

import type { Editor, KeyRef, KeyValueEdit } from '../../../editor/index.ts';
import type { GraphEditor } from './graph-editor.ts';
import { unitsPerPx } from './view.ts';

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

/**
 * Dragging the selected keys: each move is one previewBatch of the stored
 * values plus the pointer's value offset (every visible component curve of
 * a selected key; rotation: its Euler angle) and a whole-frame time offset.
 */
export class KeyDragSession {
  readonly #editor: Editor;
  readonly #graph: GraphEditor;
  readonly #refs: readonly KeyRef[];
  /** Refs that may move in time (frame 0 stays: it keeps every node's full state). */
  readonly #movable: readonly KeyRef[];
  readonly #lowestFrame: number;
  readonly #highestFrame: number;
  /** One entry per (selected key, visible component curve): its stored value and the curve's scale. */
  readonly #values: readonly { ref: KeyRef; component: number; stored: number; scale: number }[];

  constructor(editor: Editor, graph: GraphEditor) {
    this.#editor = editor;
    this.#graph = graph;
    this.#refs = editor.keySelection;
    this.#movable = this.#refs.filter((r) => r.frame !== 0);
    this.#lowestFrame = Math.min(...this.#movable.map((r) => r.frame), Number.POSITIVE_INFINITY);
    this.#highestFrame = Math.max(...this.#movable.map((r) => r.frame), 0);
    const values: { ref: KeyRef; component: number; stored: number; scale: number }[] = [];
    const curves = graph.plotCurves();
    for (const ref of this.#refs) {
      const node = editor.node(ref.nodeId);
      const key = node?.keys.find((k) => k.frame === ref.frame);
      const stored = key?.[ref.channel];
      if (stored === undefined) continue;
      for (const curve of curves) {
        if (curve.nodeId !== ref.nodeId || curve.channel !== ref.channel) continue;
        const value = typeof stored === 'number' ? stored : stored[curve.component];
        values.push({ ref, component: curve.component, stored: value, scale: curve.scale });
      }
    }
    this.#values = values;
  }

  move(dxPx: number, dyPx: number, lockAxis: boolean): void {
    const per = unitsPerPx(this.#graph.window, this.#graph.rect);
    const lockTime = lockAxis && Math.abs(dyPx) > Math.abs(dxPx);
    const lockValue = lockAxis && !lockTime;
    let deltaFrames = lockTime ? 0 : Math.round(dxPx * per.frames);
    // Within [0, endFrame]: past the end moveKeys would warn on every preview.
    const endFrame = this.#editor.scene.endFrame;
    if (this.#movable.length > 0) {
      deltaFrames = Math.max(
        -this.#lowestFrame,
        Math.min(deltaFrames, Math.max(0, endFrame - this.#highestFrame)),
      );
    } else deltaFrames = 0;
    const deltaDisplay = lockValue ? 0 : -dyPx * per.values;
    const edits: KeyValueEdit[] =
      deltaDisplay === 0
        ? []
        : this.#values.map((v) => ({
            ...v.ref,
            component: v.component,
            value: v.stored + deltaDisplay / v.scale,
          }));
    const n = this.#refs.length;
    const label = deltaFrames !== 0 ? `Move ${plural(n, 'key')}` : `Edit ${plural(n, 'key')}`;
    const editor = this.#editor;
    editor.previewBatch(label, () => {
      if (edits.length > 0) editor.setKeyValues(edits);
      if (deltaFrames !== 0) editor.moveKeys(this.#movable, deltaFrames);
    });
  }
}
