// Small in-app modal dialogs (confirm, prompt for a name) on the native
// <dialog> element: it brings the dialog role, a focus trap, the inert
// background and Escape-to-cancel for free. Each call builds a dialog, shows
// it and removes it once answered.

import './overlays.css';
import { h } from './dom.ts';

let dialogIds = 0;

export interface DialogParts {
  dialog: HTMLDialogElement;
  body: HTMLElement;
  actions: HTMLElement;
}

/** The parts of a dialog (title, body, action row), not yet shown: for dialogs with their own life cycle. */
export function buildDialog(title: string, message: string | undefined): DialogParts {
  const id = `ke-dialog-${++dialogIds}`;
  const dialog = h('dialog', 'ke-dialog', {
    'aria-labelledby': `${id}-title`,
    'aria-describedby': message ? `${id}-message` : undefined,
  });
  const heading = h('h2', 'ke-dialog-title', { id: `${id}-title` }, [title]);
  const body = h('div', 'ke-dialog-body');
  if (message) body.append(h('p', 'ke-dialog-message', { id: `${id}-message` }, [message]));
  const actions = h('div', 'ke-dialog-actions');
  dialog.append(heading, body, actions);
  return { dialog, body, actions };
}

/** Shows a built dialog modally; removes it and calls `onClose` once it closes, giving focus back. */
export function showDialog(dialog: HTMLDialogElement, onClose: () => void): void {
  const previous = document.activeElement instanceof HTMLElement ? document.activeElement : null;
  dialog.addEventListener('close', () => {
    dialog.remove();
    onClose();
    if (previous?.isConnected) previous.focus();
  });
  // Clicking the backdrop (the dialog box itself outside its content) cancels.
  dialog.addEventListener('pointerdown', (e) => {
    if (e.target === dialog) {
      const r = dialog.getBoundingClientRect();
      const inside =
        e.clientX >= r.left && e.clientX <= r.right && e.clientY >= r.top && e.clientY <= r.bottom;
      if (!inside) dialog.close('cancel');
    }
  });
  document.body.append(dialog);
  dialog.showModal();
}

export interface ConfirmOptions {
  title: string;
  message?: string;
  confirmLabel: string;
  cancelLabel?: string;
  /** Style the confirm button as destructive. */
  danger?: boolean;
}

/** Asks a yes/no question; resolves true when the confirm button was chosen. */
export function confirmDialog(options: ConfirmOptions): Promise<boolean> {
  return new Promise((resolve) => {
    const { dialog, actions } = buildDialog(options.title, options.message);
    const cancel = h('button', '', { type: 'button' }, [options.cancelLabel ?? 'Cancel']);
    const confirm = h('button', options.danger ? 'danger' : 'primary', { type: 'button' }, [
      options.confirmLabel,
    ]);
    cancel.addEventListener('click', () => dialog.close('cancel'));
    confirm.addEventListener('click', () => dialog.close('confirm'));
    actions.append(cancel, confirm);
    showDialog(dialog, () => resolve(dialog.returnValue === 'confirm'));
    // The safe choice has focus, so a stray Enter never discards work.
    cancel.focus();
  });
}

export interface PromptOptions {
  title: string;
  message?: string;
  /** The text field's label. */
  label: string;
  value: string;
  confirmLabel: string;
  /** Returns an error message for an invalid value, or null. */
  validate?: (value: string) => string | null;
  /** What an empty field says (default "Enter a name."). */
  emptyMessage?: string;
  /** The field's `inputmode` (e.g. 'decimal' for a number). */
  inputMode?: string;
  /** More controls under the field (e.g. a radio group). */
  extra?: HTMLElement;
}

/** Asks for a line of text; resolves the trimmed text, or null when cancelled. */
export function promptDialog(options: PromptOptions): Promise<string | null> {
  return new Promise((resolve) => {
    const { dialog, body, actions } = buildDialog(options.title, options.message);
    const form = h('form', 'ke-dialog-form', { method: 'dialog' });
    const inputId = `ke-dialog-input-${++dialogIds}`;
    const label = h('label', 'ke-dialog-label', { for: inputId }, [options.label]);
    const input = h('input', 'ke-dialog-input', {
      id: inputId,
      type: 'text',
      spellcheck: 'false',
      autocomplete: 'off',
      inputmode: options.inputMode,
    });
    input.value = options.value;
    const error = h('p', 'ke-dialog-error', { 'aria-live': 'polite' });
    form.append(label, input, ...(options.extra ? [options.extra] : []), error);
    body.append(form);
    const cancel = h('button', '', { type: 'button' }, ['Cancel']);
    const confirm = h('button', 'primary', { type: 'button' }, [options.confirmLabel]);
    let answer: string | null = null;
    const submit = () => {
      const value = input.value.trim();
      const problem =
        value === ''
          ? (options.emptyMessage ?? 'Enter a name.')
          : (options.validate?.(value) ?? null);
      if (problem !== null) {
        error.textContent = problem;
        input.setAttribute('aria-invalid', 'true');
        input.focus();
        return;
      }
      answer = value;
      dialog.close('confirm');
    };
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      submit();
    });
    cancel.addEventListener('click', () => dialog.close('cancel'));
    confirm.addEventListener('click', submit);
    actions.append(cancel, confirm);
    showDialog(dialog, () => resolve(answer));
    input.focus();
    input.select();
  });
}
