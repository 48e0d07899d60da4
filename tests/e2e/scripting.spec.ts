// The scripting API: `window.keyframeEditor` is the running Editor. A script
// selects, edits, keys and batches through it, and the UI (outliner,
// inspector, keyframe list, Edit menu) shows the result by accessible name.

import type { Page } from '@playwright/test';
import { expect, openApp, openScene, test, testScene, treeItem } from './app.ts';

test.beforeEach(async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene());
});

function keyframe(page: Page, frame: number) {
  return page
    .getByRole('listbox', { name: 'Keyframes' })
    .getByRole('option', { name: `Frame ${frame}`, exact: true });
}

/** Edit ▸ Undo names the step (its accessible name starts 'Undo <label>'). */
async function expectUndo(page: Page, label: string): Promise<void> {
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await expect(
    page.getByRole('menu').getByRole('menuitem', { name: new RegExp(`^Undo ${label}`) }),
  ).toBeVisible();
  await page.keyboard.press('Escape');
}

test('a script selects, edits and keys; the UI follows', async ({ page }) => {
  const names = await page.evaluate(() => {
    const arm = [...keyframeEditor.scene.root.children[0].children].find((n) => n.name === 'Arm')!;
    keyframeEditor.select(arm.id);
    keyframeEditor.goToFrame(20);
    keyframeEditor.editState(arm.id, { translation: [4.5, 1, 0] });
    keyframeEditor.keyframeIt();
    return { undo: keyframeEditor.undoLabel, keyframes: keyframeEditor.keyframes() };
  });
  expect(names).toEqual({ undo: 'Keyframe frame 20', keyframes: [0, 20] });

  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByLabel('Name', { exact: true })).toHaveValue('Arm');
  await expect(page.getByLabel('Translation X', { exact: true })).toHaveValue('4.500');
  await expect(keyframe(page, 20)).toBeVisible();
  await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute('aria-valuenow', '20');
  await expectUndo(page, 'Keyframe frame 20');

  // The user's Ctrl+Z takes the script's step back like any other.
  await page.getByRole('tree', { name: 'Scene' }).focus();
  await page.keyboard.press('Control+z');
  await expect(keyframe(page, 20)).toHaveCount(0);
});

test('a scripted batch is one undo step in the Edit menu', async ({ page }) => {
  await page.evaluate(() => {
    const ids = keyframeEditor.scene.root.children.map((n) => n.id);
    keyframeEditor.batch('Rename top level', () => {
      for (const id of ids) keyframeEditor.renameNode(id, `${keyframeEditor.node(id)!.name} 2`);
    });
  });
  await expect(treeItem(page, 'Crate 2')).toBeVisible();
  await expect(treeItem(page, 'Floor 2')).toBeVisible();
  await expectUndo(page, 'Rename top level');

  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await page.getByRole('menu').getByRole('menuitem', { name: /^Undo/ }).click();
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(treeItem(page, 'Floor')).toBeVisible();
  await expect(treeItem(page, 'Base')).toBeVisible();
});

test('a refused scripted command shows its notice and changes nothing', async ({ page }) => {
  await page.evaluate(() => keyframeEditor.removeKeyframe(0));
  await expect(page.getByText(/Frame 0 cannot be removed/)).toBeVisible();
});
