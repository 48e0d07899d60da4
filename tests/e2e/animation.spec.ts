// The Animation panel through the real app: frame box, slider, keyframe list,
// Keyframe it, Play / Stop, Loop, cubic interpolation, fps and end frame.
// In-between poses are checked against evaluateScene run here in Node on the
// same sample file the app opens.

import { expect, type Locator, type Page, test } from '@playwright/test';
import { cloneScene, serializeScene } from '../../src/scene/index.ts';
import {
  animatedNode,
  cubicNode,
  expectTransform,
  field,
  frameBox,
  goToFrame,
  loadSample,
  openApp,
  poseAt,
  readTransform,
  selectNode,
} from './panels-helpers.ts';

const sample = loadSample();

function slider(page: Page): Locator {
  return page.getByRole('slider', { name: 'Frame' });
}

function keyframes(page: Page): Locator {
  return page.getByRole('listbox', { name: 'Keyframes' });
}

function option(page: Page, frame: number): Locator {
  return keyframes(page).getByRole('option', { name: `Frame ${frame}`, exact: true });
}

/** A frame from `near` on with no keyframe within `margin` frames (so its diamond stands alone). */
function freeFrame(near: number, margin = 5): number {
  const keys = allKeyFrames();
  for (let f = near; f < sample.endFrame; f++) {
    if (keys.every((k) => Math.abs(k - f) > margin)) return f;
  }
  throw new Error('no free frame');
}

function allKeyFrames(): number[] {
  const out: number[] = [];
  const visit = (n: typeof sample.root): void => {
    for (const k of n.keys) out.push(k.frame);
    for (const c of n.children) visit(c);
  };
  visit(sample.root);
  return out;
}

/** Amber keyframe-diamond pixels in the slider's summary row around the playhead. */
async function diamondPixelsAtPlayhead(page: Page): Promise<number> {
  return page.evaluate(() => {
    const track = document.querySelector('[role="slider"][aria-label="Frame"]') as HTMLElement;
    const canvas = track.querySelector('canvas') as HTMLCanvasElement;
    const head = track.querySelector('.tl-playhead') as HTMLElement;
    const t = track.getBoundingClientRect();
    const x = head.getBoundingClientRect().left - t.left;
    // The summary row is the first row under the 22 px ruler, 22 px high.
    const y = 22 + 11;
    const dpr = window.devicePixelRatio || 1;
    const ctx = canvas.getContext('2d')!;
    let amber = 0;
    for (const dx of [-4, -3, 3, 4]) {
      const d = ctx.getImageData(Math.round((x + dx) * dpr), Math.round(y * dpr), 1, 1).data;
      if (d[0] > 200 && d[1] > 130 && d[1] < 200 && d[2] < 110) amber++;
    }
    return amber;
  });
}

test('going to in-between frames (frame box, slider drag, arrow keys) shows the interpolated pose', async ({
  page,
}) => {
  const app = await openApp(page);
  const { node, between } = animatedNode(sample);
  await selectNode(page, node.name);

  // The frame box.
  await goToFrame(page, between);
  await expect(frameBox(page)).toHaveValue(String(between));
  await expectTransform(page, poseAt(sample, node.id, between));

  // Dragging on the slider's ruler (the 22 px strip on top; below it are the dope sheet's rows).
  const box = (await slider(page).boundingBox())!;
  const y = box.y + 11;
  await page.mouse.move(box.x + box.width * 0.3, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.4, y, { steps: 4 });
  await page.mouse.move(box.x + box.width * 0.55, y, { steps: 4 });
  await page.mouse.up();
  const dragged = Number(await slider(page).getAttribute('aria-valuenow'));
  expect(dragged).toBeGreaterThan(0);
  expect(dragged).toBeLessThan(sample.endFrame);
  await expect(frameBox(page)).toHaveValue(String(dragged));
  await expectTransform(page, poseAt(sample, node.id, dragged));

  // Arrow keys on the focused slider: one frame per press, PageUp ten.
  await slider(page).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('PageUp');
  await expect(slider(page)).toHaveAttribute('aria-valuenow', String(dragged + 11));
  await expectTransform(page, poseAt(sample, node.id, dragged + 11));
  await page.keyboard.press('Home');
  await expect(frameBox(page)).toHaveValue('0');
  await page.keyboard.press('End');
  await expect(frameBox(page)).toHaveValue(String(sample.endFrame));
  await expect(slider(page)).toHaveAttribute('aria-valuemax', String(sample.endFrame));
  app.expectNoErrors();
});

test('Keyframe it adds a keyframe that the list and the slider show; removing via menu and Delete', async ({
  page,
}) => {
  const app = await openApp(page);
  const frame = freeFrame(50);
  await goToFrame(page, frame);
  await expect(option(page, frame)).toHaveCount(0);
  expect(await diamondPixelsAtPlayhead(page)).toBe(0);

  await page.getByRole('button', { name: 'Keyframe it' }).click();
  await expect(option(page, frame)).toBeVisible();
  await expect(option(page, frame)).toHaveAttribute('aria-selected', 'true');
  await expect.poll(() => diamondPixelsAtPlayhead(page)).toBeGreaterThan(0);

  // Remove it through its context menu.
  await option(page, frame).click({ button: 'right' });
  const menu = page.getByRole('menu');
  await expect(menu).toBeVisible();
  await menu.getByRole('menuitem', { name: 'Remove keyframe' }).click();
  await expect(menu).toHaveCount(0);
  await expect(option(page, frame)).toHaveCount(0);
  await expect.poll(() => diamondPixelsAtPlayhead(page)).toBe(0);

  // Key it again and remove it with Delete on the selected option.
  await page.getByRole('button', { name: 'Keyframe it' }).click();
  await option(page, frame).click();
  await expect(option(page, frame)).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('Delete');
  await expect(option(page, frame)).toHaveCount(0);
  // Clicking an option goes to its frame.
  await option(page, 0).click();
  await expect(frameBox(page)).toHaveValue('0');
  app.expectNoErrors();
});

test('frame 0 cannot be removed: the menu item is disabled and Delete is refused', async ({
  page,
}) => {
  const app = await openApp(page);
  await option(page, 0).click({ button: 'right' });
  const remove = page.getByRole('menu').getByRole('menuitem', { name: 'Remove keyframe' });
  await expect(remove).toHaveAttribute('aria-disabled', 'true');
  // Clicking it anyway does nothing.
  await remove.click({ force: true });
  await expect(option(page, 0)).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.getByRole('menu')).toHaveCount(0);

  await option(page, 0).click();
  await expect(option(page, 0)).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('Delete');
  await page.keyboard.press('Backspace');
  // The core's notice says why; the key stays.
  await expect(
    page.getByRole('status').filter({ hasText: 'Frame 0 cannot be removed' }).first(),
  ).toBeVisible();
  await expect(option(page, 0)).toBeVisible();
  app.expectNoErrors();
});

test('Up/Down in the keyframe list and the transport buttons step through keyframes', async ({
  page,
}) => {
  const app = await openApp(page);
  const frames = [...new Set(allKeyFrames())].sort((a, b) => a - b);
  expect(frames.length, 'the sample has at least three keyframes').toBeGreaterThanOrEqual(3);
  await option(page, 0).click();
  await expect(keyframes(page)).toBeFocused();
  await page.keyboard.press('ArrowDown');
  await expect(frameBox(page)).toHaveValue(String(frames[1]));
  await expect(option(page, frames[1])).toHaveAttribute('aria-selected', 'true');
  await expect(option(page, 0)).toHaveAttribute('aria-selected', 'false');
  await page.keyboard.press('ArrowDown');
  await expect(frameBox(page)).toHaveValue(String(frames[2]));
  await page.keyboard.press('ArrowUp');
  await expect(frameBox(page)).toHaveValue(String(frames[1]));

  await page.getByRole('button', { name: 'Next keyframe' }).click();
  await expect(frameBox(page)).toHaveValue(String(frames[2]));
  await page.getByRole('button', { name: 'Previous keyframe' }).click();
  await expect(frameBox(page)).toHaveValue(String(frames[1]));
  await page.getByRole('button', { name: 'Go to end' }).click();
  await expect(frameBox(page)).toHaveValue(String(sample.endFrame));
  await page.getByRole('button', { name: 'Go to start' }).click();
  await expect(frameBox(page)).toHaveValue('0');
  app.expectNoErrors();
});

test('Play advances the frame, reads Stop while playing, and at the end stops and returns to 0', async ({
  page,
}) => {
  const app = await openApp(page);
  await field(page, 'End frame').fill('60');
  await field(page, 'End frame').press('Enter');
  await expect(slider(page)).toHaveAttribute('aria-valuemax', '60');
  await goToFrame(page, 0);

  await page.getByRole('button', { name: 'Play', exact: true }).click();
  const stop = page.getByRole('button', { name: 'Stop', exact: true });
  await expect(stop).toBeVisible();
  await expect.poll(async () => Number(await frameBox(page).inputValue())).toBeGreaterThan(0);
  // At the end (2 s at 30 fps) it stops, returns to frame 0 as the 2013 modeler did, and reads Play again.
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  await expect(frameBox(page)).toHaveValue('0');
  await expect(stop).toHaveCount(0);
  app.expectNoErrors();
});

test('Loop wraps playback back to the start while still playing; Stop stops it', async ({
  page,
}) => {
  const app = await openApp(page);
  await field(page, 'End frame').fill('12');
  await field(page, 'End frame').press('Enter');
  await page.getByRole('checkbox', { name: 'Loop' }).check();
  await expect(page.getByRole('checkbox', { name: 'Loop' })).toBeChecked();
  await goToFrame(page, 0);
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  const stop = page.getByRole('button', { name: 'Stop', exact: true });

  // Watch the frame box until it goes back down while the button still reads Stop.
  let previous = -1;
  let wrapped = false;
  await expect
    .poll(
      async () => {
        const frame = Number(await frameBox(page).inputValue());
        if (frame < previous && (await stop.count()) === 1) wrapped = true;
        previous = frame;
        return wrapped;
      },
      { intervals: [50] },
    )
    .toBe(true);
  await stop.click();
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  const stoppedAt = await frameBox(page).inputValue();
  await expect(frameBox(page)).toHaveValue(stoppedAt);
  app.expectNoErrors();
});

test('cubic interpolation changes in-between poses but not the poses at keys', async ({ page }) => {
  const app = await openApp(page);
  const { node, keyFrame, between } = cubicNode(sample);
  const cubic = page.getByRole('checkbox', { name: 'Cubic spline interpolation' });
  await expect(cubic).toBeChecked({ checked: sample.interpolation === 'catmull-rom' });
  if (sample.interpolation === 'catmull-rom') await cubic.uncheck();
  await selectNode(page, node.name);

  await goToFrame(page, between);
  await expectTransform(page, poseAt(sample, node.id, between, 'linear'));
  const linearBetween = await readTransform(page);
  await goToFrame(page, keyFrame);
  await expectTransform(page, poseAt(sample, node.id, keyFrame, 'linear'));
  const linearKey = await readTransform(page);

  await cubic.check();
  await expectTransform(page, poseAt(sample, node.id, keyFrame, 'catmull-rom'));
  expect(await readTransform(page)).toEqual(linearKey);
  await goToFrame(page, between);
  await expectTransform(page, poseAt(sample, node.id, between, 'catmull-rom'));
  expect(await readTransform(page)).not.toEqual(linearBetween);

  // And back.
  await cubic.uncheck();
  await expectTransform(page, poseAt(sample, node.id, between, 'linear'));
  app.expectNoErrors();
});

test('fps and end frame settings apply; invalid values are refused', async ({ page }) => {
  const app = await openApp(page);
  const fps = field(page, 'Frames per second');
  const end = field(page, 'End frame');
  await expect(fps).toHaveValue(String(sample.fps));
  await expect(end).toHaveValue(String(sample.endFrame));

  await end.fill('120');
  await end.press('Enter');
  await expect(slider(page)).toHaveAttribute('aria-valuemax', '120');
  // The frame box clamps to the new range.
  await frameBox(page).fill('500');
  await frameBox(page).press('Enter');
  await expect(frameBox(page)).toHaveValue('120');

  await fps.fill('12');
  await fps.press('Enter');
  await expect(fps).toHaveValue('12');
  await goToFrame(page, 24);
  await expect(page.getByText('2.00 s', { exact: true })).toBeVisible();

  // Refused by the core (fps must be > 0) or not a number at all: the field reverts.
  await fps.fill('-5');
  await fps.press('Enter');
  await expect(fps).toHaveValue('12');
  await fps.fill('abc');
  await fps.press('Enter');
  await expect(fps).toHaveValue('12');
  await end.fill('1e');
  await end.press('Tab');
  await expect(end).toHaveValue('120');
  app.expectNoErrors();
});

test('a scene with 1000 keyframes: the list is virtualised but every keyframe is reachable', async ({
  page,
}) => {
  const app = await openApp(page);
  // The sample with a key on every frame 1..1000 of one node.
  const big = cloneScene(sample);
  big.name = 'Thousand keys';
  big.endFrame = 1200;
  const node = big.root.children[big.root.children.length - 1];
  const keyed = new Set(node.keys.map((k) => k.frame));
  for (let f = 1; f <= 1000; f++) {
    if (!keyed.has(f)) node.keys.push({ frame: f, translation: [Math.sin(f / 20), 0, 0] });
  }
  node.keys.sort((a, b) => a.frame - b.frame);
  await page.getByLabel('Open scene file').setInputFiles({
    name: 'thousand.json',
    mimeType: 'application/json',
    buffer: Buffer.from(serializeScene(big)),
  });
  await expect(slider(page)).toHaveAttribute('aria-valuemax', '1200');
  await expect(option(page, 0)).toBeVisible();
  // Only the rows in view (plus a margin) are in the DOM.
  const rendered = await keyframes(page).getByRole('option').count();
  expect(rendered).toBeGreaterThan(3);
  expect(rendered).toBeLessThan(80);

  await option(page, 0).click();
  await page.keyboard.press('End');
  await expect(frameBox(page)).toHaveValue('1000');
  await expect(option(page, 1000)).toBeVisible();
  await expect(option(page, 1000)).toHaveAttribute('aria-selected', 'true');
  await expect(option(page, 1000)).toHaveAttribute('aria-posinset', String(1000 + 1));
  await expect(option(page, 0)).toHaveCount(0);

  // Jumping to any frame renders its option, even far from the scrolled window.
  await goToFrame(page, 500);
  await expect(option(page, 500)).toBeVisible();
  await option(page, 500).click();
  await page.keyboard.press('ArrowDown');
  await expect(frameBox(page)).toHaveValue('501');
  await page.keyboard.press('Delete');
  await expect(option(page, 501)).toHaveCount(0);
  await expect(option(page, 502)).toBeAttached();
  app.expectNoErrors();
});

test('dragging a keyframe diamond on the slider moves that keyframe (one undo step)', async ({
  page,
}) => {
  const app = await openApp(page);
  const frame = freeFrame(100, 12);
  await goToFrame(page, frame);
  await page.getByRole('button', { name: 'Keyframe it' }).click();
  await expect(option(page, frame)).toBeVisible();
  const count = await keyframes(page).getByRole('option').count();

  const track = (await slider(page).boundingBox())!;
  const head = (await page.locator('.tl-playhead').boundingBox())!;
  // The summary row: the first 22 px row under the 22 px ruler.
  const y = track.y + 22 + 11;
  await page.mouse.move(head.x, y);
  await page.mouse.down();
  await page.mouse.move(head.x + 15, y, { steps: 3 });
  await page.mouse.move(head.x + 30, y, { steps: 3 });
  await page.mouse.up();

  await expect(option(page, frame)).toHaveCount(0);
  const moved = Number(await frameBox(page).inputValue());
  expect(moved).toBeGreaterThan(frame);
  await expect(option(page, moved)).toHaveAttribute('aria-selected', 'true');
  await expect(keyframes(page).getByRole('option')).toHaveCount(count);

  await slider(page).focus();
  await page.keyboard.press('Control+z');
  await expect(option(page, frame)).toBeVisible();
  await expect(option(page, moved)).toHaveCount(0);
  app.expectNoErrors();
});
