// Public face of src/anim: framework-agnostic interpolation math. Typed arrays
// and numbers in, numbers out; no three.js, no DOM, no other src/ folder.
// Angles are DEGREES in the Euler API and quaternions are [x, y, z, w].
export { TrackBank } from './bank.ts';
export { clampHandleFrame, setIntervalBezier } from './bezier.ts';
export { bracket, buildKeyIndex, type KeyIndex } from './bracket.ts';
export { catmullRom } from './catmull-rom.ts';
export {
  cubicBezierEase,
  EASING_PRESETS,
  type Easing,
  type EasingPreset,
  setIntervalEasing,
} from './easing.ts';
export { eulerToQuat, quatToEuler } from './euler.ts';
export { alignHandle, type ComputedHandleType, computeHandles } from './handles.ts';
export { locateKey } from './interval.ts';
export { type IntervalMode, setIntervalMode } from './modes.ts';
export { alignQuatHemispheres, normalizeQuat, quatDot, quatMultiply } from './quat.ts';
export {
  resetTrackCaches,
  sampleCatmullRom,
  sampleConstant,
  sampleLinear,
  sampleSlerp,
  sampleSmooth,
  sampleTrack,
} from './sample.ts';
export { slerp, slerpFlat } from './slerp.ts';
export { adoptTrack, createTrack, retimeTrack, type Track } from './track.ts';
export type { InterpolationMode, NumberBuffer } from './types.ts';
