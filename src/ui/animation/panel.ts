// The Animation panel (bottom): the original CS 4621 modeler's panel — frame
// slider, frame box, "Keyframe it", keyframe list, Play/Stop and the
// cubic-spline toggle — plus transport buttons, Loop, Auto-key, the scene's
// fps and end frame, and a "Not keyed" indicator while edits are pending.
//
//   [|◀ ◆◀ ▶Play ▶◆ ▶|] [Frame 12] / 300  1.67 s  [◆ Keyframe it] (Not keyed…)   [Cubic] [Loop] [Auto-key]  FPS End
//   ┌ dope sheet (region "Dope sheet": slider "Frame" + rows) ────┐┌ Keyframes ┐

import type { Editor, Unsubscribe } from '../../editor/index.ts';
import { VALUE_LIMITS } from '../../scene/index.ts';
import './panel.css';
import { formatFixed, formatTrimmed, h, inOwnForm, NumberField } from '../kit/index.ts';
import { DopeSheet, type DopeSheetOptions } from './dope-sheet/dope-sheet.ts';
import { AreaSwitch, GraphEditor, type TimelineMode } from './graph/index.ts';
import { KeyframeList } from './keyframe-list.ts';
import type { Timeline } from './timeline.ts';
import { lowerBound } from './timeline-draw.ts';
import { adjacentKeyframe } from './timeline-view.ts';
import { type TransportIconName, transportIcon } from './transport-icons.ts';

function iconButton(
  name: string,
  iconName: TransportIconName,
  title: string,
  onClick: () => void,
): HTMLButtonElement {
  const button = h('button', 'ap-icon-button', { type: 'button', 'aria-label': name, title }, [
    transportIcon(iconName),
  ]);
  button.addEventListener('click', onClick);
  return button;
}

/** A checkbox styled as a compact toggle chip; `name` is its accessible name. */
function toggleChip(name: string, text: string, title: string, onChange: (on: boolean) => void) {
  const input = h('input', 'ap-chip-input', { type: 'checkbox', 'aria-label': name });
  input.addEventListener('change', () => onChange(input.checked));
  const el = h('label', 'ap-chip', { title }, [input, h('span', '', {}, [text])]);
  return {
    el,
    input,
    set(on: boolean) {
      if (input.checked !== on) input.checked = on;
      el.classList.toggle('ap-chip-on', on);
    },
  };
}

export class AnimationPanel {
  readonly dom: HTMLElement;
  readonly dopeSheet: DopeSheet;
  readonly timeline: Timeline;
  readonly keyframeList: KeyframeList;
  /** Shares the timeline area with the dope sheet ("Dope sheet | Graph", Ctrl+Tab). */
  readonly graphEditor: GraphEditor;
  readonly #areaSwitch: AreaSwitch;
  #timelineMode: TimelineMode = 'dope-sheet';
  readonly #editor: Editor;
  readonly #unsubscribes: Unsubscribe[] = [];
  readonly #frameField: NumberField;
  readonly #fpsField: NumberField;
  readonly #endField: NumberField;
  readonly #playButton: HTMLButtonElement;
  readonly #playLabel: HTMLElement;
  readonly #prevButton: HTMLButtonElement;
  readonly #nextButton: HTMLButtonElement;
  readonly #endLabel: HTMLElement;
  readonly #timeLabel: HTMLElement;
  readonly #pending: HTMLElement;
  readonly #cubic: ReturnType<typeof toggleChip>;
  /** The scene's Lighting setting (Classic = the 2013 modeler's look, Physical = three.js's). */
  readonly #lighting: HTMLSelectElement;
  readonly #loop: ReturnType<typeof toggleChip>;
  readonly #autoKey: ReturnType<typeof toggleChip>;
  #shownPlaying: boolean | null = null;

  /** `sheetOptions.nodeLines`: the outliner's visible rows, so the dope sheet follows its order and expand / collapse. */
  constructor(editor: Editor, sheetOptions: DopeSheetOptions = {}) {
    this.#editor = editor;

    // --- transport ---
    this.#playLabel = h('span', 'ap-play-label');
    this.#playButton = h('button', 'ap-play', { type: 'button', title: 'Play / Stop (Space)' }, [
      this.#playLabel,
    ]);
    this.#playButton.addEventListener('click', () => editor.togglePlay());
    this.#prevButton = iconButton('Previous keyframe', 'prevKey', 'Previous keyframe (↓)', () =>
      this.#stepKey(-1),
    );
    this.#nextButton = iconButton('Next keyframe', 'nextKey', 'Next keyframe (↑)', () =>
      this.#stepKey(1),
    );
    const transport = h(
      'div',
      'ap-group ap-transport',
      { role: 'group', 'aria-label': 'Playback' },
      [
        iconButton('Go to start', 'toStart', 'Go to start', () => editor.goToFrame(0)),
        this.#prevButton,
        this.#playButton,
        this.#nextButton,
        iconButton('Go to end', 'toEnd', 'Go to end', () =>
          editor.goToFrame(editor.scene.endFrame),
        ),
      ],
    );

    // --- frame box ---
    this.#frameField = new NumberField({
      label: 'Current frame',
      decimals: 0,
      step: 0.25,
      min: 0,
      // Going to a frame past the end goes to the end (navigation, not a value of the document).
      clampTyped: true,
      title: 'Current frame: type a frame and press Enter, or drag the label',
      onCommit: (value) => {
        editor.goToFrame(Math.round(value));
        this.update();
      },
      scrub: {
        begin: () => {},
        preview: (value) => editor.goToFrame(Math.round(value)),
        end: () => this.update(),
      },
    });
    const frameLabel = h('span', 'ap-field-label', {}, ['Frame']);
    this.#frameField.addScrubHandle(frameLabel);
    this.#endLabel = h('span', 'ap-dim ap-end-label');
    this.#timeLabel = h('span', 'ap-dim ap-time', { title: 'Time at the current frame' });
    const frameBox = h('div', 'ap-group ap-frame', {}, [
      frameLabel,
      this.#frameField.dom,
      this.#endLabel,
      this.#timeLabel,
    ]);

    // --- keying ---
    const keyButton = h(
      'button',
      'ap-key',
      { type: 'button', title: 'Key every node at the current frame (I)' },
      [transportIcon('key', 12), 'Keyframe it'],
    );
    keyButton.addEventListener('click', () => editor.keyframeIt());
    this.#pending = h(
      'span',
      'ap-not-keyed',
      { role: 'status', title: 'Moving to another frame discards unkeyed edits' },
      ['Not keyed', h('span', 'ap-not-keyed-hint', {}, ['— press Keyframe it (I)'])],
    );
    this.#pending.hidden = true;
    const keying = h('div', 'ap-group ap-keying', {}, [keyButton, this.#pending]);

    // --- options and settings ---
    this.#cubic = toggleChip(
      'Cubic spline interpolation',
      'Cubic spline',
      'Cubic spline (Catmull-Rom) interpolation between keys; off = linear. Saved with the scene.',
      (on) => editor.setInterpolation(on ? 'catmull-rom' : 'linear'),
    );
    this.#loop = toggleChip('Loop', 'Loop', 'Playback wraps from the end frame to 0', (on) =>
      editor.setPrefs({ loop: on }),
    );
    this.#autoKey = toggleChip(
      'Auto-key',
      'Auto-key',
      'Edits off a keyframe key the node at once',
      (on) => editor.setPrefs({ autoKey: on }),
    );
    this.#autoKey.el.classList.add('ap-chip-record');
    this.#fpsField = new NumberField({
      label: 'Frames per second',
      decimals: 3,
      step: 0.1,
      range: VALUE_LIMITS.fps,
      format: (v) => formatTrimmed(v, 3),
      title: 'Frames per second',
      onCommit: (value) => {
        editor.setFps(value);
        this.update();
      },
    });
    this.#endField = new NumberField({
      label: 'End frame',
      decimals: 0,
      step: 0.5,
      range: { min: 1, max: VALUE_LIMITS.frame.max },
      title: 'Last frame of the timeline',
      onCommit: (value) => {
        editor.setEndFrame(Math.round(value));
        this.update();
      },
    });
    this.#lighting = h(
      'select',
      'ap-select',
      {
        'aria-label': 'Lighting',
        title:
          'Lighting: Classic draws as the 2013 CS 4621 modeler did (Blinn-Phong, black background); Physical is three.js shading. Saved with the scene.',
      },
      [
        h('option', '', { value: 'physical' }, ['Physical']),
        h('option', '', { value: 'classic' }, ['Classic']),
      ],
    );
    this.#lighting.addEventListener('change', () => {
      editor.setLighting(this.#lighting.value === 'classic' ? 'classic' : 'physical');
      this.update();
    });
    const fpsLabel = h('span', 'ap-field-label', {}, ['FPS']);
    const endLabel = h('span', 'ap-field-label', {}, ['End']);
    this.#fpsField.addScrubHandle(fpsLabel);
    this.#endField.addScrubHandle(endLabel);
    const options = h('div', 'ap-group ap-options', {}, [
      this.#cubic.el,
      this.#loop.el,
      this.#autoKey.el,
    ]);
    const settings = h('div', 'ap-group ap-settings', {}, [
      inOwnForm(this.#lighting),
      fpsLabel,
      this.#fpsField.dom,
      endLabel,
      this.#endField.dom,
    ]);
    this.#fpsField.dom.classList.add('ap-fps');
    this.#endField.dom.classList.add('ap-endframe');
    this.#frameField.dom.classList.add('ap-current');

    this.#areaSwitch = new AreaSwitch((mode) => this.setTimelineMode(mode));
    const toolbar = h('div', 'ap-toolbar', {}, [
      transport,
      frameBox,
      keying,
      h('div', 'ap-spacer'),
      this.#areaSwitch.dom,
      options,
      settings,
    ]);

    this.dopeSheet = new DopeSheet(editor, sheetOptions);
    this.timeline = this.dopeSheet.timeline;
    this.keyframeList = new KeyframeList(editor);
    this.graphEditor = new GraphEditor(editor);
    this.dom = h('section', 'ap', { 'aria-label': 'Animation' }, [
      toolbar,
      h('div', 'ap-main', {}, [this.dopeSheet.dom, this.graphEditor.dom, this.keyframeList.dom]),
    ]);
    this.setTimelineMode('dope-sheet');

    const update = (): void => this.update();
    for (const type of ['frame', 'document', 'playback', 'pending', 'prefs'] as const) {
      this.#unsubscribes.push(editor.on(type, update));
    }
    this.update();
  }

  get timelineMode(): TimelineMode {
    return this.#timelineMode;
  }

  /** Shows the dope sheet or the graph editor in the timeline area. */
  setTimelineMode(mode: TimelineMode): void {
    this.#timelineMode = mode;
    this.#areaSwitch.set(mode);
    this.dopeSheet.dom.hidden = mode !== 'dope-sheet';
    this.graphEditor.setShown(mode === 'graph');
  }

  /** Re-reads the editor; writes only what changed. */
  update(): void {
    const editor = this.#editor;
    const { scene } = editor;
    const frame = editor.displayFrame;
    this.#frameField.setMax(scene.endFrame);
    this.#frameField.setValue(frame);
    this.#fpsField.setValue(scene.fps);
    this.#endField.setValue(scene.endFrame);
    setText(this.#endLabel, `/ ${scene.endFrame}`);
    setText(this.#timeLabel, `${formatFixed(editor.frame / scene.fps, 2)} s`);

    const playing = editor.playing;
    if (playing !== this.#shownPlaying) {
      this.#shownPlaying = playing;
      this.#playLabel.replaceChildren(
        transportIcon(playing ? 'stop' : 'play'),
        playing ? 'Stop' : 'Play',
      );
      this.#playButton.classList.toggle('ap-playing', playing);
    }

    const frames = editor.keyframes();
    const i = lowerBound(frames, frame);
    this.#prevButton.disabled = i === 0;
    this.#nextButton.disabled = (frames[i] === frame ? i + 1 : i) >= frames.length;

    this.#pending.hidden = editor.pendingIds.length === 0;
    this.#cubic.set(scene.interpolation === 'catmull-rom');
    const lighting = scene.lighting ?? 'physical';
    if (this.#lighting.value !== lighting) this.#lighting.value = lighting;
    this.#loop.set(editor.prefs.loop);
    this.#autoKey.set(editor.prefs.autoKey);
  }

  dispose(): void {
    for (const off of this.#unsubscribes) off();
    this.#unsubscribes.length = 0;
    this.dopeSheet.dispose();
    this.keyframeList.dispose();
    this.graphEditor.dispose();
    this.#frameField.dispose();
    this.#fpsField.dispose();
    this.#endField.dispose();
    this.dom.remove();
  }

  /** Goes to the previous (-1) or next (+1) keyframe, if there is one. */
  #stepKey(direction: -1 | 1): void {
    const editor = this.#editor;
    const target = adjacentKeyframe(editor.keyframes(), editor.displayFrame, direction);
    if (target !== undefined) editor.goToFrame(target);
  }
}

function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}
