// File ▸ "Export glTF (.glb)…": the document as one binary glTF, downloaded as
// `<scene name>.glb`. The encoder is injected (main.ts passes src/gltf's
// exportGlb: ui never imports gltf), so this stays the thin UI layer: ask,
// download, tell the user what did not carry over.

import type { Editor } from '../../editor/index.ts';
import type { Scene } from '../../scene/index.ts';
import type { Alerts } from './alerts.ts';

/** What main.ts wires in from src/gltf. */
export interface GltfServices {
  /** The scene as .glb bytes, with a sentence per thing glTF could not hold. */
  exportGlb(scene: Scene): Promise<{ bytes: Uint8Array; notes: string[] }>;
  download(blob: Blob, fileName: string): void;
}

export class GltfFiles {
  readonly #editor: Editor;
  readonly #alerts: Alerts;
  readonly #services: GltfServices;

  constructor(editor: Editor, alerts: Alerts, services: GltfServices) {
    this.#editor = editor;
    this.#alerts = alerts;
    this.#services = services;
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
