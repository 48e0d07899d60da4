// `npm run bench:browser` (or, alone: `npx playwright test -c
// bench/browser/playwright.config.ts dope-sheet`): the dope sheet on the
// 1000-node × 100-key scene (scene.ts) with "Only selected" off, driven by
// real mouse and keyboard input. Each step is timed in the page, from the
// input event (a capture listener on document, so before any handler) to the
// end of the track's next full repaint (the User Timing measure
// 'track-paint', src/ui/animation/timeline.ts): handler + command + redraw,
// main-thread wall time. Nothing here draws WebGL: the viewport does not
// change when keys are selected or the rows scroll, and moving keys away
// from the current frame leaves its pose alone.
//
// Targets (issue 10): a full repaint of the visible rows ≤ 8 ms; box
// selecting 10 000 keys ≤ 50 ms; moving 10 000 selected keys as one undo
// step ≤ 100 ms (apply + redraw) and its undo ≤ 100 ms; scrolling the rows
// < 16 ms a step. Fails only when the app breaks, never on a missed target.

import { expect, type Page, test } from '@playwright/test';
import { profiled } from './profile.ts';
import { fmt, formatTable, section, statCells, stats, Targets } from './report.ts';
import { benchSceneText, KEY_SPACING, KEYS_PER_NODE, NODE_COUNT } from './scene.ts';

const REPAINTS = 20;
const SCROLL_STEPS = 40;
/** Box-select this many frames of the Summary row: 100 nodes × 3 channels keyed on each frame. */
const BOX_FRAMES = 34;
const BOX_FIRST_FRAME = 100;

declare global {
  interface Window {
    __dope: { inputAt: number; steps: number[]; paints: number[] };
  }
}

/** In the page before the app starts: input → next full repaint end, and every repaint's duration. */
function installStepTimer(): void {
  const state = { inputAt: 0, steps: [] as number[], paints: [] as number[] };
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
        state.inputAt = 0;
      }
    }
  }).observe({ entryTypes: ['measure'] });
}

/** Runs `act` and returns the time from its input event to the end of the repaint it caused. */
async function step(page: Page, act: () => Promise<void>): Promise<number> {
  const before = await page.evaluate(() => window.__dope.steps.length);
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

  // 1. Full repaints: zooming on the ruler repaints every visible row.
  await page.evaluate(() => {
    window.__dope.paints.length = 0;
  });
  const ruler = { x: track.x + track.width / 2, y: track.y + 10 };
  await page.mouse.move(ruler.x, ruler.y);
  for (let i = 0; i < REPAINTS; i++) {
    await step(page, () => page.mouse.wheel(0, i % 2 === 0 ? -120 : 120));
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
  // Every frame has a Summary diamond here: Shift lets the box start on one (and adds to nothing).
  const boxMs = await profiled(page, 'dope-box-select', () =>
    step(page, async () => {
      await page.keyboard.down('Shift');
      await page.mouse.move(frameX(BOX_FIRST_FRAME - 0.4), y - 8);
      await page.mouse.down();
      await page.mouse.move(frameX(BOX_FIRST_FRAME + BOX_FRAMES - 0.6), y + 8, { steps: 5 });
      await page.mouse.up();
      await page.keyboard.up('Shift');
    }),
  );
  const selected = await page.evaluate(() => window.keyframeEditor.keySelection.length);
  expect(selected).toBeGreaterThan(9000);

  // 3. Move them one frame (Right arrow on the track: one undo step), then undo.
  const moveMs = await profiled(page, 'dope-move', () =>
    step(page, () => page.keyboard.press('ArrowRight')),
  );
  const label = await page.evaluate(() => window.keyframeEditor.undoLabel);
  expect(label).toBe(`Move ${selected} keys`);
  const undoMs = await profiled(page, 'dope-undo', () =>
    step(page, () => page.keyboard.press('Control+z')),
  );
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).not.toBe(label);

  // 4. Scrolling the rows with the wheel.
  const rows = { x: track.x + track.width / 2, y: track.y + track.height - 20 };
  await page.mouse.move(rows.x, rows.y);
  const scrolls: number[] = [];
  await profiled(page, 'dope-scroll', async () => {
    for (let i = 0; i < SCROLL_STEPS; i++) {
      scrolls.push(await step(page, () => page.mouse.wheel(0, 66)));
    }
  });
  const scroll = stats(scrolls);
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
          '1',
          fmt(boxMs),
          '—',
          '—',
          ...targets.check('dope sheet: box select 10 000 keys', boxMs, 50),
        ],
        [
          `move ${selected} keys, one undo step (keydown → repainted)`,
          '1',
          fmt(moveMs),
          '—',
          '—',
          ...targets.check('dope sheet: move 10 000 keys', moveMs, 100),
        ],
        [
          'undo that move (keydown → repainted)',
          '1',
          fmt(undoMs),
          '—',
          '—',
          ...targets.check('dope sheet: undo the move', undoMs, 100),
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
  console.log(`row headers in the DOM while scrolled: ${rowsAfter}`);
  console.log(targets.summary());
  expect(errors).toEqual([]);
});
