// The 2013 look (issue 14 §1): the scene's Lighting setting, View ▸ Four
// views, and File ▸ Export as CS 4621 scene — through the UI by accessible
// names. The comparison with the 2013 reference renders is in
// classic-reference.spec.ts.

import { readFileSync } from 'node:fs';
import type { Locator, Page } from '@playwright/test';
import {
  addNode,
  createLight,
  createMesh,
  createScene,
  importLegacyScene,
  ROOT_ID,
} from '../../src/scene/index.ts';
import { expect, menu, openApp, openScene, openText, test, treeItem } from './app.ts';
import { PICTURE_ONLY, region, viewCheck } from './classic-helpers.ts';
import { colourStats } from './colour-stats.ts';

const VIEW_NAMES = ['Top view', 'Front view', 'Right view', 'Perspective view'];

function viewport(page: Page): Locator {
  return page.locator('.kf-viewport');
}

/** Share of the viewport's pixels that are not pure black (the Classic background). */
async function nonBlackShare(page: Page): Promise<number> {
  return (await colourStats(page, await viewport(page).screenshot())).coverage;
}

/** A box of edge 2 at the origin with a light: easy to hit in every default view. */
function boxScene() {
  const scene = createScene({ name: 'Box scene' });
  addNode(scene, ROOT_ID, createMesh(scene, 'box', 'Box'));
  const scale = scene.root.children[0].keys[0];
  scale.scale = [2, 2, 2];
  const lamp = createLight(scene, 'point', 'Lamp');
  lamp.keys[0].translation = [3, 4, 5];
  addNode(scene, ROOT_ID, lamp);
  return scene;
}

test('Lighting switches Physical ⇄ Classic as one undo step, is saved, and Classic draws on black', async ({
  page,
}) => {
  await openApp(page);
  const lighting = page.getByRole('combobox', { name: 'Lighting' });
  await expect(lighting).toHaveValue('physical');
  // Physical: the grey-blue background everywhere, no pure black.
  expect(await nonBlackShare(page)).toBeGreaterThan(0.95);

  await lighting.selectOption('classic');
  await expect(lighting).toHaveValue('classic');
  await expect.poll(() => nonBlackShare(page)).toBeLessThan(0.8);
  await menu(page, 'Edit');
  await expect(page.getByRole('menuitem', { name: 'Undo Set lighting to Classic' })).toBeVisible();
  await page.keyboard.press('Escape');

  // Saved with the scene…
  const downloading = page.waitForEvent('download');
  await menu(page, 'File', 'Save');
  const saved = readFileSync(await (await downloading).path(), 'utf8');
  expect(JSON.parse(saved).lighting).toBe('classic');

  // …and one undo step back to Physical.
  await viewport(page)
    .getByRole('img', { name: 'Viewport' })
    .click({ position: { x: 5, y: 300 } });
  await page.keyboard.press('Control+z');
  await expect(lighting).toHaveValue('physical');
  await expect.poll(() => nonBlackShare(page)).toBeGreaterThan(0.95);
});

test('a file of the original modeler opens in Classic lighting', async ({ page }) => {
  await openApp(page);
  await openText(page, 'room.txt', 'name: Root\ntype: SceneNode\nchildren: []\n');
  await expect(page.getByRole('combobox', { name: 'Lighting' })).toHaveValue('classic');
});

test('Four views: four labelled regions with their own cameras; orbit, zoom, pick, active outline; Ctrl+Alt+Q back', async ({
  page,
}) => {
  await openApp(page);
  await openScene(page, boxScene());
  for (const name of VIEW_NAMES) await expect(region(page, name)).toHaveCount(0);

  await viewCheck(page, 'Four views');
  for (const name of VIEW_NAMES) await expect(region(page, name)).toBeVisible();
  await menu(page, 'View');
  await expect(page.getByRole('menuitemcheckbox', { name: 'Four views' })).toHaveAttribute(
    'aria-checked',
    'true',
  );
  await page.keyboard.press('Escape');
  await expect(region(page, 'Perspective view')).toHaveAttribute('aria-current', 'true');

  // The four regions tile the viewport.
  const whole = (await viewport(page).boundingBox())!;
  const boxes = await Promise.all(
    VIEW_NAMES.map(async (n) => (await region(page, n).boundingBox())!),
  );
  const area = boxes.reduce((sum, b) => sum + b.width * b.height, 0);
  expect(area / (whole.width * whole.height)).toBeCloseTo(1, 2);
  expect(boxes[0].x).toBeCloseTo(whole.x, 0);
  expect(boxes[3].x + boxes[3].width).toBeCloseTo(whole.x + whole.width, 0);

  const picture = (name: string) => region(page, name).screenshot({ style: PICTURE_ONLY });
  const before = await Promise.all(VIEW_NAMES.map(picture));

  // Orbit the Top view: it becomes the active one and only its picture changes.
  const top = boxes[0];
  await page.mouse.move(top.x + top.width * 0.3, top.y + top.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(top.x + top.width * 0.5, top.y + top.height * 0.7, { steps: 8 });
  await page.mouse.up();
  await expect(region(page, 'Top view')).toHaveAttribute('aria-current', 'true');
  await expect(region(page, 'Perspective view')).not.toHaveAttribute('aria-current', 'true');
  await expect.poll(async () => (await picture('Top view')).equals(before[0])).toBe(false);
  expect((await picture('Front view')).equals(before[1])).toBe(true);
  expect((await picture('Perspective view')).equals(before[3])).toBe(true);

  // Zoom the Front view with the wheel: the box grows there.
  const front = boxes[1];
  const frontBefore = await colourStats(page, before[1], { background: [0x1b, 0x1e, 0x25] });
  await page.mouse.move(front.x + front.width / 2, front.y + front.height / 2);
  await page.mouse.wheel(0, -400);
  await expect
    .poll(
      async () =>
        (await colourStats(page, await picture('Front view'), { background: [0x1b, 0x1e, 0x25] }))
          .coverage,
    )
    .toBeGreaterThan(frontBefore.coverage * 1.3);
  expect((await picture('Right view')).equals(before[2])).toBe(true);

  // A click (no drag) in the Right view picks the box seen there and makes it active.
  const right = boxes[2];
  await page.mouse.click(right.x + right.width / 2, right.y + right.height / 2);
  await expect(treeItem(page, 'Box')).toHaveAttribute('aria-selected', 'true');
  await expect(region(page, 'Right view')).toHaveAttribute('aria-current', 'true');

  // Ctrl+Alt+Q: back to the one free view.
  await page.keyboard.press('Control+Alt+q');
  for (const name of VIEW_NAMES) await expect(region(page, name)).toHaveCount(0);
  await expect(viewport(page).getByRole('img', { name: 'Viewport' })).toBeVisible();
  await page.keyboard.press('Control+Alt+q');
  await expect(region(page, 'Top view')).toBeVisible();
});

test('File ▸ Export as CS 4621 scene (.txt)… downloads a modeler file and lists what it dropped', async ({
  page,
}) => {
  await openApp(page);
  const scene = boxScene();
  addNode(scene, ROOT_ID, createMesh(scene, 'cone', 'Spike'));
  await openScene(page, scene);
  const downloading = page.waitForEvent('download');
  await menu(page, 'File', 'Export as CS 4621 scene (.txt)…');
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('Box scene.txt');
  const text = readFileSync(await download.path(), 'utf8');
  const back = importLegacyScene(text, { onWarning: () => {} });
  expect(back.root.children.map((n) => n.name)).toEqual(['Box', 'Lamp', 'Spike']);
  await expect(page.getByText(/a cone has no counterpart.*"Spike"/)).toBeVisible();
});
