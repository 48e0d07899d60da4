// glTF through the menus: File ▸ "Export glTF (.glb)…" downloads
// `<scene name>.glb`, a valid binary glTF of the open document; File ▸
// "Import glTF…" and dropping a .glb add the model's hierarchy as a group
// named after the file, one undo step, and draws it with the file's own
// materials (each part picked and inspected as a "Model mesh"); a bad file is
// refused, nothing changes.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import validator from 'gltf-validator';
import { expect, menu, openApp, openScene, test, testScene, treeItem, treeNames } from './app.ts';

const LAMP = fileURLToPath(new URL('../../scenes/models/desk-lamp.glb', import.meta.url));

test('File ▸ Export glTF (.glb)… downloads <scene>.glb that the Khronos validator accepts', async ({
  page,
}) => {
  await openApp(page);
  await menu(page, 'File', 'Open sample', 'Robot arm');
  const downloading = page.waitForEvent('download');
  await menu(page, 'File', 'Export glTF (.glb)…');
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('Robot arm.glb');
  const bytes = new Uint8Array(readFileSync(await download.path()));
  expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
  const report = await validator.validateBytes(bytes);
  expect(report.issues.numErrors).toBe(0);
  expect(report.issues.numWarnings).toBe(0);
  // The robot arm's sky light is ambient, which glTF cannot hold: the user is told.
  await expect(
    page.getByRole('status').filter({ hasText: 'Exported Robot arm.glb' }),
  ).toContainText('no glTF equivalent');
});

test('the exported file holds the document’s nodes by name', async ({ page }) => {
  await openApp(page);
  await openScene(page, testScene('Shelf'));
  const downloading = page.waitForEvent('download');
  await menu(page, 'File', 'Export glTF (.glb)…');
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('Shelf.glb');
  const bytes = new Uint8Array(readFileSync(await download.path()));
  const jsonLength = new DataView(bytes.buffer).getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const names = json.nodes.map((n: { name: string }) => n.name);
  for (const node of testScene('Shelf').root.children) expect(names).toContain(node.name);
});

test('File ▸ Import glTF… adds the model as a group named after the file; Undo takes it out', async ({
  page,
}) => {
  await openApp(page);
  await openScene(page, testScene('Desk'));
  const before = await treeNames(page);
  const chooser = page.waitForEvent('filechooser');
  await menu(page, 'File', 'Import glTF…');
  await (await chooser).setFiles(LAMP);
  await expect(treeItem(page, 'desk-lamp')).toBeVisible();
  await expect(treeItem(page, 'desk-lamp')).toHaveAttribute('aria-selected', 'true');
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await expect(page.getByRole('menuitem', { name: 'Undo Import desk-lamp.glb' })).toBeVisible();
  await page.keyboard.press('Escape');
  await page.keyboard.press('Control+z');
  await expect(treeItem(page, 'desk-lamp')).toHaveCount(0);
  expect(await treeNames(page)).toEqual(before);
});

test('dropping a .glb on the window imports it (it does not replace the scene)', async ({
  page,
}) => {
  await openApp(page);
  await openScene(page, testScene('Desk'));
  const bytes = [...readFileSync(LAMP)];
  const data = await page.evaluateHandle((b) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(b)], 'desk-lamp.glb', { type: 'model/gltf-binary' }));
    return dt;
  }, bytes);
  await page.dispatchEvent('main', 'dragenter', { dataTransfer: data });
  await page.dispatchEvent('main', 'dragover', { dataTransfer: data });
  await page.dispatchEvent('main', 'drop', { dataTransfer: data });
  await expect(treeItem(page, 'desk-lamp')).toBeVisible();
  await expect(page).toHaveTitle('• Desk.json — Keyframe Editor'); // unsaved, still Desk
  await expect(treeItem(page, 'Crate')).toBeVisible();
});

test('a file that is not glTF is refused with a message naming it; the scene is unchanged', async ({
  page,
}) => {
  await openApp(page);
  await openScene(page, testScene('Desk'));
  const before = await treeNames(page);
  const chooser = page.waitForEvent('filechooser');
  await menu(page, 'File', 'Import glTF…');
  await (await chooser).setFiles({
    name: 'notes.glb',
    mimeType: 'model/gltf-binary',
    buffer: Buffer.from('just some notes'),
  });
  await expect(page.getByRole('alert').filter({ hasText: 'notes.glb' })).toContainText(
    'is not a glTF file',
  );
  expect(await treeNames(page)).toEqual(before);
});

/** Viewport pixels (CSS px, from the top left) whose colour is the lamp shade's orange-red, not grey. */
async function shadePixels(page: Page): Promise<{ x: number; y: number }[]> {
  const canvas = page.getByRole('img', { name: 'Viewport' });
  const png = await canvas.screenshot();
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const { data } = ctx.getImageData(0, 0, c.width, c.height);
    const found: { x: number; y: number }[] = [];
    for (let y = 0; y < c.height; y += 2) {
      for (let x = 0; x < c.width; x += 2) {
        const i = (y * c.width + x) * 4;
        const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
        if (r > 120 && r > g + 50 && r > b + 60) found.push({ x, y });
      }
    }
    return found;
  }, png.toString('base64'));
}

test('an imported model is drawn with its own materials, picked and inspected as its parts', async ({
  page,
}) => {
  await openApp(page);
  await menu(page, 'File', 'New');
  const chooser = page.waitForEvent('filechooser');
  await menu(page, 'File', 'Import glTF…');
  await (await chooser).setFiles(LAMP);
  await expect(treeItem(page, 'desk-lamp')).toBeVisible();
  // The placeholder is a grey wire box: the shade's orange-red appears once the model has decoded.
  await page.getByRole('img', { name: 'Viewport' }).focus();
  await page.keyboard.press('Home');
  await expect.poll(async () => (await shadePixels(page)).length).toBeGreaterThan(40);

  // A click on the shade selects the scene node of that glTF node, nothing below it.
  const pixels = await shadePixels(page);
  const middle = pixels[Math.floor(pixels.length / 2)];
  await page.getByRole('img', { name: 'Viewport' }).click({ position: middle });
  await expect(treeItem(page, 'Shade')).toHaveAttribute('aria-selected', 'true');

  const inspector = page.getByRole('complementary', { name: 'Inspector' });
  await expect(inspector.getByText('Model mesh', { exact: true }).first()).toBeVisible();
  await expect(inspector.getByLabel('Model file')).toHaveText('desk-lamp.glb');
  await expect(inspector.getByLabel('glTF node')).toContainText('Shade');
  await expect(inspector.getByLabel('Triangles')).toHaveText(/^[1-9]\d*$/);
  // Not editable as a primitive: no Primitive select, no size fields.
  await expect(inspector.getByRole('combobox', { name: 'Primitive' })).toHaveCount(0);
});

test('the Reading lamp sample opens with its imported lamp drawn, animated like any node', async ({
  page,
}) => {
  await openApp(page);
  await menu(page, 'File', 'Open sample', 'Reading lamp');
  await expect(page).toHaveTitle(/reading-lamp.json/);
  await expect(treeItem(page, 'Desk lamp')).toBeVisible();
  // The model decodes from the scene's own assets: the shade's colour appears (a placeholder is grey wire).
  await expect.poll(async () => (await shadePixels(page)).length).toBeGreaterThan(40);
  const atStart = await shadePixels(page);
  // At frame 105 the lamp has swivelled and leans in over the book: the shade is elsewhere.
  const frame = page.getByLabel('Current frame', { exact: true });
  await frame.fill('105');
  await frame.press('Enter');
  await expect
    .poll(async () => {
      const now = await shadePixels(page);
      const centre = (ps: { x: number; y: number }[]) =>
        ps.reduce((sum, p) => sum + p.x, 0) / Math.max(1, ps.length);
      return Math.abs(centre(now) - centre(atStart));
    })
    .toBeGreaterThan(20);
});
