// Measuring two implementations side by side with tinybench on a noisy,
// shared machine.
//
// Each comparison runs in `rounds` short tinybench rounds; the order of the two
// tasks alternates between rounds (ours first, then three.js first, …) so that
// a burst of load from another process does not always hit the same side.
// Per round and task we take the median (p50) iteration latency, which
// ignores GC pauses and preemptions better than the mean. The ratio is the
// median of the per-round ratios, each taken from two tasks that ran back to
// back (so slow phases of the machine cancel out); the nanosecond figures are
// the medians of the per-round p50s and may therefore not divide to exactly
// the reported ratio. Ratios are only meaningful between numbers taken in the
// same run.
//
// Clocks: 'wall' (process.hrtime) for the short iterations, where the p50
// simply skips the iterations another process preempted. 'cpu'
// (process.cpuUsage: this process's user + system time, all its threads, so
// V8's GC helpers included) for iterations of hundreds of milliseconds,
// which on a loaded 2-core machine are always preempted: wall time would
// mostly measure the other processes.

import { Bench, type TimestampProvider } from 'tinybench';

const cpuClock: TimestampProvider = {
  name: 'cpuUsage',
  fn: () => {
    const usage = process.cpuUsage();
    return (usage.user + usage.system) / 1000;
  },
  toMs: (value) => Number(value),
  fromMs: (ms) => ms,
};

/** One benchmark iteration: does `work` units (samples, frames, parses) and returns nothing. */
export type Iteration = () => void;

export interface MeasureOptions {
  /** Units of work per iteration: the result is divided by this. */
  work: number;
  rounds: number;
  /** tinybench time budget per task and round, ms. */
  timeMs: number;
  /** tinybench minimum iterations per task and round. */
  minIterations: number;
  /** Warmup budget (first round only), ms. */
  warmupMs: number;
  clock: 'wall' | 'cpu';
}

export interface PairResult {
  /** Nanoseconds per unit of work, median over rounds of the per-round p50. */
  oursNs: number;
  threeNs: number;
  /** Median over rounds of ours ÷ three.js within the round. */
  ratio: number;
  /** Smallest and largest per-round ratio: how much the machine's noise moved it. */
  ratioMin: number;
  ratioMax: number;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

function p50Ms(bench: Bench, name: string): number {
  const result = bench.getTask(name)?.result;
  if (result === undefined || !('latency' in result)) {
    const error = result !== undefined && 'error' in result ? result.error : undefined;
    throw new Error(`bench task '${name}' did not complete`, { cause: error });
  }
  return result.latency.p50;
}

/** Runs `ours` and `three` alternately in `rounds` tinybench rounds; see the header. */
export function measurePair(
  ours: Iteration,
  three: Iteration,
  options: MeasureOptions,
): PairResult {
  const oursMs: number[] = [];
  const threeMs: number[] = [];
  for (let round = 0; round < options.rounds; round++) {
    const bench = new Bench({
      time: options.timeMs,
      iterations: options.minIterations,
      warmup: round === 0,
      warmupTime: options.warmupMs,
      warmupIterations: Math.min(options.minIterations, 16),
      timestampProvider: options.clock === 'cpu' ? cpuClock : 'hrtimeNow',
      throws: true,
    });
    if (round % 2 === 0) bench.add('ours', ours).add('three', three);
    else bench.add('three', three).add('ours', ours);
    bench.runSync();
    oursMs.push(p50Ms(bench, 'ours'));
    threeMs.push(p50Ms(bench, 'three'));
  }
  const toNs = 1e6 / options.work;
  const ratios = oursMs.map((ms, round) => ms / threeMs[round]);
  return {
    oursNs: median(oursMs) * toNs,
    threeNs: median(threeMs) * toNs,
    ratio: median(ratios),
    ratioMin: Math.min(...ratios),
    ratioMax: Math.max(...ratios),
  };
}

/** A plain-text table: right-aligned numbers, left-aligned text. */
export function formatTable(header: string[], rows: string[][]): string {
  const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => r[c].length)));
  const isNumber = (s: string) => /^[-+]?[\d.,–]+$/.test(s);
  const line = (cells: string[]) =>
    cells
      .map((cell, c) => (isNumber(cell) ? cell.padStart(widths[c]) : cell.padEnd(widths[c])))
      .join(' | ')
      .trimEnd();
  const rule = widths.map((w) => '-'.repeat(w)).join('-|-');
  return [line(header), rule, ...rows.map(line)].join('\n');
}

/** 'min–max' of a ratio's rounds. */
export function fmtRange(result: PairResult): string {
  return `${fmt(result.ratioMin)}–${fmt(result.ratioMax)}`;
}

/** A number with 3 significant digits (no exponent for the magnitudes we print). */
export function fmt(value: number): string {
  if (!Number.isFinite(value)) return String(value);
  if (Math.abs(value) >= 100) return value.toFixed(0);
  if (Math.abs(value) >= 10) return value.toFixed(1);
  return value.toFixed(2);
}
