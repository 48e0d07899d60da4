// Which per-key curve settings (format v2) a channel admits: the one place the
// rule is written, for the loader (which drops what breaks it, with a warning)
// and the editor (which refuses it with a notice). scenes/README.md, "Curves".

import type { Channel, KeyInterpolation, RotationMode } from './types.ts';

/** Components of each channel: a curve stores one Bezier handle pair per component. */
export const CHANNEL_COMPONENTS: Readonly<Record<Channel, number>> = {
  translation: 3,
  rotation: 3,
  scale: 3,
  color: 3,
  intensity: 1,
};

/**
 * Why `interpolation` is not allowed on `channel` of a node whose rotation
 * mode is `rotationMode` (absent = 'quaternion'), or null when it is:
 * 'smooth' is a quaternion spline (quaternion rotations only); 'catmull-rom'
 * and 'bezier' interpolate per component, which a quaternion has not (Euler
 * rotations and the other channels only).
 */
export function interpolationProblem(
  channel: Channel,
  interpolation: KeyInterpolation,
  rotationMode: RotationMode = 'quaternion',
): string | null {
  if (channel !== 'rotation') {
    return interpolation === 'smooth' ? "'smooth' is for rotations only" : null;
  }
  if (rotationMode === 'euler') {
    return interpolation === 'smooth'
      ? "'smooth' is a quaternion spline; this node's rotation mode is Euler"
      : null;
  }
  return interpolation === 'catmull-rom' || interpolation === 'bezier'
    ? `'${interpolation}' on a rotation needs the node's rotation mode Euler (quaternion rotations allow auto, constant, linear, smooth)`
    : null;
}
