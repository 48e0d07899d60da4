// Public face of src/view/export: video (MP4 / WebM via WebCodecs + mediabunny),
// PNG-sequence (zip via fflate) and still exports of the document, rendered
// offscreen frame by frame (../render-out.ts).
//
//   const out = new RenderOut(editor, () => viewport.renderCamera);
//   await out.formats(320, 180, 30, 'medium');        // what this browser can encode, e.g. [{ id: 'mp4-h264', … }]
//   const result = await out.exportVideo({ startFrame: 0, endFrame: 29, width: 320, height: 180, fps: 30,
//     format: 'mp4-h264', quality: 'medium', camera: 'view', includeGrid: false }, { onProgress, signal });
//   // result.status: 'done' (blob, fileName) | 'cancelled' | 'refused' (errors by field) | 'failed' (message)
//
// While a video or PNG-sequence export runs, document edits are held
// (Editor.holdEdits): they are refused with a notice until it ends.

export { QUALITY_PRESETS, type QualityId, VIDEO_FORMATS, type VideoFormatId } from './formats.ts';
export {
  EXPORT_MEASURES,
  type ExportHooks,
  type ExportProgress,
  type ExportTiming,
} from './frame-loop.ts';
export {
  type ExportCamera,
  type ExportOutcome,
  type OfferedFormat,
  type PngSequenceSettings,
  RenderOut,
  type StillSettings,
  type VideoSettings,
} from './render-out.ts';
export {
  type ExportKind,
  type FieldErrors,
  MAX_FPS,
  MIN_FPS,
} from './settings.ts';
