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
import { h, hexToLinear, linearToHex, NumberField } from '../kit/index.ts';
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
  return { el: row(label, [field.dom], { labelEl }), field };
}

/**
 * The Mesh and Material sections of every mesh that is not a model: one part
 * for all primitives. A change of primitive (another node, or the Primitive
 * select) swaps only the parameter rows (kept per primitive kind), so moving
 * between a box and a sphere does not rebuild the sections (issue 9 §4).
 */
export function meshSections(editor: Editor, shown: ShownNode): InspectorPart {
  const mesh = (): DeepReadonly<MeshNode> | undefined => {
    const node = editor.node(shown());
    return node?.type === 'mesh' ? node : undefined;
  };
  const fields: NumberField[] = [];

  const shape = select('Primitive', PRIMITIVE_KINDS, (value) => {
    if (mesh()?.primitive.kind !== value) editor.setPrimitive(shown(), { kind: value });
  });
  /** The option a placeholder mesh shows in the select; in it only while one is shown. */
  const unsupported = h('option', '', { value: 'placeholder', disabled: true }, ['Unsupported']);
  const shapeRow = row('Primitive', [shape]);

  interface ParamRows {
    readonly els: readonly HTMLElement[];
    readonly params: readonly { key: string; field: NumberField }[];
  }
  /** Parameter rows per primitive kind (a placeholder's note per source type), built when first shown. */
  const paramRows = new Map<string, ParamRows>();
  const rowsFor = (primitive: DeepReadonly<Primitive>): ParamRows => {
    const key =
      primitive.kind === 'placeholder' ? `placeholder|${primitive.sourceType}` : primitive.kind;
    let rows = paramRows.get(key);
    if (rows !== undefined) return rows;
    if (primitive.kind === 'placeholder') {
      rows = {
        els: [
          h('p', 'ins-note', {}, [
            `"${primitive.sourceType}" meshes cannot be built here; it is drawn as a wire box.`,
          ]),
        ],
        params: [],
      };
    } else {
      const kind = primitive.kind;
      const els: HTMLElement[] = [];
      const params: { key: string; field: NumberField }[] = [];
      for (const param of Object.keys(primitive)) {
        if (param === 'kind') continue;
        const label = PARAM_LABELS[param] ?? param;
        // One cylinder radius may be 0 (a cone-like cylinder); every other size is > 0.
        const range =
          param.startsWith('radius') && kind === 'cylinder'
            ? VALUE_LIMITS.sizeOrZero
            : VALUE_LIMITS.size;
        const r = paramRow(label, { step: 0.01, range }, (value) => {
          const p = mesh()?.primitive;
          if (p === undefined || p.kind !== kind) return;
          if ((p as unknown as Record<string, number>)[param] === value) return;
          editor.setPrimitive(shown(), { ...p, [param]: value } as Primitive);
        });
        params.push({ key: param, field: r.field });
        fields.push(r.field);
        els.push(r.el);
      }
      rows = { els, params };
    }
    paramRows.set(key, rows);
    return rows;
  };
  let current: ParamRows | null = null;
  const showRows = (primitive: DeepReadonly<Primitive>): ParamRows => {
    const rows = rowsFor(primitive);
    if (rows !== current) {
      for (const el of current?.els ?? []) el.remove();
      shapeRow.after(...rows.els);
      current = rows;
      if (primitive.kind === 'placeholder') shape.prepend(unsupported);
      else unsupported.remove();
    }
    return rows;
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
    section('Mesh', [shapeRow]),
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
    const { params } = showRows(node.primitive);
    if (shape.value !== node.primitive.kind) shape.value = node.primitive.kind;
    const p = node.primitive as unknown as Record<string, number>;
    for (const { key, field } of params) field.setValue(p[key]);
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
    row('Type', [type]),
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
