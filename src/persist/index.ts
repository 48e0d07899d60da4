// Public face of src/persist: autosave records, the autosave policy and the
// browser adapters (IndexedDB store, tab presence, the page's autosave session).
// It sits beside src/ui and src/view: it imports src/editor and src/scene only.
export {
  Autosave,
  type AutosaveManifest,
  type AutosaveOptions,
  type AutosaveProblem,
  type AutosaveStart,
  type AutosaveStore,
  type AutosaveTimers,
  type RestoredWork,
  restoreCandidates,
  startAutosave,
  type TabPresence,
} from './autosave.ts';
export {
  type AutosaveBindingOptions,
  type AutosaveNotices,
  type AutosaveSession,
  bindAutosave,
  openAutosaveSession,
  type SampleFiles,
} from './autosave-session.ts';
export { idbAutosaveStore } from './idb-store.ts';
export { BrowserTabPresence } from './tab-presence.ts';
