// Public face of src/ui/shell: the application frame around the panels —
// layout, menu bar and menus, keyboard shortcuts, toolbar, title, alerts,
// the restore banner and file open / save.
export {
  APP_ACTIONS,
  type AppAction,
  actionLabel,
  type CommandAction,
  type KeyScope,
  MENU_ORDER,
  type MenuName,
  type SubmenuAction,
} from './actions.ts';
export { Alerts } from './alerts.ts';
export { AppCommands, type ViewControls } from './app-commands.ts';
export {
  type SampleScene,
  SCENE_FILE_ACCEPT,
  SceneFiles,
  sampleLabel,
  sampleScenes,
} from './files.ts';
export {
  GltfFiles,
  type GltfServices,
  isModelFileName,
  MODEL_FILE_ACCEPT,
} from './gltf-files.ts';
export { installShortcuts, keyAria, keyLabel, type ShortcutScopes } from './keymap.ts';
export { AppLayout } from './layout.ts';
export { MenuBar, type MenuEntry, type MenuSpec } from './menubar.ts';
export { appMenus } from './menus.ts';
export {
  loadStoredPrefs,
  PREFS_STORAGE_KEY,
  parseStoredPrefs,
  savePrefsOnChange,
} from './prefs.ts';
export { type OtherTabNotice, RestoreBanner } from './restore-banner.ts';
export { APP_NAME, bindDocumentTitle, documentTitle, SceneTitle } from './title.ts';
export { ViewportToolbar } from './toolbar.ts';
