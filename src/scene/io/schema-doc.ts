// Building blocks of the scene file's zod schema (schema.ts, schema-curves.ts):
// the documentation registry the JSON Schema generator reads, and numbers
// bounded by the model's VALUE_LIMITS with messages in our own words.
//
// Documentation lives in a private registry rather than zod's global one so
// that re-evaluating this module (Vite HMR, two copies of the bundle) cannot
// collide on a registered id.

import { z } from 'zod';
import { formatLimit, type ValueRange } from '../model/limits.ts';

/** Registry the JSON Schema generator reads `id` / `description` from. */
export const sceneSchemaRegistry = z.registry<{ id?: string; description?: string }>();

/** `schema`, documented in the generated JSON Schema (as a `$defs` entry when `id` is given). */
export function doc<T extends z.ZodType>(schema: T, description: string, id?: string): T {
  sceneSchemaRegistry.add(schema, id === undefined ? { description } : { id, description });
  return schema;
}

/** A number (zod rejects NaN and ±Infinity) whose type error reads `message`. */
export const finite = (message: string) => z.number({ error: message });

/** A number in `range` (model/limits.ts); every failure reads `message` when given, else zod's bound messages. */
export function ranged(range: ValueRange, message?: string) {
  const error = message === undefined ? undefined : { error: message };
  let n = (message === undefined ? z.number() : finite(message))
    .min(range.min, error)
    .max(range.max, error);
  const m = range.minMagnitude;
  if (m !== undefined) {
    n = n.refine((v) => Math.abs(v) >= m, {
      error: message ?? `must be at least ${formatLimit(m)} in magnitude`,
    });
  }
  return n;
}

/** "between -1e6 and 1e6", as the messages and descriptions word a range. */
export function rangeWords(range: ValueRange): string {
  return `between ${formatLimit(range.min)} and ${formatLimit(range.max)}`;
}
