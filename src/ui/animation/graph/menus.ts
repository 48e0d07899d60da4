// The graph editor's menus over the selected keys: Interpolation (T),
// Easing (E), Handle type, and the right-click menu that leads to them. Each
// choice is ONE editor command (setKeyInterpolation) on the shared key
// selection; the editor refuses what a channel does not allow (Smooth on a
// vector channel, Bezier on a quaternion rotation) with a notice. A mode no
// selected key allows is shown disabled; the mode every selected key already
// has is marked ✓.

import {
  EASING_NAMES,
  type Editor,
  HANDLE_TYPE_NAMES,
  INTERPOLATION_NAMES,
  type KeyCurvePatch,
  type KeyRef,
} from '../../../editor/index.ts';
import {
  allowedInterpolations,
  HANDLE_TYPES,
  KEY_INTERPOLATIONS,
  type KeyEasing,
  type ReadonlyKey,
} from '../../../scene/index.ts';
import { promptDialog } from '../../kit/index.ts';
import { type MenuAction, openActionMenu } from '../keyframe-menu.ts';

const CHECK = '✓';

function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? '' : 's'}`;
}

/** The selected keys' documents, with their nodes' rotation modes. */
function selectedKeys(editor: Editor): { ref: KeyRef; key: ReadonlyKey; euler: boolean }[] {
  return editor.keySelection.flatMap((ref) => {
    const node = editor.node(ref.nodeId);
    const key = node?.keys.find((k) => k.frame === ref.frame);
    return node === undefined || key === undefined
      ? []
      : [{ ref, key, euler: node.rotationMode === 'euler' }];
  });
}

/** The value every selected key has for `read`, or undefined when they differ (or none is selected). */
function common<T>(editor: Editor, read: (key: ReadonlyKey, ref: KeyRef) => T): T | undefined {
  const values = selectedKeys(editor).map(({ key, ref }) => JSON.stringify(read(key, ref)));
  if (values.length === 0 || values.some((v) => v !== values[0])) return undefined;
  return JSON.parse(values[0]) as T;
}

function apply(editor: Editor, patch: KeyCurvePatch): void {
  editor.setKeyInterpolation(editor.keySelection, patch);
}

function noKeys(editor: Editor): boolean {
  return editor.keySelection.length === 0;
}

/** T: Auto, Constant, Linear, Catmull-Rom, Bezier, Smooth (rotations). */
export function openInterpolationMenu(
  editor: Editor,
  x: number,
  y: number,
  back: HTMLElement,
): void {
  const keys = selectedKeys(editor);
  const current = common(editor, (key, ref) => key.curves?.[ref.channel]?.interpolation ?? 'auto');
  const actions: MenuAction[] = KEY_INTERPOLATIONS.map((mode) => ({
    label: INTERPOLATION_NAMES[mode],
    hint: current === mode ? CHECK : undefined,
    disabled:
      keys.length === 0 ||
      !keys.some(({ ref, euler }) =>
        allowedInterpolations(ref.channel, euler ? 'euler' : 'quaternion').includes(mode),
      ),
    run: () => apply(editor, { interpolation: mode }),
  }));
  openActionMenu(`Interpolation of ${plural(keys.length, 'key')}`, actions, x, y, back);
}

/** Parses 'cubic-bezier(x1, y1, x2, y2)' or four numbers; null when it is neither. */
export function parseCubicBezier(text: string): [number, number, number, number] | null {
  const inner = text
    .trim()
    .replace(/^cubic-bezier\s*\(/i, '')
    .replace(/\)\s*$/, '');
  const parts = inner.split(/[\s,]+/).filter((p) => p !== '');
  if (parts.length !== 4) return null;
  const numbers = parts.map(Number);
  return numbers.every(Number.isFinite) ? (numbers as [number, number, number, number]) : null;
}

async function customEasing(editor: Editor, back: HTMLElement): Promise<void> {
  const current = common(editor, (key, ref) => key.curves?.[ref.channel]?.easing ?? null);
  const value = Array.isArray(current)
    ? `cubic-bezier(${current.join(', ')})`
    : 'cubic-bezier(0.25, 0.1, 0.25, 1)';
  const text = await promptDialog({
    title: 'Custom easing',
    message:
      'A CSS cubic-bezier curve that remaps each selected key’s leaving segment (x1 and x2 in 0…1).',
    label: 'Easing',
    value,
    confirmLabel: 'Apply',
    validate: (t) => {
      const points = parseCubicBezier(t);
      if (points === null) return 'Write cubic-bezier(x1, y1, x2, y2) with four numbers.';
      if (points[0] < 0 || points[0] > 1 || points[2] < 0 || points[2] > 1)
        return 'x1 and x2 must be between 0 and 1.';
      return null;
    },
  });
  back.focus({ preventScroll: true });
  const points = text === null ? null : parseCubicBezier(text);
  if (points !== null) apply(editor, { easing: points });
}

/** E: None, Ease in, Ease out, Ease in-out, Custom cubic-bezier…. */
export function openEasingMenu(editor: Editor, x: number, y: number, back: HTMLElement): void {
  const disabled = noKeys(editor);
  const current = common(editor, (key, ref) => key.curves?.[ref.channel]?.easing ?? null);
  const presets = Object.keys(EASING_NAMES) as (keyof typeof EASING_NAMES)[];
  const actions: MenuAction[] = [
    {
      label: 'No easing',
      hint: current === null ? CHECK : undefined,
      disabled,
      run: () => apply(editor, { easing: null }),
    },
    ...presets.map((preset) => ({
      label: EASING_NAMES[preset],
      hint: current === preset ? CHECK : undefined,
      disabled,
      run: () => apply(editor, { easing: preset as KeyEasing }),
    })),
    {
      label: 'Custom cubic-bezier…',
      hint: Array.isArray(current) ? CHECK : undefined,
      disabled,
      run: () => void customEasing(editor, back),
    },
  ];
  openActionMenu(`Easing of ${plural(editor.keySelection.length, 'key')}`, actions, x, y, back);
}

/** Bezier handle types: Auto clamped, Aligned, Free, Vector. */
export function openHandleTypeMenu(editor: Editor, x: number, y: number, back: HTMLElement): void {
  const disabled = noKeys(editor);
  const current = common(
    editor,
    (key, ref) => key.curves?.[ref.channel]?.handleType ?? 'auto-clamped',
  );
  const actions: MenuAction[] = HANDLE_TYPES.map((type) => ({
    label: HANDLE_TYPE_NAMES[type],
    hint: current === type ? CHECK : undefined,
    disabled,
    run: () => apply(editor, { handleType: type }),
  }));
  openActionMenu(
    `Handle type of ${plural(editor.keySelection.length, 'key')}`,
    actions,
    x,
    y,
    back,
  );
}

/**
 * The selected nodes' rotation mode (Blender's rotation modes): 'Euler angles'
 * interpolates the keyed angles (0° → 720° spins twice), 'Quaternion' the
 * shortest arc. Both for all selected nodes as ONE undo step.
 */
function rotationModeActions(editor: Editor): MenuAction[] {
  const nodes = editor.selection.flatMap((id) => editor.node(id) ?? []);
  const euler = nodes.length > 0 && nodes.every((n) => n.rotationMode === 'euler');
  const quaternion = nodes.length > 0 && nodes.every((n) => n.rotationMode !== 'euler');
  const set = (mode: 'euler' | 'quaternion', label: string) => () => {
    // One node: its own command and label ('Set Arm rotation to Euler').
    if (nodes.length === 1) editor.setRotationMode(nodes[0].id, mode);
    else {
      editor.batch(label, () => {
        for (const node of nodes) editor.setRotationMode(node.id, mode);
      });
    }
  };
  return [
    {
      label: 'Rotation: Quaternion (shortest arc)',
      hint: quaternion ? CHECK : undefined,
      disabled: nodes.length === 0,
      run: set('quaternion', `Set ${plural(nodes.length, 'node')} rotation to Quaternion`),
    },
    {
      label: 'Rotation: Euler angles',
      hint: euler ? CHECK : undefined,
      disabled: nodes.length === 0,
      run: set('euler', `Set ${plural(nodes.length, 'node')} rotation to Euler`),
    },
  ];
}

/** Right-click: the three menus above, Delete keys, the rotation mode, Frame all. */
export function openCurveMenu(
  editor: Editor,
  x: number,
  y: number,
  back: HTMLElement,
  open: { interpolation(): void; easing(): void; handleType(): void; frameAll(): void },
): void {
  const disabled = noKeys(editor);
  openActionMenu(
    disabled ? 'Curves' : plural(editor.keySelection.length, 'key'),
    [
      { label: 'Interpolation…', hint: 'T', disabled, run: open.interpolation },
      { label: 'Easing…', hint: 'E', disabled, run: open.easing },
      { label: 'Handle type…', hint: 'V', disabled, run: open.handleType },
      {
        label: 'Delete keys',
        hint: 'Del',
        disabled,
        run: () => editor.deleteKeys(editor.keySelection),
      },
      ...rotationModeActions(editor),
      { label: 'Frame all', hint: 'Home', disabled: false, run: open.frameAll },
    ],
    x,
    y,
    back,
  );
}
