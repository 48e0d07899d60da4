// Public face of src/ui/export: the export dialogs (video, PNG sequence, still)
// over an injected ExportService (src/view/export's RenderOut).

export { downloadBlob } from './download.ts';
export { type ExportDialogHost, openExportDialog } from './export-dialog.ts';
export type { ExportKind, ExportService } from './service.ts';
