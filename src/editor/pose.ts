// What the viewport shows on top of the document: pending (unkeyed) edits and
// the drag preview. Both are ephemeral overlays of a few channels on a few
// nodes; they never enter the document or the history.
//
// sampleDisplay is the viewport's per-frame path: the compiled sampler fills
// the buffer, then only the overlaid nodes' slots are rewritten, from a list
// of (slot, overlay) pairs rebuilt only when the overlays or the document
// change — no Map lookups or allocation per frame.

import { eulerToQuat } from '../anim/index.ts';
import {
  type Channel,
  type Interpolation,
  LIGHT_STRIDE,
  type NodePose,
  type NodeState,
  POSE_STRIDE,
} from '../scene/index.ts';
import { pickState } from './commands/validate.ts';
import type { DocumentStore } from './document.ts';

export interface Drag {
  readonly id: string;
  readonly label: string;
  /** The channels moved so far (empty until the first preview). */
  state: Partial<NodeState>;
}

export class PoseOverlay {
  #pending = new Map<string, Partial<NodeState>>();
  #pendingIds: readonly string[] = [];
  #drag: Drag | null = null;
  /** Bumped on every change, so derived lists know when to rebuild. */
  version = 0;

  get pendingIds(): readonly string[] {
    return this.#pendingIds;
  }

  get drag(): Drag | null {
    return this.#drag;
  }

  pendingOf(id: string): Partial<NodeState> | undefined {
    return this.#pending.get(id);
  }

  /** Adds channels to a node's pending edit (later values win). */
  addPending(id: string, state: Partial<NodeState>): void {
    this.#pending.set(id, { ...this.#pending.get(id), ...pickState(state) });
    this.#pendingChanged();
  }

  /** Removes and returns one node's pending edit. */
  takePending(id: string): Partial<NodeState> | undefined {
    const state = this.#pending.get(id);
    if (state !== undefined) {
      this.#pending.delete(id);
      this.#pendingChanged();
    }
    return state;
  }

  /** Drops some channels of one node's pending edit (all of them when `channels` is undefined); returns whether any went. */
  dropPending(id: string, channels?: readonly Channel[]): boolean {
    const state = this.#pending.get(id);
    if (state === undefined) return false;
    const rest: Partial<NodeState> = { ...state };
    for (const channel of channels ?? (Object.keys(state) as Channel[])) delete rest[channel];
    if (Object.keys(rest).length === Object.keys(state).length) return false;
    if (Object.keys(rest).length === 0) this.#pending.delete(id);
    else this.#pending.set(id, rest);
    this.#pendingChanged();
    return true;
  }

  /** Drops every pending edit; returns the ids that had one. */
  clearPending(): readonly string[] {
    const ids = this.#pendingIds;
    if (ids.length > 0) {
      this.#pending.clear();
      this.#pendingChanged();
    }
    return ids;
  }

  /** Drops pending edits of nodes that no longer exist; returns their ids. */
  prunePending(exists: (id: string) => boolean): readonly string[] {
    const gone = this.#pendingIds.filter((id) => !exists(id));
    for (const id of gone) this.#pending.delete(id);
    if (gone.length > 0) this.#pendingChanged();
    return gone;
  }

  beginDrag(id: string, label: string): void {
    this.#drag = { id, label, state: {} };
    this.version++;
  }

  previewDrag(state: Partial<NodeState>): void {
    if (this.#drag === null) return;
    this.#drag.state = { ...this.#drag.state, ...pickState(state) };
    this.version++;
  }

  endDrag(): Drag | null {
    const drag = this.#drag;
    this.#drag = null;
    if (drag !== null) this.version++;
    return drag;
  }

  /** The channels shown instead of the evaluated ones: pending edit, then drag preview on top. */
  overlayOf(id: string): Partial<NodeState> | undefined {
    const pending = this.#pending.get(id);
    const preview = this.#drag?.id === id ? this.#drag.state : undefined;
    if (preview === undefined) return pending;
    return pending === undefined ? preview : { ...pending, ...preview };
  }

  /** Every overlaid node id. */
  overlaidIds(): string[] {
    const ids = [...this.#pendingIds];
    if (this.#drag !== null && !this.#pending.has(this.#drag.id)) ids.push(this.#drag.id);
    return ids;
  }

  #pendingChanged(): void {
    this.#pendingIds = Object.freeze([...this.#pending.keys()]);
    this.version++;
  }
}

/**
 * Scratch for one overlay rotation's quaternion before it is copied into a
 * pose buffer at its offset (eulerToQuat writes from index 0); module-level so
 * that sampling allocates nothing per frame.
 */
const quatScratch = new Float64Array(4);

/** A copy of `pose` with the overlay's channels in place of the evaluated ones. */
export function overlayPose(pose: NodePose, overlay: Partial<NodeState> | undefined): NodePose {
  if (overlay === undefined) return pose;
  const out: NodePose = { ...pose };
  if (overlay.translation !== undefined) out.translation = [...overlay.translation];
  if (overlay.scale !== undefined) out.scale = [...overlay.scale];
  if (overlay.rotation !== undefined) {
    const [x, y, z] = overlay.rotation;
    out.rotation = [x, y, z];
    out.quaternion = eulerToQuat(out.rotation, [0, 0, 0, 1]);
  }
  if (overlay.color !== undefined && pose.color !== undefined) out.color = [...overlay.color];
  if (overlay.intensity !== undefined && pose.intensity !== undefined) {
    out.intensity = overlay.intensity;
  }
  return out;
}

interface Slot {
  /** Offset of the node in a pose buffer (POSE_STRIDE per node). */
  pose: number;
  /** Offset of the node in a light buffer, or -1 if it is not a light. */
  light: number;
  overlay: Partial<NodeState>;
}

/** Samples the document plus its overlays into flat buffers (see the header). */
export class DisplaySampler {
  readonly #store: DocumentStore;
  readonly #overlay: PoseOverlay;
  #slots: Slot[] = [];
  #storeVersion = -1;
  #overlayVersion = -1;

  constructor(store: DocumentStore, overlay: PoseOverlay) {
    this.#store = store;
    this.#overlay = overlay;
  }

  /** Every node's local pose (compiled.nodeIds order) at `frame`, overlays applied. */
  sample(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    const buffer = this.#store.compiled.sample(frame, interpolation, out);
    const slots = this.#currentSlots();
    for (let i = 0; i < slots.length; i++) {
      const { pose: o, overlay } = slots[i];
      const t = overlay.translation;
      if (t !== undefined) {
        buffer[o] = t[0];
        buffer[o + 1] = t[1];
        buffer[o + 2] = t[2];
      }
      const r = overlay.rotation;
      if (r !== undefined) {
        const q = eulerToQuat(r, quatScratch);
        buffer[o + 3] = q[0];
        buffer[o + 4] = q[1];
        buffer[o + 5] = q[2];
        buffer[o + 6] = q[3];
      }
      const s = overlay.scale;
      if (s !== undefined) {
        buffer[o + 7] = s[0];
        buffer[o + 8] = s[1];
        buffer[o + 9] = s[2];
      }
    }
    return buffer;
  }

  /** Every light's colour and intensity (compiled.lightIds order) at `frame`, overlays applied. */
  sampleLights(frame: number, interpolation: Interpolation, out?: Float64Array): Float64Array {
    const buffer = this.#store.compiled.sampleLights(frame, interpolation, out);
    const slots = this.#currentSlots();
    for (let i = 0; i < slots.length; i++) {
      const { light: o, overlay } = slots[i];
      if (o < 0) continue;
      const c = overlay.color;
      if (c !== undefined) {
        buffer[o] = c[0];
        buffer[o + 1] = c[1];
        buffer[o + 2] = c[2];
      }
      if (overlay.intensity !== undefined) buffer[o + 3] = overlay.intensity;
    }
    return buffer;
  }

  #currentSlots(): Slot[] {
    if (
      this.#storeVersion === this.#store.version &&
      this.#overlayVersion === this.#overlay.version
    ) {
      return this.#slots;
    }
    const slots: Slot[] = [];
    for (const id of this.#overlay.overlaidIds()) {
      const index = this.#store.sampleIndex(id);
      const overlay = this.#overlay.overlayOf(id);
      if (index < 0 || overlay === undefined) continue;
      const light = this.#store.lightSampleIndex(id);
      slots.push({
        pose: index * POSE_STRIDE,
        light: light < 0 ? -1 : light * LIGHT_STRIDE,
        overlay,
      });
    }
    this.#slots = slots;
    this.#storeVersion = this.#store.version;
    this.#overlayVersion = this.#overlay.version;
    return slots;
  }
}
