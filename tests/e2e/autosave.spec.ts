// Never lose work, in the real app: the document is autosaved to IndexedDB
// (read back here with the raw IndexedDB API) and restored after a reload
// with a notice; Start fresh; a bad file changes nothing; the unsaved-changes
// guards; two tabs; and storage that is missing or full.

import type { BrowserContext, Page } from '@playwright/test';
import { serializeScene } from '../../src/scene/index.ts';
import { expect, menu, openApp, openScene, openText, test, testScene, treeItem } from './app.ts';

interface StoredSlot {
  slot: string;
  rev: number;
  dirty: boolean;
  sourceName: string;
  sceneName: string;
  /** Node name -> translation of its frame-0 key. */
  nodes: Record<string, number[]>;
}

/** What the app's autosave store holds, one entry per slot (tab). Does not create the database. */
function storedSlots(page: Page): Promise<StoredSlot[]> {
  return page.evaluate(async () => {
    const db = await new Promise<IDBDatabase | null>((resolve) => {
      const request = indexedDB.open('keyframe-editor');
      // Creating it here would leave it without the app's object store.
      request.onupgradeneeded = () => request.transaction?.abort();
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => resolve(null);
    });
    if (db === null) return [];
    try {
      if (!db.objectStoreNames.contains('autosave')) return [];
      const store = db.transaction('autosave').objectStore('autosave');
      const read = <T>(request: IDBRequest<T>) =>
        new Promise<T>((resolve, reject) => {
          request.onsuccess = () => resolve(request.result);
          request.onerror = () => reject(request.error);
        });
      const [keys, values] = await Promise.all([read(store.getAllKeys()), read(store.getAll())]);
      const byKey = new Map(keys.map((k, i) => [String(k), values[i]]));
      const slots = [];
      for (const [key, value] of byKey) {
        if (!key.endsWith('/manifest')) continue;
        const m = value as {
          slot: string;
          rev: number;
          dirty: boolean;
          sourceName: string;
          scene: { name: string };
          records: string[];
        };
        const nodes: Record<string, number[]> = {};
        for (const recordKey of m.records) {
          const record = byKey.get(recordKey) as
            | { name: string; keys: { translation?: number[] }[] }
            | undefined;
          if (record !== undefined) nodes[record.name] = record.keys[0]?.translation ?? [];
        }
        slots.push({
          slot: m.slot,
          rev: m.rev,
          dirty: m.dirty,
          sourceName: m.sourceName,
          sceneName: m.scene.name,
          nodes,
        });
      }
      return slots;
    } finally {
      db.close();
    }
  });
}

/** Waits until the only stored slot satisfies `check`. */
async function waitForAutosave(page: Page, check: (slot: StoredSlot) => boolean): Promise<void> {
  await expect
    .poll(async () => (await storedSlots(page)).filter(check).length, {
      message: 'autosaved',
    })
    .toBe(1);
}

function field(page: Page, name: string) {
  return page.getByLabel(name, { exact: true });
}

function restoredNotice(page: Page) {
  return page.getByRole('status').filter({ hasText: 'Restored your unsaved work' });
}

async function moveCrate(page: Page, x: string): Promise<void> {
  await treeItem(page, 'Crate').click();
  const input = field(page, 'Translation X');
  await input.fill(x);
  await input.press('Enter');
  await expect(input).toHaveValue(Number(x).toFixed(3));
}

async function reload(page: Page): Promise<void> {
  await page.reload();
  await expect(page.getByRole('tree', { name: 'Scene' })).toBeVisible();
}

/** Opens the test scene and moves Crate to x = 4.5 (one undoable step, autosaved). */
async function editTestScene(page: Page): Promise<void> {
  await openScene(page, testScene());
  await waitForAutosave(page, (s) => !s.dirty && 'Crate' in s.nodes);
  await moveCrate(page, '4.5');
  await waitForAutosave(page, (s) => s.dirty && s.nodes.Crate?.[0] === 4.5);
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('an edit is autosaved within a second and restored after a reload, with a notice', async ({
  page,
}) => {
  // A clean start: nothing to restore, no notice.
  await expect(restoredNotice(page)).toHaveCount(0);
  await editTestScene(page);
  await reload(page);
  await expect(restoredNotice(page)).toBeVisible();
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await treeItem(page, 'Crate').click();
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  // Restored work is in no file: still marked unsaved.
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');
  // The notice can be dismissed.
  await restoredNotice(page).getByRole('button', { name: 'Dismiss' }).click();
  await expect(restoredNotice(page)).toHaveCount(0);
});

test('a clean document comes back without the notice', async ({ page }) => {
  await openScene(page, testScene());
  await waitForAutosave(page, (s) => !s.dirty && 'Crate' in s.nodes);
  await reload(page);
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(page).toHaveTitle('Test scene.json — Keyframe Editor');
  await expect(restoredNotice(page)).toHaveCount(0);
});

test('Start fresh opens the default scene; the restored work is kept until the next change', async ({
  page,
}) => {
  await editTestScene(page);
  await reload(page);
  await restoredNotice(page).getByRole('button', { name: 'Start fresh' }).click();
  await expect(treeItem(page, 'Turret')).toBeVisible();
  await expect(treeItem(page, 'Crate')).toHaveCount(0);
  await expect(page.getByRole('status').filter({ hasText: 'Started fresh' })).toBeVisible();
  await expect(page).toHaveTitle('robot-arm.json — Keyframe Editor');

  // Not autosaved by itself: a reload still offers the restored work.
  await reload(page);
  await expect(restoredNotice(page)).toBeVisible();
  await expect(treeItem(page, 'Crate')).toBeVisible();

  // Undoable: Edit ▸ Undo brings the restored work back (still unsaved), Redo the fresh scene.
  await restoredNotice(page).getByRole('button', { name: 'Start fresh' }).click();
  await expect(treeItem(page, 'Turret')).toBeVisible();
  await menu(page, 'Edit', 'Undo Open robot-arm.json');
  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');
  await menu(page, 'Edit', 'Redo Open robot-arm.json');
  await expect(treeItem(page, 'Turret')).toBeVisible();

  // A new change after Start fresh: the fresh scene is what is kept.
  await treeItem(page, 'Turret').dblclick();
  const rename = page.getByRole('textbox', { name: 'Rename' });
  await rename.fill('Tower');
  await rename.press('Enter');
  await waitForAutosave(page, (s) => 'Tower' in s.nodes);
  await reload(page);
  await expect(treeItem(page, 'Tower')).toBeVisible();
  await expect(treeItem(page, 'Crate')).toHaveCount(0);
});

test('a rejected file changes nothing: document, undo, autosave', async ({ page }) => {
  await editTestScene(page);
  const [before] = await storedSlots(page);
  await openText(
    page,
    'broken.json',
    '{ "format": "keyframe-editor-scene", "version": 1, "name": ',
  );
  await expect(
    page.getByRole('alert').filter({ hasText: 'Could not open “broken.json”' }),
  ).toBeVisible();
  await openText(page, 'broken.yaml', 'root: [unclosed');
  await expect(page.getByRole('alert').filter({ hasText: 'broken.yaml' })).toBeVisible();

  await expect(treeItem(page, 'Crate')).toBeVisible();
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  await page.getByRole('menubar').getByRole('menuitem', { name: 'Edit', exact: true }).click();
  await expect(page.getByRole('menuitem', { name: 'Undo Move Crate' })).toBeVisible();
  await page.keyboard.press('Escape');

  // The reload flushes anything pending: nothing was, so the same snapshot comes back.
  await reload(page);
  await expect(restoredNotice(page)).toBeVisible();
  await treeItem(page, 'Crate').click();
  await expect(field(page, 'Translation X')).toHaveValue('4.500');
  const [after] = await storedSlots(page);
  expect(after).toEqual(before);
});

test('closing, New and Open over unsaved changes ask first, also for restored work', async ({
  page,
}) => {
  await editTestScene(page);
  await reload(page);
  await expect(restoredNotice(page)).toBeVisible();

  // New over the restored (unsaved) work asks first.
  await menu(page, 'File', 'New');
  const dialog = page.getByRole('dialog');
  await expect(dialog).toContainText('unsaved changes');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(treeItem(page, 'Crate')).toBeVisible();
  // So does Open (once the file has loaded).
  await openText(page, 'Other.json', serializeScene(testScene('Other')));
  await expect(dialog).toContainText('unsaved changes');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toHaveCount(0);
  await expect(page).toHaveTitle('• Test scene.json — Keyframe Editor');

  const asked: string[] = [];
  page.on('dialog', async (d) => {
    asked.push(d.type());
    await d.dismiss();
  });
  // beforeunload needs a user gesture on the page before it may ask.
  await treeItem(page, 'Crate').click();
  await page.close({ runBeforeUnload: true });
  await expect.poll(() => asked).toEqual(['beforeunload']);
});

/** Fails the test on console errors of a page the `test` fixture does not watch. */
function watchErrors(page: Page, errors: string[]): void {
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
}

async function newTab(context: BrowserContext, errors: string[]): Promise<Page> {
  const tab = await context.newPage();
  watchErrors(tab, errors);
  await tab.goto('/');
  await expect(tab.getByRole('tree', { name: 'Scene' })).toBeVisible();
  return tab;
}

test('a second tab is warned, starts on its own, and neither overwrites the other', async ({
  page,
  context,
}) => {
  const errors: string[] = [];
  await editTestScene(page);

  const second = await newTab(context, errors);
  await expect(
    second.getByRole('status').filter({ hasText: 'This editor is open in another tab' }),
  ).toBeVisible();
  await expect(
    page.getByRole('status').filter({ hasText: 'The editor was opened in another tab' }),
  ).toBeVisible();
  // The second tab does not take over the first one's work.
  await expect(treeItem(second, 'Turret')).toBeVisible();
  await expect(restoredNotice(second)).toHaveCount(0);

  await treeItem(second, 'Turret').dblclick();
  const rename = second.getByRole('textbox', { name: 'Rename' });
  await rename.fill('Tower');
  await rename.press('Enter');
  await moveCrate(page, '7');
  await expect
    .poll(async () => {
      const slots = await storedSlots(page);
      return slots.map((s) => ('Tower' in s.nodes ? 'second' : `first ${s.nodes.Crate?.[0]}`));
    })
    .toEqual(expect.arrayContaining(['second', 'first 7']));
  expect((await storedSlots(page)).length).toBe(2);

  // The first tab closes: a new tab restores its work (the second tab's is still in use).
  await page.close();
  const third = await newTab(context, errors);
  await expect(restoredNotice(third)).toBeVisible();
  await treeItem(third, 'Crate').click();
  await expect(field(third, 'Translation X')).toHaveValue('7.000');
  await expect(treeItem(second, 'Tower')).toBeVisible();
  expect(errors).toEqual([]);
});

test('no IndexedDB: says so once, and editing goes on', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(window, 'indexedDB', { value: undefined });
  });
  await reload(page);
  const notice = page.getByRole('alert').filter({ hasText: 'Autosave is off' });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('File ▸ Save');
  await openScene(page, testScene());
  await moveCrate(page, '3');
  await moveCrate(page, '5');
  await expect(field(page, 'Translation X')).toHaveValue('5.000');
  await expect(page.getByRole('alert').filter({ hasText: 'Autosave' })).toHaveCount(1);
});

test('storage full: says so once, keeps the document and keeps working', async ({ page }) => {
  await page.addInitScript(() => {
    IDBObjectStore.prototype.put = () => {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await reload(page);
  await openScene(page, testScene());
  const notice = page.getByRole('alert').filter({ hasText: 'Autosave is off' });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('full');
  await moveCrate(page, '3');
  await moveCrate(page, '6');
  await treeItem(page, 'Crate').click();
  await expect(field(page, 'Translation X')).toHaveValue('6.000');
  await menu(page, 'Edit', 'Undo Move Crate');
  await expect(field(page, 'Translation X')).toHaveValue('2.000');
  await expect(page.getByRole('alert').filter({ hasText: 'Autosave' })).toHaveCount(1);
});
