// User Timing around the viewport's two per-frame steps, read by the browser
// benchmark (bench/browser): every pose apply leaves one `anim-apply` measure
// (sample + apply, ms) and every drawn frame one `viewport-render` measure
// (renderer.render of the scene, the selection outline and the gizmo overlay:
// three's matrix update, culling and WebGL calls) on the performance
// timeline, e.g. performance.getEntriesByName('viewport-render'). Each
// update of the scene's world matrices (Scene.updateMatrixWorld, which every
// renderer.render of the scene starts with unless told not to) leaves one
// `scene-matrices` measure: the benchmark counts them per drawn frame.
//
// The start mark is cleared right after each measure, and once MAX_MEASURES
// measures of a name have piled up they are all cleared, so an editor left
// playing for hours does not grow the timeline without bound. A reader that
// wants more than the last MAX_MEASURES should use a PerformanceObserver
// ({ type: 'measure' }), which sees every entry as it is made.

export const APPLY_MEASURE = 'anim-apply';
export const RENDER_MEASURE = 'viewport-render';
export const MATRICES_MEASURE = 'scene-matrices';
export const MAX_MEASURES = 1000;

/** start() / end() pairs leave one measure named `name` each; see the header. */
export class MeasureTiming {
  readonly #name: string;
  readonly #mark: string;
  #count = 0;

  constructor(name: string) {
    this.#name = name;
    this.#mark = `${name}-start`;
  }

  start(): void {
    performance.mark(this.#mark);
  }

  end(): void {
    if (this.#count >= MAX_MEASURES) {
      performance.clearMeasures(this.#name);
      this.#count = 0;
    }
    performance.measure(this.#name, this.#mark);
    performance.clearMarks(this.#mark);
    this.#count++;
  }
}
