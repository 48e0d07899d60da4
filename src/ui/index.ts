// Public face of src/ui: the plain-DOM widgets and the application shell.
// Importing it also installs the theme (CSS variables and base styles).
import './theme.css';

export { Alerts } from './alerts.ts';
export { AnimationPanel } from './animation-panel.ts';
export { type AutosaveSession, bindAutosave, openAutosaveSession } from './autosave-session.ts';
export { AppCommands, type ViewControls } from './commands.ts';
export { confirmDialog, promptDialog } from './dialog.ts';
export { downloadBlob, type ExportKind, openExportDialog } from './export/index.ts';
export {
  type SampleScene,
  SCENE_FILE_ACCEPT,
  SceneFiles,
  sampleLabel,
  sampleScenes,
} from './files.ts';
export { Inspector } from './inspector.ts';
export { KeyframeList } from './keyframe-list.ts';
export { AppLayout } from './layout.ts';
export { MenuBar, type MenuEntry, type MenuSpec } from './menubar.ts';
export { appMenus } from './menus.ts';
export { NumberField } from './number-field.ts';
export { Outliner, ROW_HEIGHT } from './outliner.ts';
export {
  loadStoredPrefs,
  PREFS_STORAGE_KEY,
  parseStoredPrefs,
  savePrefsOnChange,
} from './prefs.ts';
export { RestoreBanner } from './restore-banner.ts';
export { installShortcuts, type ShortcutScopes } from './shortcuts.ts';
export { Timeline } from './timeline.ts';
export { APP_NAME, bindDocumentTitle, documentTitle, SceneTitle } from './title.ts';
export { ViewportToolbar } from './toolbar.ts';
