// Shared by the 2013-look specs (classic.spec.ts, classic-reference.spec.ts).

import type { Locator, Page } from '@playwright/test';

/** Screenshots of a Four views region without its label and outline: only what WebGL drew. */
export const PICTURE_ONLY =
  '.kf-quad-label { visibility: hidden } .kf-quad-view { box-shadow: none !important }';

/** Toggles a check item of the View menu (View ▸ Four views, View ▸ Show grid). */
export async function viewCheck(page: Page, name: string): Promise<void> {
  await page.getByRole('menubar').getByRole('menuitem', { name: 'View', exact: true }).click();
  await page.getByRole('menu').getByRole('menuitemcheckbox', { name, exact: true }).click();
}

/** A region of Four views by its accessible name ("Top view", …). */
export function region(page: Page, name: string): Locator {
  return page.getByRole('region', { name, exact: true });
}
