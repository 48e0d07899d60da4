// File ▸ "Export glTF (.glb)…": the document as one binary glTF, downloaded as
// `<scene name>.glb`. File ▸ "Import glTF…" (and a dropped .glb / .gltf): the
// model's node hierarchy and first animation as a new group named after the
// file, one undo step. src/gltf is injected (main.ts passes it in: ui never
// imports gltf), so this stays the thin UI layer: ask, download or insert,
// tell the user what did not carry over. A refused file changes nothing.
// The file's .glb bytes join Scene.assets in the same undo step (the model's
// meshes draw from them).

import type { Editor } from '../../editor/index.ts';
import type { Asset, GroupNode, ReadonlyScene } from '../../scene/index.ts';
import { h } from '../kit/index.ts';
import type { Alerts } from './alerts.ts';

/** The file types File ▸ Import glTF… offers and a drop is routed here for. */
export const MODEL_FILE_ACCEPT = '.glb,.gltf';

/** Whether a file name is a glTF model (by extension). */
export function isModelFileName(name: string): boolean {
  return /\.(glb|gltf)$/i.test(name);
}

/** What main.ts wires in from src/gltf. */
export interface GltfServices {
  /** The scene as .glb bytes, with a sentence per thing glTF could not hold. */
  exportGlb(scene: ReadonlyScene): Promise<{ bytes: Uint8Array; notes: string[] }>;
  download(blob: Blob, fileName: string): void;
  /**
   * The model in `bytes` as a detached group for `scene` (fresh ids), the
   * assets its meshes draw from, its last keyed frame and warnings; rejects
   * with a message for the user.
   */
  importModel(
    bytes: Uint8Array,
    fileName: string,
    scene: ReadonlyScene,
  ): Promise<{
    group: GroupNode;
    assets: Record<string, Asset>;
    lastFrame: number;
    warnings: string[];
  }>;
}

export class GltfFiles {
  readonly #editor: Editor;
  readonly #alerts: Alerts;
  readonly #services: GltfServices;
  /** Hidden file input of File ▸ Import glTF… (the shell appends `dom`). */
  readonly dom: HTMLInputElement;

  constructor(editor: Editor, alerts: Alerts, services: GltfServices) {
    this.#editor = editor;
    this.#alerts = alerts;
    this.#services = services;
    // Visually hidden but labelled, like the Open input (tests reach it by name).
    this.dom = h('input', 'ke-visually-hidden', {
      type: 'file',
      accept: MODEL_FILE_ACCEPT,
      'aria-label': 'Import glTF model file',
      tabindex: -1,
    });
    this.dom.addEventListener('change', () => {
      const file = this.dom.files?.[0];
      this.dom.value = '';
      if (file) void this.importFile(file);
    });
  }

  /** File ▸ Import glTF…: the browser's file picker (must run inside a user gesture). */
  chooseModel(): void {
    this.dom.click();
  }

  /**
   * Adds the model in `file` under the root as a group named after the file
   * (one undo step, the timeline lengthened to the model's animation if it
   * is longer); a refused file shows why and changes nothing.
   */
  async importFile(file: File): Promise<void> {
    try {
      const bytes = new Uint8Array(await file.arrayBuffer());
      const editor = this.#editor;
      const { group, assets, lastFrame, warnings } = await this.#services.importModel(
        bytes,
        file.name,
        editor.scene,
      );
      editor.batch(`Import ${file.name}`, () => {
        const inserted = editor.insertNodes(group, undefined, `Import ${file.name}`, assets);
        if (inserted !== '' && lastFrame > editor.scene.endFrame) editor.setEndFrame(lastFrame);
      });
      if (warnings.length > 0) this.#alerts.toast('warning', warnings.join(' '));
    } catch (error) {
      this.#alerts.error(
        `Could not import “${file.name}”`,
        error instanceof Error ? error.message : String(error),
      );
    }
  }

  /** The .glb's name: the document's file name with `.glb` for `.json`. */
  get exportFileName(): string {
    return this.#editor.fileName.replace(/\.json$/, '.glb');
  }

  /** Downloads the document as `<scene name>.glb`; a failure is reported, the document untouched. */
  async exportGlb(): Promise<void> {
    const fileName = this.exportFileName;
    try {
      const { bytes, notes } = await this.#services.exportGlb(this.#editor.scene);
      const blob = new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' });
      this.#services.download(blob, fileName);
      const more = notes.length > 0 ? ` ${notes.join(' ')}` : '';
      this.#alerts.toast(notes.length > 0 ? 'warning' : 'info', `Exported ${fileName}.${more}`);
    } catch (error) {
      this.#alerts.error(
        `Could not export “${fileName}”`,
        error instanceof Error ? error.message : String(error),
      );
    }
  }
}
