// Values (issue 14 §3): every number field refuses bad input the same way —
// it keeps its value and says why next to itself — the supported ranges hold
// in the fields and in files, and framing a huge scene never produces NaN.
import type { Page } from '@playwright/test';
import { keyNode, serializeScene } from '../../src/scene/index.ts';
import { expect, openApp, openScene, openText, test, testScene, treeItem } from './app.ts';

const BAD_INPUT: readonly [string, RegExp][] = [
  ['abc', /“abc” is not a number/],
  ['1e400', /“1e400” is too large/],
  ['1,5', /use a point for decimals \(1\.5\)/],
  ['', /Enter a number/],
];

const field = (page: Page, name: string) => page.getByLabel(name, { exact: true });

/** Types `text` into the field and presses Enter. */
async function type(page: Page, name: string, text: string): Promise<void> {
  await field(page, name).fill(text);
  await field(page, name).press('Enter');
}

async function selectCrate(page: Page): Promise<void> {
  await treeItem(page, 'Crate').click();
  await expect(page.getByRole('textbox', { name: 'Name', exact: true })).toHaveValue('Crate');
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene());
});

for (const name of ['Translation X', 'Scale Y', 'Width', 'Frames per second', 'End frame']) {
  test(`${name}: bad input keeps the value and says why next to the field`, async ({ page }) => {
    if (!['Frames per second', 'End frame'].includes(name)) await selectCrate(page);
    const input = field(page, name);
    const before = await input.inputValue();
    for (const [text, why] of BAD_INPUT) {
      await type(page, name, text);
      await expect(input).toHaveValue(before);
      await expect(input).toHaveAttribute('aria-invalid', 'true');
      await expect(input).toHaveAccessibleDescription(why);
      await expect(page.getByRole('status').filter({ hasText: why })).toBeVisible();
    }
    // The next edit clears the message.
    await input.fill('2');
    await expect(input).not.toHaveAttribute('aria-invalid', 'true');
  });
}

test('arithmetic still works; out-of-range values are refused with the range', async ({ page }) => {
  await selectCrate(page);
  await type(page, 'Translation X', '2+3');
  await expect(field(page, 'Translation X')).toHaveValue('5.000');

  await type(page, 'Translation X', '1e30');
  await expect(field(page, 'Translation X')).toHaveValue('5.000');
  await expect(field(page, 'Translation X')).toHaveAccessibleDescription(
    /Translation X must be between -1e6 and 1e6/,
  );

  for (const width of ['0', '1e9']) {
    await type(page, 'Width', width);
    await expect(field(page, 'Width')).toHaveValue('1.000');
    await expect(field(page, 'Width')).toHaveAccessibleDescription(
      /Width must be between 1e-6 and 1e6/,
    );
  }
  await type(page, 'Width', '2*1.5');
  await expect(field(page, 'Width')).toHaveValue('3.000');

  await type(page, 'Scale Z', '0');
  await expect(field(page, 'Scale Z')).toHaveAccessibleDescription(
    /Scale Z must be at least 1e-6 in magnitude/,
  );
  await type(page, 'Frames per second', '1000');
  await expect(field(page, 'Frames per second')).toHaveAccessibleDescription(
    /Frames per second must be between 1 and 240/,
  );
  // No notice piles up over the viewport for a refusal the field already explains.
  await expect(page.getByRole('alert')).toHaveCount(0);
});

test('a file with a value beyond the supported range is refused, naming the path', async ({
  page,
}) => {
  const file = JSON.parse(serializeScene(testScene('Huge')));
  const crate = file.root.children.find((n: { name: string }) => n.name === 'Crate');
  crate.keys[0].translation = [2, 1e308, 0];
  const text = JSON.stringify(file);
  expect(text).toContain('1e+308');
  await openText(page, 'huge.json', text);
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('Could not open “huge.json”');
  await expect(alert).toContainText(
    /root\.children\[\d\]\.keys\[0\]\.translation: expected 3 numbers between -1e6 and 1e6/,
  );
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
});

test('framing a scene at the edge of the supported range never produces NaN', async ({ page }) => {
  const scene = testScene('Far');
  const crate = scene.root.children.find((n) => n.name === 'Crate')!;
  keyNode(crate, 0, { translation: [1e6, -1e6, 1e6], scale: [1e6, 1e6, 1e6] });
  await openScene(page, scene);
  const viewport = page.getByRole('img', { name: 'Viewport' });
  await viewport.focus();
  await page.keyboard.press('Home');
  await selectCrate(page);
  await viewport.focus();
  await page.keyboard.press('f');
  // The navigator still shows its axes (a NaN camera blanks it) and nothing logged an error
  // (the test fixture fails on any console error, e.g. three's "Computed radius is NaN").
  const navigator = page.getByRole('group', { name: 'View orientation' });
  await expect(navigator.getByRole('button').first()).toBeVisible();
});
