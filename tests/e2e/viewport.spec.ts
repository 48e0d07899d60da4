// The 3D viewport through the real app, as a user drives it: it draws the
// start-up sample (robot-arm.json), clicking an object selects it in the
// Scene tree, dragging the gizmo's X arrow moves the node by one undo step,
// W / E / R switch the gizmo, scrubbing redraws.
//
// Screen positions are found from the picture itself — the selection outline
// is drawn in the accent colour and the gizmo's X handle in red — by comparing
// screenshots before and after selecting (pixels that did not change, such as
// the orange robot or the red grid axis, never count). The PNGs are decoded
// in the page (see pixels.ts), so no image library is needed.

import { expect, type Locator, type Page, test } from '@playwright/test';
import { region, viewCheck } from './classic-helpers.ts';
import { distinctColours } from './pixels.ts';

type Rgb = readonly [number, number, number];

/** The shell's --accent: the primary selection's outline. */
const ACCENT: Rgb = [0xf2, 0xa9, 0x3b];
/** The gizmo's X handle (src/view/gizmo.ts AXIS_COLORS.x). */
const GIZMO_X: Rgb = [0xe0, 0x47, 0x3f];

/** A small node on top of a pedestal, not rotated, so its gizmo's X arrow points along world X. */
const BALL = 'Ball on A';

interface Point {
  x: number;
  y: number;
}

async function openApp(page: Page): Promise<{ canvas: Locator; errors: string[] }> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  const canvas = page.getByRole('img', { name: 'Viewport' });
  await expect(canvas).toBeVisible();
  await expect(tree(page).getByRole('treeitem', { name: BALL })).toBeVisible();
  // Lit, shaded models: far more than the clear colour and the grid.
  await expect.poll(() => distinctColours(page, canvas)).toBeGreaterThan(40);
  return { canvas, errors };
}

function tree(page: Page): Locator {
  return page.getByRole('tree', { name: 'Scene' });
}

function treeItem(page: Page, name: string): Locator {
  return tree(page).getByRole('treeitem', { name, exact: true });
}

function translationX(page: Page): Locator {
  return page.getByRole('spinbutton', { name: 'Translation X' });
}

async function numberIn(field: Locator): Promise<number> {
  return Number.parseFloat(await field.inputValue());
}

/**
 * Page-space positions of the pixels that are within `tolerance` of `colour`
 * in `after` but were not in `before` (two screenshots of `target`).
 */
async function newPixels(
  page: Page,
  target: Locator,
  before: Buffer,
  after: Buffer,
  colour: Rgb,
  tolerance: number,
): Promise<Point[]> {
  const box = (await target.boundingBox())!;
  const found = await page.evaluate(
    async ({ a, b, colour, tolerance }) => {
      const decode = async (b64: string): Promise<ImageData> => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height);
      };
      const [ia, ib] = [await decode(a), await decode(b)];
      const width = ib.width;
      const pa = ia.data;
      const pb = ib.data;
      const near = (d: Uint8ClampedArray, i: number): boolean =>
        Math.abs(d[i] - colour[0]) <= tolerance &&
        Math.abs(d[i + 1] - colour[1]) <= tolerance &&
        Math.abs(d[i + 2] - colour[2]) <= tolerance;
      const out: { x: number; y: number }[] = [];
      for (let i = 0; i < pb.length; i += 4) {
        if (near(pb, i) && !near(pa, i))
          out.push({ x: (i / 4) % width, y: Math.floor(i / 4 / width) });
      }
      return out;
    },
    { a: before.toString('base64'), b: after.toString('base64'), colour, tolerance },
  );
  return found.map((p) => ({ x: box.x + p.x + 0.5, y: box.y + p.y + 0.5 }));
}

/** Waits for `count` animation frames: a change asked for before has been drawn. */
async function frames(page: Page, count = 3): Promise<void> {
  await page.evaluate(async (n) => {
    for (let i = 0; i < n; i++) await new Promise((r) => requestAnimationFrame(r));
  }, count);
}

function centreOf(points: readonly Point[]): Point {
  const xs = points.map((p) => p.x);
  const ys = points.map((p) => p.y);
  return {
    x: (Math.min(...xs) + Math.max(...xs)) / 2,
    y: (Math.min(...ys) + Math.max(...ys)) / 2,
  };
}

/** Selects `name` in the tree and returns the centre of its selection outline on screen. */
async function selectAndLocate(page: Page, canvas: Locator, name: string): Promise<Point> {
  const before = await canvas.screenshot();
  await treeItem(page, name).click();
  await expect(treeItem(page, name)).toHaveAttribute('aria-selected', 'true');
  let outline: Point[] = [];
  await expect
    .poll(async () => {
      outline = await newPixels(page, canvas, before, await canvas.screenshot(), ACCENT, 30);
      return outline.length;
    })
    // A 2-pixel ring around a small ball, partly under the gizmo.
    .toBeGreaterThan(10);
  return centreOf(outline);
}

test('the viewport draws the sample and fills its slot', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  // The shell puts the viewport in the page's main region.
  const slot = (await page.getByRole('main').boundingBox())!;
  const drawn = (await canvas.boundingBox())!;
  expect(drawn.width).toBeCloseTo(slot.width, 0);
  expect(drawn.height).toBeCloseTo(slot.height, 0);
  // The orientation widget turns the camera: the picture changes.
  const before = await canvas.screenshot();
  await page.getByRole('button', { name: 'Top view' }).click();
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
  expect(errors).toEqual([]);
});

test('clicking an object selects it, Shift-click toggles, empty space deselects', async ({
  page,
}) => {
  const { canvas, errors } = await openApp(page);
  const ball = await selectAndLocate(page, canvas, BALL);
  const area = (await canvas.boundingBox())!;
  // In the default view (framed on the robot, looking down at the floor) the
  // top middle is empty sky and the bottom right corner is open ground, far
  // from the gizmo of whatever is selected.
  const sky = { x: area.x + area.width / 2, y: area.y + area.height * 0.06 };
  const ground = { x: area.x + area.width * 0.85, y: area.y + area.height * 0.92 };
  const selected = tree(page).locator('[aria-selected="true"]');

  await page.mouse.click(sky.x, sky.y);
  await expect(selected).toHaveCount(0);

  await page.mouse.click(ball.x, ball.y);
  await expect(treeItem(page, BALL)).toHaveAttribute('aria-selected', 'true');
  await expect(selected).toHaveCount(1);

  await page.keyboard.down('Shift');
  await page.mouse.click(ground.x, ground.y);
  await expect(treeItem(page, 'Ground')).toHaveAttribute('aria-selected', 'true');
  await expect(selected).toHaveCount(2);
  await page.mouse.click(ground.x, ground.y);
  await page.keyboard.up('Shift');
  await expect(treeItem(page, 'Ground')).toHaveAttribute('aria-selected', 'false');
  await expect(treeItem(page, BALL)).toHaveAttribute('aria-selected', 'true');

  // A plain click replaces the selection.
  await page.mouse.click(ground.x, ground.y);
  await expect(treeItem(page, 'Ground')).toHaveAttribute('aria-selected', 'true');
  await expect(selected).toHaveCount(1);
  expect(errors).toEqual([]);
});

/**
 * Selects `name` in the tree and finds its gizmo's X handle: the new red
 * pixels, grabbed near the cone (where the handle's pick shape is widest).
 * Returns where to press and the arrow's screen direction (unit vector).
 */
async function xHandle(
  page: Page,
  canvas: Locator,
  name: string,
): Promise<{ grab: Point; along: Point }> {
  const before = await canvas.screenshot();
  const centre = await selectAndLocate(page, canvas, name);
  const red = await newPixels(page, canvas, before, await canvas.screenshot(), GIZMO_X, 30);
  expect(red.length).toBeGreaterThan(20);
  const byDistance = red
    .map((p) => ({ p, d: Math.hypot(p.x - centre.x, p.y - centre.y) }))
    .sort((a, b) => a.d - b.d);
  const grab = byDistance[Math.floor(byDistance.length * 0.8)].p;
  const length = Math.hypot(grab.x - centre.x, grab.y - centre.y);
  expect(length).toBeGreaterThan(10);
  return { grab, along: { x: (grab.x - centre.x) / length, y: (grab.y - centre.y) / length } };
}

/** Presses at `from` and moves `distance` px along `along` in steps, leaving the button down. */
async function dragAlong(page: Page, from: Point, along: Point, distance: number): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) {
    const d = (i / 6) * distance;
    await page.mouse.move(from.x + along.x * d, from.y + along.y * d);
  }
}

test('a selection change draws the viewport once, gizmo and outline included', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  // Every drawn frame leaves one 'viewport-render' measure (src/view/perf.ts RENDER_MEASURE).
  await page.evaluate(() => {
    const w = window as unknown as { drawn: number };
    w.drawn = 0;
    new PerformanceObserver((list) => {
      w.drawn += list.getEntriesByName('viewport-render').length;
    }).observe({ type: 'measure' });
  });
  const drawnAfter = async (action: () => Promise<void>): Promise<number> => {
    await page.evaluate(() => {
      (window as unknown as { drawn: number }).drawn = 0;
    });
    await action();
    // Ten frames later nothing is still on its way.
    await frames(page, 10);
    return page.evaluate(() => (window as unknown as { drawn: number }).drawn);
  };
  const other = tree(page).getByRole('treeitem').nth(2);
  for (const item of [treeItem(page, BALL), other, treeItem(page, BALL)]) {
    expect(await drawnAfter(() => item.click())).toBe(1);
    await expect(item).toHaveAttribute('aria-selected', 'true');
  }
  await expect(canvas).toBeVisible();
  expect(errors).toEqual([]);
});

/** The viewport after a resize there and back, which draws everything again. */
async function fullyRedrawn(page: Page, canvas: Locator): Promise<Buffer> {
  const size = page.viewportSize()!;
  await page.setViewportSize({ width: size.width + 20, height: size.height });
  await frames(page);
  await page.setViewportSize(size);
  await frames(page);
  return canvas.screenshot();
}

test('after a selection change the viewport shows what a full redraw shows, in one view and in Four views', async ({
  page,
}) => {
  // A selection change puts back a copy of the last drawn scene and draws the
  // outline and gizmo over it (src/view/scene-image.ts); a resize draws all of
  // it again. The two pictures must be the same, pixel for pixel.
  const { canvas, errors } = await openApp(page);
  for (const layout of ['one view', 'Four views']) {
    if (layout === 'Four views') {
      await viewCheck(page, 'Four views');
      await expect(region(page, 'Top view')).toBeVisible();
    }
    for (const name of [BALL, 'Upper Arm']) {
      await frames(page);
      const before = await canvas.screenshot();
      await treeItem(page, name).click();
      await expect(treeItem(page, name)).toHaveAttribute('aria-selected', 'true');
      await frames(page);
      const selected = await canvas.screenshot();
      expect(selected.equals(before), `${layout}, ${name}: the outline moved`).toBe(false);
      const redrawn = await fullyRedrawn(page, canvas);
      expect(redrawn.equals(selected), `${layout}, ${name}: as a full redraw`).toBe(true);
    }
  }
  expect(errors).toEqual([]);
});

test('a gizmo handle under the pointer lights up, as a full redraw shows it', async ({ page }) => {
  // The highlight is the gizmo's own drawing: it is drawn over the copy of the scene.
  const { canvas, errors } = await openApp(page);
  const { grab } = await xHandle(page, canvas, BALL);
  await frames(page);
  const before = await canvas.screenshot();
  await page.mouse.move(grab.x, grab.y);
  await frames(page);
  const hovered = await canvas.screenshot();
  expect(hovered.equals(before), 'the handle lit up').toBe(false);
  expect((await fullyRedrawn(page, canvas)).equals(hovered), 'as a full redraw').toBe(true);
  expect(errors).toEqual([]);
});

test('dragging the gizmo X arrow moves the node along X in one undo step', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  const { grab, along } = await xHandle(page, canvas, BALL);
  const translationY = page.getByRole('spinbutton', { name: 'Translation Y' });
  const x0 = await numberIn(translationX(page));
  const y0 = await numberIn(translationY);

  await dragAlong(page, grab, along, 80);
  await page.mouse.up();

  await expect.poll(() => numberIn(translationX(page))).toBeGreaterThan(x0 + 0.05);
  // Constrained to X.
  expect(await numberIn(translationY)).toBeCloseTo(y0, 3);

  await page.keyboard.press('Control+z');
  await expect.poll(() => numberIn(translationX(page))).toBeCloseTo(x0, 3);
  // The drag was one step: redo brings the whole move back.
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => numberIn(translationX(page))).toBeGreaterThan(x0 + 0.05);
  expect(errors).toEqual([]);
});

test('Escape during a gizmo drag puts the node back and records nothing', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  const { grab, along } = await xHandle(page, canvas, BALL);
  const x0 = await numberIn(translationX(page));

  await dragAlong(page, grab, along, 80);
  // The inspector follows the drag preview…
  await expect.poll(() => numberIn(translationX(page))).toBeGreaterThan(x0 + 0.05);
  await page.keyboard.press('Escape');
  // …and Escape restores the node at once, before the button is released.
  await expect.poll(() => numberIn(translationX(page))).toBeCloseTo(x0, 3);
  await page.mouse.move(grab.x + along.x * 120, grab.y + along.y * 120);
  await page.mouse.up();
  expect(await numberIn(translationX(page))).toBeCloseTo(x0, 3);
  // Nothing entered the history: Undo has nothing of ours to take back.
  await page.getByRole('menuitem', { name: 'Edit' }).click();
  await expect(page.getByRole('menuitem', { name: /^Undo/ })).toBeDisabled();
  expect(errors).toEqual([]);
});

test('W / E / R switch the gizmo between translate, rotate and scale', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  await selectAndLocate(page, canvas, BALL);
  const modes = [
    { key: 'e', button: 'Rotate' },
    { key: 'r', button: 'Scale' },
    { key: 'w', button: 'Translate' },
  ];
  let shot = await canvas.screenshot();
  for (const { key, button } of modes) {
    await page.keyboard.press(key);
    await expect(page.getByRole('button', { name: button, exact: true })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    // The gizmo is redrawn in its new shape.
    const previous = shot;
    await expect.poll(async () => !(await canvas.screenshot()).equals(previous)).toBe(true);
    shot = await canvas.screenshot();
  }
  expect(errors).toEqual([]);
});

test('scrubbing the timeline redraws the animated scene', async ({ page }) => {
  const { canvas, errors } = await openApp(page);
  const before = await canvas.screenshot();
  const slider = page.getByRole('slider', { name: 'Frame' });
  const track = (await slider.boundingBox())!;
  // In the ruler along the top, away from the keyframe diamonds (a press there would drag a key).
  const y = track.y + 6;
  await page.mouse.move(track.x + track.width * 0.3, y);
  await page.mouse.down();
  await page.mouse.move(track.x + track.width * 0.45, y, { steps: 4 });
  await page.mouse.up();
  await expect
    .poll(async () => Number(await slider.getAttribute('aria-valuenow')))
    .toBeGreaterThan(0);
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
  expect(errors).toEqual([]);
});
