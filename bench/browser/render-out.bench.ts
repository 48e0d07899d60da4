// `npm run bench:browser`, render out (issue 13): exporting the robot-arm
// sample (open at start) at 1280×720 through File ▸ Export video… as
// MP4 / H.264, and the split of its time between rendering (three.js +
// SwiftShader, waiting for the GPU), reading pixels back and handing frames
// to the encoder (incl. waiting for a full encoder queue). The peer in the
// same run is a PNG-sequence export of the same frames, whose render measures
// are the render-only time (no encoder running beside it). Goal: the video
// export's total ≤ 1.2 × that render-only time, i.e. encoding hidden behind
// rendering. The numbers come from the exporter's User Timing measures
// (src/view/export/frame-loop.ts). Fails only when the app breaks.

import { readFile } from 'node:fs/promises';
import { expect, type Page, test } from '@playwright/test';
import { fmt, formatTable, section, Targets } from './report.ts';

const WIDTH = 1280;
const HEIGHT = 720;
const START = 0;
const END = 59;
const FRAMES = END - START + 1;
const MEASURES = {
  render: 'render-out-render',
  readback: 'render-out-readback',
  consume: 'render-out-consume',
  total: 'render-out-export',
} as const;

interface Split {
  renderMs: number;
  readbackMs: number;
  consumeMs: number;
  totalMs: number;
  frames: number;
}

async function exportThroughDialog(
  page: Page,
  item: string,
  title: string,
  format?: string,
): Promise<number> {
  await page.getByRole('menubar').getByRole('menuitem', { name: 'File', exact: true }).click();
  await page.getByRole('menu').getByRole('menuitem', { name: item, exact: true }).click();
  const dialog = page.getByRole('dialog', { name: title });
  for (const [name, value] of Object.entries({
    'Start frame': START,
    'End frame': END,
    Width: WIDTH,
    Height: HEIGHT,
  })) {
    const field = dialog.getByRole('spinbutton', { name, exact: true });
    await field.fill(String(value));
    await field.press('Tab');
  }
  if (format !== undefined) {
    const select = dialog.getByRole('combobox', { name: 'Format' });
    await expect(select).toHaveAttribute('data-ready', 'true');
    await select.selectOption({ label: format });
  }
  const downloading = page.waitForEvent('download', { timeout: 600_000 });
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const download = await downloading;
  return (await readFile(await download.path())).byteLength;
}

function readSplit(page: Page): Promise<Split> {
  return page.evaluate((names) => {
    const sum = (name: string) =>
      performance.getEntriesByName(name).reduce((s, e) => s + e.duration, 0);
    return {
      renderMs: sum(names.render),
      readbackMs: sum(names.readback),
      consumeMs: sum(names.consume),
      totalMs: sum(names.total),
      frames: performance.getEntriesByName(names.render).length,
    };
  }, MEASURES);
}

test('export the robot arm at 1280×720: video vs render-only', async ({ page }) => {
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') pageErrors.push(m.text());
  });
  await page.goto('/');
  await expect(page.getByRole('img', { name: 'Viewport' })).toBeVisible();

  // A-B-B-A, so warming up (shader compiles, caches) and drifting machine load weigh on both alike.
  const passes: { label: string; split: Split; bytes: number }[] = [];
  for (const kind of ['png', 'video', 'video', 'png'] as const) {
    const bytes =
      kind === 'png'
        ? await exportThroughDialog(page, 'Export PNG sequence…', 'Export PNG sequence')
        : await exportThroughDialog(page, 'Export video…', 'Export video', 'MP4 / H.264');
    const split = await readSplit(page);
    expect(split.frames).toBe(FRAMES);
    passes.push({
      label: kind === 'png' ? 'PNG sequence (render-only peer)' : 'MP4 / H.264',
      split,
      bytes,
    });
  }
  expect(pageErrors).toEqual([]);

  section(`Render out: robot arm, frames ${START}–${END} (${FRAMES}) at ${WIDTH}×${HEIGHT}`);
  const perFrame = (ms: number) => fmt(ms / FRAMES);
  console.log(
    formatTable(
      [
        'export',
        'total ms',
        'fps',
        'render ms/f',
        'read-back ms/f',
        'hand-off ms/f',
        'rest ms',
        'file',
      ],
      passes.map(({ label, split: s, bytes }) => [
        label,
        fmt(s.totalMs),
        fmt((FRAMES * 1000) / s.totalMs),
        perFrame(s.renderMs),
        perFrame(s.readbackMs),
        perFrame(s.consumeMs),
        fmt(s.totalMs - s.renderMs - s.readbackMs - s.consumeMs),
        `${fmt(bytes / 1e6)} MB`,
      ]),
    ),
  );
  const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;
  const renderOnlyMs = mean(
    passes.filter((p) => p.label.startsWith('PNG')).map((p) => p.split.renderMs),
  );
  const videos = passes.filter((p) => !p.label.startsWith('PNG')).map((p) => p.split);
  const videoTotalMs = mean(videos.map((v) => v.totalMs));
  const ratio = videoTotalMs / renderOnlyMs;
  console.log(
    `\nMP4 / H.264 export: ${fmt((FRAMES * 1000) / videoTotalMs)} fps; total ${fmt(videoTotalMs)} ms = ` +
      `render ${fmt(mean(videos.map((v) => v.renderMs)))} + read-back ${fmt(mean(videos.map((v) => v.readbackMs)))} + ` +
      `encoder hand-off ${fmt(mean(videos.map((v) => v.consumeMs)))} + set-up / flush / mux ` +
      `${fmt(mean(videos.map((v) => v.totalMs - v.renderMs - v.readbackMs - v.consumeMs)))} ms; ` +
      `render-only (PNG passes' render time) ${fmt(renderOnlyMs)} ms`,
  );
  const targets = new Targets();
  targets.check('MP4 / H.264 export total ÷ render-only', ratio, 1.2, '');
  console.log(`\n${targets.summary()}`);
});
