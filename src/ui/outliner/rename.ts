// Renaming an outliner row in place: a text field over the row's name.
// Enter or leaving the field commits, Escape cancels; only a real change is a
// command (an empty name goes to the core, which refuses it with a notice).

import type { Editor } from '../../editor/index.ts';
import { h } from '../kit/index.ts';

export class InlineRename {
  readonly #editor: Editor;
  /** Called after a rename ended while its field had focus: give focus back to the row. */
  readonly #refocus: (id: string) => void;
  #current: { id: string; row: HTMLElement; input: HTMLInputElement } | null = null;

  constructor(editor: Editor, refocus: (id: string) => void) {
    this.#editor = editor;
    this.#refocus = refocus;
  }

  /** The node being renamed, if any. */
  get id(): string | undefined {
    return this.#current?.id;
  }

  /** Opens the field over `row` (the row element of `id`), filled with the name and selected. */
  start(id: string, row: HTMLElement): void {
    this.end(false);
    const name = row.querySelector<HTMLElement>('.ke-tree-name')!;
    const input = h('input', 'ke-tree-rename', {
      type: 'text',
      'aria-label': 'Rename',
      spellcheck: 'false',
      autocomplete: 'off',
    });
    input.value = this.#editor.node(id)!.name;
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.end(true);
      else if (e.key === 'Escape') this.end(false);
      else return;
      e.preventDefault();
      e.stopPropagation();
    });
    input.addEventListener('blur', () => this.end(true));
    // Presses inside the field edit text; they must not start a row drag.
    input.addEventListener('pointerdown', (e) => e.stopPropagation());
    name.hidden = true;
    name.after(input);
    this.#current = { id, row, input };
    input.focus();
    input.select();
  }

  /** Closes the field, renaming the node when `commit` and the name really changed. */
  end(commit: boolean): void {
    const current = this.#current;
    if (current === null) return;
    this.#current = null;
    const { id, row, input } = current;
    const value = input.value.trim();
    const hadFocus = document.activeElement === input;
    input.remove();
    const name = row.querySelector<HTMLElement>('.ke-tree-name');
    if (name) name.hidden = false;
    const node = this.#editor.node(id);
    if (commit && node !== undefined && value !== node.name) this.#editor.renameNode(id, value);
    if (hadFocus) this.#refocus(id);
  }
}
