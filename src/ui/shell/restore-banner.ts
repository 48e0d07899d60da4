// The autosave's notices, at the bottom of the viewport: "Restored your
// unsaved work" with Start fresh, the two-tabs warning and the one-time
// "autosave is off" notice. Each stays until dismissed (they matter more
// than a toast), and each kind is shown at most once at a time.

import './restore-banner.css';
import { h, type IconName, icon } from '../kit/index.ts';

export type OtherTabNotice = 'already-open' | 'opened-later';

const OTHER_TAB_TEXT: Record<OtherTabNotice, { title: string; detail: string }> = {
  'already-open': {
    title: 'This editor is open in another tab',
    detail:
      'Changes here are autosaved separately; the other tab’s work is not shown here and is not replaced.',
  },
  'opened-later': {
    title: 'The editor was opened in another tab',
    detail: 'Each tab autosaves its own work separately; neither overwrites the other.',
  },
};

function timeOfDay(ms: number): string {
  return new Date(ms).toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' });
}

interface NoticeParts {
  kind: string;
  role: 'status' | 'alert';
  tone: 'info' | 'warning' | 'danger';
  icon: IconName;
  title: string;
  detail: string;
  action?: { label: string; run: () => void };
}

export class RestoreBanner {
  readonly dom: HTMLElement;

  constructor() {
    this.dom = h('div', 'ke-autosave-notices');
  }

  /**
   * "Restored your unsaved work" (saved at `savedAt`, wall-clock ms). Start
   * fresh calls `startFresh`, which resolves once the default scene is open;
   * the notice then says how to get the work back.
   */
  showRestored(savedAt: number, startFresh: () => Promise<void>): HTMLElement {
    const box = this.#show({
      kind: 'restored',
      role: 'status',
      tone: 'info',
      icon: 'info',
      title: 'Restored your unsaved work',
      detail: `From ${timeOfDay(savedAt)}, not saved to a file yet.`,
      action: {
        label: 'Start fresh',
        run: () => {
          void startFresh().then(() => {
            this.#show({
              kind: 'restored',
              role: 'status',
              tone: 'info',
              icon: 'info',
              title: 'Started fresh',
              detail: 'Edit ▸ Undo brings the restored work back.',
            });
          });
        },
      },
    });
    return box;
  }

  showOtherTab(notice: OtherTabNotice): HTMLElement {
    const text = OTHER_TAB_TEXT[notice];
    return this.#show({ kind: 'tabs', role: 'status', tone: 'warning', icon: 'warning', ...text });
  }

  /** Autosave cannot store anything: said once per page. */
  showStorageProblem(message: string): HTMLElement {
    return this.#show({
      kind: 'storage',
      role: 'alert',
      tone: 'danger',
      icon: 'warning',
      title: 'Autosave is off',
      detail: `${message} Your work stays in this tab only: use File ▸ Save to keep it.`,
    });
  }

  dispose(): void {
    this.dom.remove();
  }

  /** Shows a notice, in place of the one of the same kind if there is one. */
  #show(parts: NoticeParts): HTMLElement {
    const box = h('div', `ke-autosave-notice is-${parts.tone}`, {
      role: parts.role,
      'data-kind': parts.kind,
    });
    const badge = h('span', 'ke-autosave-notice-icon', { 'aria-hidden': 'true' });
    badge.append(icon(parts.icon, 16));
    const text = h('div', 'ke-autosave-notice-text', {}, [
      h('p', 'ke-autosave-notice-title', {}, [parts.title]),
      h('p', 'ke-autosave-notice-detail', {}, [parts.detail]),
    ]);
    box.append(badge, text);
    if (parts.action !== undefined) {
      const { label, run } = parts.action;
      const button = h('button', 'ke-autosave-notice-action', { type: 'button' }, [label]);
      button.addEventListener('click', run);
      box.append(button);
    }
    const close = h('button', 'ke-icon-button ke-autosave-notice-close', {
      type: 'button',
      'aria-label': 'Dismiss',
      title: 'Dismiss',
    });
    close.append(icon('close', 12));
    close.addEventListener('click', () => box.remove());
    box.append(close);
    const previous = this.dom.querySelector(`[data-kind="${parts.kind}"]`);
    if (previous === null) this.dom.append(box);
    else previous.replaceWith(box);
    return box;
  }
}
