// The export dialog's fields: frame range, size (with presets), frame rate,
// format and quality (video), camera, grid and transparency. Each field has
// its accessible name and a message slot right below it, tied to it with
// aria-describedby, for the settings checks' refusals.

import type { Editor } from '../../editor/index.ts';
import { h, NumberField } from '../kit/index.ts';
import type {
  ExportCameraChoice,
  ExportField,
  ExportFieldErrors,
  ExportKind,
  ExportService,
  QualityChoice,
} from './service.ts';

/** The size presets of the issue; "viewport's aspect" is computed when chosen. */
const SIZE_PRESETS = [
  { id: '640x360', label: '640 × 360', width: 640, height: 360 },
  { id: '1280x720', label: '1280 × 720 (HD)', width: 1280, height: 720 },
  { id: '1920x1080', label: '1920 × 1080 (Full HD)', width: 1920, height: 1080 },
] as const;

const QUALITIES: readonly { id: QualityChoice; label: string }[] = [
  { id: 'low', label: 'Low (small file)' },
  { id: 'medium', label: 'Medium' },
  { id: 'high', label: 'High' },
];

/** What the user chose last time, per session: the next dialog starts from it. */
export interface FormValues {
  startFrame: number;
  endFrame: number;
  width: number;
  height: number;
  fps: number;
  format: string;
  quality: QualityChoice;
  camera: ExportCameraChoice;
  includeGrid: boolean;
  transparent: boolean;
}

let fieldIds = 0;

export class ExportForm {
  readonly dom: HTMLElement;
  readonly #kind: ExportKind;
  readonly #service: ExportService;
  readonly #numbers = new Map<ExportField, NumberField>();
  readonly #messages = new Map<ExportField, HTMLElement>();
  readonly #format: HTMLSelectElement;
  readonly #quality: HTMLSelectElement;
  readonly #camera: HTMLSelectElement;
  readonly #preset: HTMLSelectElement;
  readonly #grid: HTMLInputElement;
  readonly #transparent: HTMLInputElement;
  readonly #controls: (HTMLInputElement | HTMLSelectElement)[] = [];
  #formatsAsked = 0;

  constructor(
    kind: ExportKind,
    editor: Editor,
    service: ExportService,
    values: FormValues,
    viewportAspect: () => number,
  ) {
    this.#kind = kind;
    this.#service = service;
    this.dom = h('div', 'ke-export-form');
    const scene = editor.scene;
    if (kind !== 'still') {
      const range = h('div', 'ke-export-row');
      range.append(
        this.#number('startFrame', 'Start frame', Math.min(values.startFrame, scene.endFrame)),
        this.#number('endFrame', 'End frame', Math.min(values.endFrame, scene.endFrame)),
      );
      this.dom.append(range);
    }

    this.#preset = this.#select('Size preset', [
      ...SIZE_PRESETS.map((p) => ({ id: p.id, label: p.label })),
      { id: 'viewport', label: "Viewport's aspect" },
      { id: 'custom', label: 'Custom' },
    ]);
    const size = h('div', 'ke-export-row');
    size.append(
      this.#number('width', 'Width', values.width, 'px'),
      this.#number('height', 'Height', values.height, 'px'),
    );
    this.dom.append(this.#labelled(this.#preset), size);
    this.#syncPreset();
    this.#preset.addEventListener('change', () => {
      const id = this.#preset.value;
      const preset = SIZE_PRESETS.find((p) => p.id === id);
      const height = this.#numbers.get('height')!.value || 720;
      const chosen =
        preset ?? (id === 'viewport' ? evenAspectSize(viewportAspect(), height) : undefined);
      if (chosen === undefined) return;
      this.#numbers.get('width')!.setValue(chosen.width);
      this.#numbers.get('height')!.setValue(chosen.height);
      this.#refreshFormats();
    });

    this.#format = this.#select('Format', []);
    this.#quality = this.#select('Quality', QUALITIES);
    this.#quality.value = values.quality;
    if (kind === 'video') {
      this.dom.append(this.#number('fps', 'Frame rate', values.fps || scene.fps, 'fps'));
      this.dom.append(this.#labelled(this.#format, 'format'), this.#labelled(this.#quality));
      this.#format.dataset.wanted = values.format;
      this.#quality.addEventListener('change', () => this.#refreshFormats());
    }

    this.#camera = this.#select('Camera', [
      { id: 'view', label: 'Current view' },
      { id: 'frame-all', label: 'Frame all (three-quarter view)' },
    ]);
    this.#camera.value = values.camera;
    this.dom.append(this.#labelled(this.#camera));
    this.#grid = this.#checkbox('Include grid', values.includeGrid);
    this.#transparent = this.#checkbox('Transparent background', values.transparent);
    this.dom.append(this.#grid.parentElement!);
    if (kind !== 'video') this.dom.append(this.#transparent.parentElement!);
    this.#refreshFormats();
  }

  /** The values as shown (commit any half-typed number first by blurring it). */
  values(): FormValues {
    const n = (field: ExportField) => this.#numbers.get(field)?.value ?? Number.NaN;
    return {
      startFrame: n('startFrame'),
      endFrame: n('endFrame'),
      width: n('width'),
      height: n('height'),
      fps: n('fps'),
      format: this.#format.value,
      quality: this.#quality.value as QualityChoice,
      camera: this.#camera.value as ExportCameraChoice,
      includeGrid: this.#grid.checked,
      transparent: this.#transparent.checked,
    };
  }

  /** Shows each field's message (and clears the others); focuses the first field in error. */
  showErrors(errors: ExportFieldErrors): void {
    let first: HTMLElement | null = null;
    for (const [field, slot] of this.#messages) {
      const message = errors[field] ?? '';
      slot.textContent = message;
      const control = field === 'format' ? this.#format : this.#numbers.get(field)?.input;
      if (control === undefined) continue;
      if (message === '') control.removeAttribute('aria-invalid');
      else {
        control.setAttribute('aria-invalid', 'true');
        first ??= control;
      }
    }
    first?.focus();
  }

  setDisabled(disabled: boolean): void {
    for (const field of this.#numbers.values()) field.setDisabled(disabled);
    for (const control of this.#controls) control.disabled = disabled;
    if (!disabled && this.#format.options.length === 0) this.#format.disabled = true;
  }

  /** Asks the service which formats work at the current size, rate and quality (only those are offered). */
  #refreshFormats(): void {
    if (this.#kind !== 'video') return;
    const ask = ++this.#formatsAsked;
    const { width, height, fps, quality } = this.values();
    const sizeOk =
      width > 0 && height > 0 && width <= this.#service.maxSize && height <= this.#service.maxSize;
    const asked =
      sizeOk && fps > 0 ? this.#service.formats(width, height, fps, quality) : Promise.resolve([]);
    void asked.then((formats) => {
      if (ask !== this.#formatsAsked) return;
      const wanted = this.#format.value || this.#format.dataset.wanted || '';
      this.#format.replaceChildren(
        ...formats.map((f) => h('option', '', { value: f.id }, [f.label])),
      );
      if (formats.some((f) => f.id === wanted)) this.#format.value = wanted;
      this.#format.disabled = formats.length === 0;
      this.#format.dataset.ready = 'true';
      const slot = this.#messages.get('format')!;
      if (formats.length === 0 && sizeOk) {
        slot.textContent = 'This browser can encode no video format at this size and rate.';
      } else if (slot.textContent !== '' && formats.length > 0) slot.textContent = '';
    });
  }

  #syncPreset(): void {
    const width = this.#numbers.get('width')!.value;
    const height = this.#numbers.get('height')!.value;
    const preset = SIZE_PRESETS.find((p) => p.width === width && p.height === height);
    this.#preset.value = preset?.id ?? 'custom';
  }

  #number(field: ExportField, label: string, value: number, suffix?: string): HTMLElement {
    const numberField = new NumberField({
      label,
      decimals: 0,
      step: 1,
      suffix,
      onCommit: () => {
        if (field === 'width' || field === 'height') this.#syncPreset();
        if (field === 'width' || field === 'height' || field === 'fps') this.#refreshFormats();
      },
    });
    numberField.setValue(value);
    this.#numbers.set(field, numberField);
    const wrap = h('div', 'ke-export-field');
    wrap.append(h('span', 'ke-dialog-label', { 'aria-hidden': 'true' }, [label]), numberField.dom);
    wrap.append(this.#messageSlot(field, numberField.input));
    return wrap;
  }

  #messageSlot(field: ExportField, control: HTMLElement): HTMLElement {
    const id = `ke-export-msg-${++fieldIds}`;
    const slot = h('p', 'ke-dialog-error', { id, 'aria-live': 'polite' });
    control.setAttribute('aria-describedby', id);
    this.#messages.set(field, slot);
    return slot;
  }

  #select(label: string, options: readonly { id: string; label: string }[]): HTMLSelectElement {
    const select = h('select', 'ke-export-select', { id: `ke-export-select-${++fieldIds}` });
    select.append(...options.map((o) => h('option', '', { value: o.id }, [o.label])));
    this.#controls.push(select);
    select.dataset.label = label;
    return select;
  }

  #labelled(select: HTMLSelectElement, field?: ExportField): HTMLElement {
    const wrap = h('div', 'ke-export-field');
    wrap.append(
      h('label', 'ke-dialog-label', { for: select.id }, [select.dataset.label ?? '']),
      select,
    );
    if (field !== undefined) wrap.append(this.#messageSlot(field, select));
    return wrap;
  }

  #checkbox(label: string, checked: boolean): HTMLInputElement {
    const input = h('input', '', { type: 'checkbox' });
    input.checked = checked;
    this.#controls.push(input);
    h('label', 'ke-export-check', {}, [input, label]);
    return input;
  }
}

/** Even width × height of `aspect` at about `height` pixels tall. */
function evenAspectSize(aspect: number, height: number): { width: number; height: number } {
  const even = (n: number) => Math.max(2, Math.round(n / 2) * 2);
  const a = Number.isFinite(aspect) && aspect > 0 ? aspect : 16 / 9;
  return { width: even(height * a), height: even(height) };
}
