// The window title names the document's file, as desktop tools do
// (`saved1.json — Keyframe Editor`, a leading "• " while there are unsaved
// changes); the header shows the scene's own name, which a file may not share.

import type { Editor, Unsubscribe } from '../../editor/index.ts';

export const APP_NAME = 'Keyframe Editor';

/** The title for a file name and dirty state. */
export function documentTitle(fileName: string, dirty: boolean): string {
  return `${dirty ? '• ' : ''}${fileName} — ${APP_NAME}`;
}

/** Keeps `document.title` current; returns the unsubscribe. */
export function bindDocumentTitle(editor: Editor): Unsubscribe {
  const update = () => {
    document.title = documentTitle(editor.sourceName, editor.dirty);
  };
  update();
  const offs = [editor.on('file', update), editor.on('document', update)];
  return () => {
    for (const off of offs) off();
  };
}

/** The scene's own name in the header (its file in the tooltip), with a dot while there are unsaved changes. */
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
    const { dirty, sourceName } = this.#editor;
    const sceneName = this.#editor.scene.name;
    this.#name.textContent = sceneName;
    this.dom.classList.toggle('is-dirty', dirty);
    const about = `Scene “${sceneName}” in ${sourceName}`;
    this.dom.title = dirty ? `${about} — unsaved changes` : about;
  }

  dispose(): void {
    for (const off of this.#offs) off();
    this.dom.remove();
  }
}
