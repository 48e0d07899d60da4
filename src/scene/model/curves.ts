// What format v2's per-key curves allow, in one place for the loader
// (io/format-curves.ts), evaluation (eval/curves.ts) and the editor's
// commands: how many components a channel has (one handle pair each) and
// which interpolations a channel allows under its node's rotation mode.

import type { Channel, KeyInterpolation, RotationMode } from './types.ts';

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
