// What the export dialog needs from the renderer (src/view/export's
// RenderOut satisfies it; main.ts hands one in). Declared here because the
// UI does not import the view: the shapes are the contract between them.

export type ExportKind = 'video' | 'png-sequence' | 'still';
export type ExportField = 'startFrame' | 'endFrame' | 'width' | 'height' | 'fps' | 'format';
export type ExportFieldErrors = Partial<Record<ExportField, string>>;
export type ExportCameraChoice = 'view' | 'frame-all';
export type QualityChoice = 'low' | 'medium' | 'high';

export interface ExportProgressInfo {
  readonly done: number;
  readonly total: number;
  readonly elapsedMs: number;
  readonly remainingMs: number | null;
}

export interface ExportRunHooks {
  onProgress?(progress: ExportProgressInfo): void;
  signal?: AbortSignal;
}

interface CommonSettings {
  readonly width: number;
  readonly height: number;
  readonly camera: ExportCameraChoice;
  readonly includeGrid: boolean;
}

export interface VideoExportSettings extends CommonSettings {
  readonly startFrame: number;
  readonly endFrame: number;
  readonly fps: number;
  readonly format: string;
  readonly quality: QualityChoice;
}

export interface PngSequenceExportSettings extends CommonSettings {
  readonly startFrame: number;
  readonly endFrame: number;
  readonly transparent: boolean;
}

export interface StillExportSettings extends CommonSettings {
  readonly frame: number;
  readonly transparent: boolean;
}

export type ExportResultInfo =
  | { readonly status: 'done'; readonly blob: Blob; readonly fileName: string }
  | { readonly status: 'cancelled' }
  | { readonly status: 'refused'; readonly errors: ExportFieldErrors }
  | { readonly status: 'failed'; readonly message: string };

export interface ExportService {
  readonly canEncodeVideo: boolean;
  readonly busy: boolean;
  readonly maxSize: number;
  formats(
    width: number,
    height: number,
    fps: number,
    quality: QualityChoice,
  ): Promise<readonly { readonly id: string; readonly label: string }[]>;
  check(
    kind: ExportKind,
    settings: Partial<VideoExportSettings & PngSequenceExportSettings>,
  ): ExportFieldErrors;
  exportVideo(settings: VideoExportSettings, hooks?: ExportRunHooks): Promise<ExportResultInfo>;
  exportPngSequence(
    settings: PngSequenceExportSettings,
    hooks?: ExportRunHooks,
  ): Promise<ExportResultInfo>;
  exportStill(settings: StillExportSettings): Promise<ExportResultInfo>;
}
