// The Bezier handles the graph editor draws and drags: per key, channel and
// component, the in / out offsets (frames, value units) exactly as
// evaluation uses them (src/scene keyHandles: stored, or computed by the
// key's handle type, clamped into the neighbouring intervals). They are
// shown where a Bezier segment uses them: the out handle of a key whose
// leaving segment is Bezier, the in handle of a key a Bezier segment
// arrives at (V2.md "Per-key curves").

import type { Editor, KeyRef } from '../../../editor/index.ts';
import {
  type Channel,
  keyHandles,
  type ReadonlySceneNode,
  segmentInterpolation,
} from '../../../scene/index.ts';

export interface HandleOffsets {
  readonly in?: readonly [number, number];
  readonly out?: readonly [number, number];
}

/** The key's handles for one component, or undefined when no Bezier segment touches the key. */
export function keyHandleOffsets(
  node: ReadonlySceneNode,
  channel: Channel,
  frame: number,
  component: number,
): HandleOffsets | undefined {
  const keys = node.keys.filter((k) => k[channel] !== undefined);
  const i = keys.findIndex((k) => k.frame === frame);
  if (i < 0) return undefined;
  const leaving = i + 1 < keys.length && segmentInterpolation(node, keys[i], channel) === 'bezier';
  const arriving = i > 0 && segmentInterpolation(node, keys[i - 1], channel) === 'bezier';
  if (!leaving && !arriving) return undefined;
  const handles = keyHandles(node, channel, frame)?.handles[component];
  if (handles === undefined) return undefined;
  return {
    ...(arriving ? { in: [handles.in[0], handles.in[1]] as const } : {}),
    ...(leaving ? { out: [handles.out[0], handles.out[1]] as const } : {}),
  };
}

/** Sets one handle of one component (an offset in frames and value units) through the editor. */
export function setHandleOffset(
  editor: Editor,
  ref: KeyRef,
  component: number,
  side: 'in' | 'out',
  offset: readonly [number, number],
): void {
  const handle: [number, number] = [offset[0], offset[1]];
  editor.setKeyHandles(ref, component, side === 'in' ? { in: handle } : { out: handle });
}
