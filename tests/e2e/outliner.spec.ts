// The outliner: selection, keyboard, expand/collapse, rename, delete, drag
// to reparent / reorder, sync with the rest of the app, and a 1000-node tree.

import {
  bigScene,
  expect,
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

const selected = (page: Parameters<typeof tree>[0]) =>
  tree(page).getByRole('treeitem', { selected: true });

test('rows carry the tree semantics and the exact node names', async ({ page }) => {
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
  await expect(treeItem(page, 'Base')).toHaveAttribute('aria-level', '1');
  await expect(treeItem(page, 'Base')).toHaveAttribute('aria-expanded', 'true');
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-level', '2');
  await expect(treeItem(page, 'Hand')).toHaveAttribute('aria-level', '3');
  await expect(treeItem(page, 'Hand')).not.toHaveAttribute('aria-expanded');
  await expect(treeItem(page, 'Lamp')).toHaveAttribute('aria-posinset', '2');
  await expect(treeItem(page, 'Lamp')).toHaveAttribute('aria-setsize', '2');
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-selected', 'false');
});

test('click selects, Ctrl-click toggles, Shift-click selects a range', async ({ page }) => {
  await treeItem(page, 'Arm').click();
  await expect(selected(page)).toHaveCount(1);
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-selected', 'true');
  await treeItem(page, 'Floor').click({ modifiers: ['Control'] });
  await expect(selected(page)).toHaveCount(2);
  await treeItem(page, 'Arm').click({ modifiers: ['Control'] });
  await expect(selected(page)).toHaveCount(1);
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-selected', 'true');
  // The range starts at the last clicked row (Arm, even though that click deselected it).
  await treeItem(page, 'Lamp').click({ modifiers: ['Shift'] });
  await expect(selected(page)).toHaveCount(3);
  await expect(treeItem(page, 'Hand')).toHaveAttribute('aria-selected', 'true');
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-selected', 'false');
  // A plain click on one of several selected rows keeps only it.
  await treeItem(page, 'Lamp').click();
  await expect(selected(page)).toHaveCount(1);
  // The inspector follows the tree's selection.
  await expect(
    page.getByRole('complementary', { name: 'Inspector' }).getByLabel('Name'),
  ).toHaveValue('Lamp');
});

test('the tree follows selection made elsewhere', async ({ page }) => {
  await treeItem(page, 'Crate').click();
  // A click on empty space in the viewport deselects.
  await page.getByRole('img', { name: 'Viewport' }).click({ position: { x: 400, y: 15 } });
  await expect(selected(page)).toHaveCount(0);
  // A node selected inside a collapsed parent (here by Add) is revealed.
  await treeItem(page, 'Arm').click();
  await page.keyboard.press('ArrowLeft'); // collapse Arm
  await expect(treeItem(page, 'Hand')).toHaveCount(0);
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Add', exact: true }).click();
  await page.getByRole('menuitem', { name: 'Torus' }).click();
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-expanded', 'true');
  await expect(treeItem(page, 'Torus')).toHaveAttribute('aria-selected', 'true');
  await expect(treeItem(page, 'Hand')).toBeVisible();
});

test('expand and collapse with the disclosure triangle and Left / Right', async ({ page }) => {
  const base = treeItem(page, 'Base');
  // The triangle sits at the row's left edge (level 1: no indent).
  await base.click({ position: { x: 12, y: 11 } });
  await expect(base).toHaveAttribute('aria-expanded', 'false');
  await expect(treeItem(page, 'Arm')).toHaveCount(0);
  expect(await treeNames(page)).toEqual(['Base', 'Floor', 'Crate']);
  await base.click({ position: { x: 12, y: 11 } });
  await expect(base).toHaveAttribute('aria-expanded', 'true');
  await expect(treeItem(page, 'Hand')).toBeVisible();

  await treeItem(page, 'Arm').click();
  await page.keyboard.press('ArrowLeft');
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-expanded', 'false');
  await expect(treeItem(page, 'Hand')).toHaveCount(0);
  await page.keyboard.press('ArrowLeft'); // to the parent
  await expect(treeItem(page, 'Base')).toBeFocused();
  await expect(treeItem(page, 'Base')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowRight'); // already open: to the first child
  await expect(treeItem(page, 'Arm')).toBeFocused();
  await page.keyboard.press('ArrowRight'); // open
  await expect(treeItem(page, 'Hand')).toBeVisible();
});

test('Up / Down move the selection through the visible rows, Home / End to the ends', async ({
  page,
}) => {
  await treeItem(page, 'Base').click();
  await page.keyboard.press('ArrowDown');
  await expect(treeItem(page, 'Arm')).toBeFocused();
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await expect(treeItem(page, 'Lamp')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('ArrowUp');
  await expect(treeItem(page, 'Hand')).toHaveAttribute('aria-selected', 'true');
  await expect(selected(page)).toHaveCount(1);
  await page.keyboard.press('Shift+ArrowDown');
  await expect(selected(page)).toHaveCount(2);
  await page.keyboard.press('End');
  await expect(treeItem(page, 'Crate')).toBeFocused();
  await page.keyboard.press('Home');
  await expect(treeItem(page, 'Base')).toBeFocused();
  // Arrows in the tree belong to the tree: the frame does not move.
  await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute('aria-valuenow', '0');
});

test('the tree is one Tab stop: Tab leaves it, Shift+Tab comes back to the row last focused', async ({
  page,
}) => {
  await treeItem(page, 'Base').click();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await expect(treeItem(page, 'Hand')).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(tree(page).getByRole('treeitem').and(page.locator(':focus'))).toHaveCount(0);
  await page.keyboard.press('Shift+Tab');
  await expect(treeItem(page, 'Hand')).toBeFocused();
  await page.keyboard.press('Shift+Tab');
  await expect(tree(page).getByRole('treeitem').and(page.locator(':focus'))).toHaveCount(0);
});

test('rename by double-click: Enter commits, Escape cancels', async ({ page }) => {
  await treeItem(page, 'Crate').dblclick();
  const input = tree(page).getByRole('textbox', { name: 'Rename' });
  await expect(input).toBeFocused();
  await expect(input).toHaveValue('Crate');
  await input.fill('Barrel');
  await input.press('Enter');
  await expect(input).toHaveCount(0);
  await expect(treeItem(page, 'Barrel')).toBeFocused();
  await expect(treeItem(page, 'Crate')).toHaveCount(0);

  await treeItem(page, 'Barrel').dblclick();
  await tree(page).getByRole('textbox', { name: 'Rename' }).fill('Nope');
  await page.keyboard.press('Escape');
  await expect(treeItem(page, 'Barrel')).toBeVisible();
  await expect(treeItem(page, 'Nope')).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(treeItem(page, 'Crate')).toBeVisible();
});

test('rename with F2; an empty name is refused with a notice', async ({ page }) => {
  await treeItem(page, 'Lamp').click();
  await page.keyboard.press('F2');
  const input = tree(page).getByRole('textbox', { name: 'Rename' });
  await input.fill('Key light');
  await input.press('Enter');
  await expect(treeItem(page, 'Key light')).toBeVisible();
  await page.keyboard.press('F2');
  await tree(page).getByRole('textbox', { name: 'Rename' }).fill('');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('status').filter({ hasText: /name/i })).toBeVisible();
  await expect(treeItem(page, 'Key light')).toBeVisible();
});

test('Delete removes the selected nodes (and their children)', async ({ page }) => {
  await treeItem(page, 'Arm').click();
  await treeItem(page, 'Crate').click({ modifiers: ['Control'] });
  await page.keyboard.press('Delete');
  expect(await treeNames(page)).toEqual(['Base', 'Lamp', 'Floor']);
  await page.keyboard.press('Control+z');
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
});

test('Group selected puts the nodes in a new group in place of the first', async ({ page }) => {
  await treeItem(page, 'Floor').click();
  await treeItem(page, 'Crate').click({ modifiers: ['Shift'] });
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await page.getByRole('menuitem', { name: 'Group selected' }).click();
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Group', 'Floor', 'Crate']);
  await expect(treeItem(page, 'Group')).toHaveAttribute('aria-selected', 'true');
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-level', '2');
});

test('drag onto a row makes a child; between rows reorders', async ({ page }) => {
  await treeItem(page, 'Crate').dragTo(treeItem(page, 'Floor'));
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-level', '2');
  await expect(treeItem(page, 'Floor')).toHaveAttribute('aria-expanded', 'true');
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-selected', 'true');

  // Drop on the upper edge of Base: Crate goes before it, at the top level.
  const base = (await treeItem(page, 'Base').boundingBox())!;
  const crate = (await treeItem(page, 'Crate').boundingBox())!;
  await page.mouse.move(crate.x + 60, crate.y + crate.height / 2);
  await page.mouse.down();
  await page.mouse.move(base.x + 60, base.y + 10, { steps: 4 });
  await page.mouse.move(base.x + 60, base.y + 2, { steps: 2 });
  await page.mouse.up();
  expect(await treeNames(page)).toEqual(['Crate', 'Base', 'Arm', 'Hand', 'Lamp', 'Floor']);
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-level', '1');
  await page.keyboard.press('Control+z');
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
});

test('a drag onto its own child is refused with a notice', async ({ page }) => {
  await treeItem(page, 'Base').dragTo(treeItem(page, 'Hand'));
  await expect(page.getByRole('status').filter({ hasText: /Base/ })).toBeVisible();
  expect(await treeNames(page)).toEqual(['Base', 'Arm', 'Hand', 'Lamp', 'Floor', 'Crate']);
  await expect(treeItem(page, 'Base')).toHaveAttribute('aria-level', '1');
});

test('a row shows that its node has unkeyed edits', async ({ page }) => {
  await treeItem(page, 'Crate').click();
  await page.getByRole('img', { name: 'Viewport' }).focus();
  await page.keyboard.press('ArrowRight'); // frame 1: no keyframe here
  const x = page.getByRole('complementary', { name: 'Inspector' }).getByLabel('Translation X');
  await x.fill('4');
  await x.press('Enter');
  await expect(treeItem(page, 'Crate')).toHaveAccessibleDescription('edited, not keyed');
  await page.getByRole('img', { name: 'Viewport' }).focus();
  await page.keyboard.press('i');
  await expect(treeItem(page, 'Crate')).not.toHaveAccessibleDescription('edited, not keyed');
});

test('scrolling the 1000-node tree by a row adds one row and takes one away; the rest stay put', async ({
  page,
}) => {
  await openScene(page, bigScene(1000));
  await expect(treeItem(page, 'Group 0')).toBeVisible();
  const changes = await tree(page).evaluate(async (el) => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    // Well below the top, so that every row scrolled brings one in and takes one out.
    el.scrollTop = 40 * 22;
    await frame();
    await frame();
    const counts: { added: number; removed: number }[] = [];
    for (let step = 0; step < 3; step++) {
      const count = { added: 0, removed: 0 };
      const tally = (records: MutationRecord[]) => {
        for (const r of records) {
          for (const n of r.addedNodes) if ((n as Element).role === 'treeitem') count.added++;
          for (const n of r.removedNodes) if ((n as Element).role === 'treeitem') count.removed++;
        }
      };
      const observer = new MutationObserver(tally);
      observer.observe(el, { childList: true, subtree: true });
      el.scrollTop += 22;
      await frame();
      await frame();
      tally(observer.takeRecords());
      observer.disconnect();
      counts.push(count);
    }
    return counts;
  });
  // A row element put back in the list counts as removed and added: one each way per row scrolled.
  for (const { added, removed } of changes) {
    expect(added).toBe(1);
    expect(removed).toBe(1);
  }
  expect(await tree(page).getByRole('treeitem').count()).toBeLessThan(100);
});

test('a 1000-node tree renders only the visible rows and stays navigable', async ({ page }) => {
  await openScene(page, bigScene(1000));
  await expect(treeItem(page, 'Group 0')).toBeVisible();
  const rendered = await tree(page).getByRole('treeitem').count();
  expect(rendered).toBeGreaterThan(10);
  expect(rendered).toBeLessThan(100);
  await treeItem(page, 'Group 0').click();
  await page.keyboard.press('End');
  await expect(treeItem(page, 'Box 989')).toBeFocused();
  await expect(treeItem(page, 'Box 989')).toBeInViewport();
  await expect(treeItem(page, 'Box 989')).toHaveAttribute('aria-selected', 'true');
  expect(await tree(page).getByRole('treeitem').count()).toBeLessThan(100);
  // Scrolling back up renders the top rows again.
  await tree(page).evaluate((el) => {
    el.scrollTop = 0;
  });
  await expect(treeItem(page, 'Box 0')).toBeVisible();
  // The rows scrolled back in reuse the elements of rows that left: a click selects the row's own node.
  await treeItem(page, 'Box 20').click();
  await expect(treeItem(page, 'Box 20')).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByRole('textbox', { name: 'Name' })).toHaveValue('Box 20');
  // Arrow keys past the bottom edge scroll the tree along: the focused, selected row stays in view.
  for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowDown');
  const focused = tree(page).locator('[role="treeitem"]:focus');
  await expect(focused).toBeInViewport();
  await expect(focused).toHaveAttribute('aria-selected', 'true');
  await tree(page).evaluate((el) => {
    el.scrollTop = 0;
  });
  // Collapsing a group hides its 99 children.
  await treeItem(page, 'Group 0').click({ position: { x: 12, y: 11 } });
  await expect(treeItem(page, 'Group 1')).toBeInViewport();
});
