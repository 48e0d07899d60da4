// User Timing measures of the UI that the browser bench reads (bench/browser).
// Once MAX_MEASURES of a name have piled up they are all cleared, so an editor
// open for hours keeps a bounded performance timeline: the rule of
// src/view/perf.ts (MeasureTiming), which the UI does not import. A reader that
// wants every entry uses a PerformanceObserver ({ type: 'measure' }).

export const MAX_MEASURES = 1000;

/** Measures of each name on the timeline since it was last cleared here. */
const counts = new Map<string, number>();

/** Leaves a `name` measure from `start` (a performance.now() time, ms) to now. */
export function measureSince(name: string, start: number): void {
  const count = counts.get(name) ?? 0;
  if (count >= MAX_MEASURES) performance.clearMeasures(name);
  counts.set(name, count >= MAX_MEASURES ? 1 : count + 1);
  performance.measure(name, { start });
}
