// Public face of src/ui: the plain-DOM panels and the application shell.
// Importing it also installs the theme (CSS variables and base styles) and
// the panels' stylesheets.
//   kit/        widgets and DOM helpers every panel shares
//   shell/      the frame: layout, menus, shortcuts, toolbar, title, alerts, files
//   outliner/   the scene tree
//   inspector/  the primary selection's properties
//   animation/  transport, timeline and keyframe list
// The cascade order of the stylesheets (a later sheet wins at equal
// specificity, e.g. panel.css vs number-field.css). Each module imports its
// own sheet too, so a harness (dev/) works with any subset; the first import
// of a sheet fixes its place, and this list comes first.
import './kit/theme.css';
import './kit/overlays.css';
import './animation/panel.css';
import './kit/number-field.css';
import './inspector/inspector.css';
import './shell/layout.css';
import './outliner/outliner.css';
import './shell/restore-banner.css';
import './shell/toolbar.css';

export { AnimationPanel } from './animation/index.ts';
export { downloadBlob, type ExportKind, openExportDialog } from './export/index.ts';
export { Inspector } from './inspector/index.ts';
export { Outliner } from './outliner/index.ts';
export {
  Alerts,
  AppCommands,
  AppLayout,
  appMenus,
  bindDocumentTitle,
  GltfFiles,
  installShortcuts,
  isModelFileName,
  loadStoredPrefs,
  MenuBar,
  RestoreBanner,
  SceneFiles,
  SceneTitle,
  sampleScenes,
  savePrefsOnChange,
  type ViewControls,
  ViewportToolbar,
} from './shell/index.ts';
