// The move / rotate / scale manipulator: three's TransformControls on the
// primary selected node, turned into the editor's drag protocol.
//
//   mouseDown    -> editor.beginDrag(id, 'Move <name>' | 'Rotate <name>' | 'Scale <name>')
//   objectChange -> editor.previewDrag({ translation | rotation | scale })  (no history)
//   mouseUp      -> editor.commitDrag()                                      (one undo step)
//   Escape       -> editor.cancelDrag()                                      (restores)
//
// TransformControls writes the node's group directly; that is only a preview
// of what previewDrag then makes the editor display (the next pose apply
// writes the same values back), never a change to the document.

import type * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { quatToEuler } from '../anim/index.ts';
import type { Editor } from '../editor/index.ts';
import type { Vec3 } from '../scene/index.ts';

/** Same hues as viewport.css --kf-axis-*; pure enough to read as X / Y / Z at a glance. */
const AXIS_COLORS = { x: 0xe0473f, y: 0x7fc23a, z: 0x3f8fe0, active: 0xf2a93b } as const;

const VERB = { translate: 'Move', rotate: 'Rotate', scale: 'Scale' } as const;

/** The angle equivalent to `deg` (± k·360) nearest to `near`: a drag past 180° keeps counting. */
function unwrapDeg(deg: number, near: number): number {
  return deg + 360 * Math.round((near - deg) / 360);
}

/**
 * The Euler angles (degrees) of rotation `e` nearest to `near`: each angle
 * unwrapped, choosing between the two triples of every rotation, (a, b, c) and
 * (a + 180, 180 − b, c + 180). quatToEuler keeps |b| ≤ 90, so without this a
 * node keyed at Y = 120° would jump to (180, 60, 180) on the first drag event.
 */
export function nearestEuler(e: ArrayLike<number>, near: Vec3): Vec3 {
  const a: Vec3 = [unwrapDeg(e[0], near[0]), unwrapDeg(e[1], near[1]), unwrapDeg(e[2], near[2])];
  const b: Vec3 = [
    unwrapDeg(e[0] + 180, near[0]),
    unwrapDeg(180 - e[1], near[1]),
    unwrapDeg(e[2] + 180, near[2]),
  ];
  const distance = (v: Vec3): number =>
    Math.abs(v[0] - near[0]) + Math.abs(v[1] - near[1]) + Math.abs(v[2] - near[2]);
  return distance(b) < distance(a) ? b : a;
}

export class Gizmo {
  readonly controls: TransformControls;
  readonly helper: THREE.Object3D;
  readonly #editor: Editor;
  #nodeId: string | null = null;
  /** The node being dragged (set between mouseDown and mouseUp / Escape). */
  #dragId: string | null = null;
  /** The last rotation previewed (degrees): the next one is unwrapped next to it, so a drag keeps counting past ±180°. */
  #lastEuler: Vec3 = [0, 0, 0];
  readonly #quat = new Float64Array(4);
  readonly #euler = new Float64Array(3);

  readonly #onKeyDown = (event: KeyboardEvent): void => {
    if (event.key !== 'Escape' || this.#dragId === null) return;
    event.preventDefault();
    event.stopPropagation();
    this.cancel();
  };

  /** `onDragging(true|false)` lets the viewport disable camera controls during a drag. */
  constructor(
    editor: Editor,
    camera: THREE.Camera,
    canvas: HTMLElement,
    onDragging: (dragging: boolean) => void,
  ) {
    this.#editor = editor;
    this.controls = new TransformControls(camera, canvas);
    this.controls.setSize(1);
    // The shell's axis colours (the orientation widget's), the accent for the active handle.
    this.controls.setColors(AXIS_COLORS.x, AXIS_COLORS.y, AXIS_COLORS.z, AXIS_COLORS.active);
    this.helper = this.controls.getHelper();
    this.helper.name = 'gizmo';
    this.controls.addEventListener('dragging-changed', (e) => onDragging(e.value as boolean));
    this.controls.addEventListener('mouseDown', () => this.#begin());
    this.controls.addEventListener('objectChange', () => this.#preview());
    this.controls.addEventListener('mouseUp', () => this.#commit());
    this.followPrefs();
  }

  /** True while the pointer is over a handle or a drag is under way (so a click is not a pick). */
  get engaged(): boolean {
    return this.controls.dragging || this.controls.axis !== null;
  }

  get dragging(): boolean {
    return this.#dragId !== null;
  }

  followPrefs(): void {
    const { gizmoMode, gizmoSpace } = this.#editor.prefs;
    this.controls.setMode(gizmoMode);
    this.controls.setSpace(gizmoSpace);
  }

  /** Attaches to node `id`'s object (or detaches). Call again whenever the object may have been replaced. */
  attach(id: string | null, object: THREE.Object3D | undefined): void {
    if (id === null || object === undefined) {
      if (this.#dragId !== null) this.cancel();
      this.#nodeId = null;
      this.controls.detach();
      return;
    }
    if (this.#nodeId !== id && this.#dragId !== null) this.cancel();
    this.#nodeId = id;
    if (this.controls.object !== object) this.controls.attach(object);
  }

  #begin(): void {
    const id = this.#nodeId;
    if (id === null) return;
    const name = this.#editor.node(id)?.name ?? id;
    this.#lastEuler = [...this.#editor.poseOf(id).rotation] as Vec3;
    this.#dragId = id;
    document.addEventListener('keydown', this.#onKeyDown, true);
    this.#editor.beginDrag(id, `${VERB[this.controls.mode]} ${name}`);
  }

  #preview(): void {
    const object = this.controls.object;
    if (this.#dragId === null || object === undefined) return;
    switch (this.controls.mode) {
      case 'translate': {
        const p = object.position;
        this.#editor.previewDrag({ translation: [p.x, p.y, p.z] });
        break;
      }
      case 'rotate': {
        const q = object.quaternion;
        this.#quat[0] = q.x;
        this.#quat[1] = q.y;
        this.#quat[2] = q.z;
        this.#quat[3] = q.w;
        const e = quatToEuler(this.#quat, this.#euler);
        this.#lastEuler = nearestEuler(e, this.#lastEuler);
        this.#editor.previewDrag({ rotation: [...this.#lastEuler] });
        break;
      }
      case 'scale': {
        const s = object.scale;
        this.#editor.previewDrag({ scale: [s.x, s.y, s.z] });
        break;
      }
    }
  }

  #commit(): void {
    if (this.#dragId === null) return;
    this.#endDrag();
    this.#editor.commitDrag();
  }

  /** Abandons a drag under way: the node goes back to where it was, nothing enters the history. */
  cancel(): void {
    if (this.#dragId === null) return;
    this.#endDrag();
    // Stop TransformControls mid-drag: with `dragging` false its pointermove does nothing
    // and its pointerup sends no mouseUp.
    this.controls.dragging = false;
    this.controls.axis = null;
    this.#editor.cancelDrag();
  }

  #endDrag(): void {
    this.#dragId = null;
    document.removeEventListener('keydown', this.#onKeyDown, true);
  }

  dispose(): void {
    this.cancel();
    this.controls.detach();
    this.controls.dispose();
  }
}
