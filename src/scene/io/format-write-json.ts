// The scalar pieces of the scene writer (format-write.ts, format-write-curves.ts).

/** Thrown inside the writer; turned into a SceneFormatError with a path by serializeScene. */
export class BadNumber extends Error {}

/** A finite number as JSON, keeping the sign of -0 (JSON.stringify writes 0). */
export function num(n: number): string {
  if (!Number.isFinite(n)) throw new BadNumber();
  return Object.is(n, -0) ? '-0' : String(n);
}

export function text(value: unknown): string {
  return JSON.stringify(String(value));
}

export const CHANNEL_FIELDS = ['translation', 'rotation', 'scale', 'color', 'intensity'] as const;

/** A number array on one line; the hot path (every key channel). */
export function vector(v: readonly number[]): string {
  let out = '[';
  for (let i = 0; i < v.length; i++) {
    if (i > 0) out += ', ';
    out += num(v[i]);
  }
  return `${out}]`;
}
