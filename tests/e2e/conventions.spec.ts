// Keyboard and mouse conventions (issue 14 §2) and the small things of §4:
// Blender's keys for keyframes and the start / end, Escape to deselect, the
// shortcut list generated from the action table, playback that returns to 0,
// duplicate names, the window title and the playhead's frame badge.
import type { Page } from '@playwright/test';
import { keyNode, serializeScene } from '../../src/scene/index.ts';
import {
  expect,
  menu,
  openApp,
  openScene,
  openText,
  test,
  testScene,
  tree,
  treeItem,
} from './app.ts';

const KEYS = [0, 10, 30];
const END = 60;

/** The test scene with the Crate keyed at KEYS and END frames. */
function keyedScene() {
  const scene = testScene();
  scene.endFrame = END;
  const crate = scene.root.children.find((n) => n.name === 'Crate')!;
  for (const frame of KEYS.slice(1)) keyNode(crate, frame, { translation: [frame / 10, 0.5, 0] });
  return scene;
}

const slider = (page: Page) => page.getByRole('slider', { name: 'Frame' });
const viewport = (page: Page) => page.getByRole('img', { name: 'Viewport' });

async function expectFrame(page: Page, frame: number): Promise<void> {
  await expect(slider(page)).toHaveAttribute('aria-valuenow', String(frame));
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('↑ next and ↓ previous keyframe, in the viewport and in the timeline', async ({ page }) => {
  await openScene(page, keyedScene());
  await viewport(page).focus();
  await page.keyboard.press('ArrowUp');
  await expectFrame(page, 10);
  await page.keyboard.press('ArrowUp');
  await expectFrame(page, 30);
  await page.keyboard.press('ArrowUp'); // no key after 30: stays
  await expectFrame(page, 30);
  await page.keyboard.press('ArrowDown');
  await expectFrame(page, 10);

  await slider(page).focus();
  await page.keyboard.press('ArrowUp');
  await expectFrame(page, 30);
  await page.keyboard.press('ArrowDown');
  await expectFrame(page, 10);
  await page.keyboard.press('ArrowDown');
  await expectFrame(page, 0);
  // The transport buttons' tooltips say the same keys.
  await expect(page.getByRole('button', { name: 'Next keyframe' })).toHaveAttribute(
    'title',
    'Next keyframe (↑)',
  );
  await expect(page.getByRole('button', { name: 'Previous keyframe' })).toHaveAttribute(
    'title',
    'Previous keyframe (↓)',
  );
});

test('Shift+←/→ go to the start / end; Home / End in the timeline too', async ({ page }) => {
  await openScene(page, keyedScene());
  await viewport(page).focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowRight');
  await expectFrame(page, END);
  await page.keyboard.press('Shift+ArrowLeft');
  await expectFrame(page, 0);

  await slider(page).focus();
  await page.keyboard.press('End');
  await expectFrame(page, END);
  await page.keyboard.press('Home');
  await expectFrame(page, 0);
  await page.keyboard.press('Shift+ArrowRight');
  await expectFrame(page, END);
  await page.keyboard.press('Shift+ArrowLeft');
  await expectFrame(page, 0);
});

test('Home in the viewport frames all (the frame stays)', async ({ page }) => {
  await openScene(page, keyedScene());
  await viewport(page).focus();
  await page.keyboard.press('ArrowUp');
  await expectFrame(page, 10);
  const before = await viewport(page).screenshot();
  // Zoom in, then Home frames the whole scene again; the current frame is untouched.
  const box = (await viewport(page).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 5; i++) await page.mouse.wheel(0, -400);
  await expect.poll(async () => (await viewport(page).screenshot()).equals(before)).toBe(false);
  await viewport(page).focus();
  await page.keyboard.press('Home');
  await expectFrame(page, 10);
});

test('Escape clears the selection in the outliner and in the viewport', async ({ page }) => {
  await openScene(page, keyedScene());
  await treeItem(page, 'Crate').click();
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('Escape');
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-selected', 'false');
  await expect(
    page.getByRole('complementary', { name: 'Inspector' }).getByText('Select a node'),
  ).toBeVisible();

  await treeItem(page, 'Crate').click();
  await viewport(page).focus();
  await page.keyboard.press('Escape');
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-selected', 'false');
});

test('Help ▸ Keyboard shortcuts and ? list every shortcut the menus show, and the others', async ({
  page,
}) => {
  // Every menu item with a shortcut (aria-keyshortcuts), read from the menus themselves.
  const fromMenus: string[] = [];
  for (const top of ['File', 'Edit', 'View']) {
    await menu(page, top);
    const items = page.getByRole('menu').getByRole('menuitem');
    for (const item of await items.all()) {
      if ((await item.getAttribute('aria-keyshortcuts')) !== null) {
        const label = (await item.getAttribute('aria-label')) ?? (await item.innerText());
        fromMenus.push(label.split('\n')[0].trim());
      }
    }
    await page.keyboard.press('Escape');
  }
  expect(fromMenus.length).toBeGreaterThan(5);

  await menu(page, 'Help', 'Keyboard shortcuts');
  const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(dialog).toBeVisible();
  for (const label of fromMenus) {
    // Undo / Redo carry the last command in the menu ("Undo Move Box"); the list names them plainly.
    const plain = label.replace(/^(Undo|Redo) .*/, '$1');
    await expect(dialog.getByRole('rowheader', { name: plain, exact: true })).toBeVisible();
  }
  const row = (name: string) => dialog.getByRole('row', { name: new RegExp(`^${name}`) });
  await expect(row('Next keyframe')).toContainText('↑');
  await expect(row('Previous keyframe')).toContainText('↓');
  await expect(row('Go to start')).toContainText('Shift+←');
  await expect(row('Go to end')).toContainText('Shift+→');
  await expect(row('Clear the selection')).toContainText('Esc');
  await expect(row('Play / pause')).toContainText('Space');
  await expect(row('Keyboard shortcuts')).toContainText('?');
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toHaveCount(0);

  await viewport(page).focus();
  await page.keyboard.press('Shift+Slash'); // "?" on a US layout
  await expect(dialog).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toHaveCount(0);
});

test('at the end frame without Loop, playback stops and returns to frame 0', async ({ page }) => {
  await openScene(page, keyedScene()); // 60 frames at 30 fps: two seconds
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await expect
    .poll(async () => Number(await slider(page).getAttribute('aria-valuenow')))
    .toBeGreaterThan(0);
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  await expectFrame(page, 0);
  await expect(page.getByRole('button', { name: 'Stop', exact: true })).toHaveCount(0);
});

test('Duplicate names the copy like Blender, unique among its siblings', async ({ page }) => {
  await openScene(page, keyedScene());
  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Control+d');
  await expect(treeItem(page, 'Crate.001')).toHaveAttribute('aria-selected', 'true');
  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Control+d');
  await expect(treeItem(page, 'Crate.002')).toBeVisible();
  // A copy of a copy continues the numbers rather than stacking them.
  await treeItem(page, 'Crate.001').click();
  await page.keyboard.press('Control+d');
  await expect(treeItem(page, 'Crate.003')).toBeVisible();
  await expect(tree(page).getByRole('treeitem', { name: /^Crate/ })).toHaveCount(4);
});

test('the window title names the opened file; the header shows the scene name', async ({
  page,
}) => {
  const scene = keyedScene();
  scene.name = 'Untitled';
  await openText(page, 'saved1.json', serializeScene(scene));
  await expect(page).toHaveTitle('saved1.json — Keyframe Editor');
  await expect(page.getByTitle('Scene “Untitled” in saved1.json')).toHaveText('Untitled');
  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Control+d');
  await expect(page).toHaveTitle('• saved1.json — Keyframe Editor');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  expect((await download).suggestedFilename()).toBe('saved1.json');
  await expect(page).toHaveTitle('saved1.json — Keyframe Editor');
});

test('the playhead frame badge stays clear of the ruler numbers', async ({ page }) => {
  await openScene(page, keyedScene());
  const track = (await slider(page).boundingBox())!;
  for (const frame of [0, 10, 30]) {
    await page.getByLabel('Current frame', { exact: true }).fill(String(frame));
    await page.getByLabel('Current frame', { exact: true }).press('Enter');
    await expectFrame(page, frame);
    const badge = page.locator('.tl-playhead-label');
    await expect(badge).toHaveText(String(frame));
    const b = (await badge.boundingBox())!;
    // The ruler (numbers) is the track's top 22 px row; the badge sits below it, inside the track.
    expect(b.y).toBeGreaterThanOrEqual(track.y + 22);
    expect(b.y + b.height).toBeLessThanOrEqual(track.y + track.height);
  }
});
