// Files: New (with the unsaved-changes confirmation), Open… (file input,
// Ctrl+O, dropping a file), the bundled samples, legacy files, Save / Save As
// round trips, and bad files: an alert quoting the loader, nothing else changes.

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { basename, extname, join, resolve } from 'node:path';
import type { Page } from '@playwright/test';
import {
  importLegacyScene,
  parseScene,
  type Scene,
  type SceneNode,
  serializeScene,
} from '../../src/scene/index.ts';
import {
  expect,
  menu,
  openApp,
  openScene,
  openText,
  test,
  testScene,
  tree,
  treeItem,
  treeNames,
} from './app.ts';

const SCENES_DIR = resolve('scenes');
const LEGACY_DIR = resolve('tests/fixtures/legacy');
// The original course's scene files, when this machine has them (not in the repo).
const REAL_DIR = resolve('../shared/fixtures/cs4621');

const samples = readdirSync(SCENES_DIR)
  .filter((f) => f.endsWith('.json') && !f.endsWith('.schema.json'))
  .sort();
const legacyFixtures = existsSync(LEGACY_DIR)
  ? readdirSync(LEGACY_DIR).filter((f) => /\.(txt|ya?ml)$/.test(f))
  : [];
const realFixtures = existsSync(REAL_DIR)
  ? ['scene', 'animation'].flatMap((sub) =>
      existsSync(join(REAL_DIR, sub))
        ? readdirSync(join(REAL_DIR, sub))
            .filter((f) => f.endsWith('.txt'))
            .map((f) => join(REAL_DIR, sub, f))
        : [],
    )
  : [];
if (realFixtures.length === 0) {
  console.warn(`files.spec: no CS 4621 scene files at ${REAL_DIR}: their open tests are not run`);
}

/** Node names in the outliner's order when everything is expanded. */
function flatNames(scene: Scene): string[] {
  const names: string[] = [];
  const visit = (node: SceneNode) => {
    for (const c of node.children) {
      names.push(c.name);
      visit(c);
    }
  };
  visit(scene.root);
  return names;
}

/** The loader's message for bad input (what the alert must quote). */
function loaderMessage(load: () => unknown): string {
  try {
    load();
  } catch (error) {
    return (error as Error).message;
  }
  throw new Error('expected the loader to refuse this input');
}

/** Checks the outliner against a scene: the object count and the first rows (the rest is virtualised). */
async function expectTreeShows(page: Page, scene: Scene): Promise<void> {
  const names = flatNames(scene);
  await expect(page.getByRole('region', { name: 'Outliner' })).toContainText(
    names.length === 1 ? '1 object' : `${names.length} objects`,
  );
  const shown = await treeNames(page);
  const n = Math.min(names.length, 12);
  expect(shown.slice(0, n)).toEqual(names.slice(0, n));
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('the robot arm sample is open at start-up, clean', async ({ page }) => {
  const robot = parseScene(readFileSync(join(SCENES_DIR, 'robot-arm.json'), 'utf8'));
  await expect(page).toHaveTitle('robot-arm.json — Keyframe Editor');
  await expect(page.getByTitle(`Scene “${robot.name}” in robot-arm.json`)).toHaveText(robot.name);
  await expectTreeShows(page, robot);
  await menu(page, 'Edit');
  await expect(page.getByRole('menuitem', { name: 'Undo', exact: true })).toHaveAttribute(
    'aria-disabled',
    'true',
  );
});

for (const file of samples) {
  test(`File ▸ Open sample ▸ opens ${file}`, async ({ page }) => {
    const scene = parseScene(readFileSync(join(SCENES_DIR, file), 'utf8'));
    const stem = basename(file, '.json').replace(/[-_]+/g, ' ');
    const label = stem.charAt(0).toUpperCase() + stem.slice(1);
    await openScene(page, testScene()); // start from something else
    await menu(page, 'File', 'Open sample', label);
    await expect(page).toHaveTitle(`${file} — Keyframe Editor`);
    await expectTreeShows(page, scene);
  });
}

for (const file of legacyFixtures) {
  test(`opens the legacy file ${file}`, async ({ page }) => {
    const text = readFileSync(join(LEGACY_DIR, file), 'utf8');
    const scene = importLegacyScene(text, { name: basename(file, extname(file)) });
    await openText(page, file, text);
    await expect(page).toHaveTitle(`${file} — Keyframe Editor`);
    await expectTreeShows(page, scene);
  });
}

for (const path of realFixtures) {
  test(`opens the original course file ${basename(path)}`, async ({ page }) => {
    const text = readFileSync(path, 'utf8');
    const scene = importLegacyScene(text, { name: basename(path, '.txt') });
    await openText(page, basename(path), text);
    await expect(page).toHaveTitle(`${basename(path)} — Keyframe Editor`);
    await expectTreeShows(page, scene);
    await expect(page.getByRole('alert')).toHaveCount(0);
  });
}

test('Open… and Ctrl+O show the file picker for scene files', async ({ page }) => {
  await expect(page.getByLabel('Open scene file')).toHaveAttribute(
    'accept',
    '.json,.txt,.yaml,.yml',
  );
  let chooser = page.waitForEvent('filechooser');
  await menu(page, 'File', 'Open…');
  await (await chooser).setFiles({
    name: 'Picked.json',
    mimeType: 'application/json',
    buffer: Buffer.from(serializeScene(testScene('Picked'))),
  });
  await expect(page).toHaveTitle('Picked.json — Keyframe Editor');
  chooser = page.waitForEvent('filechooser');
  await page.keyboard.press('Control+o');
  expect((await chooser).isMultiple()).toBe(false);
});

test('dropping a file on the window opens it', async ({ page }) => {
  const text = serializeScene(testScene('Dropped'));
  const data = await page.evaluateHandle((t) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], 'Dropped.json', { type: 'application/json' }));
    return dt;
  }, text);
  await page.dispatchEvent('main', 'dragenter', { dataTransfer: data });
  await expect(page.getByText('Drop to open')).toBeVisible();
  await page.dispatchEvent('main', 'dragover', { dataTransfer: data });
  await page.dispatchEvent('main', 'drop', { dataTransfer: data });
  await expect(page.getByText('Drop to open')).toBeHidden();
  await expect(page).toHaveTitle('Dropped.json — Keyframe Editor');
  await expect(treeItem(page, 'Crate')).toBeVisible();
});

test('Save As… renames, downloads <name>.json, and opening it gives the same scene', async ({
  page,
}) => {
  await openScene(page, testScene());
  await treeItem(page, 'Crate').click();
  await menu(page, 'Add', 'Torus');
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');

  await menu(page, 'File', 'Save As…');
  const dialog = page.getByRole('dialog', { name: 'Save As' });
  const name = dialog.getByLabel('Scene name');
  await expect(name).toHaveValue('Test scene');
  await name.fill('Round trip');
  const downloading = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Save' }).click();
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('Round trip.json');
  const saved = readFileSync(await download.path(), 'utf8');
  await expect(page).toHaveTitle('Round trip.json — Keyframe Editor');
  const before = await treeNames(page);

  await menu(page, 'File', 'Open sample', 'Robot arm');
  await expect(treeItem(page, 'Crate')).toHaveCount(0);
  await page.getByLabel('Open scene file').setInputFiles(await download.path());
  // The title names the file opened: Playwright keeps downloads under a generated name.
  await expect(page).toHaveTitle(`${basename(await download.path())} — Keyframe Editor`);
  expect(await treeNames(page)).toEqual(before);
  // Saving the reopened scene writes the same file.
  const again = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  expect(readFileSync(await (await again).path(), 'utf8')).toBe(saved);
});

test('Save As… can be cancelled, and refuses an empty name', async ({ page }) => {
  await openScene(page, testScene());
  await menu(page, 'File', 'Save As…');
  const dialog = page.getByRole('dialog', { name: 'Save As' });
  await dialog.getByLabel('Scene name').fill('  ');
  await dialog.getByRole('button', { name: 'Save' }).click();
  await expect(dialog).toContainText('Enter a name.');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
});

test('New asks before discarding unsaved changes', async ({ page }) => {
  await openScene(page, testScene());
  // Clean: no question.
  await menu(page, 'File', 'New');
  await expect(page.getByRole('dialog')).toHaveCount(0);
  await expect(tree(page).getByRole('treeitem')).toHaveCount(0);
  await expect(page).toHaveTitle('Untitled.json — Keyframe Editor');
  await expect(tree(page)).toContainText('Empty scene');

  await menu(page, 'Add', 'Box');
  await menu(page, 'File', 'New');
  const dialog = page.getByRole('dialog');
  await expect(dialog).toContainText('unsaved changes');
  await expect(dialog.getByRole('button', { name: 'Cancel' })).toBeFocused();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(treeItem(page, 'Box')).toBeVisible();
  await menu(page, 'File', 'New');
  await page.getByRole('dialog').getByRole('button', { name: 'Discard changes' }).click();
  await expect(treeItem(page, 'Box')).toHaveCount(0);
  await expect(page).toHaveTitle('Untitled.json — Keyframe Editor');
});

test('Open asks before discarding unsaved changes, and only for a good file', async ({ page }) => {
  await openScene(page, testScene());
  await menu(page, 'Add', 'Box');
  await expect(treeItem(page, 'Box')).toBeVisible();

  // A bad file is refused without a question, and the edit stays.
  await openText(page, 'bad.json', '{ "format": ');
  await expect(page.getByRole('alert').filter({ hasText: 'bad.json' })).toBeVisible();
  await expect(page.getByRole('dialog')).toHaveCount(0);
  await expect(treeItem(page, 'Box')).toBeVisible();

  // A good one asks; Cancel keeps the work.
  await menu(page, 'File', 'Open sample', 'Robot arm');
  const dialog = page.getByRole('dialog');
  await expect(dialog).toContainText('unsaved changes');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(treeItem(page, 'Box')).toBeVisible();
  await expect(page).toHaveTitle(/Test scene/);

  // Discard changes opens it.
  await menu(page, 'File', 'Open sample', 'Robot arm');
  await page.getByRole('dialog').getByRole('button', { name: 'Discard changes' }).click();
  await expect(treeItem(page, 'Upper Arm')).toBeVisible();
  await expect(treeItem(page, 'Box')).toHaveCount(0);
});

const BAD_FILES = [
  {
    name: 'broken.json',
    text: '{ "format": "keyframe-editor-scene", "version": 1, "name": ',
    load: (t: string) => parseScene(t),
  },
  {
    name: 'broken.yaml',
    text: 'frames: {0: 0\nroot:\n  name: [Root\n',
    load: (t: string) => importLegacyScene(t, { name: 'broken' }),
  },
  {
    name: 'wrong.json',
    text: JSON.stringify({ format: 'keyframe-editor-scene', version: 1, name: 'X', fps: -3 }),
    load: (t: string) => parseScene(t),
  },
];

for (const bad of BAD_FILES) {
  test(`a bad file (${bad.name}) shows the loader's message and changes nothing`, async ({
    page,
  }) => {
    const message = loaderMessage(() => bad.load(bad.text));
    await openScene(page, testScene());
    // Some state the failed open must leave alone: an edit, a selection, a frame.
    await treeItem(page, 'Crate').click();
    await menu(page, 'Add', 'Cone');
    await page.getByRole('img', { name: 'Viewport' }).focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const names = await treeNames(page);
    const title = await page.title();

    await openText(page, bad.name, bad.text);
    const alert = page.getByRole('alert');
    await expect(alert).toContainText(`Could not open “${bad.name}”`);
    await expect(alert).toContainText(message);
    expect(await treeNames(page)).toEqual(names);
    await expect(page).toHaveTitle(title);
    await expect(treeItem(page, 'Cone')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute('aria-valuenow', '2');
    await menu(page, 'Edit');
    await expect(page.getByRole('menuitem', { name: 'Undo Add Cone' })).toBeVisible();
    await page.keyboard.press('Escape');

    await alert.getByRole('button', { name: 'Dismiss' }).click();
    await expect(page.getByRole('alert')).toHaveCount(0);
  });
}
