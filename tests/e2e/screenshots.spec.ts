// Screenshot tests: the whole editor as it opens, and the viewport at frame 0
// and at an in-between frame in both interpolation modes. Baselines live in
// tests/e2e/__screenshots__; SwiftShader renders them byte-stably here.
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './app.ts';

const IN_BETWEEN = 45; // between the robot arm's keys at 30 and 50

async function goToFrame(page: Page, frame: number): Promise<void> {
  const box = page.getByLabel('Current frame');
  await box.fill(String(frame));
  await box.press('Enter');
  await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute(
    'aria-valuenow',
    String(frame),
  );
  // Leave the frame box so its focus ring and caret are not in the picture.
  await page.getByRole('img', { name: 'Viewport' }).hover({ position: { x: 5, y: 5 } });
  await box.blur();
}

test('the whole editor at start-up', async ({ page }) => {
  await openApp(page);
  await expect(page).toHaveScreenshot('editor.png');
});

test('the viewport at frame 0 and in between, linear and cubic', async ({ page }) => {
  await openApp(page);
  const viewport = page.getByRole('img', { name: 'Viewport' });
  const cubic = page.getByRole('checkbox', { name: 'Cubic spline interpolation' });
  await expect(cubic).not.toBeChecked();

  await goToFrame(page, 0);
  await expect(viewport).toHaveScreenshot('viewport-frame0.png');

  await goToFrame(page, IN_BETWEEN);
  await expect(viewport).toHaveScreenshot('viewport-between-linear.png');
  const linear = await viewport.screenshot();

  await cubic.check();
  await expect(viewport).toHaveScreenshot('viewport-between-cubic.png');
  const spline = await viewport.screenshot();
  // The modes must differ in between (they agree at keys).
  expect(spline.equals(linear)).toBe(false);

  await goToFrame(page, 0);
  await expect(viewport).toHaveScreenshot('viewport-frame0.png');
});
