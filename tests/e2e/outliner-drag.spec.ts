// Dragging several outliner rows at once: one gesture, one undo step.

import { expect, openApp, openScene, test, testScene, tree, treeItem, treeNames } from './app.ts';

test.beforeEach(async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene());
});

test('dragging two selected rows into a group is one undo step', async ({ page }) => {
  const before = await treeNames(page);
  expect(before).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
  await treeItem(page, 'Floor').click();
  await treeItem(page, 'Crate').click({ modifiers: ['Control'] });
  await expect(tree(page).getByRole('treeitem', { selected: true })).toHaveCount(2);

  // Press on Crate (selected, so the whole selection is carried) and drop
  // onto the middle of the Base row: both become Base's last children
  // (after Arm and Lamp), so the rows keep their order one level deeper.
  await treeItem(page, 'Crate').dragTo(treeItem(page, 'Base'));
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-level', '2');
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-level', '2');
  expect(await treeNames(page)).toEqual(before);
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-posinset', '4');

  await page.getByRole('menuitem', { name: 'Edit' }).click();
  await expect(page.getByRole('menuitem', { name: 'Undo Move 2 objects into Base' })).toBeVisible();
  await page.keyboard.press('Escape');

  await page.keyboard.press('Control+z');
  expect(await treeNames(page)).toEqual(before);
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-level', '1');
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-level', '1');
});
