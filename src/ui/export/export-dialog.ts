// File ▸ Export video… / Export PNG sequence… / Export frame as PNG: a
// <dialog> with the settings (export-form.ts), then, while a multi-frame
// export runs, the same dialog turned non-modal with a progress bar, so the
// editor stays usable for viewing (orbit, scrub, play); document edits are
// held by the editor core until the export ends or is cancelled, and the
// dialog says so. Cancel stops within one frame; only a finished file is
// handed to the browser as a download.

import './export.css';
import type { Editor } from '../../editor/index.ts';
import { buildDialog, h } from '../kit/index.ts';
import { ExportForm, type FormValues } from './export-form.ts';
import { progressText } from './progress-text.ts';
import type { ExportKind, ExportResultInfo, ExportService } from './service.ts';

const TITLES: Record<ExportKind, string> = {
  video: 'Export video',
  'png-sequence': 'Export PNG sequence',
  still: 'Export frame as PNG',
};

/** Remembered for the session, per kind: a second export starts from the first one's settings. */
const remembered = new Map<ExportKind, FormValues>();

function defaults(editor: Editor): FormValues {
  return {
    startFrame: 0,
    endFrame: editor.scene.endFrame,
    width: 1280,
    height: 720,
    fps: editor.scene.fps,
    format: 'mp4-h264',
    quality: 'medium',
    camera: 'view',
    includeGrid: false,
    transparent: false,
  };
}

export interface ExportDialogHost {
  readonly editor: Editor;
  readonly service: ExportService;
  /** The viewport's width / height, for the "Viewport's aspect" size preset. */
  viewportAspect(): number;
  /** Hands a finished file to the browser. */
  download(blob: Blob, fileName: string): void;
  /** An unexpected failure (the encoder broke, WebGL is missing…). */
  reportError(title: string, message: string): void;
}

/** Opens the export dialog of `kind`; resolves when it is closed (exported, cancelled or dismissed). */
export function openExportDialog(host: ExportDialogHost, kind: ExportKind): Promise<void> {
  if (host.service.busy) {
    host.reportError(
      'An export is running',
      'Wait for it to finish, or cancel it, before starting another.',
    );
    return Promise.resolve();
  }
  return new ExportDialog(host, kind).closed;
}

class ExportDialog {
  readonly closed: Promise<void>;
  readonly #host: ExportDialogHost;
  #kind: ExportKind;
  readonly #dialog: HTMLDialogElement;
  readonly #title: HTMLElement;
  readonly #body: HTMLElement;
  readonly #exportButton: HTMLButtonElement;
  readonly #cancelButton: HTMLButtonElement;
  #form!: ExportForm;
  #abort: AbortController | null = null;
  #resolve!: () => void;
  /** Focus goes back here when the dialog closes (as with the kit's other dialogs). */
  readonly #previousFocus =
    document.activeElement instanceof HTMLElement ? document.activeElement : null;

  constructor(host: ExportDialogHost, kind: ExportKind) {
    this.#host = host;
    this.#kind = kind;
    this.closed = new Promise((resolve) => {
      this.#resolve = resolve;
    });
    const parts = buildDialog(TITLES[kind], undefined);
    this.#dialog = parts.dialog;
    this.#dialog.classList.add('ke-export-dialog');
    this.#title = this.#dialog.querySelector<HTMLElement>('.ke-dialog-title')!;
    this.#body = parts.body;
    this.#cancelButton = h('button', '', { type: 'button' }, ['Cancel']);
    this.#exportButton = h('button', 'primary', { type: 'button' }, ['Export']);
    parts.actions.append(this.#cancelButton, this.#exportButton);

    this.#cancelButton.addEventListener('click', () => this.#cancel());
    this.#exportButton.addEventListener('click', () => void this.#export());
    // Escape: the modal dialog's own cancel, and while exporting (non-modal) a cancel of the export.
    this.#dialog.addEventListener('cancel', (e) => {
      e.preventDefault();
      this.#cancel();
    });
    this.#dialog.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.#abort !== null) this.#cancel();
    });
    this.#build();
    document.body.append(this.#dialog);
    this.#dialog.showModal();
    this.#focusFirst();
  }

  #build(): void {
    const { editor, service } = this.#host;
    const kind = this.#kind;
    this.#title.textContent = TITLES[kind];
    this.#body.replaceChildren();
    if (kind === 'video' && !service.canEncodeVideo) {
      // Nothing to set up: say why and offer what works.
      const offer = h('button', '', { type: 'button' }, ['Export PNG sequence…']);
      offer.addEventListener('click', () => {
        this.#kind = 'png-sequence';
        this.#build();
        this.#focusFirst();
      });
      this.#body.append(
        h('p', 'ke-dialog-message', { role: 'status' }, [
          'This browser cannot encode video: it has no WebCodecs video encoder. A PNG sequence works everywhere; a video editor or ffmpeg can turn it into a clip.',
        ]),
        offer,
      );
      this.#exportButton.hidden = true;
      return;
    }
    this.#exportButton.hidden = false;
    const values = remembered.get(kind) ?? defaults(editor);
    this.#form = new ExportForm(kind, editor, service, values, () => this.#host.viewportAspect());
    this.#body.append(this.#form.dom);
    if (kind === 'still') {
      this.#body.append(
        h('p', 'ke-dialog-message', {}, [
          `Frame ${editor.displayFrame}, as shown in the timeline.`,
        ]),
      );
    } else {
      this.#body.append(
        h('p', 'ke-dialog-message', {}, [
          'While it exports you can look around, scrub and play; document edits wait until the export ends (or cancel it).',
        ]),
      );
    }
  }

  #focusFirst(): void {
    (this.#body.querySelector('input, select, button') as HTMLElement | null)?.focus();
  }

  async #export(): Promise<void> {
    if (this.#abort !== null) return;
    // Commits a half-typed number (fields commit on blur).
    if (
      document.activeElement instanceof HTMLElement &&
      this.#dialog.contains(document.activeElement)
    ) {
      document.activeElement.blur();
    }
    const values = this.#form.values();
    const { service, editor } = this.#host;
    const kind = this.#kind;
    const errors = service.check(kind, values);
    this.#form.showErrors(errors);
    if (Object.keys(errors).length > 0) return;
    remembered.set(kind, values);

    let result: ExportResultInfo;
    if (kind === 'still') {
      this.#exportButton.disabled = true;
      result = await service.exportStill({ ...values, frame: editor.displayFrame });
      this.#exportButton.disabled = false;
    } else {
      result = await this.#runWithProgress(values);
    }
    this.#finish(result);
  }

  async #runWithProgress(values: FormValues): Promise<ExportResultInfo> {
    const { service } = this.#host;
    const abort = new AbortController();
    this.#abort = abort;
    const bar = h('progress', 'ke-export-progress', {
      'aria-label': 'Export progress',
      max: 1,
      value: 0,
    });
    const text = h('p', 'ke-export-progress-text', { 'aria-live': 'polite' }, ['Starting…']);
    const summary = `Frames ${values.startFrame}–${values.endFrame} · ${values.width} × ${values.height}`;
    const panel = h('div', 'ke-export-running', {}, [
      h('p', 'ke-dialog-message', {}, [summary]),
      bar,
      text,
    ]);
    this.#body.append(panel);
    // A compact panel while it runs: the settings are hidden (and disabled), the progress shows.
    this.#form.dom.hidden = true;
    this.#form.setDisabled(true);
    this.#exportButton.hidden = true;
    // Non-modal while it runs: the editor behind stays usable for viewing.
    this.#dialog.close();
    this.#dialog.classList.add('ke-export-busy');
    this.#dialog.show();
    this.#cancelButton.focus();
    const hooks = {
      signal: abort.signal,
      onProgress: (p: {
        done: number;
        total: number;
        elapsedMs: number;
        remainingMs: number | null;
      }) => {
        bar.max = p.total;
        bar.value = p.done;
        bar.setAttribute('aria-valuetext', `${p.done} of ${p.total} frames`);
        text.textContent = progressText(p);
      },
    };
    const result =
      this.#kind === 'video'
        ? await service.exportVideo(values, hooks)
        : await service.exportPngSequence(values, hooks);
    this.#abort = null;
    panel.remove();
    this.#form.dom.hidden = false;
    this.#form.setDisabled(false);
    this.#exportButton.hidden = false;
    this.#dialog.classList.remove('ke-export-busy');
    return result;
  }

  #finish(result: ExportResultInfo): void {
    switch (result.status) {
      case 'done':
        this.#host.download(result.blob, result.fileName);
        this.#close();
        return;
      case 'cancelled':
        this.#close();
        return;
      case 'refused':
        this.#modalAgain();
        this.#form.showErrors(result.errors);
        return;
      case 'failed':
        this.#close();
        this.#host.reportError(`${TITLES[this.#kind]} failed`, result.message);
        return;
    }
  }

  /** Back to the modal settings form (after a refusal found only when the export started). */
  #modalAgain(): void {
    if (!this.#dialog.open || this.#dialog.matches(':modal')) return;
    this.#dialog.close();
    this.#dialog.showModal();
  }

  #cancel(): void {
    if (this.#abort !== null) {
      this.#abort.abort();
      return;
    }
    this.#close();
  }

  #close(): void {
    if (this.#dialog.open) this.#dialog.close();
    this.#dialog.remove();
    if (this.#previousFocus?.isConnected) this.#previousFocus.focus();
    this.#resolve();
  }
}
