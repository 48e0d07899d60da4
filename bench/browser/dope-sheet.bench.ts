// `npm run bench:browser` (or, alone: `npx playwright test -c
// bench/browser/playwright.config.ts dope-sheet`): the dope sheet on the
// 1000-node × 100-key scene (scene.ts) with "Only selected" off, driven by
// real mouse and keyboard input. Each step is timed in the page, from the
// input event (a capture listener on document, so before any handler) to the
// end of the track's next full repaint (the User Timing measure
// 'track-paint', src/ui/animation/timeline.ts): handler + command + redraw,
// main-thread wall time. Selecting keys and scrolling the rows draw no
// WebGL: the viewport does not change.
//
// Note: the viewport does redraw after a move or undo (it recompiles the
// document's tracks on every document change, src/view/Viewport.ts), and
// that recompile of 1000 × 100 keys runs in the same frame as the repaint.
//
// Targets (issue 10): a full repaint of the visible rows ≤ 8 ms; box
// selecting 10 000 keys ≤ 50 ms; moving 10 000 selected keys as one undo
// step ≤ 100 ms (apply + redraw) and its undo ≤ 100 ms (medians of
// EDIT_ROUNDS rounds); scrolling the rows < 16 ms a step. Fails only when
// the app breaks, never on a missed target.

import { expect, type Page, test } from '@playwright/test';
import { profiled } from './profile.ts';
import { formatTable, section, statCells, stats, Targets } from './report.ts';
import { benchSceneText, KEY_SPACING, KEYS_PER_NODE, NODE_COUNT } from './scene.ts';
import { cpuMsIn, GpuTrace } from './trace.ts';

const REPAINTS = 20;
const SCROLL_STEPS = 40;
/** Box-select this many frames of the Summary row: 100 nodes × 3 channels keyed on each frame. */
const BOX_FRAMES = 34;
const BOX_FIRST_FRAME = 100;
/** Box select + move + undo rounds: their medians are the targets. */
const EDIT_ROUNDS = 5;
/** Quiet time before a timed edit, ms: longer than the autosave's debounce (src/persist AUTOSAVE_MAX_WAIT_MS). */
const SETTLE_MS = 1200;

declare global {
  interface Window {
    __dope: {
      inputAt: number;
      steps: number[];
      /** Each step's [input, end of its repaint], page ms. */
      windows: [number, number][];
      paints: number[];
    };
  }
}

/** In the page before the app starts: input → next full repaint end, and every repaint's duration. */
function installStepTimer(): void {
  const state = {
    inputAt: 0,
    steps: [] as number[],
    windows: [] as [number, number][],
    paints: [] as number[],
  };
  window.__dope = state;
  for (const type of ['pointerup', 'keydown', 'wheel']) {
    document.addEventListener(
      type,
      () => {
        state.inputAt = performance.now();
      },
      { capture: true },
    );
  }
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) {
      // src/ui/animation/timeline.ts TRACK_PAINT_MEASURE (this function runs in the page: no imports).
      if (entry.name !== 'track-paint') continue;
      state.paints.push(entry.duration);
      if (state.inputAt > 0 && entry.startTime >= state.inputAt) {
        state.steps.push(entry.startTime + entry.duration - state.inputAt);
        state.windows.push([state.inputAt, entry.startTime + entry.duration]);
        state.inputAt = 0;
      }
    }
  }).observe({ entryTypes: ['measure'] });
}

/** Selects no keys (not timed), and waits for the repaint that shows it. */
async function clearKeySelection(page: Page): Promise<void> {
  const before = await page.evaluate(() => {
    const n = window.__dope.paints.length;
    if (window.keyframeEditor.keySelection.length === 0) return -1;
    window.keyframeEditor.selectKeys([], 'replace');
    return n;
  });
  if (before >= 0) await page.waitForFunction((n) => window.__dope.paints.length > n, before);
}

/**
 * Waits until the page has been idle for SETTLE_MS (idle callbacks with a
 * nearly full 50 ms budget), at most 10 s: the autosave of the previous
 * edit (written AUTOSAVE_DELAY_MS after it, in chunks) then does not land
 * in the next timed step.
 */
async function settle(page: Page): Promise<void> {
  await page.evaluate(
    (quietMs) =>
      new Promise<void>((resolve) => {
        const started = performance.now();
        let quietSince = started;
        // With a timeout: a page that is never idle would never call back (a timed-out call counts as busy).
        const tick = (deadline: IdleDeadline) => {
          const now = performance.now();
          if (deadline.didTimeout || deadline.timeRemaining() < 40) quietSince = now;
          if (now - quietSince >= quietMs || now - started > 10_000) resolve();
          else requestIdleCallback(tick, { timeout: 200 });
        };
        requestIdleCallback(tick, { timeout: 200 });
      }),
    SETTLE_MS,
  );
}

type StepKind = 'repaint' | 'box' | 'move' | 'undo' | 'scroll';
/** What each timed step was, in the page's step order. */
const stepKinds: StepKind[] = [];

/** Runs `act` and returns the time from its input event to the end of the repaint it caused. */
async function step(page: Page, kind: StepKind, act: () => Promise<void>): Promise<number> {
  const before = await page.evaluate(() => window.__dope.steps.length);
  stepKinds[before] = kind;
  await act();
  await page.waitForFunction((n) => window.__dope.steps.length > n, before);
  return page.evaluate(() => window.__dope.steps.at(-1)!);
}

test('the dope sheet on 1000 nodes × 100 keys, Only selected off', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const targets = new Targets();
  const name = `Dope bench ${KEYS_PER_NODE} keys`;
  const text = benchSceneText({ name });
  await page.addInitScript(installStepTimer);
  await page.goto('/');
  await page.getByLabel('Open scene file').setInputFiles({
    name: `${name}.json`,
    mimeType: 'application/json',
    buffer: Buffer.from(text),
  });
  await expect(page).toHaveTitle(new RegExp(`^${name}(\\.json)? — `), { timeout: 120_000 });
  const dope = page.getByRole('region', { name: 'Dope sheet' });
  await dope.getByRole('checkbox', { name: 'Only selected' }).uncheck();
  await expect(dope.getByRole('rowheader', { name: 'Group 0', exact: true })).toBeVisible();
  const slider = page.getByRole('slider', { name: 'Frame' });
  const track = (await slider.boundingBox())!;
  const rowsInDom = await dope.getByRole('rowheader').count();

  section(
    `Dope sheet: ${NODE_COUNT} nodes × ${KEYS_PER_NODE} keys (translation, rotation, scale), ` +
      `${KEYS_PER_NODE * KEY_SPACING} keyframes, Only selected off; track ${track.width}×${track.height} CSS px, ` +
      `${rowsInDom} row headers in the DOM`,
  );

  // The main thread's tasks, for each step's CPU time (trace.ts cpuMsIn).
  const trace = await GpuTrace.start(page, { tasks: true });

  // 1. Full repaints: zooming on the ruler repaints every visible row.
  await page.evaluate(() => {
    window.__dope.paints.length = 0;
  });
  const ruler = { x: track.x + track.width / 2, y: track.y + 10 };
  await page.mouse.move(ruler.x, ruler.y);
  for (let i = 0; i < REPAINTS; i++) {
    await step(page, 'repaint', () => page.mouse.wheel(0, i % 2 === 0 ? -120 : 120));
  }
  const paints = stats(await page.evaluate(() => window.__dope.paints.slice()));
  await page.mouse.dblclick(ruler.x, ruler.y); // the whole range again

  // 2. Box select ~10 000 keys: the Summary row over BOX_FRAMES frames.
  const frameX = (f: number) => {
    const x0 = track.x + 116;
    const x1 = track.x + track.width - 12;
    return x0 + (f / (KEYS_PER_NODE * KEY_SPACING)) * (x1 - x0);
  };
  const summary = (await dope.getByRole('rowheader', { name: 'Summary' }).boundingBox())!;
  const y = summary.y + summary.height / 2;
  // 2–3, EDIT_ROUNDS times (one-off steps are at the mercy of a shared machine): box select,
  // move them one frame (Right arrow on the track: one undo step), undo; each round starts
  // with no keys selected and after the autosave of the last round has been written.
  const boxSteps: number[] = [];
  const moveSteps: number[] = [];
  const undoSteps: number[] = [];
  let selected = 0;
  for (let round = 1; round <= EDIT_ROUNDS; round++) {
    await clearKeySelection(page);
    await settle(page);
    const only = <T>(name: string, act: () => Promise<T>) =>
      round === 1 ? profiled(page, name, act) : act();
    // Every frame has a Summary diamond here: Shift lets the box start on one (and adds to nothing).
    boxSteps.push(
      await only('dope-box-select', () =>
        step(page, 'box', async () => {
          await page.keyboard.down('Shift');
          await page.mouse.move(frameX(BOX_FIRST_FRAME - 0.4), y - 8);
          await page.mouse.down();
          await page.mouse.move(frameX(BOX_FIRST_FRAME + BOX_FRAMES - 0.6), y + 8, { steps: 5 });
          await page.mouse.up();
          await page.keyboard.up('Shift');
        }),
      ),
    );
    selected = await page.evaluate(() => window.keyframeEditor.keySelection.length);
    expect(selected).toBeGreaterThan(9000);
    await settle(page);
    moveSteps.push(
      await only('dope-move', () => step(page, 'move', () => page.keyboard.press('ArrowRight'))),
    );
    const label = await page.evaluate(() => window.keyframeEditor.undoLabel);
    expect(label).toBe(`Move ${selected} keys`);
    await settle(page);
    undoSteps.push(
      await only('dope-undo', () => step(page, 'undo', () => page.keyboard.press('Control+z'))),
    );
    expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).not.toBe(label);
  }
  const box = stats(boxSteps);
  const move = stats(moveSteps);
  const undo = stats(undoSteps);
  await settle(page);

  // 4. Scrolling the rows with the wheel (after the last undo's autosave, see settle).
  const rows = { x: track.x + track.width / 2, y: track.y + track.height - 20 };
  await page.mouse.move(rows.x, rows.y);
  const scrolls: number[] = [];
  await profiled(page, 'dope-scroll', async () => {
    for (let i = 0; i < SCROLL_STEPS; i++) {
      scrolls.push(await step(page, 'scroll', () => page.mouse.wheel(0, 66)));
    }
  });
  const scroll = stats(scrolls);
  const { tasks } = await trace.stopWithTasks(page);
  const windows = await page.evaluate(() => window.__dope.windows.slice());
  const cpu = (kind: StepKind) =>
    stats(
      windows.filter((_, i) => stepKinds[i] === kind).map(([from, to]) => cpuMsIn(tasks, from, to)),
    );
  const rowsAfter = await dope.getByRole('rowheader').count();

  console.log(
    formatTable(
      ['step', 'n', 'median ms', 'p95 ms', 'max ms', 'target', 'met?'],
      [
        [
          'full repaint of the visible rows (track-paint)',
          String(paints.n),
          ...statCells(paints),
          ...targets.check('dope sheet: full repaint, median', paints.median, 8),
        ],
        [
          `box select ${selected} keys (pointerup → repainted)`,
          String(box.n),
          ...statCells(box),
          ...targets.check('dope sheet: box select 10 000 keys, median', box.median, 50),
        ],
        [
          `move ${selected} keys, one undo step (keydown → repainted)`,
          String(move.n),
          ...statCells(move),
          ...targets.check('dope sheet: move 10 000 keys, median', move.median, 100),
        ],
        [
          'undo that move (keydown → repainted)',
          String(undo.n),
          ...statCells(undo),
          ...targets.check('dope sheet: undo the move, median', undo.median, 100),
        ],
        [
          `scroll the rows, 3 rows a wheel step (wheel → repainted)`,
          String(scroll.n),
          ...statCells(scroll),
          ...targets.check('dope sheet: scroll step, max', scroll.max, 16),
        ],
      ],
    ),
  );
  console.log(
    formatTable(
      [
        'step: main-thread CPU time (Chrome trace, without waiting for a core)',
        'n',
        'median ms',
        'p95 ms',
        'max ms',
      ],
      (
        [
          ['full repaint (wheel on the ruler → repainted)', 'repaint'],
          ['box select', 'box'],
          ['move', 'move'],
          ['undo', 'undo'],
          ['scroll step', 'scroll'],
        ] as const
      ).map(([label, kind]) => {
        const s = cpu(kind);
        return [label, String(s.n), ...statCells(s)];
      }),
    ),
  );
  console.log(`row headers in the DOM while scrolled: ${rowsAfter}`);
  console.log(targets.summary());
  expect(errors).toEqual([]);
});
