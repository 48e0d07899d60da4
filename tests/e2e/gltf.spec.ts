// glTF through the menus: File ▸ "Export glTF (.glb)…" downloads
// `<scene name>.glb`, a valid binary glTF of the open document.

import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';
import { expect, menu, openApp, openScene, test, testScene } from './app.ts';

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
