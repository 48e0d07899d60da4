// The error every scene reader and writer throws, and the small helpers that
// build its `path: problem` lines. Shared by format.ts (JSON), format-write.ts
// and legacy.ts (the CS 4621 importer).

import type { WarningHandler } from '../model/types.ts';
import { SCENE_LIMITS } from './schema.ts';

export interface SceneFormatProblem {
  /** Where, e.g. `root.children[2].keys[3].rotation`; '' for the file as a whole. */
  path: string;
  message: string;
}

/** How many problems an error message lists before "…and N more". */
const LISTED_PROBLEMS = 10;

/** A scene (JSON or legacy) that cannot be read; `problems` lists every problem found. */
export class SceneFormatError extends Error {
  override readonly name = 'SceneFormatError';
  readonly problems: readonly SceneFormatProblem[];

  constructor(
    problems: readonly SceneFormatProblem[],
    options: { summary?: string; cause?: unknown } = {},
  ) {
    const list = problems.length > 0 ? problems : [{ path: '', message: 'unknown problem' }];
    super(
      composeMessage(options.summary ?? 'Invalid scene file', list),
      options.cause === undefined ? undefined : { cause: options.cause },
    );
    this.problems = list;
  }
}

function problemLine(problem: SceneFormatProblem): string {
  return problem.path === '' ? problem.message : `${problem.path}: ${problem.message}`;
}

function composeMessage(summary: string, problems: readonly SceneFormatProblem[]): string {
  if (problems.length === 1) return `${summary}: ${problemLine(problems[0])}`;
  const lines = problems.slice(0, LISTED_PROBLEMS).map((p) => `  ${problemLine(p)}`);
  if (problems.length > LISTED_PROBLEMS) {
    lines.push(`  …and ${problems.length - LISTED_PROBLEMS} more`);
  }
  return `${summary} (${problems.length} problems):\n${lines.join('\n')}`;
}

export function fail(path: string, message: string, summary?: string): never {
  throw new SceneFormatError([{ path, message }], { summary });
}

// ---------------------------------------------------------------- paths, values

export type PathSegment = string | number;

const IDENTIFIER = /^[A-Za-z_$][A-Za-z0-9_$]*$/;

/** `['root', 'children', 2, 'keys']` → `root.children[2].keys`. */
export function formatPath(segments: readonly PathSegment[]): string {
  let out = '';
  for (const seg of segments) {
    if (typeof seg === 'number') out += `[${seg}]`;
    else if (IDENTIFIER.test(seg)) out += out === '' ? seg : `.${seg}`;
    else out += `[${JSON.stringify(seg)}]`;
  }
  return out;
}

/** Short, safe description of a value for an error message (never throws). */
export function describeValue(value: unknown): string {
  try {
    if (value === undefined) return 'nothing';
    if (value === null) return 'null';
    if (typeof value === 'number') return String(value);
    if (typeof value === 'string') {
      const shown = value.length > 40 ? `${value.slice(0, 40)}…` : value;
      return JSON.stringify(shown);
    }
    if (typeof value === 'boolean') return String(value);
    if (Array.isArray(value)) {
      const simple = value.every(
        (v) => v === null || ['number', 'string', 'boolean'].includes(typeof v),
      );
      if (simple && value.length <= 6) {
        const parts = value.map((v) =>
          typeof v === 'string' ? JSON.stringify(v.slice(0, 20)) : String(v),
        );
        return `[${parts.join(', ')}]`;
      }
      return `an array of ${value.length}`;
    }
    if (typeof value === 'object') return 'an object';
    return `a ${typeof value}`;
  } catch {
    return 'an unreadable value';
  }
}

/** `base` (an already formatted path) extended by one field name. */
export function childPath(base: string, field: string): string {
  if (!IDENTIFIER.test(field)) return `${base}[${JSON.stringify(field)}]`;
  return base === '' ? field : `${base}.${field}`;
}

export function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

const MB = 1_000_000;

function sizeText(chars: number): string {
  return `${(chars / MB).toFixed(1)} MB (${chars.toLocaleString('en-US')} characters)`;
}

/** Rejects text over `limit` characters (the JSON limit by default); shared with the legacy importer. */
export function checkTextSize(text: string, limit: number = SCENE_LIMITS.maxTextLength): void {
  if (text.length > limit) {
    fail('', `the file is ${sizeText(text.length)}; the limit is ${limit / MB} MB`);
  }
}

/** Converts anything thrown inside a reader into a SceneFormatError. */
export function asSceneFormatError(error: unknown, summary?: string): SceneFormatError {
  if (error instanceof SceneFormatError) return error;
  const message =
    error instanceof RangeError && /call stack/i.test(error.message)
      ? 'the file is nested too deeply to read'
      : `could not read the file: ${error instanceof Error ? error.message : describeValue(error)}`;
  return new SceneFormatError([{ path: '', message }], { summary, cause: error });
}

/** Most warnings a single read reports one by one; the rest are counted in a last line. */
const MAX_WARNINGS = 50;

/**
 * Wraps a warning handler so one hostile file cannot produce thousands of
 * callbacks: after MAX_WARNINGS, warnings are counted and `flush` reports the count.
 */
export function cappedWarnings(handler: WarningHandler | undefined): {
  warn: WarningHandler;
  flush: () => void;
} {
  let count = 0;
  return {
    warn(message) {
      count += 1;
      if (handler && count <= MAX_WARNINGS) handler(message);
    },
    flush() {
      if (handler && count > MAX_WARNINGS) handler(`…and ${count - MAX_WARNINGS} more warnings`);
    },
  };
}
