// Independent references for the src/anim tests: rotation matrices built from
// elementary rotations, quaternion → matrix, and slerp via the axis-angle of
// a⁻¹b. None of it shares code or formulas with src/anim.

export type Mat3 = number[]; // row-major 3×3

const D = Math.PI / 180;

export function mul3(a: Mat3, b: Mat3): Mat3 {
  const r: Mat3 = new Array(9).fill(0);
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      for (let k = 0; k < 3; k++) r[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
  return r;
}

/** Rz(c)·Ry(b)·Rx(a), angles in degrees: rotate a about X, then b about Y, then c about Z. */
export function eulerMatrix(aDeg: number, bDeg: number, cDeg: number): Mat3 {
  const [ca, sa] = [Math.cos(aDeg * D), Math.sin(aDeg * D)];
  const [cb, sb] = [Math.cos(bDeg * D), Math.sin(bDeg * D)];
  const [cc, sc] = [Math.cos(cDeg * D), Math.sin(cDeg * D)];
  const rx = [1, 0, 0, 0, ca, -sa, 0, sa, ca];
  const ry = [cb, 0, sb, 0, 1, 0, -sb, 0, cb];
  const rz = [cc, -sc, 0, sc, cc, 0, 0, 0, 1];
  return mul3(rz, mul3(ry, rx));
}

/** Rotation matrix of a quaternion [x, y, z, w] of any non-zero length. */
export function quatMatrix(q: ArrayLike<number>): Mat3 {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  const [x, y, z, w] = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  return [
    1 - 2 * (y * y + z * z),
    2 * (x * y - z * w),
    2 * (x * z + y * w),
    2 * (x * y + z * w),
    1 - 2 * (x * x + z * z),
    2 * (y * z - x * w),
    2 * (x * z - y * w),
    2 * (y * z + x * w),
    1 - 2 * (x * x + y * y),
  ];
}

export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return a.length === b.length ? m : Number.POSITIVE_INFINITY;
}

/** Largest entry difference of the rotation matrices of two quaternions. */
export function rotationDistance(p: ArrayLike<number>, q: ArrayLike<number>): number {
  return maxAbsDiff(quatMatrix(p), quatMatrix(q));
}

function hamilton(a: number[], b: number[]): number[] {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

function unit(q: ArrayLike<number>): number[] {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/**
 * Reference slerp: a · exp(t · log(a⁻¹ b)) on the shorter arc, i.e. rotate
 * from a about the axis of r = a⁻¹b by t times r's angle.
 */
export function referenceSlerp(a: ArrayLike<number>, b: ArrayLike<number>, t: number): number[] {
  const ua = unit(a);
  let ub = unit(b);
  if (ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2] + ua[3] * ub[3] < 0) ub = ub.map((v) => -v);
  const r = hamilton([-ua[0], -ua[1], -ua[2], ua[3]], ub);
  const s = Math.hypot(r[0], r[1], r[2]);
  if (s === 0) return ua;
  const half = Math.atan2(s, r[3]); // half the rotation angle of a⁻¹b
  const k = Math.sin(t * half) / s;
  return hamilton(ua, [r[0] * k, r[1] * k, r[2] * k, Math.cos(t * half)]);
}

/** Angle in (−180, 180] congruent to deg. */
export function wrap180(deg: number): number {
  let r = deg % 360;
  if (r > 180) r -= 360;
  if (r <= -180) r += 360;
  return r;
}

/**
 * Angular velocity (rad per frame, a 3-vector in the rotating frame) of the
 * quaternion curve `at` at `frame`, from the difference of its samples at
 * frame ± h: ω ≈ 2·vec(conj(a)·b) / (2h) for small steps.
 */
export function angularVelocity(
  at: (frame: number) => ArrayLike<number>,
  frame: number,
  h: number,
): number[] {
  const a = at(frame - h);
  const b = at(frame + h);
  const [ax, ay, az, aw] = [-a[0], -a[1], -a[2], a[3]];
  const [bx, by, bz, bw] = [b[0], b[1], b[2], b[3]];
  const x = aw * bx + ax * bw + ay * bz - az * by;
  const y = aw * by - ax * bz + ay * bw + az * bx;
  const z = aw * bz + ax * by - ay * bx + az * bw;
  return [x / h, y / h, z / h];
}

/** Euler keys (degrees) of a tumbling spin, for the smooth-rotation tests. */
export const SPIN_EULERS: readonly (readonly [number, number, number])[] = [
  [0, 0, 0],
  [80, 20, -10],
  [170, 60, 40],
  [200, -30, 120],
  [330, 10, 200],
];
