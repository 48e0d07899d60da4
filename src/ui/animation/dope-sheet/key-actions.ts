// The dope sheet's key commands that the keyboard and the key context menu
// share: delete, copy, paste (each one editor command, one undo step), and
// the context menu itself (Delete keys, Copy, Paste, Select all keys on this
// frame / row).

import type { Editor } from '../../../editor/index.ts';
import { openActionMenu } from '../keyframe-menu.ts';
import type { DiamondHit, DopeSheet } from './dope-sheet.ts';
import { type DopeRow, rowKeyRefs } from './rows.ts';

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

export class KeyActions {
  readonly #editor: Editor;
  readonly #sheet: DopeSheet;
  /** The nodes the copied keys came from (pasting elsewhere needs other nodes selected). */
  #copiedFrom: ReadonlySet<string> = new Set();

  constructor(editor: Editor, sheet: DopeSheet) {
    this.#editor = editor;
    this.#sheet = sheet;
  }

  delete(): void {
    this.#editor.deleteKeys(this.#editor.keySelection);
  }

  copy(): void {
    const refs = this.#editor.keySelection;
    const n = this.#editor.copyKeys(refs);
    if (n === 0) return;
    this.#copiedFrom = new Set(refs.map((r) => r.nodeId));
    this.#sheet.note(`Copied ${plural(n, 'key')}`);
  }

  /** Pastes at the playhead: onto the copied nodes, or onto the selected nodes when other ones are selected. */
  paste(): void {
    const editor = this.#editor;
    const root = editor.scene.root.id;
    const selected = editor.selection.filter((id) => id !== root);
    const elsewhere = selected.length > 0 && selected.some((id) => !this.#copiedFrom.has(id));
    editor.pasteKeys(editor.displayFrame, elsewhere ? selected : undefined);
  }

  /** The menu of a right-click on `row` (on the diamond `hit`, which it selects first unless it is selected). */
  openMenu(e: MouseEvent, row: DopeRow, hit: DiamondHit | undefined): void {
    const editor = this.#editor;
    if (hit !== undefined) {
      const refs = rowKeyRefs(editor, hit.row, hit.frame, hit.frame);
      if (!refs.some((r) => editor.isKeySelected(r.nodeId, r.channel, r.frame))) {
        editor.selectKeys(refs, 'replace');
      }
    }
    const some = editor.keySelection.length > 0;
    const frame =
      hit?.frame ?? Math.max(0, Math.round(this.#sheet.timeline.frameAtClientX(e.clientX)));
    openActionMenu(
      hit === undefined ? row.name : `Keys at frame ${frame}`,
      [
        { label: 'Delete keys', hint: 'Del', disabled: !some, run: () => this.delete() },
        { label: 'Copy', hint: 'Ctrl+C', disabled: !some, run: () => this.copy() },
        {
          label: 'Paste',
          hint: 'Ctrl+V',
          disabled: editor.keyClipboardSize === 0,
          run: () => this.paste(),
        },
        {
          label: 'Select all keys on this frame',
          disabled: false,
          run: () => editor.selectKeys(editor.keyRefs({ fromFrame: frame, toFrame: frame })),
        },
        {
          label: 'Select all keys on this row',
          disabled: false,
          run: () => editor.selectKeys(this.#sheet.rowRefs(row)),
        },
      ],
      e.clientX,
      e.clientY,
      this.#sheet.timeline.dom,
    );
  }
}
