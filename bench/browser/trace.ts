// Where the WebGL frame's time really goes on a machine without a GPU.
//
// Here Chromium composites in software, so at each commit the renderer's main
// thread reads the WebGL canvas back (GLES2::ReadPixels) and blocks until the
// GPU process, drawing with SwiftShader, has executed every WebGL command of
// the frame. The app's `viewport-render` measure only sees three.js issuing
// those commands; the drawing itself shows up as this wait, after the
// animation-frame callbacks. With a GPU compositor the wait does not exist.
//
// A Chrome trace of the `gpu` category (plus `blink.user_timing`, to map
// trace time onto the page's performance.now) gives these waits; the spec
// subtracts them, with `viewport-render`, from a step's main-thread time to
// get the time spent outside WebGL rendering.

import type { CDPSession, Page } from '@playwright/test';
import type { StepTiming } from './probe.ts';

interface TraceEvent {
  name: string;
  cat: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  /** Thread (CPU) time of a complete event, µs: without the time spent waiting for a core. */
  tdur?: number;
  args?: { name?: string; data?: { startTime?: number } };
}

/** A span of page time (ms, performance.now) the main thread spent waiting for WebGL drawing. */
export interface Span {
  start: number;
  end: number;
}

/** A task of the renderer's main thread in page time, with the CPU time it really ran. */
export interface TaskSpan extends Span {
  cpuMs: number;
}

/** What a trace gives back: the readback waits and, if asked for, the main thread's tasks. */
export interface TraceResult {
  /** The readbacks (GLES2::ReadPixels on the main thread), with the CPU time each took. */
  waits: TaskSpan[];
  tasks: TaskSpan[];
}

const CLOCK_MARK = 'bench-trace-clock';

export class GpuTrace {
  readonly #cdp: CDPSession;
  readonly #events: TraceEvent[] = [];

  private constructor(cdp: CDPSession) {
    this.#cdp = cdp;
    cdp.on('Tracing.dataCollected', (chunk) => {
      this.#events.push(...(chunk.value as unknown as TraceEvent[]));
    });
  }

  /** `tasks`: also record the main thread's tasks (category `toplevel`) for stopWithTasks. */
  static async start(page: Page, options: { tasks?: boolean } = {}): Promise<GpuTrace> {
    const trace = new GpuTrace(await page.context().newCDPSession(page));
    await trace.#cdp.send('Tracing.start', {
      categories: `gpu,blink.user_timing${options.tasks ? ',toplevel' : ''}`,
      transferMode: 'ReportEvents',
    });
    return trace;
  }

  /** Ends the trace; returns the renderer main thread's readback waits in page time. */
  async stop(page: Page): Promise<TaskSpan[]> {
    return (await this.stopWithTasks(page)).waits;
  }

  /** Ends the trace; the readback waits and the main thread's top-level tasks, in page time. */
  async stopWithTasks(page: Page): Promise<TraceResult> {
    await page.evaluate((name) => void performance.mark(name), CLOCK_MARK);
    const complete = new Promise<void>((resolve) => {
      this.#cdp.once('Tracing.tracingComplete', () => resolve());
    });
    await this.#cdp.send('Tracing.end');
    await complete;
    await this.#cdp.detach();
    const events = this.#events;
    const clock = events.find((e) => e.name === CLOCK_MARK);
    const markTime = clock?.args?.data?.startTime;
    if (clock === undefined || markTime === undefined) {
      throw new Error('the trace has no clock mark: cannot map trace time to page time');
    }
    // Trace timestamps are µs on the browser's monotonic clock.
    const offsetMs = clock.ts / 1000 - markTime;
    const main = new Set(
      events
        .filter(
          (e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain',
        )
        .map((e) => `${e.pid}:${e.tid}`),
    );
    const onMain = (e: TraceEvent) => e.ph === 'X' && main.has(`${e.pid}:${e.tid}`);
    const span = (e: TraceEvent): Span => {
      const start = e.ts / 1000 - offsetMs;
      return { start, end: start + (e.dur ?? 0) / 1000 };
    };
    const task = (e: TraceEvent): TaskSpan => ({
      ...span(e),
      cpuMs: (e.tdur ?? e.dur ?? 0) / 1000,
    });
    return {
      waits: events.filter((e) => e.name === 'GLES2::ReadPixels' && onMain(e)).map(task),
      tasks: events
        .filter((e) => e.cat === 'toplevel' && e.name.endsWith('RunTask') && onMain(e))
        .map(task),
    };
  }
}

/**
 * The main thread's CPU time within [from, to] (page ms): each task's CPU
 * time in proportion to the part of it inside the window. On a shared
 * machine it leaves out the time the thread waited for a core, which wall
 * time includes.
 */
export function cpuMsIn(tasks: readonly TaskSpan[], from: number, to: number): number {
  let sum = 0;
  for (const t of tasks) {
    const inside = Math.min(t.end, to) - Math.max(t.start, from);
    if (inside <= 0) continue;
    const wall = t.end - t.start;
    sum += wall <= 0 ? t.cpuMs : t.cpuMs * (inside / wall);
  }
  return sum;
}

/** Milliseconds of `spans` inside [from, to]. */
export function overlapMs(spans: readonly Span[], from: number, to: number): number {
  let sum = 0;
  for (const s of spans) sum += Math.max(0, Math.min(s.end, to) - Math.max(s.start, from));
  return sum;
}

/** A step's main-thread time split into WebGL rendering and everything else. */
export interface StepCost {
  handlerMs: number;
  /** First animation-frame callback → after paint (commit included). */
  frameMs: number;
  /** `viewport-render`: three.js issuing the WebGL commands. */
  renderMs: number;
  /** The commit's wait for the GPU process to draw them (see the header). */
  readbackMs: number;
  applyMs: number;
  /** handler + frame − render − readback. */
  outsideRenderMs: number;
  /**
   * The main thread's CPU time from the handler to the paint, less render
   * (with tasks traced; see cpuMsIn): what the step costs the main thread,
   * without the time it waited for a core that SwiftShader's drawing held.
   */
  cpuOutsideRenderMs?: number;
  /**
   * The part of cpuOutsideRenderMs spent inside the readbacks (with tasks
   * traced): the CPU the wait itself costs, which a GPU compositor would not.
   */
  readbackCpuMs?: number;
}

export function stepCosts(
  steps: readonly StepTiming[],
  waits: readonly TaskSpan[],
  tasks?: readonly TaskSpan[],
): StepCost[] {
  return steps.map((s) => {
    const frameMs = s.paintedAt - s.frameStart;
    const readbackMs = overlapMs(waits, s.frameStart, s.paintedAt);
    const cost: StepCost = {
      handlerMs: s.handlerMs,
      frameMs,
      renderMs: s.renderMs,
      readbackMs,
      applyMs: s.applyMs,
      outsideRenderMs: s.handlerMs + frameMs - s.renderMs - readbackMs,
    };
    if (tasks !== undefined) {
      cost.readbackCpuMs = cpuMsIn(waits, s.frameStart, s.paintedAt);
      cost.cpuOutsideRenderMs = Math.max(
        0,
        cpuMsIn(tasks, s.handlerStart, s.paintedAt) - s.renderMs,
      );
    }
    return cost;
  });
}
