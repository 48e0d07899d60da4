// Notices (issue 14 §3): at most three on screen, newest on top, repeats
// merged with a count, infos / warnings fade, errors stay until dismissed, and
// every one of them stays readable in View ▸ Messages.
import type { Page } from '@playwright/test';
import { expect, menu, openApp, openText, test } from './app.ts';

/** Posts a warning notice through the scripting API (README "Scripting"): a refused command. */
async function refuse(page: Page, frame: number): Promise<void> {
  await page.evaluate((f) => window.keyframeEditor.moveKeyframe(f, f + 1), frame);
}

const stack = (page: Page) => page.locator('.ke-messages');
const notices = (page: Page) => stack(page).getByRole('status');

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('at most three notices, newest on top, repeats merged with a count', async ({ page }) => {
  for (const frame of [1001, 1002, 1003, 1004]) await refuse(page, frame);
  await expect(notices(page)).toHaveCount(3);
  await expect(notices(page).nth(0)).toContainText('1004');
  await expect(notices(page).nth(1)).toContainText('1003');
  await expect(notices(page).nth(2)).toContainText('1002');

  // The same message again is merged into its card (×3) and comes to the top.
  await refuse(page, 1002);
  await refuse(page, 1002);
  await expect(notices(page)).toHaveCount(3);
  await expect(notices(page).nth(0)).toContainText('1002');
  await expect(notices(page).nth(0)).toContainText('×3');
});

test('warnings fade by themselves; errors stay until dismissed', async ({ page }) => {
  await refuse(page, 1001);
  await openText(page, 'broken.json', '{ not json');
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('Could not open “broken.json”');
  await expect(notices(page)).toHaveCount(1);
  // The warning goes after its few seconds; the error is still there.
  await expect(notices(page)).toHaveCount(0, { timeout: 15_000 });
  await expect(alert).toBeVisible();
  // Opening the same bad file again merges into the same error.
  await openText(page, 'broken.json', '{ not json');
  await expect(alert).toHaveCount(1);
  await expect(alert).toContainText('×2');
  await alert.getByRole('button', { name: 'Dismiss' }).click();
  await expect(alert).toHaveCount(0);
});

test('View ▸ Messages lists every message, the faded and dismissed ones too', async ({ page }) => {
  for (const frame of [1001, 1002, 1003, 1004, 1005]) await refuse(page, frame);
  await refuse(page, 1005);
  await openText(page, 'broken.json', '{ not json');
  await page.getByRole('alert').getByRole('button', { name: 'Dismiss' }).click();

  await menu(page, 'View', 'Messages');
  const dialog = page.getByRole('dialog', { name: 'Messages' });
  const items = dialog.getByRole('list', { name: 'Messages' }).getByRole('listitem');
  await expect(items).toHaveCount(6);
  // Newest first: the error, then the repeated warning with its count.
  await expect(items.nth(0)).toContainText('Error');
  await expect(items.nth(0)).toContainText('Could not open “broken.json”');
  await expect(items.nth(1)).toContainText('1005');
  await expect(items.nth(1)).toContainText('×2');
  await expect(items.nth(5)).toContainText('1001');

  await dialog.getByRole('button', { name: 'Clear' }).click();
  await expect(dialog.getByText('No messages yet.')).toBeVisible();
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(notices(page)).toHaveCount(0);
});
