// Animation ▸ "Change frame rate…" and "Scale time…": small modal dialogs
// (kit's promptDialog on a native <dialog>) that ask for a number and run ONE
// editor command — setFps(fps, { keepTiming }) or scaleTime(factor). The
// core checks the value and refuses bad ones with a notice; the dialog only
// catches what is not a number at all, before closing.

import './retime-dialogs.css';
import type { Editor } from '../../editor/index.ts';
import { formatTrimmed, h, parseNumberExpression, promptDialog } from '../kit/index.ts';

let fieldIds = 0;

interface NumberDialog {
  title: string;
  message: string;
  label: string;
  value: number;
  confirmLabel: string;
  /** Extra controls under the number field. */
  extra?: HTMLElement;
  /** Called with the number when confirmed (after the dialog is gone, so a notice it causes shows). */
  apply(value: number): void;
}

const NOT_A_NUMBER = 'Enter a number.';

/** Kit's prompt dialog for a number: anything that is not one is caught before it closes. */
function openNumberDialog(options: NumberDialog): void {
  const { value, apply, ...prompt } = options;
  void promptDialog({
    ...prompt,
    value: formatTrimmed(value, 3),
    inputMode: 'decimal',
    emptyMessage: NOT_A_NUMBER,
    validate: (text) => (Number.isFinite(parseNumberExpression(text)) ? null : NOT_A_NUMBER),
  }).then((text) => {
    if (text !== null) apply(parseNumberExpression(text));
  });
}

function radio(name: string, label: string, checked: boolean): HTMLLabelElement {
  const input = h('input', '', { type: 'radio', name, value: label, checked });
  return h('label', 'ke-dialog-choice', {}, [input, h('span', '', {}, [label])]);
}

/** Animation ▸ Change frame rate…: the new fps, keeping the timing (rescaled key frames) or the frames. */
export function changeFrameRateDialog(editor: Editor): void {
  const group = `ke-fps-mode-${++fieldIds}`;
  const keepTiming = radio(group, 'Keep timing (rescale key frames)', true);
  const keepFrames = radio(group, 'Keep frames (play faster or slower)', false);
  const choices = h('div', 'ke-dialog-choices', { role: 'radiogroup', 'aria-label': 'Keys' }, [
    keepTiming,
    keepFrames,
  ]);
  openNumberDialog({
    title: 'Change frame rate',
    message: `Now ${formatTrimmed(editor.scene.fps, 3)} frames per second.`,
    label: 'Frames per second',
    value: editor.scene.fps,
    confirmLabel: 'Change',
    extra: choices,
    apply: (fps) => editor.setFps(fps, { keepTiming: keepTiming.querySelector('input')!.checked }),
  });
}

/** Animation ▸ Scale time…: every key and the end frame times a factor, about frame 0. */
export function scaleTimeDialog(editor: Editor): void {
  openNumberDialog({
    title: 'Scale time',
    message:
      'Every key and the end frame are multiplied by the factor: 2 plays twice as long, 0.5 twice as fast.',
    label: 'Factor',
    value: 1,
    confirmLabel: 'Scale',
    apply: (factor) => editor.scaleTime(factor),
  });
}
