// The editor's exports in one service: checks settings, snapshots the
// document, holds document edits while a multi-frame export runs, renders
// offscreen and encodes. The UI asks it and downloads what it returns; it
// never touches the DOM.

import type { Editor } from '../../editor/index.ts';
import { cloneScene, type Scene } from '../../scene/index.ts';
import { FrameRenderer, maxRenderSize, type RenderCamera } from '../render-out.ts';
import {
  bitrateFor,
  hasVideoEncoder,
  type QualityId,
  supportedConfig,
  supportedFormats,
  type VideoFormatId,
  videoFormat,
} from './formats.ts';
import { EXPORT_MEASURES, type ExportHooks, type ExportTiming } from './frame-loop.ts';
import { encodePngSequence, renderStill } from './png.ts';
import {
  checkFps,
  checkRange,
  checkSize,
  type ExportKind,
  type ExportSize,
  type FieldErrors,
  type FrameRange,
} from './settings.ts';
import { encodeVideo } from './video.ts';

/** 'view': the viewport's current camera; 'frame-all': the whole document from the default three-quarter view. */
export type ExportCamera = 'view' | 'frame-all';

interface CommonSettings extends ExportSize {
  readonly camera: ExportCamera;
  readonly includeGrid: boolean;
}

export interface VideoSettings extends CommonSettings, FrameRange {
  readonly fps: number;
  readonly format: VideoFormatId;
  readonly quality: QualityId;
}

export interface PngSequenceSettings extends CommonSettings, FrameRange {
  readonly transparent: boolean;
}

export interface StillSettings extends CommonSettings {
  readonly frame: number;
  readonly transparent: boolean;
}

export type ExportOutcome =
  | {
      readonly status: 'done';
      readonly blob: Blob;
      readonly fileName: string;
      readonly timing: ExportTiming | null;
    }
  | { readonly status: 'cancelled' }
  | { readonly status: 'refused'; readonly errors: FieldErrors }
  | { readonly status: 'failed'; readonly message: string };

/** The formats offered for a size: id and label, in the dialog's order. */
export interface OfferedFormat {
  readonly id: VideoFormatId;
  readonly label: string;
}

function hasErrors(errors: FieldErrors): boolean {
  return Object.keys(errors).length > 0;
}

export class RenderOut {
  readonly #editor: Editor;
  readonly #viewCamera: () => RenderCamera;
  #busy = false;

  /** `viewCamera` reads the viewport's current camera (Viewport.renderCamera). */
  constructor(editor: Editor, viewCamera: () => RenderCamera) {
    this.#editor = editor;
    this.#viewCamera = viewCamera;
  }

  /** Whether WebCodecs video encoding exists here (if not, only PNG exports work). */
  get canEncodeVideo(): boolean {
    return hasVideoEncoder();
  }

  /** Whether an export is running (one at a time). */
  get busy(): boolean {
    return this.#busy;
  }

  /** The largest width or height the renderer can draw. */
  get maxSize(): number {
    return maxRenderSize();
  }

  /** The video formats this browser can encode at this size, rate and quality. */
  async formats(
    width: number,
    height: number,
    fps: number,
    quality: QualityId,
  ): Promise<OfferedFormat[]> {
    const found = await supportedFormats(width, height, fps, quality);
    return found.map(({ format }) => ({ id: format.id, label: format.label }));
  }

  /** The settings' problems by field (synchronous checks; the encoder's own limits are asked at export). */
  check(kind: ExportKind, settings: Partial<VideoSettings & PngSequenceSettings>): FieldErrors {
    const lastFrame = this.#editor.scene.endFrame;
    const errors: FieldErrors = {};
    if (kind !== 'still' && settings.startFrame !== undefined && settings.endFrame !== undefined) {
      Object.assign(
        errors,
        checkRange({ startFrame: settings.startFrame, endFrame: settings.endFrame }, lastFrame),
      );
    }
    if (settings.width !== undefined && settings.height !== undefined) {
      Object.assign(
        errors,
        checkSize({ width: settings.width, height: settings.height }, kind, this.maxSize),
      );
    }
    if (kind === 'video' && settings.fps !== undefined)
      Object.assign(errors, checkFps(settings.fps));
    return errors;
  }

  async exportVideo(settings: VideoSettings, hooks: ExportHooks = {}): Promise<ExportOutcome> {
    const errors = this.check('video', settings);
    if (hasErrors(errors)) return { status: 'refused', errors };
    if (!hasVideoEncoder()) {
      return {
        status: 'refused',
        errors: { format: 'This browser cannot encode video (no WebCodecs).' },
      };
    }
    const format = videoFormat(settings.format);
    const { width, height, fps } = settings;
    const encoding = await supportedConfig(
      format,
      width,
      height,
      fps,
      bitrateFor(settings.quality, width, height, fps),
    );
    if (encoding === null) {
      const message = `${format.label} cannot encode ${width}×${height} at ${fps} fps here (over the encoder's limit).`;
      return { status: 'refused', errors: { width: message } };
    }
    const job = { startFrame: settings.startFrame, endFrame: settings.endFrame, fps, encoding };
    return this.#run(
      'Exporting video',
      `${this.#baseName()}.${format.extension}`,
      settings,
      false,
      hooks,
      (r) => encodeVideo(r, job, hooks),
    );
  }

  async exportPngSequence(
    settings: PngSequenceSettings,
    hooks: ExportHooks = {},
  ): Promise<ExportOutcome> {
    const errors = this.check('png-sequence', settings);
    if (hasErrors(errors)) return { status: 'refused', errors };
    const base = this.#baseName();
    return this.#run(
      'Exporting PNG sequence',
      `${base}-png.zip`,
      settings,
      settings.transparent,
      hooks,
      (r) => encodePngSequence(r, settings.startFrame, settings.endFrame, base, hooks),
    );
  }

  /** Frame `settings.frame` as one PNG (quick: edits are not held). */
  async exportStill(settings: StillSettings): Promise<ExportOutcome> {
    const errors = this.check('still', settings);
    if (hasErrors(errors)) return { status: 'refused', errors };
    let renderer: FrameRenderer | null = null;
    try {
      renderer = this.#renderer(cloneScene(this.#editor.scene), settings, settings.transparent);
      const blob = await renderStill(renderer, settings.frame);
      const frame = String(settings.frame).padStart(4, '0');
      return { status: 'done', blob, fileName: `${this.#baseName()}_${frame}.png`, timing: null };
    } catch (error) {
      return { status: 'failed', message: error instanceof Error ? error.message : String(error) };
    } finally {
      renderer?.dispose();
    }
  }

  /** One multi-frame export: snapshot, hold edits, render, always release and dispose. */
  async #run(
    holdReason: string,
    fileName: string,
    settings: CommonSettings,
    transparent: boolean,
    hooks: ExportHooks,
    encode: (renderer: FrameRenderer) => Promise<{ blob: Blob; timing: ExportTiming } | null>,
  ): Promise<ExportOutcome> {
    if (this.#busy) return { status: 'failed', message: 'Another export is running.' };
    if (hooks.signal?.aborted === true) return { status: 'cancelled' };
    this.#busy = true;
    const release = this.#editor.holdEdits(holdReason);
    let renderer: FrameRenderer | null = null;
    try {
      // A snapshot: the export shows the document as it was when Export was pressed.
      const began = performance.now();
      renderer = this.#renderer(cloneScene(this.#editor.scene), settings, transparent);
      const result = await encode(renderer);
      if (result === null) return { status: 'cancelled' };
      performance.clearMeasures(EXPORT_MEASURES.total);
      performance.measure(EXPORT_MEASURES.total, { start: began });
      return { status: 'done', blob: result.blob, fileName, timing: result.timing };
    } catch (error) {
      return { status: 'failed', message: error instanceof Error ? error.message : String(error) };
    } finally {
      renderer?.dispose();
      release();
      this.#busy = false;
    }
  }

  #renderer(scene: Scene, settings: CommonSettings, transparent: boolean): FrameRenderer {
    return new FrameRenderer(scene, {
      width: settings.width,
      height: settings.height,
      camera: settings.camera === 'view' ? this.#viewCamera() : 'frame-all',
      includeGrid: settings.includeGrid,
      transparent,
    });
  }

  /** The document's file name without `.json`: exports are named after the scene. */
  #baseName(): string {
    return this.#editor.fileName.replace(/\.json$/i, '');
  }
}
