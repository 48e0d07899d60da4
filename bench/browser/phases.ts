// The benchmark's phases, each driving the real app through its accessible
// UI and reading the probe (probe.ts) back. They return plain numbers; the
// spec (editor.bench.ts) prints them.

import type { Page } from '@playwright/test';
import type { MutationCount, StepTiming, TimedEntry } from './probe.ts';
import { GpuTrace, overlapMs, type StepCost, stepCosts } from './trace.ts';

const APPLY = 'anim-apply'; // src/view/perf.ts APPLY_MEASURE
const RENDER = 'viewport-render'; // src/view/perf.ts RENDER_MEASURE
const MATRICES = 'scene-matrices'; // src/view/perf.ts MATRICES_MEASURE

export interface OpenResult {
  /** File input `change` → the tree has the new rows (end of the task that opened it). */
  toTreeMs: number;
  /** File input `change` → the frame showing those rows has been painted. */
  toPaintedMs: number;
  /** setInputFiles called → painted, seen from Node (adds Playwright sending the file). */
  wallMs: number;
  /** The first viewport frame after the open: build + apply, and render. */
  firstRenderMs: number;
  firstApplyMs: number;
  /** Main-thread wait for the GPU process to draw that frame (trace.ts). */
  readbackMs: number;
  longTasks: number[];
}

/**
 * Opens `text` through the file input "Open scene file" and waits until the
 * tree shows the node "Group 0" and the window title names the file
 * `fileName` (src/ui/shell/title.ts: the title names the file, not the
 * scene; waiting for the scene's name, as this did, never ended).
 */
export async function openScene(
  page: Page,
  fileName: string,
  sceneName: string,
  text: string,
): Promise<OpenResult> {
  const shown = page.evaluate(
    ({ fileName, sceneName }) =>
      window.__bench.waitFor(
        () =>
          (document.title.startsWith(`${fileName} — `) ||
            document.title.startsWith(`${sceneName} — `)) &&
          document.querySelector('[role="treeitem"][aria-label="Group 0"]') !== null,
      ),
    { fileName, sceneName },
  );
  const trace = await GpuTrace.start(page);
  const t0 = Date.now();
  await page.getByLabel('Open scene file').setInputFiles({
    name: fileName,
    mimeType: 'application/json',
    buffer: Buffer.from(text),
  });
  const { seenAt, paintedAt } = await shown;
  const wallMs = Date.now() - t0;
  const waits = await trace.stop(page);
  const result = await page.evaluate(
    ({ seenAt, paintedAt, wallMs, APPLY, RENDER }) => {
      const probe = window.__bench;
      probe.flush();
      const start = probe.openStartedAt;
      const after = (name: string) =>
        probe.entries.find((e) => e.name === name && e.startTime >= start);
      return {
        start,
        toTreeMs: seenAt - start,
        toPaintedMs: paintedAt - start,
        wallMs,
        firstRenderMs: after(RENDER)?.duration ?? Number.NaN,
        firstApplyMs: after(APPLY)?.duration ?? Number.NaN,
        longTasks: probe.entries
          .filter((e) => e.name === 'self' && e.startTime >= start && e.startTime <= paintedAt)
          .map((e) => e.duration),
      };
    },
    { seenAt, paintedAt, wallMs, APPLY, RENDER },
  );
  const { start, ...rest } = result;
  return { ...rest, readbackMs: overlapMs(waits, start, paintedAt) };
}

export interface PlaybackResult {
  seconds: number;
  /** Frames the playhead moved (slider "Frame" before Play and after Stop). */
  framesAdvanced: number;
  apply: number[];
  render: number[];
  /** Durations of the scene's world-matrix updates (scene-matrices measures), ms. */
  matrices: number[];
  /** Main-thread waits for the GPU process to draw each frame (trace.ts), ms. */
  readback: number[];
  /** Rendered frames per second (viewport-render measures over the playback). */
  renderFps: number;
  /** Animation frames per second the page got meanwhile. */
  rafFps: number;
  mutations: Record<string, MutationCount>;
  /** WebGL calls during playback, by method. */
  gl: Record<string, number>;
  longTasks: number[];
}

/** Clicks Play, lets it run `seconds`, clicks Stop; everything the page did meanwhile. */
export async function play(page: Page, seconds: number): Promise<PlaybackResult> {
  const trace = await GpuTrace.start(page);
  const before = await page.evaluate(() => {
    const probe = window.__bench;
    probe.flush();
    probe.countMutations(true);
    probe.countFrames(true);
    const slider = document.querySelector('[role="slider"][aria-label="Frame"]');
    return {
      at: performance.now(),
      gl: { ...probe.gl },
      frame: Number(slider?.getAttribute('aria-valuenow')),
    };
  });
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.waitForTimeout(seconds * 1000);
  await page.getByRole('button', { name: 'Stop', exact: true }).click();
  const result = await page.evaluate(
    ({ from, glBefore, APPLY, RENDER, MATRICES }) => {
      const probe = window.__bench;
      const to = performance.now();
      const frames = probe.countFrames(false);
      const mutations = probe.countMutations(false);
      probe.flush();
      const inWindow = (name: string): TimedEntry[] =>
        probe.entries.filter((e) => e.name === name && e.startTime >= from && e.startTime <= to);
      const renders = inWindow(RENDER);
      const span =
        renders.length > 1 ? renders[renders.length - 1].startTime - renders[0].startTime : 0;
      const gl: Record<string, number> = {};
      for (const [name, count] of Object.entries(probe.gl)) {
        const delta = count - (glBefore[name] ?? 0);
        if (delta > 0) gl[name] = delta;
      }
      const seconds = (to - from) / 1000;
      const slider = document.querySelector('[role="slider"][aria-label="Frame"]');
      return {
        frame: Number(slider?.getAttribute('aria-valuenow')),
        from,
        to,
        seconds,
        apply: inWindow(APPLY).map((e) => e.duration),
        render: renders.map((e) => e.duration),
        matrices: inWindow(MATRICES).map((e) => e.duration),
        renderFps: span > 0 ? ((renders.length - 1) * 1000) / span : Number.NaN,
        rafFps: frames / seconds,
        mutations,
        gl,
        longTasks: inWindow('self').map((e) => e.duration),
      };
    },
    { from: before.at, glBefore: before.gl, APPLY, RENDER, MATRICES },
  );
  const waits = await trace.stop(page);
  const { from, to, frame, ...rest } = result;
  const readback = waits
    .filter((w) => w.start >= from && w.start <= to)
    .map((w) => w.end - w.start);
  return { ...rest, framesAdvanced: frame - before.frame, readback };
}

export interface StepsResult {
  steps: StepCost[];
  longTasks: number[];
}

/**
 * `count` key presses dispatched on the element matching `selector` (focused
 * first), cycling through `keys`, each timed with its frame (probe.timeStep).
 */
export async function keySteps(
  page: Page,
  selector: string,
  keys: readonly string[],
  count: number,
): Promise<StepsResult> {
  const trace = await GpuTrace.start(page, { tasks: true });
  const result = await page.evaluate(
    async ({ selector, keys, count }) => {
      const probe = window.__bench;
      probe.flush();
      const from = performance.now();
      const steps: StepTiming[] = [];
      for (let i = 0; i < count; i++) {
        // Focus may move (the outliner focuses the newly selected row): dispatch where it is now.
        const target =
          document.activeElement?.closest(selector) != null
            ? (document.activeElement as HTMLElement)
            : document.querySelector<HTMLElement>(selector)!;
        if (i === 0) target.focus();
        const key = keys[i % keys.length];
        steps.push(
          await probe.timeStep(() =>
            target.dispatchEvent(
              new KeyboardEvent('keydown', { key, code: key, bubbles: true, cancelable: true }),
            ),
          ),
        );
      }
      probe.flush();
      const longTasks = probe.entries
        .filter((e) => e.name === 'self' && e.startTime >= from)
        .map((e) => e.duration);
      return { steps, longTasks };
    },
    { selector, keys, count },
  );
  const { waits, tasks } = await trace.stopWithTasks(page);
  return { ...result, steps: stepCosts(result.steps, waits, tasks) };
}

export interface OutlinerResult<Step = StepCost> {
  rowsAtTop: number;
  rowsScrolled: number;
  select: Step[];
  toggle: Step[];
  scroll: Step[];
}

/** Clicks rows, collapses / expands groups and scrolls the tree, each step timed. */
export async function pokeOutliner(page: Page, rounds: number): Promise<OutlinerResult> {
  const trace = await GpuTrace.start(page);
  const result: OutlinerResult<StepTiming> = await page.evaluate(async (rounds) => {
    const probe = window.__bench;
    const tree = document.querySelector<HTMLElement>('[role="tree"][aria-label="Scene"]')!;
    const rowCount = () => tree.querySelectorAll('[role="treeitem"]').length;
    const press = (el: Element) => {
      const init = { bubbles: true, cancelable: true, button: 0, pointerId: 1, isPrimary: true };
      el.dispatchEvent(new PointerEvent('pointerdown', init));
      el.dispatchEvent(new PointerEvent('pointerup', init));
    };
    const row = (name: string) =>
      tree.querySelector<HTMLElement>(`[role="treeitem"][aria-label="${name}"]`);
    tree.scrollTop = 0;
    tree.dispatchEvent(new Event('scroll'));
    const rowsAtTop = rowCount();

    const select: StepTiming[] = [];
    for (let i = 0; i < rounds; i++) {
      // Groups 0 and 1 and their first meshes are in the first screenful.
      const name = [`Mesh 0.${i % 9}`, `Group ${i % 2}`][i % 2];
      const el = row(name);
      if (el !== null) select.push(await probe.timeStep(() => press(el)));
    }

    const toggle: StepTiming[] = [];
    for (let i = 0; i < rounds; i++) {
      // Collapse, then expand, the group at the top (its 9 meshes vanish and come back).
      const caret = row('Group 0')?.querySelector('.ke-tree-toggle');
      if (caret) toggle.push(await probe.timeStep(() => press(caret)));
    }

    const scroll: StepTiming[] = [];
    const maxTop = tree.scrollHeight - tree.clientHeight;
    let rowsScrolled = 0;
    for (let i = 0; i < rounds; i++) {
      const top = Math.round((maxTop * ((i * 7) % rounds)) / Math.max(1, rounds - 1));
      scroll.push(
        await probe.timeStep(() => {
          tree.scrollTop = top;
          tree.dispatchEvent(new Event('scroll'));
        }),
      );
      rowsScrolled = Math.max(rowsScrolled, rowCount());
    }
    tree.scrollTop = 0;
    tree.dispatchEvent(new Event('scroll'));
    return {
      rowsAtTop,
      rowsScrolled,
      select,
      toggle,
      scroll,
    };
  }, rounds);
  const waits = await trace.stop(page);
  return {
    ...result,
    select: stepCosts(result.select, waits),
    toggle: stepCosts(result.toggle, waits),
    scroll: stepCosts(result.scroll, waits),
  };
}

/** How many elements with `role` the element matching `selector` holds now. */
export function countRole(page: Page, selector: string, role: string): Promise<number> {
  return page.evaluate(
    ({ selector, role }) =>
      document.querySelector(selector)!.querySelectorAll(`[role="${role}"]`).length,
    { selector, role },
  );
}

export interface MachineInfo {
  userAgent: string;
  webgl: string;
  devicePixelRatio: number;
  viewport: string;
  canvas: string;
}

export function machineInfo(page: Page): Promise<MachineInfo> {
  return page.evaluate(() => {
    const probeCanvas = document.createElement('canvas');
    const gl = probeCanvas.getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    const webgl =
      gl === null
        ? 'no WebGL 2'
        : String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    const view = document.querySelector<HTMLCanvasElement>('canvas[role="img"]');
    return {
      userAgent: navigator.userAgent,
      webgl,
      devicePixelRatio: window.devicePixelRatio,
      viewport: `${window.innerWidth}×${window.innerHeight}`,
      canvas: view === null ? '?' : `${view.width}×${view.height}`,
    };
  });
}
