// Our renders of the three shared CS 4621 scenes in Four views with Classic
// lighting, next to the screenshots the original modeler made of the same
// files in 2013 (../shared/fixtures/cs4621/reference; never copied here).
// The references' cameras differ from ours (the user had panned the
// orthographic views, and the window is smaller), so the comparison uses
// statistics a camera change does not spoil (colour-stats.ts):
//   - the mean CIELAB colour of the perspective view's foreground, within
//     ΔE*ab 10 of the reference's (Physical, today's look, misses it by far);
//   - the share of dark (unlit, nearly black) pixels of the foreground of
//     the Front and Right views together, within 0.15 of the reference's.
// The measured figures are attached to each test (annotations) for the note.

import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from '@playwright/test';
import { expect, openApp, openText, test } from './app.ts';
import { PICTURE_ONLY, viewCheck } from './classic-helpers.ts';
import { type ColourStats, type Crop, colourStats, deltaE76 } from './colour-stats.ts';

const SHARED = resolve('../shared/fixtures/cs4621');
const SCENES = ['house', 'tea_table', 'trs_test'];
const present = SCENES.every((name) => existsSync(resolve(SHARED, 'reference', `${name}.png`)));
if (!present) {
  console.warn(
    `\n*** cs4621 reference renders NOT FOUND at ${SHARED}: the 2013 comparison tests are SKIPPED ***\n`,
  );
}

/**
 * Where the 2013 window (914 × 714 screenshot) drew its four views: 365 × 253
 * pixel quarters inside a 2-pixel grey cross at x 432–433, y 378–379; the same
 * in all three references.
 */
const REFERENCE_VIEWS: Record<'front' | 'right' | 'perspective', Crop> = {
  front: { x: 434, y: 124, width: 365, height: 254 },
  right: { x: 68, y: 380, width: 364, height: 253 },
  perspective: { x: 434, y: 380, width: 365, height: 253 },
};

const MAX_DELTA_E = 10;
const MAX_DARK_SHARE_DIFFERENCE = 0.15;
const PHYSICAL_BACKGROUND = [0x1b, 0x1e, 0x25] as const;

/** Dark share of several images' foregrounds together (weighted by their foreground sizes). */
function pooledDarkShare(stats: readonly ColourStats[]): number {
  const foreground = stats.reduce((n, s) => n + s.foreground, 0);
  return stats.reduce((n, s) => n + s.darkShare * s.foreground, 0) / Math.max(1, foreground);
}

async function viewStats(page: Page, background?: readonly [number, number, number]) {
  const shot = (name: string) =>
    page.getByRole('region', { name, exact: true }).screenshot({ style: PICTURE_ONLY });
  const perspective = await colourStats(page, await shot('Perspective view'), { background });
  const front = await colourStats(page, await shot('Front view'), { background });
  const right = await colourStats(page, await shot('Right view'), { background });
  return { perspective, orthoDark: pooledDarkShare([front, right]) };
}

const fmt = (v: readonly number[]) => `(${v.map((x) => x.toFixed(1)).join(', ')})`;

for (const name of SCENES) {
  test(`${name}: Four views in Classic lighting match the 2013 render's colours`, async ({
    page,
  }) => {
    test.skip(!present, `the cs4621 reference renders are not at ${SHARED}`);
    await openApp(page);
    const text = readFileSync(resolve(SHARED, 'scene', `${name}.txt`), 'utf8');
    await openText(page, `${name}.txt`, text);
    await expect(page.getByRole('combobox', { name: 'Lighting' })).toHaveValue('classic');
    await viewCheck(page, 'Show grid'); // the 2013 views had no grid
    await viewCheck(page, 'Four views');
    await expect(page.getByRole('region', { name: 'Perspective view' })).toBeVisible();
    await expect(page.locator('.kf-viewport')).toHaveScreenshot(`four-views-classic-${name}.png`);

    const reference = readFileSync(resolve(SHARED, 'reference', `${name}.png`));
    const ref = await colourStats(page, reference, { crop: REFERENCE_VIEWS.perspective });
    const refOrthoDark = pooledDarkShare([
      await colourStats(page, reference, { crop: REFERENCE_VIEWS.front }),
      await colourStats(page, reference, { crop: REFERENCE_VIEWS.right }),
    ]);
    const classic = await viewStats(page);
    const deltaE = deltaE76(classic.perspective.meanLab, ref.meanLab);

    // Today's look, for contrast: the same views in Physical lighting.
    await page.getByRole('combobox', { name: 'Lighting' }).selectOption('physical');
    // Drawn once the grey background has replaced the black one.
    await expect
      .poll(
        async () =>
          (await colourStats(page, await page.locator('.kf-viewport').screenshot())).coverage,
      )
      .toBeGreaterThan(0.95);
    const physical = await viewStats(page, PHYSICAL_BACKGROUND);
    const physicalDeltaE = deltaE76(physical.perspective.meanLab, ref.meanLab);

    test.info().annotations.push({
      type: 'measured',
      description:
        `${name}: perspective mean L*a*b* ours ${fmt(classic.perspective.meanLab)} vs 2013 ${fmt(ref.meanLab)}, ` +
        `ΔE*ab ${deltaE.toFixed(2)} (Physical ${physicalDeltaE.toFixed(2)}); ` +
        `dark share of Front+Right ours ${classic.orthoDark.toFixed(3)} vs 2013 ${refOrthoDark.toFixed(3)} ` +
        `(Physical ${physical.orthoDark.toFixed(3)}); perspective dark share ours ` +
        `${classic.perspective.darkShare.toFixed(3)} vs 2013 ${ref.darkShare.toFixed(3)}`,
    });
    console.log(test.info().annotations.at(-1)?.description);

    expect(classic.perspective.foreground).toBeGreaterThan(1000);
    expect(deltaE).toBeLessThanOrEqual(MAX_DELTA_E);
    expect(Math.abs(classic.orthoDark - refOrthoDark)).toBeLessThanOrEqual(
      MAX_DARK_SHARE_DIFFERENCE,
    );
    // The checks tell the looks apart: today's washed-out render fails both.
    expect(physicalDeltaE).toBeGreaterThan(MAX_DELTA_E);
    expect(Math.abs(physical.orthoDark - refOrthoDark)).toBeGreaterThan(MAX_DARK_SHARE_DIFFERENCE);
  });
}
