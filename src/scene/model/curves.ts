// What format v2's per-key curves allow, in one place for the loader
// (io/format-curves.ts), evaluation (eval/curves.ts) and the editor's
// commands: how many components a channel has (one handle pair each) and
// which interpolations a channel allows under its node's rotation mode.
//
// Also: how per-key curves (format v2 `key.curves[channel]`) follow their keys
// when the keys are retimed: moved, scaled in time, mirrored in time.
//
// A curve mixes two kinds of settings. The key's own: its handle type and
// handles (offsets from the key, in frames and value). The segment's: the
// interpolation and easing of the segment LEAVING the key.
// - Scaling time by f > 0 (scale keys, Scale time…, a frame rate that keeps
//   timing) stretches stored handles' frame offsets by f (Blender transforms
//   handles with their keys); values and segment settings stay.
// - A mirror in time (reverse keys, a negative scale factor) turns each
//   segment around. Each key keeps its handle type, its handles mirrored
//   (dFrame negated, in and out swapped), so a Bezier segment is exactly
//   its mirror image. The segment between two consecutive reversed keys
//   k_i → k_{i+1} now leaves k_{i+1}: k_{i+1} takes k_i's interpolation and
//   its easing mirrored (cubic-bezier(x1, y1, x2, y2) → (1 − x2, 1 − y2,
//   1 − x1, 1 − y1): ease-in ↔ ease-out). The first reversed key, now last,
//   takes the last one's settings for the segment that leaves the span
//   (it goes to the same next key as before). Blender instead leaves each
//   key's interpolation on the key, so a reversed ease or hold lands on the
//   wrong segment; we keep the animation's mirror image. Constant stays
//   Constant (it holds the key that leads the segment, so a reversed hold
//   jumps at the other end).

import type {
  Channel,
  ChannelCurve,
  ComponentHandles,
  KeyEasing,
  KeyInterpolation,
  RotationMode,
} from './types.ts';

/** Numbers per key of each channel (rotation: the three Euler angles): one handle pair per component. */
export const CHANNEL_COMPONENTS: Readonly<Record<Channel, number>> = {
  translation: 3,
  rotation: 3,
  scale: 3,
  color: 3,
  intensity: 1,
};

/** A quaternion rotation: slerp ('auto', 'linear'), hold, or the C¹ spline. */
const QUATERNION_ROTATION: readonly KeyInterpolation[] = ['auto', 'constant', 'linear', 'smooth'];
/** Vectors, intensity and an Euler rotation: per-component curves. */
const PER_COMPONENT: readonly KeyInterpolation[] = [
  'auto',
  'constant',
  'linear',
  'catmull-rom',
  'bezier',
];

/** The interpolations a key of `channel` may have on a node with `rotationMode` (absent = 'quaternion'). */
export function allowedInterpolations(
  channel: Channel,
  rotationMode: RotationMode | undefined,
): readonly KeyInterpolation[] {
  return channel === 'rotation' && rotationMode !== 'euler' ? QUATERNION_ROTATION : PER_COMPONENT;
}

/**
 * Why `interpolation` is not allowed on `channel` of a node whose rotation
 * mode is `rotationMode` (absent = 'quaternion'), or null when it is — the
 * loader's warning and the editor's notice: 'smooth' is a quaternion spline
 * (quaternion rotations only); 'catmull-rom' and 'bezier' interpolate per
 * component, which a quaternion has not (Euler rotations and the other
 * channels only).
 */
export function interpolationProblem(
  channel: Channel,
  interpolation: KeyInterpolation,
  rotationMode: RotationMode = 'quaternion',
): string | null {
  if (allowedInterpolations(channel, rotationMode).includes(interpolation)) return null;
  if (channel !== 'rotation') return "'smooth' is for rotations only";
  return rotationMode === 'euler'
    ? "'smooth' is a quaternion spline; this node's rotation mode is Euler"
    : `'${interpolation}' on a rotation needs the node's rotation mode Euler (quaternion rotations allow auto, constant, linear, smooth)`;
}

/** The CSS presets' mirrors in time. */
const MIRRORED_PRESETS = {
  'ease-in': 'ease-out',
  'ease-out': 'ease-in',
  'ease-in-out': 'ease-in-out',
} as const;

/** An easing played backwards: e'(t) = 1 − e(1 − t). */
export function mirrorEasing(easing: KeyEasing): KeyEasing {
  if (typeof easing === 'string') return MIRRORED_PRESETS[easing];
  const [x1, y1, x2, y2] = easing;
  return [1 - x2 + 0, 1 - y2 + 0, 1 - x1 + 0, 1 - y1 + 0];
}

function retimeHandles(handles: readonly ComponentHandles[], factor: number): ComponentHandles[] {
  const f = Math.abs(factor);
  // + 0: never store −0.
  return factor < 0
    ? handles.map((h) => ({ in: [-h.out[0] * f + 0, h.out[1]], out: [-h.in[0] * f + 0, h.in[1]] }))
    : handles.map((h) => ({ in: [h.in[0] * f + 0, h.in[1]], out: [h.out[0] * f + 0, h.out[1]] }));
}

/** The curve with `key`'s own settings (handle type, handles) and `segment`'s (interpolation, easing). */
function compose(
  key: ChannelCurve | undefined,
  segment: ChannelCurve | undefined,
  mirrorSegment: boolean,
  factor: number,
): ChannelCurve | undefined {
  const out: ChannelCurve = {};
  if (segment?.interpolation !== undefined) out.interpolation = segment.interpolation;
  if (segment?.easing !== undefined) {
    out.easing = mirrorSegment ? mirrorEasing(segment.easing) : segment.easing;
  }
  if (key?.handleType !== undefined) out.handleType = key.handleType;
  if (key?.handles !== undefined) out.handles = retimeHandles(key.handles, factor);
  return Object.keys(out).length === 0 ? undefined : out;
}

/**
 * The curves of one channel's retimed keys, given in their OLD frame order,
 * after scaling time by `factor` (1: a move, nothing changes; negative: a
 * mirror, see the header). Returns new objects where anything changed; the
 * i-th result belongs to the i-th key.
 */
export function retimeCurves(
  curves: readonly (ChannelCurve | undefined)[],
  factor: number,
): (ChannelCurve | undefined)[] {
  if (factor === 1) return [...curves];
  if (factor > 0) return curves.map((curve) => compose(curve, curve, false, factor));
  const last = curves.length - 1;
  return curves.map((curve, i) =>
    i === 0
      ? compose(curve, curves[last], false, factor)
      : compose(curve, curves[i - 1], true, factor),
  );
}
