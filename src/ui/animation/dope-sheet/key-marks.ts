// What each dope-sheet row draws: its diamonds' frames and which of them are
// selected, with a preview applied (keys being dragged or scaled drawn where
// they would land, their old places gone unless something else is left
// there). Derived, ephemeral drawing data: the key selection and the drag are
// the editor's (editor.keySelection, editor.keyDrag; a scale's landing frames
// come from scaledKeyFrame); this only indexes them so that drawing a row
// asks a Set per diamond instead of searching.

import type { Editor, KeyRef } from '../../../editor/index.ts';
import type { Channel, ReadonlyKey, ReadonlySceneNode } from '../../../scene/index.ts';
import { lowerBound } from '../timeline-draw.ts';
import { channelRowKey, type DopeRow, rowFrames, SUMMARY_KEY } from './rows.ts';

/** Keys drawn elsewhere than in the document: where `target` puts them (originals kept when `duplicate`). */
export interface KeyPreview {
  readonly refs: readonly KeyRef[];
  target(frame: number): number;
  readonly duplicate: boolean;
}

export interface RowMarks {
  /** Sorted, distinct. */
  readonly frames: readonly number[];
  readonly selected: ReadonlySet<number>;
}

const NONE: ReadonlySet<number> = new Set();

/** Frames (with how many keys there) per row key: 'summary', node id, node id + channel. */
type FrameIndex = Map<string, Map<number, number>>;

function count(index: FrameIndex, rowKey: string, frame: number): void {
  let frames = index.get(rowKey);
  if (frames === undefined) {
    frames = new Map();
    index.set(rowKey, frames);
  }
  frames.set(frame, (frames.get(frame) ?? 0) + 1);
}

/** The refs indexed by the rows that show them. */
function indexRefs(refs: readonly KeyRef[], frameOf: (ref: KeyRef) => number): FrameIndex {
  const index: FrameIndex = new Map();
  for (const ref of refs) {
    const frame = frameOf(ref);
    count(index, SUMMARY_KEY, frame);
    count(index, ref.nodeId, frame);
    count(index, channelRowKey(ref.nodeId, ref.channel), frame);
  }
  return index;
}

function channelsAt(node: ReadonlySceneNode, frame: number): number {
  const key = node.keys.find((k) => k.frame === frame);
  return key === undefined ? 0 : channelCount(key);
}

function channelCount(key: ReadonlyKey): number {
  let n = 0;
  for (const channel of ['translation', 'rotation', 'scale', 'color', 'intensity'] as Channel[]) {
    if (key[channel] !== undefined) n++;
  }
  return n;
}

/**
 * The key selection grouped for drawing: its frames (the Summary row's
 * selected diamonds) and its refs per node. One Map look-up per ref, no
 * string keys: a box select of 10 000 keys is indexed in well under a
 * millisecond, and a row's own set is made only when the row is drawn.
 */
class SelectionIndex {
  readonly frames = new Set<number>();
  readonly #byNode = new Map<string, KeyRef[]>();
  /** Each row's set, made once: the same object for as long as this selection stands. */
  readonly #ofRow = new Map<string, ReadonlySet<number>>();

  constructor(refs: readonly KeyRef[]) {
    for (const ref of refs) {
      this.frames.add(ref.frame);
      const list = this.#byNode.get(ref.nodeId);
      if (list === undefined) this.#byNode.set(ref.nodeId, [ref]);
      else list.push(ref);
    }
  }

  /** The frames of `row`'s selected diamonds. */
  of(row: DopeRow): ReadonlySet<number> {
    if (row.kind === 'summary') return this.frames;
    const refs = this.#byNode.get(row.nodeId);
    if (refs === undefined) return NONE;
    let frames = this.#ofRow.get(row.key);
    if (frames === undefined) {
      const set = new Set<number>();
      for (const ref of refs)
        if (row.channel === null || ref.channel === row.channel) set.add(ref.frame);
      frames = set;
      this.#ofRow.set(row.key, frames);
    }
    return frames;
  }
}

export class KeyMarks {
  readonly #editor: Editor;
  #selected = new SelectionIndex([]);
  #selectionRefs: readonly KeyRef[] | null = null;
  #preview: { preview: KeyPreview; from: FrameIndex; to: FrameIndex } | null = null;
  /** Keys per frame over the whole scene (for the Summary row during a drag), built on demand. */
  #totals: Map<number, number> | null = null;
  /**
   * Each row's frames (rowFrames), per row key, until the document changes:
   * the same array while the row's keys stay, so a repaint for anything else
   * (another node selected) finds the row unchanged and keeps it as drawn
   * (timeline-draw.ts unchangedRows, DiamondPaths).
   */
  readonly #frames = new Map<string, readonly number[]>();

  constructor(editor: Editor) {
    this.#editor = editor;
  }

  /** Call after a document change. */
  documentChanged(): void {
    this.#totals = null;
    this.#frames.clear();
  }

  /** Draws keys where a drag or scale would put them (null: as they are). */
  setPreview(preview: KeyPreview | null): void {
    this.#preview =
      preview === null
        ? null
        : {
            preview,
            from: indexRefs(preview.refs, (ref) => ref.frame),
            to: indexRefs(preview.refs, (ref) => preview.target(ref.frame)),
          };
  }

  get previewing(): boolean {
    return this.#preview !== null;
  }

  /** The marks of `row` now (the selection read from the editor). */
  marks(row: DopeRow): RowMarks {
    const editor = this.#editor;
    const refs = editor.keySelection;
    if (refs !== this.#selectionRefs) {
      this.#selectionRefs = refs;
      this.#selected = new SelectionIndex(refs);
    }
    const preview = this.#preview;
    if (preview === null) return { frames: this.#rowFrames(row), selected: this.#selected.of(row) };
    return this.#previewed(row, preview.preview.duplicate, preview.from, preview.to);
  }

  #previewed(row: DopeRow, duplicate: boolean, from: FrameIndex, to: FrameIndex): RowMarks {
    const frames = this.#rowFrames(row);
    const leaving = from.get(row.key);
    const arriving = to.get(row.key);
    if (leaving === undefined && arriving === undefined) {
      return { frames, selected: this.#selected.of(row) };
    }
    const kept: number[] = [];
    for (const frame of frames) {
      const moved = duplicate ? 0 : (leaving?.get(frame) ?? 0);
      if (moved === 0 || moved < this.#keysAt(row, frame)) kept.push(frame);
    }
    const selected = new Set<number>(arriving?.keys() ?? []);
    for (const frame of selected) {
      const i = lowerBound(kept, frame);
      if (kept[i] !== frame) kept.splice(i, 0, frame);
    }
    return { frames: kept, selected };
  }

  #rowFrames(row: DopeRow): readonly number[] {
    let frames = this.#frames.get(row.key);
    if (frames === undefined) {
      frames = rowFrames(this.#editor, row);
      this.#frames.set(row.key, frames);
    }
    return frames;
  }

  /** How many keys the row's diamond at `frame` stands for. */
  #keysAt(row: DopeRow, frame: number): number {
    if (row.kind === 'channel') return 1;
    if (row.kind === 'node') {
      const node = this.#editor.node(row.nodeId);
      return node === undefined ? 0 : channelsAt(node, frame);
    }
    if (this.#totals === null) {
      const totals = new Map<number, number>();
      const visit = (node: ReadonlySceneNode) => {
        for (const key of node.keys) {
          totals.set(key.frame, (totals.get(key.frame) ?? 0) + channelCount(key));
        }
        for (const child of node.children) visit(child);
      };
      visit(this.#editor.scene.root);
      this.#totals = totals;
    }
    return this.#totals.get(frame) ?? 0;
  }
}
