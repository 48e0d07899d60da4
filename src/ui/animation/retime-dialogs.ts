// Animation ▸ "Change frame rate…" and "Scale time…": small modal dialogs
// (kit's buildDialog on a native <dialog>) that ask for a number and run ONE
// editor command — setFps(fps, { keepTiming }) or scaleTime(factor). The
// core checks the value and refuses bad ones with a notice; the dialog only
// catches what is not a number at all, before closing.

import './retime-dialogs.css';
import type { Editor } from '../../editor/index.ts';
import { buildDialog, formatTrimmed, h, parseNumberExpression } from '../kit/index.ts';

let fieldIds = 0;

interface NumberDialog {
  title: string;
  message: string;
  label: string;
  value: number;
  confirmLabel: string;
  /** Extra controls under the number field. */
  extra?: HTMLElement;
  /** Called with the number when confirmed. */
  apply(value: number): void;
}

function openNumberDialog(options: NumberDialog): void {
  const { dialog, body, actions } = buildDialog(options.title, options.message);
  const id = `ke-retime-${++fieldIds}`;
  const input = h('input', 'ke-dialog-input', {
    id,
    type: 'text',
    inputmode: 'decimal',
    spellcheck: 'false',
    autocomplete: 'off',
  });
  input.value = formatTrimmed(options.value, 3);
  const error = h('p', 'ke-dialog-error', { 'aria-live': 'polite' });
  const form = h('form', 'ke-dialog-form', { method: 'dialog' }, [
    h('label', 'ke-dialog-label', { for: id }, [options.label]),
    input,
    ...(options.extra ? [options.extra] : []),
    error,
  ]);
  body.append(form);
  const cancel = h('button', '', { type: 'button' }, ['Cancel']);
  const confirm = h('button', 'primary', { type: 'button' }, [options.confirmLabel]);
  actions.append(cancel, confirm);
  let value: number | null = null;
  const submit = (): void => {
    const parsed = parseNumberExpression(input.value);
    if (!Number.isFinite(parsed)) {
      error.textContent = 'Enter a number.';
      input.setAttribute('aria-invalid', 'true');
      input.focus();
      return;
    }
    value = parsed;
    dialog.close('confirm');
  };
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    submit();
  });
  cancel.addEventListener('click', () => dialog.close('cancel'));
  confirm.addEventListener('click', submit);
  const previous = document.activeElement instanceof HTMLElement ? document.activeElement : null;
  dialog.addEventListener('close', () => {
    dialog.remove();
    if (previous?.isConnected) previous.focus();
    // After the dialog is gone, so that a notice it causes is not hidden behind it.
    if (value !== null) options.apply(value);
  });
  document.body.append(dialog);
  dialog.showModal();
  input.focus();
  input.select();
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
