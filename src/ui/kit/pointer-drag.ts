// One pointer-drag session for every widget that follows a pressed pointer:
// number-field scrubs, timeline scrubs and key drags, outliner row drags and
// the layout's splitters. It owns what they all need and must agree on: the
// drag threshold, following only the pointer that pressed, listening on
// `document` only while the button is down, Escape to cancel, and cleaning
// all of it up however the press ends.
//
//   const drag = beginPointerDrag(pointerDownEvent, {
//     onStart: (e) => …,             // moved past the threshold (a drag, not a click)
//     onMove: (e) => …,              // every move after that
//     onEnd: (commit, dragged) => …, // released (commit) or Escape / pointercancel / drag.cancel()
//   }, { threshold: 'x', capture: handleElement });
//
// Blender's default drag threshold for a mouse is 3 px too
// (Preferences ▸ Input ▸ Drag Threshold).

/** Pointer travel (CSS px) before a press becomes a drag; less is a click. */
export const DRAG_THRESHOLD_PX = 3;

export interface PointerDragHandlers {
  /** The press became a drag: at once with `threshold: 'none'`, else after DRAG_THRESHOLD_PX of travel. */
  onStart?(e: PointerEvent): void;
  /** A move of the pressing pointer once the drag has started (the starting move included). */
  onMove?(e: PointerEvent): void;
  /**
   * The session is over: `commit` is true for a release, false for Escape,
   * pointercancel or cancel(); `dragged` is false when it never passed the
   * threshold (a click, if committed).
   */
  onEnd?(commit: boolean, dragged: boolean): void;
}

export interface PointerDragOptions {
  /**
   * When the press becomes a drag: 'none' at once, 'x' after that much
   * horizontal travel (horizontal scrubbers), 'distance' after that much
   * travel in any direction. Default 'distance'.
   */
  threshold?: 'none' | 'x' | 'distance';
  /** Captures the pointer to this element (its cursor and :hover stay while dragging). */
  capture?: Element;
  /** Whether Escape cancels the session (default true). */
  escapeCancels?: boolean;
}

export interface PointerDrag {
  /** Whether the press has become a drag. */
  readonly dragging: boolean;
  /** Ends the session as cancelled (onEnd(false, …)); does nothing once it is over. */
  cancel(): void;
}

/** Follows the pointer of `press` (a pointerdown) until it is released or the session is cancelled. */
export function beginPointerDrag(
  press: PointerEvent,
  handlers: PointerDragHandlers,
  options: PointerDragOptions = {},
): PointerDrag {
  const { threshold = 'distance', capture, escapeCancels = true } = options;
  const { pointerId, clientX: startX, clientY: startY } = press;
  let dragging = false;
  let over = false;

  const passedThreshold = (e: PointerEvent): boolean => {
    const dx = e.clientX - startX;
    if (threshold === 'x') return Math.abs(dx) >= DRAG_THRESHOLD_PX;
    return Math.hypot(dx, e.clientY - startY) >= DRAG_THRESHOLD_PX;
  };
  const onMove = (e: PointerEvent): void => {
    if (e.pointerId !== pointerId) return;
    if (!dragging) {
      if (!passedThreshold(e)) return;
      dragging = true;
      handlers.onStart?.(e);
    }
    handlers.onMove?.(e);
  };
  const onUp = (e: PointerEvent): void => {
    if (e.pointerId === pointerId) finish(true);
  };
  const onCancel = (e: PointerEvent): void => {
    if (e.pointerId === pointerId) finish(false);
  };
  const onKey = (e: KeyboardEvent): void => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    e.stopPropagation();
    finish(false);
  };
  const finish = (commit: boolean): void => {
    if (over) return;
    over = true;
    document.removeEventListener('pointermove', onMove);
    document.removeEventListener('pointerup', onUp);
    document.removeEventListener('pointercancel', onCancel);
    if (escapeCancels) document.removeEventListener('keydown', onKey, true);
    if (capture?.hasPointerCapture(pointerId)) capture.releasePointerCapture(pointerId);
    handlers.onEnd?.(commit, dragging);
  };

  // A captured pointer's events are targeted at `capture` and bubble up to
  // `document`, so listening there serves both cases.
  capture?.setPointerCapture(pointerId);
  document.addEventListener('pointermove', onMove);
  document.addEventListener('pointerup', onUp);
  document.addEventListener('pointercancel', onCancel);
  if (escapeCancels) document.addEventListener('keydown', onKey, true);
  if (threshold === 'none') {
    dragging = true;
    handlers.onStart?.(press);
  }
  return {
    get dragging() {
      return dragging;
    },
    cancel: () => finish(false),
  };
}
