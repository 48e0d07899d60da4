// File handling: New (confirming when there are unsaved changes), Open… (a
// labelled file input), dropping a file on the window, Save / Save As…
// (download `<scene name>.json`) and the bundled sample scenes.
//
// Loading goes through Editor.openFile, which parses and replaces the
// document as one undoable step or throws without touching anything; on a
// throw we only show the loader's message — nothing else is reset.

import '../kit/overlays.css';
import { type Editor, type LoadedFile, loadSceneFile } from '../../editor/index.ts';
import { confirmDialog, h, icon, promptDialog } from '../kit/index.ts';
import type { Alerts } from './alerts.ts';

/** What the Open… picker offers: JSON scenes, and the original modeler's text / YAML files. */
export const SCENE_FILE_ACCEPT = '.json,.txt,.yaml,.yml';

export interface SampleScene {
  /** File stem, e.g. 'robot-arm'. */
  id: string;
  /** Menu label, e.g. 'Robot arm'. */
  name: string;
  fileName: string;
  load(): Promise<string>;
}

// Bundled by Vite as lazy raw-text chunks: each sample is fetched only when
// opened. The JSON schema lives beside the samples but is not a scene.
const SAMPLE_SOURCES = import.meta.glob<string>('/scenes/*.json', {
  query: '?raw',
  import: 'default',
});

/** 'robot-arm' → 'Robot arm'. */
export function sampleLabel(stem: string): string {
  const words = stem.replace(/[-_]+/g, ' ').trim();
  return words.charAt(0).toUpperCase() + words.slice(1);
}

/** The bundled samples in scenes/, sorted by label. */
export function sampleScenes(): SampleScene[] {
  return Object.entries(SAMPLE_SOURCES)
    .filter(([path]) => !path.endsWith('.schema.json'))
    .map(([path, load]) => {
      const fileName = path.slice(path.lastIndexOf('/') + 1);
      const id = fileName.replace(/\.json$/, '');
      return { id, name: sampleLabel(id), fileName, load };
    })
    .sort((a, b) => a.name.localeCompare(b.name));
}

function errorMessage(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

export interface SceneFilesOptions {
  /** Called after a file or sample opened successfully (e.g. to frame the new scene). */
  onOpened?: () => void;
  /** A dropped file this returns true for is handed to `onModelFile` instead of being opened (glTF models). */
  isModelFile?: (fileName: string) => boolean;
  onModelFile?: (file: File) => void;
}

export class SceneFiles {
  /** Holds the hidden file input and the drop overlay. */
  readonly dom: HTMLElement;
  readonly samples: readonly SampleScene[] = sampleScenes();
  readonly #editor: Editor;
  readonly #alerts: Alerts;
  readonly #input: HTMLInputElement;
  readonly #overlay: HTMLElement;
  readonly #options: SceneFilesOptions;
  readonly #onOpened: () => void;
  /** dragenter/dragleave fire for every child crossed; count them to know when the drag left the window. */
  #dragDepth = 0;

  constructor(editor: Editor, alerts: Alerts, options: SceneFilesOptions = {}) {
    this.#editor = editor;
    this.#alerts = alerts;
    this.#onOpened = options.onOpened ?? (() => {});
    this.#options = options;
    this.dom = h('div', 'ke-files');
    // Visually hidden, but labelled and in the accessibility tree so that
    // tests and assistive tech can reach it; the menu item clicks it.
    this.#input = h('input', 'ke-visually-hidden', {
      type: 'file',
      accept: SCENE_FILE_ACCEPT,
      'aria-label': 'Open scene file',
      tabindex: -1,
    });
    this.#input.addEventListener('change', () => {
      const file = this.#input.files?.[0];
      // Reset so that choosing the same file again still fires `change`.
      this.#input.value = '';
      if (file) void this.openFile(file);
    });
    this.#overlay = h('div', 'ke-drop-overlay', { 'aria-hidden': 'true' });
    const card = h('div', 'ke-drop-card');
    card.append(
      icon('file', 28),
      h('p', 'ke-drop-title', {}, ['Drop to open']),
      h('p', 'ke-drop-hint', {}, ['Scene JSON, or an original modeler .txt / .yaml file']),
    );
    this.#overlay.append(card);
    this.dom.append(this.#input, this.#overlay);
    window.addEventListener('dragenter', this.#onDragEnter);
    window.addEventListener('dragover', this.#onDragOver);
    window.addEventListener('dragleave', this.#onDragLeave);
    window.addEventListener('drop', this.#onDrop);
  }

  /** File ▸ New: asks first when there are unsaved changes. */
  async newScene(): Promise<void> {
    if (!(await this.#confirmDiscard('Start a new scene?'))) return;
    this.#editor.newScene();
    this.#onOpened();
  }

  /** File ▸ Open…: the browser's file picker (must run inside a user gesture). */
  chooseFile(): void {
    this.#input.click();
  }

  /** Opens a chosen or dropped file; asks first when there are unsaved changes. */
  async openFile(file: File): Promise<void> {
    let text: string;
    try {
      text = await file.text();
    } catch (error) {
      this.#alerts.error(`Could not read “${file.name}”`, errorMessage(error));
      return;
    }
    await this.openText(file.name, text);
  }

  /**
   * Opens scene text. A file that fails to load shows the loader's message and
   * changes nothing; a good one asks first when there are unsaved changes.
   * Resolves to whether the scene was opened.
   */
  async openText(fileName: string, text: string): Promise<boolean> {
    const loaded = this.#read(fileName, text);
    if (loaded === null || !(await this.#confirmDiscard(`Open “${fileName}”?`))) return false;
    this.#editor.openLoaded(fileName, loaded);
    this.#onOpened();
    return true;
  }

  /** Like openText, without asking about unsaved changes (the user already chose to drop them). */
  replaceWithText(fileName: string, text: string): boolean {
    const loaded = this.#read(fileName, text);
    if (loaded === null) return false;
    this.#editor.openLoaded(fileName, loaded);
    this.#onOpened();
    return true;
  }

  #read(fileName: string, text: string): LoadedFile | null {
    try {
      return loadSceneFile(fileName, text);
    } catch (error) {
      this.#alerts.error(`Could not open “${fileName}”`, errorMessage(error));
      return null;
    }
  }

  async openSample(id: string): Promise<void> {
    const sample = this.samples.find((s) => s.id === id);
    if (sample === undefined) return;
    let text: string;
    try {
      text = await sample.load();
    } catch (error) {
      this.#alerts.error(`Could not load the sample “${sample.name}”`, errorMessage(error));
      return;
    }
    await this.openText(sample.fileName, text);
  }

  /** File ▸ Save: downloads the document under its file's name (`<scene name>.json` if it has none) and marks it saved. */
  save(fileName?: string): void {
    const saved = this.#editor.save(fileName);
    download(saved.fileName, saved.text);
  }

  /**
   * File ▸ Export as CS 4621 scene (.txt)…: downloads the document in the
   * 2013 modeler's format; the editor's notice says what the format dropped.
   */
  exportLegacy(): void {
    const { fileName, text } = this.#editor.exportLegacy();
    download(fileName, text, 'text/plain');
  }

  /** File ▸ Save As…: asks for the scene name (renaming the scene if it changed), then saves. */
  async saveAs(): Promise<void> {
    const current = this.#editor.scene.name;
    const name = await promptDialog({
      title: 'Save As',
      message: 'The scene is downloaded as a JSON file named after it.',
      label: 'Scene name',
      value: current,
      confirmLabel: 'Save',
      validate: (value) =>
        /[\\/:*?"<>|]/.test(value) ? 'A file name cannot contain \\ / : * ? " < > |' : null,
    });
    if (name === null) return;
    if (name !== current) this.#editor.setSceneName(name);
    this.save(name);
  }

  dispose(): void {
    window.removeEventListener('dragenter', this.#onDragEnter);
    window.removeEventListener('dragover', this.#onDragOver);
    window.removeEventListener('dragleave', this.#onDragLeave);
    window.removeEventListener('drop', this.#onDrop);
    this.dom.remove();
  }

  async #confirmDiscard(title: string): Promise<boolean> {
    if (!this.#editor.dirty) return true;
    return confirmDialog({
      title,
      message: `“${this.#editor.scene.name}” has unsaved changes. They will be lost.`,
      confirmLabel: 'Discard changes',
      danger: true,
    });
  }

  #showOverlay(on: boolean): void {
    this.#overlay.classList.toggle('is-visible', on);
  }

  readonly #onDragEnter = (e: DragEvent): void => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    this.#dragDepth++;
    this.#showOverlay(true);
  };

  readonly #onDragOver = (e: DragEvent): void => {
    if (!hasFiles(e)) return;
    // Without this the browser would navigate to the dropped file.
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
  };

  readonly #onDragLeave = (e: DragEvent): void => {
    if (!hasFiles(e)) return;
    this.#dragDepth = Math.max(0, this.#dragDepth - 1);
    if (this.#dragDepth === 0) this.#showOverlay(false);
  };

  readonly #onDrop = (e: DragEvent): void => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    this.#dragDepth = 0;
    this.#showOverlay(false);
    const file = e.dataTransfer?.files[0];
    if (file && this.#options.onModelFile && this.#options.isModelFile?.(file.name)) {
      this.#options.onModelFile(file);
    } else if (file) void this.openFile(file);
  };
}

function hasFiles(e: DragEvent): boolean {
  return e.dataTransfer?.types.includes('Files') ?? false;
}

/** Hands `text` to the browser as a download named `fileName`. */
function download(fileName: string, text: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = h('a', '', { href: url, download: fileName });
  document.body.append(a);
  a.click();
  a.remove();
  // Revoking at once can cancel the download in some browsers; a minute is plenty.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
