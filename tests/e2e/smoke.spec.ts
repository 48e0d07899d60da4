import { expect, test } from '@playwright/test';
import { distinctColours } from './pixels.ts';

test('the page loads without console errors and the viewport draws the scene', async ({ page }) => {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  const canvas = page.locator('canvas').first();
  await expect(canvas).toBeVisible();
  // A cleared canvas has one colour; a lit, shaded scene has many.
  expect(await distinctColours(page, canvas)).toBeGreaterThan(20);
  expect(errors).toEqual([]);
});
