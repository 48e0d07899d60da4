// The application shell: layout, menus, title, toolbar, shortcuts, notices,
// preferences and the unsaved-changes guard.

import {
  expect,
  menu,
  openApp,
  openScene,
  test,
  testScene,
  tree,
  treeItem,
  treeNames,
} from './app.ts';

test.beforeEach(async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene());
});

test('the regions fill a 1280×800 window without overlapping', async ({ page }) => {
  const boxes = {
    menubar: await page.getByRole('menubar').boundingBox(),
    outliner: await tree(page).boundingBox(),
    viewport: await page.getByRole('img', { name: 'Viewport' }).boundingBox(),
    inspector: await page.getByRole('complementary', { name: 'Inspector' }).boundingBox(),
    animation: await page.getByRole('region', { name: 'Animation' }).boundingBox(),
    toolbar: await page.getByRole('toolbar', { name: 'Viewport tools' }).boundingBox(),
  };
  for (const [name, box] of Object.entries(boxes)) {
    expect(box, name).not.toBeNull();
    expect(box!.width, name).toBeGreaterThan(20);
    expect(box!.height, name).toBeGreaterThan(20);
  }
  const { menubar, outliner, viewport, inspector, animation, toolbar } = boxes as Record<
    string,
    { x: number; y: number; width: number; height: number }
  >;
  // Outliner | viewport | inspector side by side, under the menu bar, above the animation panel.
  expect(outliner.x + outliner.width).toBeLessThanOrEqual(viewport.x + 1);
  expect(viewport.x + viewport.width).toBeLessThanOrEqual(inspector.x + 1);
  expect(menubar.y + menubar.height).toBeLessThanOrEqual(viewport.y);
  expect(viewport.y + viewport.height).toBeLessThanOrEqual(animation.y + 1);
  expect(animation.y + animation.height).toBeGreaterThanOrEqual(799);
  expect(inspector.x + inspector.width).toBeGreaterThanOrEqual(1279);
  expect(viewport.width).toBeGreaterThan(600);
  // The toolbar floats inside the viewport.
  expect(toolbar.x).toBeGreaterThanOrEqual(viewport.x);
  expect(toolbar.y).toBeGreaterThanOrEqual(viewport.y);
  await page.screenshot({ path: 'test-results/shell-layout.png' });
});

test('the viewport follows a window resize', async ({ page }) => {
  const canvas = page.getByRole('img', { name: 'Viewport' });
  const before = (await canvas.boundingBox())!;
  await page.setViewportSize({ width: 1000, height: 700 });
  await expect.poll(async () => (await canvas.boundingBox())!.width).toBeLessThan(before.width);
  const after = (await canvas.boundingBox())!;
  const inspector = (await page.getByRole('complementary', { name: 'Inspector' }).boundingBox())!;
  expect(after.x + after.width).toBeLessThanOrEqual(inspector.x + 1);
});

test('a splitter resizes the outliner with the keyboard', async ({ page }) => {
  const outliner = tree(page);
  const before = (await outliner.boundingBox())!.width;
  const splitter = page.getByRole('separator', { name: 'Resize outliner' });
  await splitter.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await outliner.boundingBox())!.width).toBe(before + 32);
});

test('the title shows the file name, and a marker while there are unsaved changes', async ({
  page,
}) => {
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
  await treeItem(page, 'Crate').click();
  await menu(page, 'Add', 'Box');
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');
  await page.keyboard.press('Control+z');
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
  await page.keyboard.press('Control+Shift+z');
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  expect((await download).suggestedFilename()).toBe('Test scene.json');
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
});

test('menus open by click, switch on hover, and close with Escape or a click outside', async ({
  page,
}) => {
  const bar = page.getByRole('menubar');
  const file = bar.getByRole('menuitem', { name: 'File', exact: true });
  await file.click();
  await expect(page.getByRole('menu', { name: 'File' })).toBeVisible();
  await expect(file).toHaveAttribute('aria-expanded', 'true');
  for (const name of ['New', 'Open…', 'Open sample', 'Save', 'Save As…']) {
    await expect(page.getByRole('menu').getByRole('menuitem', { name, exact: true })).toBeVisible();
  }
  await bar.getByRole('menuitem', { name: 'Add', exact: true }).hover();
  await expect(page.getByRole('menu', { name: 'Add' })).toBeVisible();
  await expect(page.getByRole('menu', { name: 'File' })).toHaveCount(0);
  for (const name of ['Group', 'Box', 'Sphere', 'Cylinder', 'Cone', 'Torus', 'Plane', 'Teapot']) {
    await expect(page.getByRole('menuitem', { name, exact: true })).toBeVisible();
  }
  for (const name of ['Point light', 'Directional light', 'Spot light', 'Ambient light']) {
    await expect(page.getByRole('menuitem', { name, exact: true })).toBeVisible();
  }
  await page.keyboard.press('Escape');
  await expect(page.getByRole('menu')).toHaveCount(0);
  await file.click();
  await expect(page.getByRole('menu', { name: 'File' })).toBeVisible();
  await page.getByRole('img', { name: 'Viewport' }).click({ position: { x: 400, y: 300 } });
  await expect(page.getByRole('menu')).toHaveCount(0);
});

test('menus work from the keyboard', async ({ page }) => {
  await treeItem(page, 'Crate').click();
  // Keyboard only: the pointer rests away from where the menus open (a menu that opens under a resting
  // pointer gets hover events from it, and the File menu reaches down over the tree).
  await page.mouse.move(640, 300);
  const bar = page.getByRole('menubar');
  await bar.getByRole('menuitem', { name: 'File', exact: true }).focus();
  await page.keyboard.press('ArrowRight'); // Edit
  await page.keyboard.press('ArrowRight'); // Add
  await expect(bar.getByRole('menuitem', { name: 'Add', exact: true })).toBeFocused();
  await page.keyboard.press('ArrowDown');
  await expect(page.getByRole('menuitem', { name: 'Group', exact: true })).toBeFocused();
  await page.keyboard.press('ArrowDown');
  await expect(page.getByRole('menuitem', { name: 'Box', exact: true })).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('menu')).toHaveCount(0);
  await expect(treeItem(page, 'Box')).toHaveAttribute('aria-selected', 'true');
  // Into a submenu and out again.
  await bar.getByRole('menuitem', { name: 'File', exact: true }).focus();
  await page.keyboard.press('Enter');
  await page.keyboard.press('ArrowDown'); // Open…
  await page.keyboard.press('ArrowDown'); // Open sample
  await expect(page.getByRole('menuitem', { name: 'Open sample' })).toBeFocused();
  await page.keyboard.press('ArrowRight');
  await expect(page.getByRole('menuitem', { name: 'Open sample' })).toHaveAttribute(
    'aria-expanded',
    'true',
  );
  await page.keyboard.press('ArrowLeft');
  await expect(page.getByRole('menuitem', { name: 'Open sample' })).toBeFocused();
  await expect(page.getByRole('menuitem', { name: 'Open sample' })).toHaveAttribute(
    'aria-expanded',
    'false',
  );
  await page.keyboard.press('Escape');
  await expect(page.getByRole('menu')).toHaveCount(0);
  await expect(bar.getByRole('menuitem', { name: 'File', exact: true })).toBeFocused();
});

test('Edit ▸ Undo / Redo name the step and are disabled when there is none', async ({ page }) => {
  // Opening a file is a step too: undoing it leaves nothing to undo.
  await menu(page, 'Edit', 'Undo Open Test scene.json');
  await expect(treeItem(page, 'Crate')).toHaveCount(0);
  await menu(page, 'Edit');
  const undoPlain = page.getByRole('menuitem', { name: 'Undo', exact: true });
  await expect(undoPlain).toHaveAttribute('aria-disabled', 'true');
  await expect(undoPlain).toHaveAttribute('aria-keyshortcuts', 'Control+Z');
  await undoPlain.click({ force: true }); // disabled: nothing happens, the menu stays open
  await page.getByRole('menuitem', { name: 'Redo Open Test scene.json' }).click();
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await menu(page, 'Edit');
  await expect(page.getByRole('menuitem', { name: 'Redo', exact: true })).toHaveAttribute(
    'aria-disabled',
    'true',
  );
  await page.keyboard.press('Escape');

  await treeItem(page, 'Crate').click();
  await menu(page, 'Add', 'Sphere');
  await expect(treeItem(page, 'Sphere')).toBeVisible();
  await menu(page, 'Edit', 'Undo Add Sphere');
  await expect(treeItem(page, 'Sphere')).toHaveCount(0);
  await menu(page, 'Edit', 'Redo Add Sphere');
  await expect(treeItem(page, 'Sphere')).toBeVisible();
});

test('Add ▸ Box adds a child of the selection and selects it', async ({ page }) => {
  await treeItem(page, 'Arm').click();
  await menu(page, 'Add', 'Box');
  const box = treeItem(page, 'Box');
  await expect(box).toHaveAttribute('aria-selected', 'true');
  await expect(box).toHaveAttribute('aria-level', '3');
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-selected', 'false');
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Box', 'Lamp', 'Floor', 'Crate']);
  // With nothing selected, a light goes to the top level.
  await tree(page).click({ position: { x: 100, y: 300 } });
  await expect(tree(page).getByRole('treeitem', { selected: true })).toHaveCount(0);
  await menu(page, 'Add', 'Spot light');
  await expect(treeItem(page, 'Spot Light')).toHaveAttribute('aria-level', '1');
  await expect(treeItem(page, 'Spot Light')).toHaveAttribute('aria-selected', 'true');
});

test('Edit ▸ Duplicate, Delete and Group selected act on the selection', async ({ page }) => {
  await menu(page, 'Edit');
  await expect(page.getByRole('menuitem', { name: 'Delete' })).toHaveAttribute(
    'aria-disabled',
    'true',
  );
  await page.keyboard.press('Escape');
  await treeItem(page, 'Crate').click();
  await menu(page, 'Edit', 'Duplicate');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(2);
  await menu(page, 'Edit', 'Delete');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(1);
  await treeItem(page, 'Floor').click();
  await treeItem(page, 'Crate').click({ modifiers: ['Control'] });
  await menu(page, 'Edit', 'Group selected');
  await expect(treeItem(page, 'Group')).toHaveAttribute('aria-selected', 'true');
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-level', '2');
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-level', '2');
});

test('View menu offers framing, camera views and the grid toggle', async ({ page }) => {
  await menu(page, 'View');
  await expect(page.getByRole('menuitem', { name: 'Frame all' })).toBeVisible();
  await expect(page.getByRole('menuitem', { name: 'Frame selection' })).toHaveAttribute(
    'aria-disabled',
    'true',
  );
  const grid = page.getByRole('menuitemcheckbox', { name: 'Show grid' });
  await expect(grid).toHaveAttribute('aria-checked', 'true');
  await grid.click();
  await menu(page, 'View');
  await expect(page.getByRole('menuitemcheckbox', { name: 'Show grid' })).toHaveAttribute(
    'aria-checked',
    'false',
  );
  await page.getByRole('menuitem', { name: 'Camera view' }).click();
  await page.getByRole('menuitem', { name: 'Top', exact: true }).click();
  await expect(page.getByRole('menu')).toHaveCount(0);
  await menu(page, 'View', 'Frame all');
});

test('the toolbar and W / E / R set the gizmo mode; the space toggles; both persist', async ({
  page,
}) => {
  const translate = page.getByRole('button', { name: 'Translate' });
  const rotate = page.getByRole('button', { name: 'Rotate' });
  const scale = page.getByRole('button', { name: 'Scale' });
  await expect(translate).toHaveAttribute('aria-pressed', 'true');
  await expect(translate).toHaveAttribute('title', 'Translate (W)');
  await rotate.click();
  await expect(rotate).toHaveAttribute('aria-pressed', 'true');
  await expect(translate).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('r');
  await expect(scale).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('w');
  await expect(translate).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('e');
  await expect(rotate).toHaveAttribute('aria-pressed', 'true');

  const space = page.getByRole('group', { name: 'Transform space' });
  await expect(space.getByRole('button', { name: 'Local' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await space.getByRole('button', { name: 'World' }).click();
  await expect(space.getByRole('button', { name: 'World' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(space.getByRole('button', { name: 'Local' })).toHaveAttribute(
    'aria-pressed',
    'false',
  );

  await page.reload();
  await expect(page.getByRole('button', { name: 'Rotate' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(
    page.getByRole('group', { name: 'Transform space' }).getByRole('button', { name: 'World' }),
  ).toHaveAttribute('aria-pressed', 'true');
});

test('shortcuts: Space plays, I keys, arrows step frames and keys, Ctrl+Z/Y, Ctrl+D, Delete', async ({
  page,
}) => {
  const slider = page.getByRole('slider', { name: 'Frame' });
  await page.getByRole('img', { name: 'Viewport' }).click({ position: { x: 30, y: 200 } });
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(slider).toHaveAttribute('aria-valuenow', '2');
  await page.keyboard.press('ArrowLeft');
  await expect(slider).toHaveAttribute('aria-valuenow', '1');
  await page.keyboard.press('i');
  await expect(page.getByRole('option', { name: 'Frame 1' })).toBeVisible();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowDown'); // previous keyframe (Blender: ↓)
  await expect(slider).toHaveAttribute('aria-valuenow', '1');
  await page.keyboard.press('ArrowDown');
  await expect(slider).toHaveAttribute('aria-valuenow', '0');
  await page.keyboard.press('ArrowUp'); // next keyframe (Blender: ↑)
  await expect(slider).toHaveAttribute('aria-valuenow', '1');

  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Stop' })).toBeVisible();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();

  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Control+d');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(2);
  await page.keyboard.press('Control+z');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(1);
  await page.keyboard.press('Control+y');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(2);
  await tree(page).getByRole('treeitem', { name: 'Crate' }).last().click();
  await page.keyboard.press('Delete');
  await expect(tree(page).getByRole('treeitem', { name: 'Crate' })).toHaveCount(1);
  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Control+g');
  await expect(treeItem(page, 'Group')).toBeVisible();
});

test('typing in a field does not trigger shortcuts, and Delete in the keyframe list is its own', async ({
  page,
}) => {
  await treeItem(page, 'Crate').click();
  const name = page.getByRole('complementary', { name: 'Inspector' }).getByLabel('Name');
  await name.click();
  await page.keyboard.press('End');
  await page.keyboard.type(' wider');
  await page.keyboard.press('Backspace');
  await expect(page.getByRole('button', { name: 'Translate' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(name).toHaveValue('Crate wide');
  await page.keyboard.press('Escape');
  // Delete on the keyframe list removes a keyframe (its own handler), not the selected node.
  await page.getByRole('img', { name: 'Viewport' }).click({ position: { x: 30, y: 200 } });
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('i');
  await treeItem(page, 'Crate').click();
  await page.getByRole('option', { name: 'Frame 1' }).click();
  await page.keyboard.press('Delete');
  await expect(page.getByRole('option', { name: 'Frame 1' })).toHaveCount(0);
  await expect(treeItem(page, 'Crate')).toBeVisible();
});

test('core notices show as transient status messages', async ({ page }) => {
  await treeItem(page, 'Crate').dblclick();
  const input = page.getByRole('textbox', { name: 'Rename' });
  await input.fill('   ');
  await input.press('Enter');
  const toast = page.getByRole('status').filter({ hasText: /name/i });
  await expect(toast).toBeVisible();
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await toast.getByRole('button', { name: 'Close notice' }).click();
  await expect(toast).toHaveCount(0);
});

test('leaving with unsaved changes asks first', async ({ page }) => {
  let asked = 0;
  page.on('dialog', async (dialog) => {
    expect(dialog.type()).toBe('beforeunload');
    asked++;
    await dialog.dismiss();
  });
  await treeItem(page, 'Crate').click();
  await page.keyboard.press('Delete');
  await expect(page).toHaveTitle(/^• /);
  await page.close({ runBeforeUnload: true });
  await expect.poll(() => asked).toBe(1);
});

test('a clean page closes without the guard', async ({ page }) => {
  let asked = 0;
  page.on('dialog', async (dialog) => {
    asked++;
    await dialog.dismiss();
  });
  // beforeunload needs a user gesture on the page before it may ask.
  await treeItem(page, 'Crate').click();
  await page.close({ runBeforeUnload: true });
  await expect.poll(() => page.isClosed()).toBe(true);
  expect(asked).toBe(0);
});
