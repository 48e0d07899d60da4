// Summaries and the printed report of the browser benchmark, in the style of
// `npm run bench` (bench/run.ts): one table per section, PASS / MISS per
// target, a closing `targets: N/M met` line.

import { fmt, formatTable } from '../harness.ts';
import type { StepCost } from './trace.ts';

export { fmt, formatTable };

export interface Stats {
  n: number;
  median: number;
  p95: number;
  max: number;
}

/** Nearest-rank percentile `q` (0..1) of ascending `sorted`. */
function percentile(sorted: readonly number[], q: number): number {
  if (sorted.length === 0) return Number.NaN;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1))];
}

export function stats(values: readonly number[]): Stats {
  const sorted = [...values].sort((a, b) => a - b);
  return {
    n: sorted.length,
    median: percentile(sorted, 0.5),
    p95: percentile(sorted, 0.95),
    max: sorted.length === 0 ? Number.NaN : sorted[sorted.length - 1],
  };
}

/** `[median, p95, max]` formatted. */
export function statCells(s: Stats): string[] {
  return [fmt(s.median), fmt(s.p95), fmt(s.max)];
}

export type StepPart = keyof StepCost;

/** One table row per part of a series of steps: part | median | p95 | max. */
export function stepRows(steps: readonly StepCost[], parts: [StepPart, string][]): string[][] {
  return parts.map(([part, label]) => {
    const values = steps.map((s) => s[part]).filter((v): v is number => v !== undefined);
    return [label, ...statCells(stats(values))];
  });
}

export interface Target {
  label: string;
  measured: number;
  limit: number;
  unit: string;
}

/** Collects the targets; `check` returns the `target` and `met?` cells of a table row. */
export class Targets {
  readonly all: Target[] = [];

  check(label: string, measured: number, limit: number, unit = 'ms'): string[] {
    this.all.push({ label, measured, limit, unit });
    return [`≤ ${fmt(limit)}${unit === '' ? '' : ` ${unit}`}`, verdict(measured, limit)];
  }

  /** The closing table and `targets: N/M met`. */
  summary(): string {
    const rows = this.all.map((t) => [
      t.label,
      `${fmt(t.measured)}${t.unit === '' ? '' : ` ${t.unit}`}`,
      `≤ ${fmt(t.limit)}`,
      verdict(t.measured, t.limit),
      t.measured <= t.limit ? '' : `${fmt(t.measured / Math.max(t.limit, 1e-9))}× the limit`,
    ]);
    const met = this.all.filter((t) => t.measured <= t.limit).length;
    return [
      formatTable(['target', 'measured', 'limit', 'met?', ''], rows),
      '',
      `targets: ${met}/${this.all.length} met`,
    ].join('\n');
  }
}

function verdict(measured: number, limit: number): string {
  return measured <= limit ? 'PASS' : 'MISS';
}

export function section(title: string): void {
  console.log(`\n## ${title}\n`);
}
