// Render out (issue 13), checked through the menus and the export dialog:
// videos read back with mediabunny's demuxer and decoded in the page, PNG
// sequences unzipped with fflate, cancel, and refused settings. Small sizes
// (320×180, 30 frames): the browser renders on the CPU here.

import { unzipSync } from 'fflate';
import { expect, openApp, test, treeItem } from './app.ts';
import { goToFrame } from './panels-helpers.ts';
import {
  demux,
  exportAndDownload,
  exportStill,
  numberField,
  offeredFormats,
  openExport,
  pngSize,
  psnrAgainstPngs,
  samePixels,
  setFields,
} from './render-out-helpers.ts';

const WIDTH = 320;
const HEIGHT = 180;
/** The robot-arm sample (opened at start) runs at 30 fps. */
const FPS = 30;

// This Chromium has software H.264, VP9 and AV1 encoders: all three must be offered.
const FORMATS = [
  { label: 'MP4 / H.264', codec: 'avc', extension: 'mp4' },
  { label: 'WebM / VP9', codec: 'vp9', extension: 'webm' },
  { label: 'WebM / AV1', codec: 'av1', extension: 'webm' },
] as const;

test.describe.configure({ timeout: 300_000 });

test('the dialog offers the formats the browser can encode, with the scene’s range and rate', async ({
  page,
}) => {
  await openApp(page);
  const dialog = await openExport(page, 'video');
  await setFields(dialog, { Width: WIDTH, Height: HEIGHT });
  const offered = await offeredFormats(dialog);
  const supported = await page.evaluate(async () => {
    const answers = await Promise.all(
      ['avc1.42e01e', 'vp09.00.10.08', 'av01.0.00M.08'].map(async (codec) => {
        const { supported } = await VideoEncoder.isConfigSupported({
          codec,
          width: 320,
          height: 180,
        });
        return supported === true;
      }),
    );
    return answers;
  });
  expect(offered).toEqual(FORMATS.filter((_, i) => supported[i]).map((f) => f.label));
  expect(offered).toEqual(FORMATS.map((f) => f.label));
  await expect(numberField(dialog, 'Start frame')).toHaveValue('0');
  await expect(numberField(dialog, 'End frame')).toHaveValue('240');
  await expect(numberField(dialog, 'Frame rate')).toHaveValue(String(FPS));
  await expect(dialog.getByRole('button', { name: 'Cancel' })).toBeVisible();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
});

for (const format of FORMATS) {
  test(`${format.label}: frames 0–29 read back frame-exact and match offscreen renders`, async ({
    page,
  }) => {
    await openApp(page);
    // The references: frames 0 and 15 rendered offscreen (File ▸ Export frame as PNG).
    const still0 = await exportStill(page, WIDTH, HEIGHT);
    await goToFrame(page, 15);
    const still15 = await exportStill(page, WIDTH, HEIGHT);
    await goToFrame(page, 0);

    const dialog = await openExport(page, 'video');
    await setFields(dialog, { 'Start frame': 0, 'End frame': 29, Width: WIDTH, Height: HEIGHT });
    expect(await offeredFormats(dialog)).toContain(format.label);
    await dialog.getByRole('combobox', { name: 'Format' }).selectOption({ label: format.label });
    await dialog.getByRole('combobox', { name: 'Quality' }).selectOption({ label: 'High' });
    const file = await exportAndDownload(page, dialog);
    expect(file.name).toBe(`Robot arm.${format.extension}`);

    const video = await demux(file.bytes);
    expect(video.codec).toBe(format.codec);
    expect([video.width, video.height]).toEqual([WIDTH, HEIGHT]);
    expect(video.packets).toHaveLength(30);
    expect(Math.abs(video.durationSec - 30 / FPS)).toBeLessThanOrEqual(0.001);
    const psnr = await psnrAgainstPngs(page, video, FPS, { 0: still0, 15: still15 });
    test.info().annotations.push({
      type: 'PSNR',
      description: `${format.label}: frame 0 ${psnr[0].toFixed(1)} dB, frame 15 ${psnr[15].toFixed(1)} dB, ${file.bytes.byteLength} bytes`,
    });
    expect(psnr[0]).toBeGreaterThanOrEqual(30);
    expect(psnr[15]).toBeGreaterThanOrEqual(30);
    // Frame-exact: frame 15 is not frame 0 (the arm moves), so matching both means the right frames.
    const [crossed] = Object.values(await psnrAgainstPngs(page, video, FPS, { 15: still0 }));
    expect(crossed).toBeLessThan(psnr[15]);
  });
}

test('PNG sequence: a zip of exactly the frames asked, each a PNG of the size; frame 15 equals a direct render', async ({
  page,
}) => {
  await openApp(page);
  await goToFrame(page, 15);
  const still15 = await exportStill(page, WIDTH, HEIGHT);

  const dialog = await openExport(page, 'png-sequence');
  await setFields(dialog, { 'Start frame': 12, 'End frame': 17, Width: WIDTH, Height: HEIGHT });
  const file = await exportAndDownload(page, dialog);
  expect(file.name).toBe('Robot arm-png.zip');
  const entries = unzipSync(new Uint8Array(file.bytes));
  const names = Object.keys(entries).sort();
  expect(names).toEqual(
    [12, 13, 14, 15, 16, 17].map((f) => `Robot arm_${String(f).padStart(4, '0')}.png`),
  );
  for (const name of names)
    expect(pngSize(entries[name])).toEqual({ width: WIDTH, height: HEIGHT });
  expect(await samePixels(page, entries['Robot arm_0015.png'], still15)).toEqual({
    equal: true,
    differing: 0,
  });
  expect((await samePixels(page, entries['Robot arm_0012.png'], still15)).equal).toBe(false);
});

test('Cancel mid-export: nothing downloaded, no error, edits wait meanwhile, the next export works', async ({
  page,
}) => {
  await openApp(page);
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  // A long animation (6001 frames, minutes to export here), so Cancel surely comes mid-export.
  const sceneEnd = page.getByRole('spinbutton', { name: 'End frame', exact: true });
  await sceneEnd.fill('6000');
  await sceneEnd.press('Enter');
  const dialog = await openExport(page, 'video');
  await setFields(dialog, { 'Start frame': 0, 'End frame': 6000, Width: WIDTH, Height: HEIGHT });
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const bar = dialog.getByRole('progressbar');
  await expect(bar).toBeVisible();
  // A compact panel while it runs: the settings make way for the progress.
  await expect(numberField(dialog, 'Width')).toBeHidden();
  await expect(dialog.getByRole('button', { name: 'Export', exact: true })).toBeHidden();
  await expect(dialog.getByText(/document edits wait until the export ends/)).toBeVisible();
  await expect(
    dialog.getByText(
      /^\d+ \/ 6001 frames · \d+:\d\d elapsed · (about \d+:\d\d left|estimating time left)$/,
    ),
  ).toBeVisible();
  await expect
    .poll(async () => Number(await bar.getAttribute('value')), { timeout: 60_000 })
    .toBeGreaterThanOrEqual(3);

  // The editor stays usable for viewing; an edit is refused with a notice while it runs.
  await treeItem(page, 'Ground').click();
  await page.keyboard.press('Delete');
  await expect(
    page.getByText(/Exporting video: document edits wait until it ends/).first(),
  ).toBeVisible();

  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
  expect(downloads).toEqual([]);

  // Edits go through again, and a second export runs to the end.
  await expect(treeItem(page, 'Ground')).toBeVisible();
  const again = await openExport(page, 'video');
  await setFields(again, { 'Start frame': 0, 'End frame': 4, Width: WIDTH, Height: HEIGHT });
  const file = await exportAndDownload(page, again);
  expect((await demux(file.bytes)).packets).toHaveLength(5);
  expect(downloads).toEqual([file.name]);
});

test('bad settings are refused next to their field, and nothing is exported', async ({ page }) => {
  await openApp(page);
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  const dialog = await openExport(page, 'video');
  const exportButton = dialog.getByRole('button', { name: 'Export', exact: true });
  const cases: [Record<string, number>, string, RegExp][] = [
    [
      { 'Start frame': 20, 'End frame': 10, Width: WIDTH, Height: HEIGHT },
      'End frame',
      /not be before the start frame \(20\)/,
    ],
    [{ 'Start frame': 0, 'End frame': 241 }, 'End frame', /The scene ends at frame 240/],
    [{ 'End frame': 29, Width: 0 }, 'Width', /at least 2/],
    [{ Width: 321 }, 'Width', /must be even/],
    [{ Width: WIDTH, Height: 181 }, 'Height', /must be even/],
    [{ Width: 100_000, Height: HEIGHT }, 'Width', /over this browser's limit/],
  ];
  for (const [values, field, message] of cases) {
    await setFields(dialog, values);
    await exportButton.click();
    await expect(numberField(dialog, field)).toHaveAttribute('aria-invalid', 'true');
    await expect(numberField(dialog, field)).toHaveAccessibleDescription(message);
    await expect(dialog).toBeVisible();
  }
  // Within what WebGL draws but over what the encoder takes (H.264's largest level is 139 264 macroblocks).
  await setFields(dialog, { Width: 8000, Height: 8000 });
  const limit = await page.evaluate(() => {
    const gl = new OffscreenCanvas(1, 1).getContext('webgl2')!;
    return Math.min(
      gl.getParameter(gl.MAX_RENDERBUFFER_SIZE),
      ...gl.getParameter(gl.MAX_VIEWPORT_DIMS),
    );
  });
  expect(limit).toBeGreaterThanOrEqual(8000);
  await exportButton.click();
  await expect(numberField(dialog, 'Width')).toHaveAccessibleDescription(
    /over the encoder's limit/,
  );
  await expect(dialog).toBeVisible();
  expect(downloads).toEqual([]);
});

test('without WebCodecs the video dialog says so and offers the PNG sequence', async ({ page }) => {
  await page.addInitScript(() => {
    delete (globalThis as { VideoEncoder?: unknown }).VideoEncoder;
  });
  await openApp(page);
  const dialog = await openExport(page, 'video');
  await expect(
    dialog.getByText(/cannot encode video: it has no WebCodecs video encoder/),
  ).toBeVisible();
  await expect(dialog.getByRole('button', { name: 'Export', exact: true })).toBeHidden();
  await dialog.getByRole('button', { name: 'Export PNG sequence…' }).click();
  const sequence = page.getByRole('dialog', { name: 'Export PNG sequence' });
  await setFields(sequence, { 'Start frame': 0, 'End frame': 2, Width: 64, Height: 36 });
  const file = await exportAndDownload(page, sequence);
  expect(Object.keys(unzipSync(new Uint8Array(file.bytes)))).toHaveLength(3);
});
