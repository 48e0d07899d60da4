// The graph editor (issue 11) through the real app, by accessible names and
// real mouse / keyboard input: switching the timeline area to Graph (the
// radio group and Ctrl+Tab), the channel list, selecting a key on its curve,
// setting it to Constant from the T menu and seeing the viewport hold,
// dragging a key in value and a Bezier handle — each one undo step — and a
// screenshot of a Bezier curve. Key points are found on the canvas through
// the same view transform the panel uses (view.ts, draw.ts) after Home.

import type { Locator, Page } from '@playwright/test';
import {
  addNode,
  createMesh,
  createScene,
  keyHandles,
  keyNode,
  type ReadonlySceneNode,
  ROOT_ID,
  type Scene,
} from '../../src/scene/index.ts';
import { plotRect } from '../../src/ui/animation/graph/draw.ts';
import {
  frameAllWindow,
  frameToX,
  type GraphWindow,
  valueToY,
} from '../../src/ui/animation/graph/view.ts';
import { expect, menu, openApp, openScene, test, treeItem } from './app.ts';

/** Box: translation X 0 → 4 (frame 20) → 2 (frame 40), linear; Y and Z stay 0. */
function graphScene(): Scene {
  const scene = createScene({ name: 'Graph test', endFrame: 40 });
  scene.interpolation = 'linear';
  const box = createMesh(scene, 'box', 'Box');
  addNode(scene, ROOT_ID, box);
  keyNode(box, 20, { translation: [4, 0, 0] });
  keyNode(box, 40, { translation: [2, 0, 0] });
  return scene;
}

/** A mesh's curves, in channel-list order. */
const TRANSFORM_CURVES = ['Translation', 'Rotation', 'Scale'].flatMap((channel) =>
  ['X', 'Y', 'Z'].map((axis) => `${channel} ${axis}`),
);

function graph(page: Page): Locator {
  return page.getByRole('region', { name: 'Graph editor' });
}

function plot(page: Page): Locator {
  return graph(page).getByRole('application', { name: 'Curves' });
}

function boxId(page: Page): Promise<string> {
  return page.evaluate(() => window.keyframeEditor.scene.root.children[0].id);
}

function boxNode(page: Page): Promise<ReadonlySceneNode> {
  return page.evaluate(() =>
    JSON.parse(JSON.stringify(window.keyframeEditor.scene.root.children[0])),
  );
}

/** Opens the scene, selects Box, switches to Graph and shows only Translation X (then frames it with Home). */
async function openGraph(page: Page): Promise<void> {
  await openApp(page);
  await openScene(page, graphScene());
  await treeItem(page, 'Box').click();
  await page.getByRole('radio', { name: 'Graph' }).check();
  await expect(graph(page)).toBeVisible();
  for (const name of ['Translation Y', 'Translation Z', 'Rotation X', 'Rotation Y', 'Rotation Z']) {
    await graph(page).getByRole('listitem', { name }).getByRole('checkbox').uncheck();
  }
  await hideCurves(page, ['Scale X', 'Scale Y', 'Scale Z']);
  await plot(page).focus();
  await page.keyboard.press('Home');
}

/** Where frame / value is drawn in the page, for Translation X framed by Home (keys 0…40, values lo…hi). */
async function pointOf(page: Page, frame: number, value: number, lo = 0, hi = 4) {
  const box = (await plot(page).boundingBox())!;
  const rect = plotRect(Math.floor(box.width), Math.floor(box.height));
  const w: GraphWindow = frameAllWindow(0, 40, lo, hi);
  return { x: box.x + frameToX(w, rect, frame), y: box.y + valueToY(w, rect, value) };
}

/** A real mouse drag from `a` to `b` (page px). */
async function drag(
  page: Page,
  a: { x: number; y: number },
  b: { x: number; y: number },
  steps = 6,
): Promise<void> {
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps });
  await page.mouse.up();
}

/** Unticks "Show <name>" in the channel list for each name. */
async function hideCurves(page: Page, names: readonly string[]): Promise<void> {
  for (const name of names) {
    await graph(page)
      .getByRole('checkbox', { name: `Show ${name}` })
      .uncheck();
  }
}

/** The share of pixels (0…1) that differ noticeably between two PNG screenshots of the same size. */
async function differingShare(page: Page, a: Buffer, b: Buffer): Promise<number> {
  return page.evaluate(
    async ([a64, b64]) => {
      const read = async (b64: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const [pa, pb] = [await read(a64), await read(b64)];
      let differing = 0;
      for (let i = 0; i < pa.length; i += 4) {
        const d =
          Math.abs(pa[i] - pb[i]) +
          Math.abs(pa[i + 1] - pb[i + 1]) +
          Math.abs(pa[i + 2] - pb[i + 2]);
        if (d > 24) differing++;
      }
      return differing / (pa.length / 4);
    },
    [a.toString('base64'), b.toString('base64')],
  );
}

function translationX(page: Page, frame: number): Promise<number> {
  return page.evaluate((f) => {
    const ed = window.keyframeEditor;
    ed.goToFrame(f);
    return ed.poseOf(ed.scene.root.children[0].id).translation[0];
  }, frame);
}

test('switches the timeline area between the dope sheet and the graph (radio group, Ctrl+Tab)', async ({
  page,
}) => {
  await openApp(page);
  await openScene(page, graphScene());
  await treeItem(page, 'Box').click();
  const dope = page.getByRole('region', { name: 'Dope sheet' });
  await expect(page.getByRole('radio', { name: 'Dope sheet' })).toBeChecked();
  await expect(dope).toBeVisible();
  await expect(graph(page)).toBeHidden();
  await page.getByRole('radio', { name: 'Graph' }).check();
  await expect(graph(page)).toBeVisible();
  await expect(dope).toBeHidden();
  const names = await graph(page)
    .getByRole('listitem')
    .evaluateAll((items) => items.map((i) => i.getAttribute('aria-label')));
  expect(names).toEqual(['Box', ...TRANSFORM_CURVES]);
  await plot(page).focus();
  await page.keyboard.press('Control+Tab');
  await expect(dope).toBeVisible();
  await expect(page.getByRole('radio', { name: 'Dope sheet' })).toBeChecked();
  await page.keyboard.press('Control+Tab');
  await expect(graph(page)).toBeVisible();
});

test('selects a key on its curve, sets it to Constant from the T menu, the viewport holds; undo', async ({
  page,
}) => {
  await openGraph(page);
  const id = await boxId(page);
  const key = await pointOf(page, 20, 4);
  await page.mouse.click(key.x, key.y);
  await expect(graph(page).getByRole('status')).toHaveText('1 key selected');
  expect(await page.evaluate(() => window.keyframeEditor.keySelection)).toEqual([
    { nodeId: id, channel: 'translation', frame: 20 },
  ]);
  await page.keyboard.press('t');
  const modes = page.getByRole('menu', { name: 'Interpolation of 1 key' });
  await expect(modes).toBeVisible();
  await expect(modes.getByRole('menuitem', { name: 'Smooth' })).toHaveAttribute(
    'aria-disabled',
    'true',
  );
  await modes.getByRole('menuitem', { name: 'Constant' }).click();
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).toMatch(/Constant/);
  // Held at 4 from frame 20 until the key at 40: the viewport shows the same picture at 25 and 35
  // (the playhead's frame readout aside), where Linear had moved the box by a whole unit.
  expect(await translationX(page, 30)).toBe(4);
  const viewport = page.getByRole('img', { name: 'Viewport' });
  await translationX(page, 30);
  await menu(page, 'View', 'Frame selection');
  const shot = async (frame: number) => {
    await translationX(page, frame);
    await page.evaluate(
      () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
    );
    return viewport.screenshot();
  };
  const at25 = await shot(25);
  expect(await differingShare(page, await shot(35), at25)).toBeLessThan(0.002);
  await plot(page).focus();
  await page.keyboard.press('Control+z');
  expect(await translationX(page, 30)).toBe(3);
  const linear25 = await shot(25);
  expect(await differingShare(page, await shot(35), linear25)).toBeGreaterThan(0.01);
});

test('drags a key in value (one undo step) and Shift locks it to time', async ({ page }) => {
  await openGraph(page);
  const key = await pointOf(page, 20, 4);
  const target = await pointOf(page, 20, 3);
  await drag(page, key, target);
  const node = await boxNode(page);
  const moved = node.keys.find((k) => k.frame === 20)!.translation![0];
  expect(moved).toBeCloseTo(3, 1);
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).toBe('Edit 1 key');
  expect(await page.evaluate(() => window.keyframeEditor.undoDepth)).toBe(2); // Open + the drag
  await plot(page).focus();
  await page.keyboard.press('Control+z');
  expect((await boxNode(page)).keys.find((k) => k.frame === 20)!.translation).toEqual([4, 0, 0]);
  // Shift: the key moves in time only (whole frames), its value stays.
  const key2 = await pointOf(page, 20, 4);
  const later = await pointOf(page, 25, 3.5);
  await page.mouse.move(key2.x, key2.y);
  await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(later.x, later.y, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  const after = await boxNode(page);
  expect(after.keys.map((k) => k.frame)).toContain(25);
  expect(after.keys.find((k) => k.frame === 25)!.translation).toEqual([4, 0, 0]);
});

test('drags a Bezier handle (one undo step)', async ({ page }) => {
  await openGraph(page);
  const key = await pointOf(page, 20, 4);
  await page.mouse.click(key.x, key.y);
  await page.keyboard.press('t');
  await page.getByRole('menu').getByRole('menuitem', { name: 'Bezier' }).click();
  const node = await boxNode(page);
  const out = keyHandles(node, 'translation', 20)!.handles[0].out;
  const handle = await pointOf(page, 20 + out[0], 4 + out[1]);
  const target = await pointOf(page, 20 + out[0], 4 + out[1] + 0.6);
  const steps = await page.evaluate(() => window.keyframeEditor.undoDepth);
  await drag(page, handle, target);
  expect(await page.evaluate(() => window.keyframeEditor.undoDepth)).toBe(steps + 1);
  const edited = keyHandles(await boxNode(page), 'translation', 20)!.handles[0].out;
  expect(edited[1]).toBeCloseTo(out[1] + 0.6, 1);
  await plot(page).focus();
  await page.keyboard.press('Control+z');
  expect(keyHandles(await boxNode(page), 'translation', 20)!.handles[0].out).toEqual(out);
});

test('box select, Delete and undo; the wheel zooms, Home frames all again', async ({ page }) => {
  await openGraph(page);
  const a = await pointOf(page, 15, 4.25);
  const b = await pointOf(page, 43, 1.5);
  await drag(page, a, b);
  await expect(graph(page).getByRole('status')).toHaveText('2 keys selected');
  await page.keyboard.press('Delete');
  expect((await boxNode(page)).keys.map((k) => k.frame)).toEqual([0]);
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).toBe('Delete 2 keys');
  await page.keyboard.press('Control+z');
  expect((await boxNode(page)).keys.map((k) => k.frame)).toEqual([0, 20, 40]);
  // Zoomed in about the pointer, the key at 20 is no longer where Home drew it…
  const key = await pointOf(page, 20, 4);
  const box = (await plot(page).boundingBox())!;
  await page.mouse.move(box.x + 100, box.y + box.height / 2);
  await page.mouse.wheel(0, -600);
  await page.mouse.click(key.x, key.y);
  await expect(graph(page).getByRole('status')).toHaveText('');
  // …and Home brings it back.
  await page.keyboard.press('Home');
  await page.mouse.click(key.x, key.y);
  await expect(graph(page).getByRole('status')).toHaveText('1 key selected');
});

test('drags a rotation key: its Euler angle changes and the quaternion follows; right-click sets Euler mode', async ({
  page,
}) => {
  await openApp(page);
  const scene = createScene({ name: 'Spin', endFrame: 40 });
  scene.interpolation = 'linear';
  const box = createMesh(scene, 'box', 'Box');
  addNode(scene, ROOT_ID, box);
  keyNode(box, 20, { rotation: [0, 0, 90] });
  keyNode(box, 40, { rotation: [0, 0, 0] });
  await openScene(page, scene);
  await treeItem(page, 'Box').click();
  await page.getByRole('radio', { name: 'Graph' }).check();
  await hideCurves(page, [
    'Translation X',
    'Translation Y',
    'Translation Z',
    'Rotation X',
    'Rotation Y',
  ]);
  await hideCurves(page, ['Scale X', 'Scale Y', 'Scale Z']);
  await plot(page).focus();
  await page.keyboard.press('Home');
  const key = await pointOf(page, 20, 90, 0, 90);
  const target = await pointOf(page, 20, 60, 0, 90);
  await drag(page, key, target);
  const z = (await boxNode(page)).keys.find((k) => k.frame === 20)!.rotation![2];
  expect(z).toBeGreaterThan(55);
  expect(z).toBeLessThan(65);
  const q = await page.evaluate(() => {
    const ed = window.keyframeEditor;
    ed.goToFrame(20);
    return ed.poseOf(ed.scene.root.children[0].id).quaternion;
  });
  const half = (z * Math.PI) / 360;
  expect(Math.abs(q[2]) - Math.sin(half)).toBeCloseTo(0, 9);
  expect(Math.abs(q[3]) - Math.cos(half)).toBeCloseTo(0, 9);
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).toBe('Edit 1 key');
  await page.mouse.click(key.x + 40, key.y + 40, { button: 'right' });
  await page.getByRole('menu').getByRole('menuitem', { name: 'Rotation: Euler angles' }).click();
  expect(await page.evaluate(() => window.keyframeEditor.undoLabel)).toBe(
    'Set Box rotation to Euler',
  );
  expect((await boxNode(page)).rotationMode).toBe('euler');
  await plot(page).focus();
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  const back = await boxNode(page);
  expect(back.rotationMode).toBeUndefined();
  expect(back.keys.find((k) => k.frame === 20)!.rotation).toEqual([0, 0, 90]);
});

test('screenshot: a Bezier curve in the graph editor', async ({ page }) => {
  await openApp(page);
  const scene = graphScene();
  keyNode(scene.root.children[0], 30, { rotation: [0, 0, 270] });
  await openScene(page, scene);
  await treeItem(page, 'Box').click();
  await page.evaluate(() => {
    const ed = window.keyframeEditor;
    const id = ed.scene.root.children[0].id;
    const refs = [0, 20].map((frame) => ({ nodeId: id, channel: 'translation' as const, frame }));
    ed.setKeyInterpolation(refs, { interpolation: 'bezier' });
    ed.selectKeys([refs[1]]);
    ed.goToFrame(12);
  });
  // A taller animation panel, as one would give a graph editor.
  const splitter = page.getByRole('separator', { name: 'Resize animation panel' });
  const bar = (await splitter.boundingBox())!;
  const middle = { x: bar.x + bar.width / 2, y: bar.y + bar.height / 2 };
  await drag(page, middle, { x: middle.x, y: middle.y - 170 }, 5);
  await page.getByRole('radio', { name: 'Graph' }).check();
  await hideCurves(page, TRANSFORM_CURVES.slice(3));
  await plot(page).focus();
  await page.keyboard.press('Home');
  await page.getByRole('img', { name: 'Viewport' }).hover({ position: { x: 5, y: 5 } });
  await expect(page.getByRole('region', { name: 'Animation' })).toHaveScreenshot(
    'graph-editor.png',
  );
});
