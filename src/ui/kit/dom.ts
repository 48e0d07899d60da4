// Tiny DOM helpers shared by the shell's widgets.

type Attrs = Record<string, string | number | boolean | undefined>;

/**
 * A new element with a class name (may be '' for none), attributes and
 * children. `true` sets an empty attribute, `false`/`undefined` leaves it out.
 */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className = '',
  attrs: Attrs = {},
  children: ReadonlyArray<Node | string> = [],
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (className) el.className = className;
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    el.setAttribute(name, value === true ? '' : String(value));
  }
  el.append(...children);
  return el;
}

/**
 * `control` (a select the UI sets from the document) in a `<form>` of its own,
 * which never submits and hands its control the place it takes (`.ke-own-form`).
 * Chrome's autofill reads the form of a select whose option changes, by script
 * too while the page has user activation (after any key press or click). A
 * control in no form makes it read every control in no form on the page,
 * ~2 ms with the inspector's fields; a form of one control, ~0.3 ms.
 */
export function inOwnForm(control: HTMLElement): HTMLFormElement {
  const form = h('form', 'ke-own-form', {}, [control]);
  form.addEventListener('submit', (e) => e.preventDefault());
  return form;
}

/** True when keyboard input at `target` belongs to a text field (typing must not trigger shortcuts). */
export function isTextEntry(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLInputElement) {
    // Checkboxes, buttons and sliders take no typing; everything else does.
    return !['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'color', 'file'].includes(
      target.type,
    );
  }
  return false;
}

/** The platform's "command" modifier: Cmd on macOS, Ctrl elsewhere (either is accepted). */
export function hasCommandModifier(e: KeyboardEvent | MouseEvent): boolean {
  return e.ctrlKey || e.metaKey;
}
