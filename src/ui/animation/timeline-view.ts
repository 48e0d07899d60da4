// The timeline's frame arithmetic, pure (no DOM): which frames the track
// shows (zoom, pan, following the playhead), which keyframe a point is on,
// and where the slider's keys go. Frames are numbers, x in CSS px from the
// track's left edge (timeline-draw.ts maps between them).

import { type FrameScale, frameToX, lowerBound, xToFrame } from './timeline-draw.ts';

/** The visible frame range; null = the whole timeline. */
export type FrameView = { start: number; end: number } | null;

/** The fewest frames a zoomed view shows. */
export const MIN_VISIBLE_FRAMES = 10;

/** The view that keeps `frame` in sight, paging like a DAW when it runs off the edge. */
export function followFrame(view: FrameView, frame: number, endFrame: number): FrameView {
  if (view === null) return null;
  const span = view.end - view.start;
  if (frame >= view.start && frame <= view.end) return view;
  const start = Math.min(Math.max(0, frame - span * 0.1), Math.max(0, endFrame - span));
  return { start, end: start + span };
}

export interface WheelInput {
  deltaX: number;
  deltaY: number;
  shiftKey: boolean;
  /** The pointer, CSS px from the track's left edge: zooming keeps that frame under it. */
  x: number;
}

/** The view after a wheel turn: vertical zooms around the pointer, Shift or horizontal pans. */
export function wheelView(s: FrameScale, endFrame: number, wheel: WheelInput): FrameView {
  const span = s.end - s.start;
  const horizontal = wheel.shiftKey || Math.abs(wheel.deltaX) > Math.abs(wheel.deltaY);
  let start: number;
  let end: number;
  if (horizontal) {
    const delta =
      ((wheel.shiftKey ? wheel.deltaY : wheel.deltaX) / Math.max(1, s.x1 - s.x0)) * span;
    start = Math.min(Math.max(0, s.start + delta), endFrame - span);
    end = start + span;
  } else {
    const pivot = xToFrame(s, wheel.x);
    const zoom = Math.exp(wheel.deltaY * 0.0015);
    const newSpan = Math.min(endFrame, Math.max(MIN_VISIBLE_FRAMES, span * zoom));
    const t = span > 0 ? (pivot - s.start) / span : 0;
    start = Math.min(Math.max(0, pivot - t * newSpan), endFrame - newSpan);
    end = start + newSpan;
  }
  return start <= 0 && end >= endFrame ? null : { start, end };
}

/** The keyframe of `frames` (sorted) drawn within `radiusPx` of `x`, nearest first, if any. */
export function keyframeNear(
  frames: readonly number[],
  s: FrameScale,
  x: number,
  radiusPx: number,
): number | undefined {
  const i = lowerBound(frames, xToFrame(s, x));
  let best: number | undefined;
  let bestDx = radiusPx + 1;
  for (const j of [i - 1, i]) {
    if (j < 0 || j >= frames.length) continue;
    const dx = Math.abs(frameToX(s, frames[j]) - x);
    if (dx < bestDx) {
      bestDx = dx;
      best = frames[j];
    }
  }
  return bestDx <= radiusPx ? best : undefined;
}

/** The keyframe list as it would be with `from` moved to `to` (for drawing a drag). */
export function movedFrames(
  frames: readonly number[],
  drag: { from: number; to: number },
): number[] {
  const out = frames.filter((f) => f !== drag.from && f !== drag.to);
  out.splice(lowerBound(out, drag.to), 0, drag.to);
  return out;
}

/** The keyframe before (-1) or after (+1) `frame` in the sorted `keyframes`, or undefined at either end. */
export function adjacentKeyframe(
  keyframes: readonly number[],
  frame: number,
  direction: -1 | 1,
): number | undefined {
  const i = lowerBound(keyframes, frame);
  return direction < 0 ? keyframes[i - 1] : keyframes[keyframes[i] === frame ? i + 1 : i];
}

/**
 * The frame a key on the focused timeline goes to (clamped to 0…endFrame), or
 * undefined if the key is not the timeline's. Blender's conventions: ←/→ one
 * frame, ↑/↓ the next / previous keyframe (none: stay), Shift+←/→ and
 * Home/End the start / end; PageUp/PageDown ±10 (the ARIA slider's big step).
 */
export function sliderKeyFrame(
  key: string,
  shift: boolean,
  frame: number,
  endFrame: number,
  keyframes: readonly number[],
): number | undefined {
  let target: number;
  switch (key) {
    case 'ArrowLeft':
      target = shift ? 0 : frame - 1;
      break;
    case 'ArrowRight':
      target = shift ? endFrame : frame + 1;
      break;
    case 'ArrowUp':
      target = adjacentKeyframe(keyframes, frame, 1) ?? frame;
      break;
    case 'ArrowDown':
      target = adjacentKeyframe(keyframes, frame, -1) ?? frame;
      break;
    case 'PageDown':
      target = frame - 10;
      break;
    case 'PageUp':
      target = frame + 10;
      break;
    case 'Home':
      target = 0;
      break;
    case 'End':
      target = endFrame;
      break;
    default:
      return undefined;
  }
  return Math.min(endFrame, Math.max(0, target));
}
