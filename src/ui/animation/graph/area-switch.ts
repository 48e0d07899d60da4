// "Dope sheet | Graph": which view fills the timeline area (Blender's
// Ctrl+Tab between the Dope Sheet and the Graph Editor). A radio group of
// two options; the panel shows one view and hides the other. Ephemeral (not
// saved, not undoable).

import { h } from '../../kit/index.ts';

export type TimelineMode = 'dope-sheet' | 'graph';

const OPTIONS: readonly { mode: TimelineMode; label: string }[] = [
  { mode: 'dope-sheet', label: 'Dope sheet' },
  { mode: 'graph', label: 'Graph' },
];

let switchIds = 0;

export class AreaSwitch {
  readonly dom: HTMLElement;
  readonly #inputs = new Map<TimelineMode, HTMLInputElement>();

  constructor(onChange: (mode: TimelineMode) => void) {
    const name = `ge-area-${++switchIds}`;
    const options = OPTIONS.map(({ mode, label }) => {
      const input = h('input', '', { type: 'radio', name, value: mode });
      input.addEventListener('change', () => {
        if (input.checked) onChange(mode);
      });
      this.#inputs.set(mode, input);
      return h('label', 'ge-switch-option', { title: `${label} (Ctrl+Tab switches)` }, [
        input,
        label,
      ]);
    });
    this.dom = h(
      'div',
      'ge-switch',
      { role: 'radiogroup', 'aria-label': 'Timeline view' },
      options,
    );
  }

  set(mode: TimelineMode): void {
    const input = this.#inputs.get(mode);
    if (input !== undefined && !input.checked) input.checked = true;
  }
}
