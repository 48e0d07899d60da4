// User Timing around the viewport's sample + apply step, read by the browser
// benchmark: every apply leaves one `anim-apply` measure (duration in ms)
// on the performance timeline, e.g. performance.getEntriesByName('anim-apply').
//
// The start mark is cleared right after each measure, and once MAX_MEASURES
// measures have piled up they are all cleared, so an editor left playing for
// hours does not grow the timeline without bound. A reader that wants more
// than the last MAX_MEASURES applies should use a PerformanceObserver
// ({ type: 'measure' }), which sees every entry as it is made.

export const APPLY_MARK = 'anim-apply-start';
export const APPLY_MEASURE = 'anim-apply';
export const MAX_MEASURES = 1000;

export class ApplyTiming {
  #count = 0;

  start(): void {
    performance.mark(APPLY_MARK);
  }

  end(): void {
    if (this.#count >= MAX_MEASURES) {
      performance.clearMeasures(APPLY_MEASURE);
      this.#count = 0;
    }
    performance.measure(APPLY_MEASURE, APPLY_MARK);
    performance.clearMarks(APPLY_MARK);
    this.#count++;
  }
}
