// Shared shapes of src/anim: what callers hand in and what the kernels write to.

/**
 * A buffer the caller owns and the library writes results into: a plain
 * `number[]` or any typed array. Kernels only index it; they never resize it.
 */
export type NumberBuffer = { [index: number]: number; readonly length: number };

/**
 * How `sampleTrack` fills the gap between two keys: per component
 * ('linear', 'catmull-rom'), as quaternions ('slerp'; 'smooth': a C¹ SQUAD
 * spline through the keys), or not at all ('constant': the key's value holds
 * until the next key).
 */
export type InterpolationMode = 'linear' | 'catmull-rom' | 'slerp' | 'smooth' | 'constant';
