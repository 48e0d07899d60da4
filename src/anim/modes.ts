// Per-interval interpolation modes: an interval of a track may interpolate
// otherwise than the mode its sampler is called with (the track's default,
// e.g. the scene's Linear / Catmull-Rom, or slerp for rotations), as each
// key's interpolation in Blender applies to the segment leaving it. Stored
// as `track.modes`, one code per key interval (0: the sampler's mode), like
// `track.easing`; sampleTrack and TrackBank honour it alike.

import type { Track } from './track.ts';

/** What one interval may interpolate with: the samplers' modes and 'bezier' (bezier.ts). */
export type IntervalMode = 'linear' | 'catmull-rom' | 'slerp' | 'smooth' | 'constant' | 'bezier';

/** `track.modes` codes: 0 = the sampler's mode, else the interval's own. */
export const MODE_CODES = {
  linear: 1,
  'catmull-rom': 2,
  slerp: 3,
  smooth: 4,
  constant: 5,
  bezier: 6,
} as const satisfies Record<IntervalMode, number>;

/** MODE_CODES inverted (index 0 stands for the sampler's own mode and is never read). */
export const MODE_OF_CODE: readonly IntervalMode[] = [
  'linear',
  'linear',
  'catmull-rom',
  'slerp',
  'smooth',
  'constant',
  'bezier',
];

/** track.modes[interval] = code, allocating `track.modes` (all 0) on first use. */
export function setIntervalModeCode(track: Track, interval: number, code: number): void {
  if (!track.modes) {
    if (code === 0) return;
    track.modes = new Uint8Array(track.times.length - 1);
  }
  track.modes[interval] = code;
}

/**
 * Sets (or with null clears back to the sampler's mode) the mode of
 * `track`'s key interval `interval` (from key `interval` to the next).
 * 'bezier' is set with its handles by `setIntervalBezier`. RangeError for an
 * interval that does not exist, an unknown mode or 'bezier'; a quaternion
 * mode ('slerp', 'smooth') on a stride that is not a multiple of 4 throws
 * when sampled. The caches need no reset (they are keyed by mode); build a
 * TrackBank after setting modes.
 */
export function setIntervalMode(
  track: Track,
  interval: number,
  mode: Exclude<IntervalMode, 'bezier'> | null,
): void {
  const intervals = track.times.length - 1;
  if (!(Number.isInteger(interval) && interval >= 0 && interval < intervals)) {
    throw new RangeError(
      `setIntervalMode: no key interval ${interval} (the track has ${intervals})`,
    );
  }
  if (mode === null) {
    setIntervalModeCode(track, interval, 0);
    return;
  }
  if (!Object.hasOwn(MODE_CODES, mode) || mode === ('bezier' as string)) {
    throw new RangeError(
      `setIntervalMode: unknown mode '${String(mode)}' (a Bezier interval is set by setIntervalBezier)`,
    );
  }
  setIntervalModeCode(track, interval, MODE_CODES[mode]);
}
