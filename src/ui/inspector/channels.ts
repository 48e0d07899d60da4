// The inspector's animated-channel rows (translation, rotation, scale, light
// intensity): they show the DISPLAYED pose (editor.poseOf: the evaluated
// frame plus any pending edit or drag preview) and edit through the editing
// rules (editState: on a key, off a key pending, or auto-keyed). A label
// scrub is one drag: beginDrag / previewDrag / commitDrag, one undo step.
// Each row's key diamond is a button: it keys just that channel of the node
// at the current frame (keyNodes), or unkeys it there (unkeyChannel).

import { CHANNEL_NAMES, type Editor } from '../../editor/index.ts';
import {
  type NodePose,
  type NodeState,
  type ReadonlySceneNode,
  searchKeys,
  VALUE_LIMITS,
  type Vec3,
} from '../../scene/index.ts';
import { h, NumberField } from '../kit/index.ts';
import { type KeyState, keyDiamond, row, setKeyState } from './property-rows.ts';

export type VectorChannel = 'translation' | 'rotation' | 'scale';
type AnimatedChannel = VectorChannel | 'color' | 'intensity';

/** Refreshable piece of the inspector. */
export interface InspectorPart {
  readonly el: HTMLElement;
  /** Shows the node's current values; `pose` is editor.poseOf(id), read once per update by the caller. */
  refresh(pose: NodePose): void;
  dispose(): void;
}

const AXES = ['x', 'y', 'z'] as const;

const CHANNEL_UI: Record<
  VectorChannel,
  { label: string; verb: string; step: number; suffix?: string }
> = {
  translation: { label: 'Translation', verb: 'Move', step: 0.01 },
  rotation: { label: 'Rotation', verb: 'Rotate', step: 0.5, suffix: '°' },
  scale: { label: 'Scale', verb: 'Scale', step: 0.01 },
};

/** Whether `node` has a key carrying `channel` at `frame`, or only elsewhere. */
export function channelKeyState(
  node: ReadonlySceneNode,
  channel: AnimatedChannel,
  frame: number,
): KeyState {
  const keys = node.keys;
  const at = searchKeys(keys, frame);
  if (at >= 0 && keys[at][channel] !== undefined) return 'keyed';
  // Animated once the channel has a second key: the loop stops there.
  let count = 0;
  for (const key of keys) if (key[channel] !== undefined && ++count > 1) return 'animated';
  return 'static';
}

/**
 * The node a part edits, asked at each use: the inspector shows another node
 * of the same kind in the same elements (issue 9: no rebuild per selection
 * change), so a part never keeps an id of its own.
 */
export type ShownNode = () => string;

/** The key button of `channel` of the shown node: keys that channel at the current frame, or unkeys it there. */
export function channelKeyButton(
  editor: Editor,
  shown: ShownNode,
  channel: AnimatedChannel,
): HTMLButtonElement {
  return keyDiamond(`Key ${CHANNEL_NAMES[channel]}`, () => {
    const id = shown();
    const node = editor.node(id);
    if (node === undefined) return;
    const frame = editor.displayFrame;
    if (channelKeyState(node, channel, frame) === 'keyed') editor.unkeyChannel(id, channel, frame);
    else editor.keyNodes([id], [channel]);
  });
}

/** A row of three fields editing one vector channel of the shown node. */
export function vectorRow(editor: Editor, shown: ShownNode, channel: VectorChannel): InspectorPart {
  const ui = CHANNEL_UI[channel];
  const diamond = channelKeyButton(editor, shown, channel);
  const name = (): string => editor.node(shown())?.name ?? '';
  // The vector the scrub started from; the other two axes stay at these values.
  let dragBase: Vec3 | null = null;

  const withAxis = (base: readonly number[], axis: number, value: number): Vec3 => {
    const v = [base[0], base[1], base[2]] as Vec3;
    v[axis] = value;
    return v;
  };

  const fields = AXES.map((axis, i) => {
    return new NumberField({
      label: `${ui.label} ${axis.toUpperCase()}`,
      text: axis.toUpperCase(),
      axis,
      step: ui.step,
      range: VALUE_LIMITS[channel],
      ...(ui.suffix !== undefined ? { suffix: ui.suffix } : {}),
      onCommit: (value) => {
        const id = shown();
        const current = editor.poseOf(id)[channel];
        if (current[i] === value) return;
        const state: Partial<NodeState> = { [channel]: withAxis(current, i, value) };
        editor.editState(id, state, `${ui.verb} ${name()}`);
      },
      scrub: {
        begin: () => {
          const id = shown();
          dragBase = [...editor.poseOf(id)[channel]] as Vec3;
          editor.beginDrag(id, `${ui.verb} ${name()}`);
        },
        preview: (value) => {
          if (dragBase === null) return;
          editor.previewDrag({ [channel]: withAxis(dragBase, i, value) });
        },
        end: (commit) => {
          if (dragBase === null) return;
          dragBase = null;
          if (commit) editor.commitDrag();
          else editor.cancelDrag();
        },
      },
    });
  });

  // Stacked X / Y / Z, Blender-style: room for values like "-123.456°".
  const stack = h(
    'div',
    'ins-vec',
    {},
    fields.map((f) => f.dom),
  );
  const el = row(ui.label, [stack], { diamond });
  el.classList.add('ins-row-vec');

  return {
    el,
    refresh(pose) {
      const node = editor.node(shown());
      if (node === undefined) return;
      const v = pose[channel];
      for (let i = 0; i < 3; i++) fields[i].setValue(v[i]);
      setKeyState(diamond, channelKeyState(node, channel, editor.displayFrame));
    },
    dispose() {
      for (const f of fields) f.dispose();
    },
  };
}

/** The light's animated intensity: a single field with the row label as its scrub handle. */
export function intensityRow(editor: Editor, shown: ShownNode): InspectorPart {
  const diamond = channelKeyButton(editor, shown, 'intensity');
  const name = (): string => editor.node(shown())?.name ?? '';
  let dragging = false;
  const field = new NumberField({
    label: 'Intensity',
    step: 0.01,
    range: VALUE_LIMITS.intensity,
    onCommit: (value) => {
      const id = shown();
      if (editor.poseOf(id).intensity === value) return;
      editor.editState(id, { intensity: value }, `Intensity ${name()}`);
    },
    scrub: {
      begin: () => {
        dragging = true;
        editor.beginDrag(shown(), `Intensity ${name()}`);
      },
      preview: (value) => {
        if (dragging) editor.previewDrag({ intensity: value });
      },
      end: (commit) => {
        if (!dragging) return;
        dragging = false;
        if (commit) editor.commitDrag();
        else editor.cancelDrag();
      },
    },
  });
  const label = h('span', '', {}, ['Intensity']);
  field.addScrubHandle(label);
  const el = row('Intensity', [field.dom], { diamond, labelEl: label });
  return {
    el,
    refresh(pose) {
      const node = editor.node(shown());
      if (node === undefined) return;
      field.setValue(pose.intensity ?? 0);
      setKeyState(diamond, channelKeyState(node, 'intensity', editor.displayFrame));
    },
    dispose() {
      field.dispose();
    },
  };
}
