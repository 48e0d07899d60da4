// The window title follows the document: `<scene name> — Keyframe Editor`,
// with a leading "• " while there are unsaved changes.

import type { Editor, Unsubscribe } from '../../editor/index.ts';

export const APP_NAME = 'Keyframe Editor';

/** The title for a scene name and dirty state. */
export function documentTitle(sceneName: string, dirty: boolean): string {
  return `${dirty ? '• ' : ''}${sceneName} — ${APP_NAME}`;
}

/** Keeps `document.title` current; returns the unsubscribe. */
export function bindDocumentTitle(editor: Editor): Unsubscribe {
  const update = () => {
    document.title = documentTitle(editor.scene.name, editor.dirty);
  };
  update();
  const offs = [editor.on('file', update), editor.on('document', update)];
  return () => {
    for (const off of offs) off();
  };
}

/** The scene name in the header, with a dot while there are unsaved changes. */
export class SceneTitle {
  readonly dom: HTMLElement;
  readonly #editor: Editor;
  readonly #name: HTMLElement;
  readonly #offs: Unsubscribe[];

  constructor(editor: Editor) {
    this.#editor = editor;
    this.dom = document.createElement('div');
    this.dom.className = 'ke-scene-title';
    this.#name = document.createElement('span');
    this.#name.className = 'ke-scene-title-name';
    const dot = document.createElement('span');
    dot.className = 'ke-scene-title-dirty';
    dot.title = 'Unsaved changes';
    this.dom.append(this.#name, dot);
    this.#offs = [
      editor.on('file', () => this.update()),
      editor.on('document', () => this.update()),
    ];
    this.update();
  }

  update(): void {
    const { dirty, fileName } = this.#editor;
    this.#name.textContent = fileName;
    this.dom.classList.toggle('is-dirty', dirty);
    this.dom.title = dirty ? `${fileName} — unsaved changes` : fileName;
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.dom.remove();
  }
}
