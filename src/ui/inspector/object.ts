// The inspector's type-specific sections: a mesh's primitive and material, a
// light's kind, colour, intensity and range. Primitive, material and light
// parameters are not animated (setPrimitive / setMaterial / setLightParams,
// one undo step each); a light's colour and intensity are channels and go
// through the editing rules like the transform.

import type { Editor } from '../../editor/index.ts';
import {
  type Color,
  type DeepReadonly,
  type LightKind,
  type LightNode,
  type LightParams,
  type Material,
  type MeshNode,
  type Primitive,
  type PrimitiveKind,
  VALUE_LIMITS,
  type ValueRange,
} from '../../scene/index.ts';
import { h, hexToLinear, inOwnForm, linearToHex, NumberField } from '../kit/index.ts';
import {
  channelKeyButton,
  channelKeyState,
  type InspectorPart,
  intensityRow,
  type ShownNode,
} from './channels.ts';
import { row, section, setKeyState } from './property-rows.ts';

/** Visible (and accessible) names of the primitive parameters. */
const PARAM_LABELS: Record<string, string> = {
  width: 'Width',
  height: 'Height',
  depth: 'Depth',
  radius: 'Radius',
  radiusTop: 'Radius top',
  radiusBottom: 'Radius bottom',
  tube: 'Tube',
  size: 'Size',
};

const PRIMITIVE_KINDS: readonly { kind: PrimitiveKind; label: string }[] = [
  { kind: 'box', label: 'Box' },
  { kind: 'sphere', label: 'Sphere' },
  { kind: 'cylinder', label: 'Cylinder' },
  { kind: 'cone', label: 'Cone' },
  { kind: 'torus', label: 'Torus' },
  { kind: 'plane', label: 'Plane' },
  { kind: 'teapot', label: 'Teapot' },
];

const LIGHT_KINDS: readonly { kind: LightKind; label: string }[] = [
  { kind: 'point', label: 'Point' },
  { kind: 'directional', label: 'Directional' },
  { kind: 'spot', label: 'Spot' },
  { kind: 'ambient', label: 'Ambient' },
];

function select<T extends string>(
  label: string,
  options: readonly { kind: T; label: string }[],
  onChange: (value: T) => void,
): HTMLSelectElement {
  const el = h('select', 'ins-select', { 'aria-label': label });
  for (const o of options) el.append(h('option', '', { value: o.kind }, [o.label]));
  el.addEventListener('change', () => onChange(el.value as T));
  return el;
}

/**
 * A select per value, each showing its own value; only the shown value's is
 * visible and named `label` (the others are hidden and nameless, like
 * parked parameter rows). Moving between nodes of different values then
 * changes which select is shown instead of a select's option: Chrome's
 * autofill handles a select whose option changes, by script too while the
 * page has user activation, in a task of its own that forces a style and
 * layout (~2.5 ms on each ArrowDown between a box and a sphere; issue 9).
 * `extra` options (such as a disabled "Unsupported") are listed first in
 * their own select only.
 */
function selectPerValue<T extends string>(
  label: string,
  options: readonly { kind: T; label: string }[],
  onChange: (value: T) => void,
  extra: readonly { kind: string; label: string }[] = [],
): { el: HTMLElement; show(value: string): void } {
  interface Entry {
    readonly own: string;
    readonly form: HTMLFormElement;
    readonly select: HTMLSelectElement;
  }
  const entries = new Map<string, Entry>();
  const el = h('div', 'ins-select-per-value');
  for (const own of [...options, ...extra]) {
    const isExtra = !options.includes(own as { kind: T; label: string });
    // An extra value's own option comes first, disabled: the user cannot pick it.
    const control = select(
      label,
      isExtra ? [own as { kind: T; label: string }, ...options] : options,
      onChange,
    );
    control.options[0].disabled = isExtra;
    control.removeAttribute('aria-label'); // named while shown
    control.value = own.kind;
    const form = inOwnForm(control);
    form.hidden = true;
    entries.set(own.kind, { own: own.kind, form, select: control });
    el.append(form);
  }
  /** After a pick (taken, or refused by the core), a select shows its own value again. */
  const reset = (entry: Entry): void => {
    if (entry.select.value !== entry.own) entry.select.value = entry.own;
  };
  let shown: Entry | undefined;
  return {
    el,
    show(value) {
      const next = entries.get(value);
      if (next !== shown) {
        const focused = shown !== undefined && shown.select === document.activeElement;
        if (shown !== undefined) {
          shown.form.hidden = true;
          shown.select.removeAttribute('aria-label');
          reset(shown);
        }
        shown = next;
        if (next !== undefined) {
          next.select.setAttribute('aria-label', label);
          next.form.hidden = false;
          if (focused) next.select.focus();
        }
      }
      if (next !== undefined) reset(next);
    },
  };
}

/** A colour swatch; `onPick` gets the picked linear colour when it differs from the shown one. */
function colorInput(label: string, onPick: (color: Color) => void) {
  const input = h('input', 'ins-color', { type: 'color', 'aria-label': label });
  const hex = h('span', 'ins-color-hex', { 'aria-hidden': 'true' });
  let shown = '';
  input.addEventListener('change', () => {
    if (input.value.toLowerCase() === shown) return;
    onPick(hexToLinear(input.value));
  });
  input.addEventListener('input', () => {
    hex.textContent = input.value.toUpperCase();
  });
  return {
    el: h('div', 'ins-color-wrap', {}, [input, hex]),
    set(color: readonly number[]) {
      const value = linearToHex(color);
      if (value === shown) return;
      shown = value;
      input.value = value;
      hex.textContent = value.toUpperCase();
    },
  };
}

/** A single-number row whose label scrubs; commits once per edit or scrub. */
function paramRow(
  label: string,
  options: { step: number; min?: number; max?: number; range?: ValueRange; suffix?: string },
  onCommit: (value: number) => void,
) {
  const field = new NumberField({ label, ...options, onCommit });
  const labelEl = h('span', '', {}, [label]);
  field.addScrubHandle(labelEl);
  return { el: row(label, [field.dom], { labelEl }), field, labelEl };
}

/**
 * The Mesh and Material sections of every mesh that is not a model: one part
 * for all primitives. The parameters are rows that each primitive relabels
 * (a box's Width is a sphere's Radius), as many as the most any primitive
 * shown so far has had; the ones the shown primitive does not use are
 * parked, out of the layout and without a name, but keep their style and
 * layout, so moving between a box and a sphere changes labels and values
 * instead of rows (issue 9 §4).
 */
export function meshSections(editor: Editor, shown: ShownNode): InspectorPart {
  const mesh = (): DeepReadonly<MeshNode> | undefined => {
    const node = editor.node(shown());
    return node?.type === 'mesh' ? node : undefined;
  };
  const fields: NumberField[] = [];

  // A placeholder mesh's select shows a disabled "Unsupported" first.
  const shape = selectPerValue(
    'Primitive',
    PRIMITIVE_KINDS,
    (value) => {
      if (mesh()?.primitive.kind !== value) editor.setPrimitive(shown(), { kind: value });
    },
    [{ kind: 'placeholder', label: 'Unsupported' }],
  );
  const shapeRow = row('Primitive', [shape.el]);

  interface ParamSlot {
    readonly el: HTMLElement;
    readonly labelEl: HTMLElement;
    readonly field: NumberField;
    /** The primitive parameter it shows, or null while parked. */
    key: string | null;
  }
  const slots: ParamSlot[] = [];
  const params = h('div', 'ins-params');
  /** Builds parked parameter rows until there are `count`: a primitive with more than any before. */
  const ensureSlots = (count: number): void => {
    while (slots.length < count) {
      const r = paramRow('', { step: 0.01, range: VALUE_LIMITS.size }, (value) => {
        const p = mesh()?.primitive as unknown as Record<string, number> | undefined;
        const key = slot.key;
        if (p === undefined || key === null || !(key in p) || p[key] === value) return;
        editor.setPrimitive(shown(), { ...p, [key]: value } as unknown as Primitive);
      });
      const slot: ParamSlot = { el: r.el, labelEl: r.labelEl, field: r.field, key: null };
      r.el.classList.add('ins-param', 'is-parked');
      params.append(r.el);
      slots.push(slot);
      fields.push(r.field);
    }
  };
  /** A placeholder's note (per source type), shown instead of the parameters. */
  let note: HTMLElement | null = null;
  let shownKey = '';
  const showParams = (primitive: DeepReadonly<Primitive>): void => {
    const key =
      primitive.kind === 'placeholder' ? `placeholder|${primitive.sourceType}` : primitive.kind;
    if (key === shownKey) return;
    shownKey = key;
    const placeholder = primitive.kind === 'placeholder';
    if (placeholder) {
      const text = `"${primitive.sourceType}" meshes cannot be built here; it is drawn as a wire box.`;
      note ??= h('p', 'ins-note');
      note.textContent = text;
      if (!note.isConnected) shapeRow.after(note);
    } else {
      note?.remove();
    }
    params.hidden = placeholder;
    const keys = placeholder ? [] : Object.keys(primitive).filter((k) => k !== 'kind');
    ensureSlots(keys.length);
    slots.forEach((slot, i) => {
      const param = keys[i] ?? null;
      slot.key = param;
      slot.el.classList.toggle('is-parked', param === null);
      if (param === null) {
        slot.labelEl.textContent = '';
        slot.field.relabel('');
        return;
      }
      const label = PARAM_LABELS[param] ?? param;
      // One cylinder radius may be 0 (a cone-like cylinder); every other size is > 0.
      const range =
        param.startsWith('radius') && primitive.kind === 'cylinder'
          ? VALUE_LIMITS.sizeOrZero
          : VALUE_LIMITS.size;
      if (slot.labelEl.textContent !== label) slot.labelEl.textContent = label;
      slot.field.relabel(label, range);
    });
  };

  const setMaterial = (patch: Partial<Material>): void => editor.setMaterial(shown(), patch);
  const color = colorInput('Color', (c) => setMaterial({ color: c }));
  const specular = colorInput('Specular', (c) => setMaterial({ specular: c }));
  const ambient = colorInput('Ambient', (c) => setMaterial({ ambient: c }));
  const shininess = paramRow('Shininess', { step: 0.5, min: 0 }, (value) => {
    if (mesh()?.material.shininess !== value) setMaterial({ shininess: value });
  });
  const opacity = paramRow('Opacity', { step: 0.005, min: 0, max: 1 }, (value) => {
    if (mesh()?.material.opacity !== value) setMaterial({ opacity: value });
  });
  fields.push(shininess.field, opacity.field);

  const el = h('div', 'ins-part', {}, [
    section('Mesh', [shapeRow, params]),
    section('Material', [
      row('Color', [color.el]),
      row('Specular', [specular.el]),
      row('Ambient', [ambient.el]),
      shininess.el,
      opacity.el,
    ]),
  ]);

  const refresh = (): void => {
    const node = mesh();
    if (node === undefined) return;
    showParams(node.primitive);
    shape.show(node.primitive.kind);
    const p = node.primitive as unknown as Record<string, number>;
    for (const { key, field } of slots) if (key !== null) field.setValue(p[key]);
    color.set(node.material.color);
    specular.set(node.material.specular);
    ambient.set(node.material.ambient);
    shininess.field.setValue(node.material.shininess);
    opacity.field.setValue(node.material.opacity);
  };
  return {
    el,
    refresh,
    dispose() {
      for (const f of fields) f.dispose();
    },
  };
}

export function lightSection(editor: Editor, shown: ShownNode): InspectorPart {
  const light = (): DeepReadonly<LightNode> | undefined => {
    const node = editor.node(shown());
    return node?.type === 'light' ? node : undefined;
  };
  const kind = light()!.light.kind;
  const name = (): string => light()?.name ?? '';
  const setParams = (patch: Partial<LightParams>): void => editor.setLightParams(shown(), patch);
  const fields: NumberField[] = [];

  const type = select('Light type', LIGHT_KINDS, (value) => {
    if (light()?.light.kind !== value) setParams({ kind: value });
  });
  const colorDiamond = channelKeyButton(editor, shown, 'color');
  const color = colorInput('Color', (c) =>
    editor.editState(shown(), { color: c }, `Color ${name()}`),
  );
  const intensity = intensityRow(editor, shown);
  const rows: HTMLElement[] = [
    row('Type', [inOwnForm(type)]),
    row('Color', [color.el], { diamond: colorDiamond }),
    intensity.el,
  ];

  let distance: NumberField | null = null;
  let angle: NumberField | null = null;
  let penumbra: NumberField | null = null;
  if (kind === 'point' || kind === 'spot') {
    const r = paramRow('Distance', { step: 0.05, range: VALUE_LIMITS.distance }, (value) => {
      if ((light()?.light.distance ?? 0) !== value) setParams({ distance: value });
    });
    r.field.dom.title = '0 = infinite range';
    distance = r.field;
    rows.push(r.el);
  }
  if (kind === 'spot') {
    const a = paramRow('Angle', { step: 0.5, min: 0, max: 90, suffix: '°' }, (value) => {
      if (light()?.light.angleDeg !== value) setParams({ angleDeg: value });
    });
    const p = paramRow('Penumbra', { step: 0.005, min: 0, max: 1 }, (value) => {
      if (light()?.light.penumbra !== value) setParams({ penumbra: value });
    });
    angle = a.field;
    penumbra = p.field;
    rows.push(a.el, p.el);
  }
  for (const f of [distance, angle, penumbra]) if (f) fields.push(f);

  const el = section('Light', rows);
  return {
    el,
    refresh(pose) {
      const node = light();
      if (node === undefined) return;
      if (type.value !== node.light.kind) type.value = node.light.kind;
      color.set(pose.color ?? [1, 1, 1]);
      setKeyState(colorDiamond, channelKeyState(node, 'color', editor.displayFrame));
      intensity.refresh(pose);
      distance?.setValue(node.light.distance ?? 0);
      angle?.setValue(node.light.angleDeg ?? 0);
      penumbra?.setValue(node.light.penumbra ?? 0);
    },
    dispose() {
      intensity.dispose();
      for (const f of fields) f.dispose();
    },
  };
}
