// Autosave in the page: before the editor exists, find this tab's slot and any
// work to restore (openAutosaveSession); once it exists, keep it saved, flush
// when the page is hidden or closed, and show the notices (bindAutosave).
// The policy itself (slots per tab, timing, failures) is in autosave.ts.
// The notices and the sample files are src/ui's: they come in through the two
// small interfaces below (persist and ui are siblings; neither imports the other).
//
// "Start fresh" opens the start-up sample as an ordinary, undoable Open (so
// Edit ▸ Undo brings the restored work back) and does not autosave that
// change: the store keeps the restored work until the next change, so a
// reload right after Start fresh still offers it.

import type { Editor, Unsubscribe } from '../editor/index.ts';
import { Autosave, type AutosaveStart, startAutosave } from './autosave.ts';
import { idbAutosaveStore } from './idb-store.ts';
import { BrowserTabPresence } from './tab-presence.ts';

/** Where the session's notices appear (src/ui's RestoreBanner). */
export interface AutosaveNotices {
  /** Restored work is shown; `startFresh` replaces it with the start-up sample. */
  showRestored(savedAt: number, startFresh: () => Promise<void>): unknown;
  showOtherTab(notice: 'already-open' | 'opened-later'): unknown;
  showStorageProblem(message: string): unknown;
}

/** The bundled samples and a way to open one as an ordinary, undoable Open (src/ui's SceneFiles). */
export interface SampleFiles {
  readonly samples: readonly { id: string; fileName: string; load(): Promise<string> }[];
  /** Opens `text` as `fileName`; false (and the user told) when it cannot be read. */
  replaceWithText(fileName: string, text: string): boolean;
}

export interface AutosaveSession {
  readonly start: AutosaveStart;
  readonly presence: BrowserTabPresence;
  /** Messages of slots that were found but could not be read (left as they are). */
  readonly unreadable: readonly string[];
}

function newId(): string {
  // randomUUID exists only in secure contexts (https, localhost).
  return (
    globalThis.crypto?.randomUUID?.() ??
    `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`
  );
}

/** Opens the store, claims this tab's slot and reads the work to restore, if any. Never throws. */
export async function openAutosaveSession(): Promise<AutosaveSession> {
  const presence = new BrowserTabPresence(newId());
  const unreadable: string[] = [];
  const start = await startAutosave({
    store: idbAutosaveStore(),
    presence,
    newSlot: newId,
    onUnreadable: (_slot, error) => {
      unreadable.push(error instanceof Error ? error.message : String(error));
    },
  });
  return { start, presence, unreadable };
}

export interface AutosaveBindingOptions {
  files: SampleFiles;
  /** The sample "Start fresh" opens (the start-up scene). */
  defaultSample: string;
}

/** Autosaves `editor` (built on `session.start.restored` when there was one) and shows the notices. */
export function bindAutosave(
  editor: Editor,
  session: AutosaveSession,
  banner: AutosaveNotices,
  options: AutosaveBindingOptions,
): { autosave: Autosave; dispose: Unsubscribe } {
  const autosave = new Autosave(editor, session.start, {
    onProblem: (problem) => banner.showStorageProblem(problem.message),
  });
  const { restored, otherTabs } = session.start;
  if (restored?.dirty && editor.scene === restored.scene) {
    banner.showRestored(restored.savedAt, () => startFresh(editor, autosave, options));
  }
  if (session.unreadable.length > 0) {
    banner.showStorageProblem(
      `Autosaved work from an earlier session could not be read (${session.unreadable[0]}); it was left as it is.`,
    );
  }
  if (otherTabs > 0) banner.showOtherTab('already-open');
  const offTabs = session.presence.onOtherTab(() => banner.showOtherTab('opened-later'));
  session.presence.announce();

  // Leaving or switching away: write now (one transaction; nobody is watching).
  const onVisibility = () => {
    if (document.visibilityState === 'hidden') void autosave.flush({ urgent: true });
  };
  const onPageHide = (e: PageTransitionEvent) => {
    void autosave.flush({ urgent: true });
    // Not coming back (no back-forward cache): let a reload take the slot over at once.
    if (!e.persisted) session.presence.releaseAll();
  };
  document.addEventListener('visibilitychange', onVisibility);
  window.addEventListener('pagehide', onPageHide);
  return {
    autosave,
    dispose: () => {
      offTabs();
      document.removeEventListener('visibilitychange', onVisibility);
      window.removeEventListener('pagehide', onPageHide);
      autosave.dispose();
    },
  };
}

async function startFresh(
  editor: Editor,
  autosave: Autosave,
  { files, defaultSample }: AutosaveBindingOptions,
): Promise<void> {
  const sample = files.samples.find((s) => s.id === defaultSample);
  const text = sample === undefined ? null : await sample.load().catch(() => null);
  autosave.withoutSaving(() => {
    if (sample === undefined || text === null || !files.replaceWithText(sample.fileName, text)) {
      editor.newScene();
    }
  });
}
