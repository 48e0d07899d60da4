// A numeric field: type a value (Enter or blur commits, Escape reverts),
// step it with Up/Down, or drag its label sideways to scrub it (Blender-style).
//
// The input is `type="text"` with role="spinbutton" rather than
// `type="number"`: number inputs reject "1+2", reformat as you type, and
// change value on a stray mouse wheel. aria-valuenow carries the number.
//
// The owner pushes model values in with setValue(); a field the user is
// typing into ("dirty") is never overwritten, so playback or an event from
// elsewhere cannot eat half-typed input.
//
// Every field treats bad typed input the same way: text that is not a number
// ("abc", "1,5", "1e400", nothing) or a value outside the field's range
// (options.range, or min/max) is refused — the field keeps its value and says
// why right under itself (aria-invalid + aria-describedby), until the next
// edit. Up/Down steps and scrubs clamp to the range instead.

import './number-field.css';
import { rangeProblem, type ValueRange } from '../../scene/index.ts';
import { formatFixed, parseNumberInput } from './parse-number.ts';
import { beginPointerDrag, type PointerDrag } from './pointer-drag.ts';

export interface ScrubHandlers {
  /** The scrub starts (first real movement after pointerdown). */
  begin(): void;
  /** Called with each new value during the scrub. */
  preview(value: number): void;
  /** The scrub ends: commit (pointer released) or cancel (Escape / pointer cancelled). */
  end(commit: boolean): void;
}

export interface NumberFieldOptions {
  /** Accessible name, e.g. "Translation X". */
  label: string;
  /** Short visible label inside the field, which is also a scrub handle, e.g. "X". */
  text?: string;
  /** Colours the field like Blender's axis fields. */
  axis?: 'x' | 'y' | 'z';
  /** Value change per pixel of scrubbing and per Up/Down press. Default 0.01. */
  step?: number;
  /** Decimals shown; values are rounded to them when scrubbed. Default 3. */
  decimals?: number;
  /** Custom display text (e.g. trimmed zeros); defaults to exactly `decimals` decimals. */
  format?: (value: number) => string;
  /** Unit drawn after the value, not part of it (e.g. "°"). */
  suffix?: string;
  min?: number;
  max?: number;
  /** The supported range (scene VALUE_LIMITS entry); replaces min / max, and its hole around 0 is refused too. */
  range?: ValueRange;
  /** Typed values outside min / max go to the nearest bound instead of being refused (navigation, e.g. the current frame). */
  clampTyped?: boolean;
  /** Called with a new value that differs from the shown one. */
  onCommit(value: number): void;
  /** Live scrubbing. Without it a scrub previews in the field and commits once at the end. */
  scrub?: ScrubHandlers;
  /** Tooltip. */
  title?: string;
}

const FINE = 0.1;
const COARSE = 10;
/** How long a refusal message stays under the field, ms (it also goes at the next edit). */
const MESSAGE_MS = 6000;
let messageIds = 0;

export class NumberField {
  readonly dom: HTMLElement;
  readonly input: HTMLInputElement;
  readonly #options: NumberFieldOptions;
  readonly #decimals: number;
  readonly #step: number;
  /** The last value pushed by the owner (or committed). */
  #modelValue = 0;
  /** The text that shows modelValue; anything else in the input is the user's edit. */
  #shownText = '';
  #dirty = false;
  #disabled = false;
  /** The scrub in progress (from the press on a handle to its release). */
  #scrub: PointerDrag | null = null;
  #flashTimer = 0;
  readonly #message: HTMLElement;
  #messageTimer = 0;

  constructor(options: NumberFieldOptions) {
    this.#options = options;
    if (options.range !== undefined) {
      options.min = options.range.min;
      options.max = options.range.max;
    }
    this.#decimals = options.decimals ?? 3;
    this.#step = options.step ?? 0.01;

    this.dom = document.createElement('div');
    this.dom.className = 'nf';
    if (options.axis) this.dom.classList.add(`nf-${options.axis}`);
    if (options.title) this.dom.title = options.title;

    if (options.text !== undefined) {
      const handle = document.createElement('span');
      handle.className = 'nf-handle';
      handle.textContent = options.text;
      handle.setAttribute('aria-hidden', 'true');
      this.dom.append(handle);
      this.addScrubHandle(handle);
    }

    this.input = document.createElement('input');
    this.input.type = 'text';
    this.input.inputMode = 'decimal';
    this.input.autocomplete = 'off';
    this.input.spellcheck = false;
    this.input.className = 'nf-input';
    this.input.setAttribute('role', 'spinbutton');
    // An empty label: a field without a name until relabel gives it one.
    if (options.label !== '') this.input.setAttribute('aria-label', options.label);
    if (options.min !== undefined) this.input.setAttribute('aria-valuemin', String(options.min));
    if (options.max !== undefined) this.input.setAttribute('aria-valuemax', String(options.max));
    this.dom.append(this.input);

    if (options.suffix) {
      const suffix = document.createElement('span');
      suffix.className = 'nf-suffix';
      suffix.textContent = options.suffix;
      suffix.setAttribute('aria-hidden', 'true');
      this.dom.append(suffix);
    }

    // Fixed-positioned under the field when shown, so a panel's overflow cannot clip it.
    this.#message = document.createElement('span');
    this.#message.className = 'nf-message';
    this.#message.id = `nf-message-${++messageIds}`;
    this.#message.setAttribute('role', 'status');
    this.#message.hidden = true;
    this.dom.append(this.#message);

    this.input.addEventListener('input', this.#onInput);
    this.input.addEventListener('keydown', this.#onKeyDown);
    this.input.addEventListener('blur', this.#onBlur);
    this.input.addEventListener('focus', this.#onFocus);
    this.setValue(0);
  }

  /** The value the field shows (the model's, not half-typed text). */
  get value(): number {
    return this.#modelValue;
  }

  /** Shows `value` unless the user is typing into the field; writes the DOM only when the text changes. */
  setValue(value: number): void {
    this.#modelValue = value;
    if (this.#dirty || this.#scrub !== null) return;
    this.#show(value);
  }

  /** Changes the upper bound (clamping typed and scrubbed values; aria-valuemax). */
  setMax(max: number): void {
    if (this.#options.max === max) return;
    this.#options.max = max;
    this.input.setAttribute('aria-valuemax', String(max));
  }

  /**
   * Gives the field another accessible name and range, for a field that
   * serves several values in turn (the inspector's primitive parameters);
   * an empty label leaves it without a name, for a field not shown. What
   * was about the old value goes: a refusal message, and with a new name
   * also a scrub in progress (cancelled) and half-typed text (reverted).
   */
  relabel(label: string, range?: ValueRange): void {
    const options = this.#options;
    if (label !== options.label) {
      this.#scrub?.cancel();
      if (this.#dirty) this.#revert();
      options.label = label;
      if (label === '') this.input.removeAttribute('aria-label');
      else this.input.setAttribute('aria-label', label);
    }
    if (range !== undefined && range !== options.range) {
      options.range = range;
      options.min = range.min;
      options.max = range.max;
      this.input.setAttribute('aria-valuemin', String(range.min));
      this.input.setAttribute('aria-valuemax', String(range.max));
    }
    this.#hideMessage();
  }

  setDisabled(disabled: boolean): void {
    if (disabled === this.#disabled) return;
    this.#disabled = disabled;
    this.input.disabled = disabled;
    this.dom.classList.toggle('nf-disabled', disabled);
  }

  /** Makes `el` (e.g. a row label) a scrub handle for this field: drag sideways to change the value. */
  addScrubHandle(el: HTMLElement): void {
    el.classList.add('nf-scrub');
    el.addEventListener('pointerdown', (e) => this.#onHandleDown(e, el));
  }

  /** The refusal message under the field ('' when there is none). */
  get message(): string {
    return this.#message.hidden ? '' : (this.#message.textContent ?? '');
  }

  dispose(): void {
    this.#scrub?.cancel();
    window.clearTimeout(this.#flashTimer);
    window.clearTimeout(this.#messageTimer);
    this.dom.remove();
  }

  #format(value: number): string {
    return this.#options.format ? this.#options.format(value) : formatFixed(value, this.#decimals);
  }

  #show(value: number): void {
    const text = this.#format(value);
    this.#shownText = text;
    if (this.input.value !== text) this.input.value = text;
    const now = String(value);
    if (this.input.getAttribute('aria-valuenow') !== now) {
      this.input.setAttribute('aria-valuenow', now);
    }
  }

  #clamp(value: number): number {
    const { min, max, range } = this.#options;
    if (min !== undefined && value < min) return min;
    if (max !== undefined && value > max) return max;
    // A scrub or step across the refused hole around 0 (a scale) stops at its edge.
    const m = range?.minMagnitude;
    if (m !== undefined && Math.abs(value) < m) return value < 0 ? -m : m;
    return value;
  }

  #round(value: number): number {
    const f = 10 ** this.#decimals;
    return Math.round(value * f) / f;
  }

  readonly #onFocus = (): void => {
    // Select everything so typing replaces the value, as in every DCC tool.
    this.input.select();
  };

  readonly #onInput = (): void => {
    this.#dirty = this.input.value !== this.#shownText;
    this.dom.classList.remove('nf-invalid');
    this.#hideMessage();
  };

  readonly #onBlur = (): void => {
    if (this.#dirty) this.#commitText();
  };

  readonly #onKeyDown = (e: KeyboardEvent): void => {
    switch (e.key) {
      case 'Enter':
        e.preventDefault();
        if (this.#dirty) this.#commitText();
        this.input.select();
        break;
      case 'Escape':
        if (!this.#dirty) return; // let the app use Escape (e.g. to blur or deselect)
        e.preventDefault();
        e.stopPropagation();
        this.#revert();
        this.input.select();
        break;
      case 'ArrowUp':
      case 'ArrowDown': {
        // Up/Down steps the value (spinbutton semantics) and must not reach the
        // app's Up/Down (previous / next keyframe) shortcut.
        e.preventDefault();
        e.stopPropagation();
        const typed = this.#dirty ? parseNumberInput(this.input.value) : null;
        if (typed !== null && !typed.ok) {
          this.#reject(typed.problem);
          return;
        }
        const base = typed?.value ?? this.#modelValue;
        const factor = e.shiftKey ? FINE : e.ctrlKey || e.metaKey ? COARSE : 1;
        const sign = e.key === 'ArrowUp' ? 1 : -1;
        this.#dirty = false;
        this.#commitValue(this.#clamp(this.#round(base + sign * this.#step * factor)));
        this.input.select();
        break;
      }
      default:
        break;
    }
  };

  /** Parses the typed text; commits a changed value, or flashes and reverts on invalid input. */
  #commitText(): void {
    const text = this.input.value;
    this.#dirty = false;
    if (text === this.#shownText) return;
    const parsed = parseNumberInput(text);
    if (!parsed.ok) {
      this.#reject(parsed.problem);
      return;
    }
    if (this.#options.clampTyped === true) {
      this.#commitValue(this.#clamp(parsed.value));
      return;
    }
    const problem = this.#rangeProblem(parsed.value);
    if (problem !== null) {
      this.#reject(problem);
      return;
    }
    this.#commitValue(parsed.value);
  }

  /** Why a typed `value` is outside the field's range, in limits.ts's words, or null. */
  #rangeProblem(value: number): string | null {
    const { min, max, range, label } = this.#options;
    return rangeProblem(
      range ?? { min: min ?? Number.NEGATIVE_INFINITY, max: max ?? Number.POSITIVE_INFINITY },
      value,
      label,
    );
  }

  #commitValue(value: number): void {
    this.#hideMessage();
    if (value === this.#modelValue) {
      this.#show(this.#modelValue);
      return;
    }
    // Show the new value at once; the owner's next setValue() corrects it if
    // the model refused or adjusted it (clamping, rounding, a notice).
    this.#modelValue = value;
    this.#show(value);
    this.#options.onCommit(value);
  }

  #revert(): void {
    this.#dirty = false;
    this.#show(this.#modelValue);
  }

  /** Invalid input: back to the model value, with a short red flash and `problem` under the field. */
  #reject(problem: string): void {
    this.#revert();
    this.#showMessage(problem);
    this.dom.classList.remove('nf-invalid');
    // Restart the animation even when rejecting twice in a row.
    void this.dom.offsetWidth;
    this.dom.classList.add('nf-invalid');
    window.clearTimeout(this.#flashTimer);
    this.#flashTimer = window.setTimeout(() => this.dom.classList.remove('nf-invalid'), 700);
  }

  #showMessage(problem: string): void {
    const box = this.dom.getBoundingClientRect();
    const m = this.#message;
    m.textContent = `${problem}; kept ${this.#format(this.#modelValue)}`;
    m.style.left = `${Math.round(box.left)}px`;
    m.style.top = `${Math.round(box.bottom + 2)}px`;
    m.hidden = false;
    this.input.setAttribute('aria-invalid', 'true');
    this.input.setAttribute('aria-describedby', m.id);
    window.clearTimeout(this.#messageTimer);
    this.#messageTimer = window.setTimeout(() => this.#hideMessage(), MESSAGE_MS);
  }

  #hideMessage(): void {
    if (this.#message.hidden) return;
    window.clearTimeout(this.#messageTimer);
    this.#message.hidden = true;
    this.input.removeAttribute('aria-invalid');
    this.input.removeAttribute('aria-describedby');
  }

  #onHandleDown(e: PointerEvent, handle: HTMLElement): void {
    if (e.button !== 0 || this.#disabled || this.#scrub !== null) return;
    e.preventDefault();
    if (this.#dirty) this.#commitText();
    // A scrub is not typing: a text field still focused (this one or another,
    // e.g. after Enter in the frame box) lets go, so Ctrl+Z etc. reach the app.
    const active = document.activeElement;
    if (active instanceof HTMLInputElement || active instanceof HTMLTextAreaElement) active.blur();
    const startValue = this.#modelValue;
    let value = startValue;
    // Integrate movement so that switching Shift/Ctrl mid-drag does not jump.
    let accumulated = 0;
    let lastX = e.clientX;
    this.dom.classList.add('nf-scrubbing');

    this.#scrub = beginPointerDrag(
      e,
      {
        onStart: () => this.#options.scrub?.begin(),
        onMove: (ev) => {
          const dx = ev.clientX - lastX;
          lastX = ev.clientX;
          const factor = ev.shiftKey ? FINE : ev.ctrlKey || ev.metaKey ? COARSE : 1;
          accumulated += dx * this.#step * factor;
          const next = this.#clamp(this.#round(startValue + accumulated));
          if (next === value) return;
          value = next;
          // Show the scrubbed value directly (setValue is held off while scrubbing).
          this.#show(value);
          this.#options.scrub?.preview(value);
        },
        onEnd: (commit, scrubbed) => {
          this.dom.classList.remove('nf-scrubbing');
          this.#scrub = null;
          if (!scrubbed) {
            // A click on the label edits the field.
            if (commit) this.input.focus();
            return;
          }
          const scrub = this.#options.scrub;
          if (scrub) {
            scrub.end(commit);
            if (!commit) this.#show(this.#modelValue);
          } else if (commit && value !== startValue) {
            this.#modelValue = startValue;
            this.#commitValue(value);
          } else {
            this.#show(this.#modelValue);
          }
        },
      },
      { threshold: 'x', capture: handle },
    );
  }
}
