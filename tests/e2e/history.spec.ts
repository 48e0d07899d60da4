// Undo and redo through the real app: four kinds of edit (an inspector value,
// a rename, an added node, a new keyframe) taken back and replayed through
// Edit ▸ Undo / Redo, whose items name the step, and through Ctrl+Z,
// Ctrl+Shift+Z and Ctrl+Y; the tree, the inspector and the keyframe list follow.

import type { Locator, Page } from '@playwright/test';
import { expect, menu, openApp, openScene, test, testScene, tree, treeItem } from './app.ts';

test.beforeEach(async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene());
});

function field(page: Page, name: string): Locator {
  return page.getByLabel(name, { exact: true });
}

function keyframe(page: Page, frame: number): Locator {
  return page
    .getByRole('listbox', { name: 'Keyframes' })
    .getByRole('option', { name: `Frame ${frame}`, exact: true });
}

function editItem(page: Page, name: string | RegExp): Locator {
  return page
    .getByRole('menu')
    .getByRole('menuitem', typeof name === 'string' ? { name, exact: true } : { name });
}

/** The Edit menu's Undo and Redo item labels (the menu is closed again afterwards). */
async function editLabels(page: Page): Promise<{ undo: string; redo: string }> {
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  const undo = await visibleText(editItem(page, /^Undo/));
  const redo = await visibleText(editItem(page, /^Redo/));
  await page.keyboard.press('Escape');
  await expect(page.getByRole('menu')).toHaveCount(0);
  return { undo, redo };
}

/** An item's text without its aria-hidden parts (the shortcut hint). */
function visibleText(item: Locator): Promise<string> {
  return item.evaluate((el) =>
    [...el.childNodes]
      .filter((n) => !(n instanceof Element && n.getAttribute('aria-hidden') === 'true'))
      .map((n) => n.textContent)
      .join('')
      .trim(),
  );
}

async function commit(page: Page, name: string, text: string): Promise<void> {
  const input = field(page, name);
  await input.fill(text);
  await input.press('Enter');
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

async function select(page: Page, name: string): Promise<void> {
  await treeItem(page, name).click();
  await expect(field(page, 'Name')).toHaveValue(name);
}

/** Four steps on the test scene: Move Crate, Rename Crate, Add Sphere (under it), Keyframe frame 10. */
async function makeEdits(page: Page): Promise<void> {
  await select(page, 'Crate');
  await expect(field(page, 'Translation X')).toHaveValue('2.000');
  await commit(page, 'Translation X', '4.5');
  await expect(field(page, 'Translation X')).toHaveValue('4.500');

  await treeItem(page, 'Crate').dblclick();
  const rename = page.getByRole('textbox', { name: 'Rename' });
  await rename.fill('Big crate');
  await rename.press('Enter');
  await expect(treeItem(page, 'Big crate')).toBeVisible();

  await menu(page, 'Add', 'Sphere');
  await expect(treeItem(page, 'Sphere')).toHaveAttribute('aria-selected', 'true');

  await goToFrame(page, 10);
  await expect(keyframe(page, 10)).toHaveCount(0);
  await page.getByRole('button', { name: 'Keyframe it' }).click();
  await expect(keyframe(page, 10)).toBeVisible();
}

test('each edit is one step, named in the Edit menu, undone and redone from it', async ({
  page,
}) => {
  expect(await editLabels(page)).toEqual({ undo: 'Undo Open Test scene.json', redo: 'Redo' });
  await makeEdits(page);
  expect(await editLabels(page)).toEqual({ undo: 'Undo Keyframe frame 10', redo: 'Redo' });

  await menu(page, 'Edit', 'Undo Keyframe frame 10');
  await expect(keyframe(page, 10)).toHaveCount(0);
  await expect(keyframe(page, 0)).toBeVisible();
  await menu(page, 'Edit', 'Undo Add Sphere');
  await expect(treeItem(page, 'Sphere')).toHaveCount(0);
  await menu(page, 'Edit', 'Undo Rename Crate');
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(treeItem(page, 'Big crate')).toHaveCount(0);
  await goToFrame(page, 0);
  await select(page, 'Crate');
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  await menu(page, 'Edit', 'Undo Move Crate');
  await expect(field(page, 'Translation X')).toHaveValue('2.000');
  expect(await editLabels(page)).toEqual({
    undo: 'Undo Open Test scene.json',
    redo: 'Redo Move Crate',
  });

  await menu(page, 'Edit', 'Redo Move Crate');
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  await menu(page, 'Edit', 'Redo Rename Crate');
  await expect(treeItem(page, 'Big crate')).toBeVisible();
  await expect(field(page, 'Name')).toHaveValue('Big crate');
  await menu(page, 'Edit', 'Redo Add Sphere');
  await expect(treeItem(page, 'Sphere')).toBeVisible();
  await menu(page, 'Edit', 'Redo Keyframe frame 10');
  await expect(keyframe(page, 10)).toBeVisible();
  expect(await editLabels(page)).toEqual({ undo: 'Undo Keyframe frame 10', redo: 'Redo' });
});

test('Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y walk the same steps', async ({ page }) => {
  await makeEdits(page);
  // Shortcuts act when focus is outside a text field.
  await page.getByRole('slider', { name: 'Frame' }).focus();

  await page.keyboard.press('Control+z');
  await expect(keyframe(page, 10)).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(treeItem(page, 'Sphere')).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await page.keyboard.press('Control+z');
  await goToFrame(page, 0);
  await select(page, 'Crate');
  await expect(field(page, 'Translation X')).toHaveValue('2.000');
  expect(await editLabels(page)).toEqual({
    undo: 'Undo Open Test scene.json',
    redo: 'Redo Move Crate',
  });

  await page.getByRole('slider', { name: 'Frame' }).focus();
  await page.keyboard.press('Control+Shift+z');
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  await page.keyboard.press('Control+y');
  await expect(treeItem(page, 'Big crate')).toBeVisible();
  await page.keyboard.press('Control+Shift+z');
  await expect(treeItem(page, 'Sphere')).toBeVisible();
  await page.keyboard.press('Control+y');
  await expect(keyframe(page, 10)).toBeVisible();
  // Nothing left to redo: another Ctrl+Y changes nothing.
  await page.keyboard.press('Control+y');
  expect(await editLabels(page)).toEqual({ undo: 'Undo Keyframe frame 10', redo: 'Redo' });
  await expect(keyframe(page, 10)).toBeVisible();
});

test('Undo and Redo are disabled when there is nothing to take back or replay', async ({
  page,
}) => {
  await menu(page, 'Edit', 'Undo Open Test scene.json');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(0);
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await expect(editItem(page, 'Undo')).toHaveAttribute('aria-disabled', 'true');
  await expect(editItem(page, 'Redo Open Test scene.json')).not.toHaveAttribute(
    'aria-disabled',
    'true',
  );
  // A disabled item does nothing.
  await editItem(page, 'Undo').click({ force: true });
  await page.keyboard.press('Escape');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(0);
  await page.getByRole('slider', { name: 'Frame' }).focus();
  await page.keyboard.press('Control+z');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(0);

  await page.keyboard.press('Control+y');
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await expect(editItem(page, 'Redo')).toHaveAttribute('aria-disabled', 'true');
  await expect(editItem(page, 'Undo Open Test scene.json')).not.toHaveAttribute(
    'aria-disabled',
    'true',
  );
  await page.keyboard.press('Escape');
});
