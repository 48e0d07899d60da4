// What the benchmark installs in the page before the app starts
// (page.addInitScript(installProbe)): observers and counters the spec reads
// back with page.evaluate. Nothing here changes what the app does; the only
// app-side hooks are its User Timing measures (src/view/perf.ts).
//
// installProbe is serialised into the page, so it must not use anything
// from its module scope: every constant is inside it.

/** One User Timing measure or long task, in page time (ms since navigation). */
export interface TimedEntry {
  name: string;
  startTime: number;
  duration: number;
}

/** Per-region DOM mutation counts: records, plus nodes added and removed. */
export interface MutationCount {
  records: number;
  attributes: number;
  text: number;
  added: number;
  removed: number;
}

/** One step (an input handler and the frame it caused), in page time (ms). */
export interface StepTiming {
  /** When the handler started (page ms). */
  handlerStart: number;
  /** The synchronous handler (the dispatched event), ms. */
  handlerMs: number;
  /** The first animation-frame callback of the next frame. */
  frameStart: number;
  /** After that frame's animation-frame callbacks. */
  callbacksEnd: number;
  /** A task queued then has run: the frame's style, layout, paint and commit are done. */
  paintedAt: number;
  /** `viewport-render` measures inside the frame's callbacks, ms. */
  renderMs: number;
  /** `anim-apply` measures inside the frame's callbacks, ms. */
  applyMs: number;
}

export interface BenchProbe {
  /** Every measure and long task seen since the page started (flush() first). */
  entries: TimedEntry[];
  /** Calls to WebGL methods by name (resource creation and uploads, draws). */
  gl: Record<string, number>;
  /** Starts (true) or stops counting animation frames; returns the count so far. */
  countFrames(on: boolean): number;
  /** Page time of the last `change` on a file input (an Open starts). */
  openStartedAt: number;
  /** Delivers the observers' pending entries into `entries` now. */
  flush(): void;
  /** Starts counting DOM mutations per region (see REGIONS); returns the previous counts. */
  countMutations(on: boolean): Record<string, MutationCount>;
  /** Runs `action` (which dispatches an input event) and times it and the frame it causes. */
  timeStep(action: () => void): Promise<StepTiming>;
  /** Resolves when `test` is true at the end of a task, then after the next painted frame; returns both times. */
  waitFor(test: () => boolean): Promise<{ seenAt: number; paintedAt: number }>;
}

declare global {
  interface Window {
    __bench: BenchProbe;
  }
}

export function installProbe(): void {
  const APPLY = 'anim-apply'; // src/view/perf.ts APPLY_MEASURE
  const RENDER = 'viewport-render'; // src/view/perf.ts RENDER_MEASURE
  // Regions of the shell, most specific first (accessible names, as the e2e tests use).
  const REGIONS: [string, string][] = [
    ['outliner', 'section[aria-label="Outliner"]'],
    ['keyframe list', '[role="listbox"][aria-label="Keyframes"]'],
    ['timeline', '[role="slider"][aria-label="Frame"]'],
    ['animation toolbar', 'section[aria-label="Animation"]'],
    ['inspector', 'aside[aria-label="Inspector"]'],
    ['viewport HUD', '.kf-viewport'],
  ];
  // WebGL calls that create or upload resources (a rebuilt mesh, material or
  // texture shows up here), and the draw calls.
  const GL_METHODS = [
    'createBuffer',
    'deleteBuffer',
    'bufferData',
    'bufferSubData',
    'createTexture',
    'deleteTexture',
    'texImage2D',
    'texSubImage2D',
    'texStorage2D',
    'createVertexArray',
    'deleteVertexArray',
    'createProgram',
    'compileShader',
    'linkProgram',
    'createFramebuffer',
    'createRenderbuffer',
    'drawArrays',
    'drawElements',
    'drawArraysInstanced',
    'drawElementsInstanced',
  ];

  const entries: TimedEntry[] = [];
  const gl: Record<string, number> = {};
  const keep = (list: PerformanceEntryList) => {
    for (const e of list)
      entries.push({ name: e.name, startTime: e.startTime, duration: e.duration });
  };
  const measures = new PerformanceObserver((list) => keep(list.getEntries()));
  measures.observe({ type: 'measure' });
  const longTasks = new PerformanceObserver((list) => keep(list.getEntries()));
  try {
    longTasks.observe({ type: 'longtask' });
  } catch {
    // No Long Tasks API: the long-task rows stay empty.
  }

  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    const methods = proto as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of GL_METHODS) {
      const original = methods[name];
      if (typeof original !== 'function') continue;
      methods[name] = function (this: unknown, ...args: unknown[]) {
        gl[name] = (gl[name] ?? 0) + 1;
        return original.apply(this, args);
      };
    }
  }

  const nextFrame = () => new Promise<number>((resolve) => requestAnimationFrame(resolve));
  /** A task queued now runs after the current frame's style, layout and paint. */
  const nextTask = () =>
    new Promise<number>((resolve) => {
      const channel = new MessageChannel();
      channel.port1.onmessage = () => resolve(performance.now());
      channel.port2.postMessage(0);
    });
  const sumIn = (name: string, from: number, to: number) => {
    let sum = 0;
    for (const e of performance.getEntriesByName(name, 'measure')) {
      if (e.startTime >= from && e.startTime <= to) sum += e.duration;
    }
    return sum;
  };

  /** Ids of frame-count loops; an older loop sees it is no longer the active one and stops. */
  let lastLoop = 0;
  let activeLoop = 0;
  let frameCount = 0;
  const countFrom = (loop: number) => {
    requestAnimationFrame(() => {
      if (loop !== activeLoop) return;
      frameCount++;
      countFrom(loop);
    });
  };

  let mutations: Record<string, MutationCount> = {};
  const regionOf = (node: Node): string => {
    const el = node instanceof Element ? node : node.parentElement;
    if (el === null) return 'other';
    for (const [name, selector] of REGIONS) if (el.closest(selector) !== null) return name;
    return 'other';
  };
  const tally = (records: MutationRecord[]) => {
    for (const r of records) {
      const region = regionOf(r.target);
      let count = mutations[region];
      if (count === undefined) {
        count = { records: 0, attributes: 0, text: 0, added: 0, removed: 0 };
        mutations[region] = count;
      }
      count.records++;
      if (r.type === 'attributes') count.attributes++;
      else if (r.type === 'characterData') count.text++;
      count.added += r.addedNodes.length;
      count.removed += r.removedNodes.length;
    }
  };
  const mutationObserver = new MutationObserver(tally);

  const probe: BenchProbe = {
    entries,
    gl,
    countFrames(on) {
      const seen = frameCount;
      frameCount = 0;
      activeLoop = on ? ++lastLoop : 0;
      if (on) countFrom(activeLoop);
      return seen;
    },
    openStartedAt: Number.NaN,
    flush() {
      keep(measures.takeRecords());
      keep(longTasks.takeRecords());
    },
    countMutations(on) {
      tally(mutationObserver.takeRecords());
      const previous = mutations;
      mutations = {};
      mutationObserver.disconnect();
      if (on) {
        mutationObserver.observe(document.body, {
          subtree: true,
          childList: true,
          attributes: true,
          characterData: true,
        });
      }
      return previous;
    },
    async timeStep(action) {
      // Start between frames, with nothing of an earlier step pending.
      await nextFrame();
      await nextTask();
      // Registered before the handler runs, so it is the first callback of the next frame.
      let frameStart = Number.NaN;
      requestAnimationFrame(() => {
        frameStart = performance.now();
      });
      const t0 = performance.now();
      action();
      const handlerMs = performance.now() - t0;
      // Registered after the handler: runs after the callbacks it requested.
      await nextFrame();
      const callbacksEnd = performance.now();
      const paintedAt = await nextTask();
      return {
        handlerStart: t0,
        handlerMs,
        frameStart,
        callbacksEnd,
        paintedAt,
        renderMs: sumIn(RENDER, frameStart, callbacksEnd),
        applyMs: sumIn(APPLY, frameStart, callbacksEnd),
      };
    },
    waitFor(test) {
      return new Promise((resolve) => {
        const check = () => {
          if (!test()) return false;
          const seenAt = performance.now();
          nextFrame()
            .then(nextTask)
            .then((paintedAt) => resolve({ seenAt, paintedAt }));
          return true;
        };
        if (check()) return;
        const observer = new MutationObserver(() => {
          if (check()) observer.disconnect();
        });
        observer.observe(document, { subtree: true, childList: true, attributes: true });
      });
    },
  };
  window.__bench = probe;

  document.addEventListener(
    'change',
    (e) => {
      if (e.target instanceof HTMLInputElement && e.target.type === 'file') {
        probe.openStartedAt = performance.now();
      }
    },
    true,
  );
}
