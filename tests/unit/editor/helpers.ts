// Shared set-up for the editor tests: a small scene, an editor on a manual
// clock, an event recorder, and an exact document snapshot.

import {
  Editor,
  type EditorEvents,
  type EditorPrefs,
  ManualClock,
} from '../../../src/editor/index.ts';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  type Scene,
} from '../../../src/scene/index.ts';

/**
 * Root
 * ├─ Arm (group 'arm', keyed at 0 and 30)
 * │  ├─ UpperArm (box 'upper')
 * │  │  └─ Wrist (sphere 'wrist')
 * │  └─ Lamp (point light 'lamp')
 * └─ Box (box 'box')
 */
export function sampleScene(): Scene {
  const scene = createScene({ name: 'Robot Arm', fps: 30, endFrame: 60 });
  const arm = createGroup(scene, 'Arm');
  arm.id = 'arm';
  const upper = createMesh(scene, 'box', 'UpperArm');
  upper.id = 'upper';
  const wrist = createMesh(scene, 'sphere', 'Wrist');
  wrist.id = 'wrist';
  const lamp = createLight(scene, 'point', 'Lamp');
  lamp.id = 'lamp';
  const box = createMesh(scene, 'box', 'Box');
  box.id = 'box';
  arm.keys.push({ frame: 30, translation: [3, 0, 0], rotation: [0, 90, 0], scale: [1, 1, 1] });
  addNode(scene, 'root', arm);
  addNode(scene, 'arm', upper);
  addNode(scene, 'upper', wrist);
  addNode(scene, 'arm', lamp);
  addNode(scene, 'root', box);
  return scene;
}

export interface Harness {
  editor: Editor;
  clock: ManualClock;
  events: Recorder;
}

export function makeEditor(options: { scene?: Scene; prefs?: Partial<EditorPrefs> } = {}): Harness {
  const clock = new ManualClock(1000);
  const editor = new Editor({ scene: options.scene ?? sampleScene(), clock, prefs: options.prefs });
  return { editor, clock, events: new Recorder(editor) };
}

type Logged = {
  [K in keyof EditorEvents]: { type: K; event: EditorEvents[K] };
}[keyof EditorEvents];

/** Records every event the editor emits, in order. */
export class Recorder {
  log: Logged[] = [];

  constructor(editor: Editor) {
    const types: (keyof EditorEvents)[] = [
      'document',
      'selection',
      'frame',
      'playback',
      'history',
      'pose',
      'pending',
      'file',
      'prefs',
      'notice',
      'keySelection',
      'keyDrag',
    ];
    for (const type of types) {
      editor.on(type, (event) => this.log.push({ type, event } as Logged));
    }
  }

  of<K extends keyof EditorEvents>(type: K): EditorEvents[K][] {
    return this.log.filter((e) => e.type === type).map((e) => e.event as EditorEvents[K]);
  }

  notices(): string[] {
    return this.of('notice').map((n) => n.message);
  }

  clear(): void {
    this.log = [];
  }
}

/** The document as JSON text: equal texts mean equal content AND equal key / child / field order. */
export function snapshot(editor: Editor): string {
  return JSON.stringify(editor.scene);
}
