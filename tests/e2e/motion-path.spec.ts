// View ▸ Motion path and View ▸ Onion skin, through the menu's accessible
// names and the real mouse. The key handles' screen positions come from the
// viewport element's `data-motion-path-keys` (a read-only JSON list of
// { frame, x, y } in CSS px from the viewport's top-left corner, see
// src/view/motion-path.ts); values are checked in the inspector.

import type { Locator, Page } from '@playwright/test';
import {
  addNode,
  createGroup,
  createMesh,
  createScene,
  ROOT_ID,
  type Scene,
} from '../../src/scene/index.ts';
import { expect, menu, openApp, openScene, test, treeItem } from './app.ts';
import { viewCheck } from './classic-helpers.ts';

/** Pivot (turned 90° about Y) ▸ Ball, keyed at 0, 12, 28 and 40 (Catmull-Rom); a floor. */
function pathScene(): Scene {
  const scene = createScene({ name: 'Path', endFrame: 40, interpolation: 'catmull-rom' });
  const pivot = createGroup(scene, 'Pivot');
  pivot.keys[0].rotation = [0, 90, 0];
  addNode(scene, ROOT_ID, pivot);
  const ball = createMesh(scene, 'sphere', 'Ball');
  ball.keys[0].translation = [-1.5, 0.3, 1];
  ball.keys[0].scale = [0.4, 0.4, 0.4];
  ball.keys.push({ frame: 12, translation: [-0.5, 1.6, -1] });
  ball.keys.push({ frame: 28, translation: [0.8, 1.2, 1.2] });
  ball.keys.push({ frame: 40, translation: [1.6, 0.3, -0.8] });
  addNode(scene, pivot.id, ball);
  // A flat box, not a plane: "frame all" then takes it in, and so the whole path.
  const floor = createMesh(scene, 'box', 'Floor');
  floor.keys[0].translation = [0, -0.05, 0];
  floor.keys[0].scale = [4, 0.1, 4];
  addNode(scene, ROOT_ID, floor);
  return scene;
}

interface Handle {
  frame: number;
  x: number;
  y: number;
}

function viewport(page: Page): Locator {
  return page.getByRole('img', { name: 'Viewport' });
}

function field(page: Page, name: string): Locator {
  return page.getByRole('complementary', { name: 'Inspector' }).getByLabel(name, { exact: true });
}

/** The key handles as the viewport publishes them, in page coordinates. */
async function handles(page: Page): Promise<Handle[]> {
  const element = viewport(page).locator('..');
  await expect(element).toHaveAttribute('data-motion-path-keys', /frame/);
  const list = JSON.parse((await element.getAttribute('data-motion-path-keys'))!) as Handle[];
  const box = (await viewport(page).boundingBox())!;
  return list.map((h) => ({ frame: h.frame, x: box.x + h.x, y: box.y + h.y }));
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  const box = page.getByLabel('Current frame', { exact: true });
  await box.fill(String(frame));
  await box.press('Enter');
  await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute(
    'aria-valuenow',
    String(frame),
  );
}

async function translation(page: Page): Promise<number[]> {
  const names = ['Translation X', 'Translation Y', 'Translation Z'];
  return Promise.all(names.map(async (n) => Number(await field(page, n).inputValue())));
}

async function checked(page: Page, name: string): Promise<string | null> {
  await menu(page, 'View');
  const value = await page
    .getByRole('menu')
    .getByRole('menuitemcheckbox', { name, exact: true })
    .getAttribute('aria-checked');
  await page.keyboard.press('Escape');
  return value;
}

/** Opens View ▸ Motion path range. */
async function rangeMenu(page: Page): Promise<void> {
  await menu(page, 'View');
  await page.getByRole('menuitem', { name: 'Motion path range', exact: true }).click();
}

async function setUp(page: Page): Promise<void> {
  await openApp(page);
  await openScene(page, pathScene());
  await treeItem(page, 'Ball').click();
  await expect(field(page, 'Name')).toHaveValue('Ball');
}

test('drag a motion-path key handle: the key moves in its parent space, one undo step', async ({
  page,
}) => {
  await setUp(page);
  expect(await checked(page, 'Motion path')).toBe('false');
  await expect(viewport(page).locator('..')).not.toHaveAttribute('data-motion-path-keys');

  await viewCheck(page, 'Motion path');
  expect(await checked(page, 'Motion path')).toBe('true');
  const before = await handles(page);
  expect(before.map((h) => h.frame)).toEqual([0, 12, 28, 40]);

  await goToFrame(page, 12);
  const original = await translation(page);
  expect(original).toEqual([-0.5, 1.6, -1]);
  await goToFrame(page, 0);

  // Drag the frame-12 handle (not the current frame) 80 px right and 50 px up.
  const key = before.find((h) => h.frame === 12)!;
  await page.mouse.move(key.x, key.y);
  await page.mouse.down();
  await page.mouse.move(key.x + 40, key.y - 25, { steps: 5 });
  // Live: the handle follows while the button is still down.
  await expect
    .poll(async () => (await handles(page)).find((h) => h.frame === 12)!.x)
    .toBeGreaterThan(key.x + 30);
  await page.mouse.move(key.x + 80, key.y - 50, { steps: 5 });
  await page.mouse.up();

  // The handle ends where it was dropped: the world point went into the (rotated) parent's space correctly.
  const after = (await handles(page)).find((h) => h.frame === 12)!;
  expect(Math.abs(after.x - (key.x + 80))).toBeLessThan(1.5);
  expect(Math.abs(after.y - (key.y - 50))).toBeLessThan(1.5);
  // The other keys stayed.
  const others = (await handles(page)).filter((h) => h.frame !== 12);
  expect(others).toEqual(before.filter((h) => h.frame !== 12));

  await goToFrame(page, 12);
  const moved = await translation(page);
  expect(moved).not.toEqual(original);

  // One undo step brings the key back exactly.
  await viewport(page).focus();
  await page.keyboard.press('Control+z');
  await expect(field(page, 'Translation X')).toHaveValue('-0.500');
  expect(await translation(page)).toEqual(original);
  expect((await handles(page)).find((h) => h.frame === 12)).toEqual(key);
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => translation(page)).toEqual(moved);
});

test('View ▸ Motion path range: ±10 frames draws fewer key handles around the playhead', async ({
  page,
}) => {
  await setUp(page);
  await viewCheck(page, 'Motion path');
  expect((await handles(page)).map((h) => h.frame)).toEqual([0, 12, 28, 40]);
  await goToFrame(page, 20);
  await rangeMenu(page);
  await page.getByRole('menuitemcheckbox', { name: '±10 frames' }).click();
  await expect.poll(async () => (await handles(page)).map((h) => h.frame)).toEqual([12, 28]);
  await rangeMenu(page);
  await expect(page.getByRole('menuitemcheckbox', { name: '±10 frames' })).toHaveAttribute(
    'aria-checked',
    'true',
  );
  await page.getByRole('menuitemcheckbox', { name: 'Whole timeline' }).click();
  await expect.poll(async () => (await handles(page)).map((h) => h.frame)).toEqual([0, 12, 28, 40]);
});

test('Escape during a handle drag puts the key back and records nothing', async ({ page }) => {
  await setUp(page);
  await viewCheck(page, 'Motion path');
  const key = (await handles(page)).find((h) => h.frame === 40)!;
  await page.mouse.move(key.x, key.y);
  await page.mouse.down();
  await page.mouse.move(key.x - 60, key.y + 30, { steps: 5 });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect((await handles(page)).find((h) => h.frame === 40)).toEqual(key);
  await menu(page, 'Edit');
  // The last step is still opening the file.
  await expect(
    page.getByRole('menu').getByRole('menuitem', { name: 'Undo Open Path.json' }),
  ).toBeVisible();
  await page.keyboard.press('Escape');
});

test('onion skin: on shows ghosts of the selection at its neighbouring keys, off removes them; not pickable', async ({
  page,
}) => {
  await setUp(page);
  await goToFrame(page, 6);
  // Where the frame-0 ghost will be drawn: the motion path's frame-0 handle.
  await viewCheck(page, 'Motion path');
  const ghostAt = (await handles(page)).find((h) => h.frame === 0)!;
  await viewCheck(page, 'Motion path');
  await viewport(page).hover({ position: { x: 5, y: 5 } });
  const plain = await viewport(page).screenshot();

  expect(await checked(page, 'Onion skin')).toBe('false');
  await viewCheck(page, 'Onion skin');
  expect(await checked(page, 'Onion skin')).toBe('true');
  await viewport(page).hover({ position: { x: 5, y: 5 } });
  await expect.poll(async () => (await viewport(page).screenshot()).equals(plain)).toBe(false);

  // Clicking a ghost clicks through it: nothing there to select, so the selection clears.
  await page.mouse.click(ghostAt.x, ghostAt.y);
  await expect(treeItem(page, 'Ball')).toHaveAttribute('aria-selected', 'false');
  await treeItem(page, 'Ball').click();

  await viewCheck(page, 'Onion skin');
  await viewport(page).hover({ position: { x: 5, y: 5 } });
  await expect.poll(async () => (await viewport(page).screenshot()).equals(plain)).toBe(true);
});

test('the motion path picture', async ({ page }) => {
  await setUp(page);
  await goToFrame(page, 20);
  await viewCheck(page, 'Motion path');
  await handles(page);
  await viewport(page).hover({ position: { x: 5, y: 5 } });
  await expect(viewport(page)).toHaveScreenshot('motion-path.png');
});
