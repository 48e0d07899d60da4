// The dope sheet (issue 10) through the real app, by accessible names and
// real mouse / keyboard input: rows (Summary, nodes in outliner order,
// channel rows, Only selected), selecting keys (click, Shift, box, Ctrl+A,
// Alt+A), editing them (drag, G, nudge, S, Alt+drag, Delete, copy / paste,
// Shift+D, the context menu) with one undo step each, keying (K, the
// inspector's channel key buttons) and the Animation menu's retiming.
// The document is read back through window.keyframeEditor (the scripting API).

import type { Locator, Page } from '@playwright/test';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  keyNode,
  ROOT_ID,
  type Scene,
} from '../../src/scene/index.ts';
import { expect, menu, openApp, openScene, test, tree, treeItem } from './app.ts';

const END_FRAME = 60;
/** The track's header column and paddings (timeline.ts): frame f is drawn at x0 + f / end · (width − x0 − 12). */
const TRACK_X0 = 104 + 12;
const TRACK_PAD_RIGHT = 12;

/**
 * Base (group) ▸ Arm (box, translation keys at 10 and 20, rotation at 20) ▸ Hand (sphere);
 * Base ▸ Lamp (point light, intensity key at 30); Crate (box, translation at 10 and 40).
 */
function dopeScene(): Scene {
  const scene = createScene({ name: 'Dope test', endFrame: END_FRAME });
  const base = createGroup(scene, 'Base');
  addNode(scene, ROOT_ID, base);
  const arm = createMesh(scene, 'box', 'Arm');
  addNode(scene, base.id, arm);
  keyNode(arm, 10, { translation: [1, 0, 0] });
  keyNode(arm, 20, { translation: [2, 0, 0], rotation: [0, 45, 0] });
  addNode(scene, arm.id, createMesh(scene, 'sphere', 'Hand'));
  const lamp = createLight(scene, 'point', 'Lamp');
  addNode(scene, base.id, lamp);
  keyNode(lamp, 30, { intensity: 2 });
  const crate = createMesh(scene, 'box', 'Crate');
  addNode(scene, ROOT_ID, crate);
  keyNode(crate, 10, { translation: [0, 1, 0] });
  keyNode(crate, 40, { translation: [0, 2, 0] });
  return scene;
}

function dope(page: Page): Locator {
  return page.getByRole('region', { name: 'Dope sheet' });
}

function header(page: Page, name: string): Locator {
  return dope(page).getByRole('rowheader', { name, exact: true });
}

function status(page: Page): Locator {
  return dope(page).getByRole('status');
}

function slider(page: Page): Locator {
  return page.getByRole('slider', { name: 'Frame' });
}

/** The names of the dope sheet's row headers, top to bottom. */
async function rowNames(page: Page): Promise<string[]> {
  return dope(page)
    .getByRole('rowheader')
    .evaluateAll((els) => els.map((el) => el.getAttribute('aria-label') ?? ''));
}

/** Viewport point of the diamond at `frame` in the row whose header is `name` (the same band). */
async function keyPoint(
  page: Page,
  name: string,
  frame: number,
): Promise<{ x: number; y: number }> {
  const track = (await slider(page).boundingBox())!;
  const row = (await header(page, name).boundingBox())!;
  const x0 = track.x + TRACK_X0;
  const x1 = track.x + track.width - TRACK_PAD_RIGHT;
  return { x: x0 + (frame / END_FRAME) * (x1 - x0), y: row.y + row.height / 2 };
}

async function clickKey(
  page: Page,
  name: string,
  frame: number,
  modifiers: ('Shift' | 'Control')[] = [],
) {
  const p = await keyPoint(page, name, frame);
  await page.mouse.move(p.x, p.y);
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.down();
  await page.mouse.up();
  for (const m of modifiers) await page.keyboard.up(m);
}

/** Frames of `channel` keys on the node named `name`, read from the document. */
async function channelFrames(page: Page, name: string, channel: string): Promise<number[]> {
  return page.evaluate(
    ([n, c]) => {
      const ed = window.keyframeEditor;
      return ed
        .keyRefs()
        .filter((r) => r.channel === c && ed.node(r.nodeId)?.name === n)
        .map((r) => r.frame);
    },
    [name, channel] as const,
  );
}

async function undoLabel(page: Page): Promise<string | null> {
  return page.evaluate(() => window.keyframeEditor.undoLabel);
}

async function openDopeScene(page: Page): Promise<void> {
  await openApp(page);
  await openScene(page, dopeScene());
}

/** Selects `name` in the outliner (Only selected shows its row) and expands its row into channels. */
async function showChannels(page: Page, name: string): Promise<void> {
  await treeItem(page, name).click();
  await header(page, name).click();
  await page.keyboard.press('ArrowRight');
  await expect(header(page, name)).toHaveAttribute('aria-expanded', 'true');
}

test('rows: Summary, the selected nodes, channel rows, Only selected off follows the outliner', async ({
  page,
}) => {
  await openDopeScene(page);
  await expect(dope(page)).toBeVisible();
  expect(await rowNames(page)).toEqual(['Summary']);
  const only = dope(page).getByRole('checkbox', { name: 'Only selected' });
  await expect(only).toBeChecked();

  await treeItem(page, 'Arm').click();
  expect(await rowNames(page)).toEqual(['Summary', 'Arm']);
  await expect(header(page, 'Arm')).toHaveAttribute('aria-expanded', 'false');
  // The disclosure triangle, then Left / Right on the focused header.
  await header(page, 'Arm').locator('.ds-toggle').click();
  expect(await rowNames(page)).toEqual([
    'Summary',
    'Arm',
    'Arm Translation',
    'Arm Rotation',
    'Arm Scale',
  ]);
  await page.keyboard.press('ArrowLeft');
  expect(await rowNames(page)).toEqual(['Summary', 'Arm']);

  // Every node, in outliner order; a collapsed outliner group hides its children's rows.
  await only.uncheck();
  expect(await rowNames(page)).toEqual(['Summary', 'Base', 'Arm', 'Hand', 'Lamp', 'Crate']);
  await tree(page).getByRole('treeitem', { name: 'Base' }).locator('.ke-tree-toggle').click();
  expect(await rowNames(page)).toEqual(['Summary', 'Base', 'Crate']);
  await tree(page).getByRole('treeitem', { name: 'Base' }).locator('.ke-tree-toggle').click();

  // Lights have Color and Intensity rows.
  await header(page, 'Lamp').focus();
  await page.keyboard.press('ArrowRight');
  const names = await rowNames(page);
  expect(names.slice(names.indexOf('Lamp'), names.indexOf('Lamp') + 6)).toEqual([
    'Lamp',
    'Lamp Translation',
    'Lamp Rotation',
    'Lamp Scale',
    'Lamp Color',
    'Lamp Intensity',
  ]);

  // A row header selects its node in the outliner too.
  await header(page, 'Crate').click();
  await expect(treeItem(page, 'Crate')).toHaveAttribute('aria-selected', 'true');
  await expect(treeItem(page, 'Arm')).toHaveAttribute('aria-selected', 'false');
});

test('selecting keys: click, Shift+click, a Summary diamond, box select (Shift adds), Ctrl+A, Alt+A, Escape', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await expect(status(page)).toHaveText('');

  await clickKey(page, 'Arm Translation', 10);
  await expect(status(page)).toHaveText('1 key selected');
  await clickKey(page, 'Arm Translation', 20, ['Shift']);
  await expect(status(page)).toHaveText('2 keys selected');
  await clickKey(page, 'Arm Translation', 20, ['Shift']);
  await expect(status(page)).toHaveText('1 key selected');

  // A node diamond stands for all its channels there; a Summary one for every key at that frame.
  await clickKey(page, 'Arm', 20);
  await expect(status(page)).toHaveText('2 keys selected');
  await clickKey(page, 'Summary', 10);
  await expect(status(page)).toHaveText('2 keys selected'); // Arm and Crate translation
  expect(await page.evaluate(() => window.keyframeEditor.keySelection.map((r) => r.frame))).toEqual(
    [10, 10],
  );

  // Box select: from empty space left of frame 5 in the Translation row to past frame 25 in the Rotation row.
  const a = await keyPoint(page, 'Arm Translation', 5);
  const b = await keyPoint(page, 'Arm Rotation', 25);
  await page.mouse.move(a.x, a.y - 6);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, b.y, { steps: 4 });
  await page.mouse.move(b.x, b.y + 6, { steps: 4 });
  await expect(dope(page).locator('.ds-box')).toBeVisible();
  await page.mouse.up();
  await expect(status(page)).toHaveText('3 keys selected');
  await expect(dope(page).locator('.ds-box')).toBeHidden();

  // Shift+box adds the Scale row's frame-0 key.
  const c = await keyPoint(page, 'Arm Scale', 0);
  await page.keyboard.down('Shift');
  await page.mouse.move(c.x - 8, c.y - 8);
  await page.mouse.down();
  await page.mouse.move(c.x + 8, c.y + 8, { steps: 4 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await expect(status(page)).toHaveText('4 keys selected');

  const all = await page.evaluate(() => window.keyframeEditor.keyRefs().length);
  await page.keyboard.press('Control+a');
  await expect(status(page)).toHaveText(`${all} keys selected`);
  await page.keyboard.press('Alt+a');
  await expect(status(page)).toHaveText('');
  await page.keyboard.press('Control+a');
  await page.keyboard.press('Escape');
  await expect(status(page)).toHaveText('');
  // A click on empty space selects nothing.
  await clickKey(page, 'Arm Translation', 10);
  await clickKey(page, 'Arm Translation', 33);
  await expect(status(page)).toHaveText('');
});

test('drag-move in whole frames with the offset shown; Escape cancels; one undo step', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  const from = await keyPoint(page, 'Arm Translation', 10);
  const to = await keyPoint(page, 'Arm Translation', 15);

  // Escape during the drag puts everything back.
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await expect(dope(page).locator('.ds-drag-label')).toHaveText('+5');
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
  await expect(dope(page).locator('.ds-drag-label')).toBeHidden();

  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x + 2, to.y + 3, { steps: 6 });
  await page.mouse.up();
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 15, 20]);
  expect(await undoLabel(page)).toBe('Move 1 key');
  await expect(status(page)).toHaveText('1 key selected');

  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
});

test('G grab with the arrow keys, Left / Right nudge, each one undo step', async ({ page }) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await clickKey(page, 'Arm Translation', 20);
  await clickKey(page, 'Arm Rotation', 20, ['Shift']);
  await expect(status(page)).toHaveText('2 keys selected');

  await page.keyboard.press('g');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(dope(page).locator('.ds-drag-label')).toHaveText('+3');
  await page.keyboard.press('Enter');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 23]);
  expect(await channelFrames(page, 'Arm', 'rotation')).toEqual([0, 23]);
  expect(await undoLabel(page)).toBe('Move 2 keys');

  // G then Escape: nothing.
  await page.keyboard.press('g');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Escape');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 23]);

  await page.keyboard.press('ArrowLeft');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 22]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 23]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
  expect(await channelFrames(page, 'Arm', 'rotation')).toEqual([0, 20]);
});

test('S and Alt+drag scale around the playhead; one undo step each', async ({ page }) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await clickKey(page, 'Arm Translation', 10);
  await clickKey(page, 'Arm Translation', 20, ['Shift']);

  // S at frame 0, factor 2.0 from the keyboard (+0.1 per Right).
  await page.keyboard.press('s');
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
  await expect(dope(page).locator('.ds-drag-label')).toHaveText('×2.00');
  await page.keyboard.press('Enter');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 20, 40]);
  expect(await undoLabel(page)).toBe('Scale 2 keys');
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);

  // Alt+drag from frame 20 to frame 30 with the playhead at 0: × 1.5.
  await clickKey(page, 'Arm Translation', 10);
  await clickKey(page, 'Arm Translation', 20, ['Shift']);
  const from = await keyPoint(page, 'Arm Translation', 20);
  const to = await keyPoint(page, 'Arm Translation', 30);
  await page.keyboard.down('Alt');
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('Alt');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 15, 30]);
  expect(await undoLabel(page)).toBe('Scale 2 keys');
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
});

test('Delete and X delete the selected keys (one undo step); frame 0 is refused with a notice', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await clickKey(page, 'Arm Translation', 10);
  await page.keyboard.press('Delete');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 20]);
  expect(await undoLabel(page)).toBe('Delete 1 key');
  await clickKey(page, 'Arm', 20);
  await page.keyboard.press('x');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0]);
  expect(await channelFrames(page, 'Arm', 'rotation')).toEqual([0]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'rotation')).toEqual([0, 20]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);

  await clickKey(page, 'Arm Translation', 0);
  await page.keyboard.press('Delete');
  await expect(
    page.getByRole('status').filter({ hasText: 'Frame-0 keys cannot be deleted' }),
  ).toBeVisible();
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
});

test('Ctrl+C / Ctrl+V paste at the playhead onto the same or the selected nodes; Shift+D duplicates', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await clickKey(page, 'Arm Translation', 10);
  await clickKey(page, 'Arm Translation', 20, ['Shift']);
  await page.keyboard.press('Control+c');
  await expect(status(page)).toHaveText('Copied 2 keys');

  const frameBox = page.getByLabel('Current frame');
  await frameBox.fill('30');
  await frameBox.press('Enter');
  await slider(page).focus();
  await page.keyboard.press('Control+v');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20, 30, 40]);
  expect(await undoLabel(page)).toBe('Paste 2 keys');
  await expect(status(page)).toHaveText('2 keys selected');
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);

  // Another node selected: onto its matching channel.
  await treeItem(page, 'Hand').click();
  await slider(page).focus();
  await page.keyboard.press('Control+v');
  expect(await channelFrames(page, 'Hand', 'translation')).toEqual([0, 30, 40]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Hand', 'translation')).toEqual([0]);

  // Shift+D: copies that follow the keyboard, confirmed with Enter: one step.
  await showChannels(page, 'Crate');
  await clickKey(page, 'Crate Translation', 10);
  await page.keyboard.press('Shift+D');
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Enter');
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 15, 40]);
  expect(await undoLabel(page)).toBe('Duplicate 1 key');
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 40]);
});

test('the key context menu: Delete keys, Copy / Paste, Select all keys on this frame / row', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  const p = await keyPoint(page, 'Arm Translation', 20);
  await page.mouse.click(p.x, p.y, { button: 'right' });
  const keyMenu = page.getByRole('menu', { name: 'Keys at frame 20' });
  await expect(keyMenu).toBeVisible();
  await keyMenu.getByRole('menuitem', { name: 'Select all keys on this frame' }).click();
  await expect(status(page)).toHaveText('2 keys selected'); // translation and rotation at 20

  await page.mouse.click(p.x, p.y, { button: 'right' });
  await page.getByRole('menuitem', { name: 'Select all keys on this row' }).click();
  await expect(status(page)).toHaveText('3 keys selected'); // translation at 0, 10, 20

  const q = await keyPoint(page, 'Arm Translation', 10);
  await page.mouse.click(q.x, q.y, { button: 'right' });
  await page.getByRole('menuitem', { name: 'Delete keys' }).click();
  // Frame 0 stays (a notice says so); 10 and 20 go, in one step.
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0]);
  expect(await undoLabel(page)).toBe('Delete 2 keys');
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Arm', 'translation')).toEqual([0, 10, 20]);
});

/** The value of `channel` in the key at `frame` of the node named `name`. */
async function keyValue(
  page: Page,
  name: string,
  frame: number,
  channel: string,
): Promise<unknown> {
  return page.evaluate(
    ([n, f, c]) => {
      const ed = window.keyframeEditor;
      const ref = ed.keyRefs().find((r) => ed.node(r.nodeId)?.name === n);
      const node = ref === undefined ? undefined : ed.node(ref.nodeId);
      const key = node?.keys.find((k) => k.frame === f) as Record<string, unknown> | undefined;
      return key?.[c as string];
    },
    [name, frame, channel] as const,
  );
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  const box = page.getByLabel('Current frame');
  await box.fill(String(frame));
  await box.press('Enter');
  await expect(slider(page)).toHaveAttribute('aria-valuenow', String(frame));
}

test('K keys the selected nodes; the inspector channel key buttons key / unkey one channel', async ({
  page,
}) => {
  await openDopeScene(page);
  await treeItem(page, 'Crate').click();
  await goToFrame(page, 25);
  await slider(page).focus();
  await page.keyboard.press('k');
  expect(await undoLabel(page)).toBe('Key Crate');
  for (const channel of ['translation', 'rotation', 'scale']) {
    expect(await channelFrames(page, 'Crate', channel)).toContain(25);
  }
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Crate', 'rotation')).toEqual([0]);

  const keyRotation = page.getByRole('button', { name: 'Key Rotation', exact: true });
  await expect(keyRotation).toHaveAttribute('aria-pressed', 'false');
  await keyRotation.click();
  await expect(keyRotation).toHaveAttribute('aria-pressed', 'true');
  expect(await channelFrames(page, 'Crate', 'rotation')).toEqual([0, 25]);
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 40]);
  expect(await undoLabel(page)).toBe('Key Crate Rotation');
  await keyRotation.click();
  await expect(keyRotation).toHaveAttribute('aria-pressed', 'false');
  expect(await channelFrames(page, 'Crate', 'rotation')).toEqual([0]);
  expect(await undoLabel(page)).toBe('Unkey Crate Rotation');
  await page.keyboard.press('Control+z');
  await expect(keyRotation).toHaveAttribute('aria-pressed', 'true');
});

test('Animation ▸ Change frame rate… (keep timing or frames), Scale time…, Reverse selected keys', async ({
  page,
}) => {
  await openDopeScene(page);
  const fps = await page.evaluate(() => window.keyframeEditor.scene.fps);

  await menu(page, 'Animation', 'Change frame rate…');
  const dialog = page.getByRole('dialog', { name: 'Change frame rate' });
  await dialog.getByLabel('Frames per second').fill(String(fps * 2));
  await expect(
    dialog.getByRole('radio', { name: 'Keep timing (rescale key frames)' }),
  ).toBeChecked();
  await dialog.getByRole('button', { name: 'Change' }).click();
  await expect(dialog).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.keyframeEditor.scene.fps)).toBe(fps * 2);
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 20, 80]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 40]);

  await menu(page, 'Animation', 'Change frame rate…');
  await dialog.getByLabel('Frames per second').fill(String(fps * 2));
  await dialog.getByRole('radio', { name: 'Keep frames (play faster or slower)' }).check();
  await dialog.getByRole('button', { name: 'Change' }).click();
  // The dialog applies its value when it has closed (the close event comes a task later).
  await expect.poll(() => page.evaluate(() => window.keyframeEditor.scene.fps)).toBe(fps * 2);
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 40]);

  await menu(page, 'Animation', 'Scale time…');
  const scale = page.getByRole('dialog', { name: 'Scale time' });
  await scale.getByLabel('Factor').fill('0.5');
  await scale.getByLabel('Factor').press('Enter');
  await expect(scale).toBeHidden();
  await expect.poll(() => channelFrames(page, 'Crate', 'translation')).toEqual([0, 5, 20]);
  await page.keyboard.press('Control+z');
  expect(await channelFrames(page, 'Crate', 'translation')).toEqual([0, 10, 40]);

  await showChannels(page, 'Crate');
  await clickKey(page, 'Crate Translation', 10);
  await clickKey(page, 'Crate Translation', 40, ['Shift']);
  await menu(page, 'Animation', 'Reverse selected keys');
  expect(await keyValue(page, 'Crate', 10, 'translation')).toEqual([0, 2, 0]);
  expect(await keyValue(page, 'Crate', 40, 'translation')).toEqual([0, 1, 0]);
  expect(await undoLabel(page)).toBe('Reverse 2 keys');
});

/** Two animation frames: what a change asked to paint is on the canvas. */
function settle(page: Page): Promise<unknown> {
  return page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(null)))),
  );
}

/** A resize clears the track's canvas: everything is painted again, at the size put back. */
async function repaintAll(page: Page): Promise<void> {
  const size = page.viewportSize()!;
  await page.setViewportSize({ width: size.width + 40, height: size.height });
  await settle(page);
  await page.setViewportSize(size);
  await settle(page);
}

test('a repaint for another selection keeps the ruler and looks exactly like a whole new paint', async ({
  page,
}) => {
  await openDopeScene(page);
  const track = slider(page);
  await treeItem(page, 'Arm').click();
  await expect(header(page, 'Arm')).toBeVisible();
  // A new end frame rescales the ruler; the selection change after it repaints only the rows.
  await page.evaluate(() => window.keyframeEditor.setEndFrame(80));
  await settle(page);
  await treeItem(page, 'Crate').click();
  await expect(header(page, 'Crate')).toBeVisible();
  await settle(page);
  const afterSelection = await track.screenshot();
  await repaintAll(page);
  expect((await track.screenshot()).equals(afterSelection)).toBe(true);
});

test('a repaint for another selection keeps the Summary row, its rim at the playhead too, and looks exactly like a whole new paint', async ({
  page,
}) => {
  await openDopeScene(page);
  const track = slider(page);
  // Frame 10 is a key of the Summary, Arm and Crate: each row rims its diamond there.
  await page.evaluate(() => window.keyframeEditor.goToFrame(10));
  await treeItem(page, 'Arm').click();
  await expect(header(page, 'Arm')).toBeVisible();
  await settle(page);
  const withArm = await track.screenshot();
  // Only the node row changes: the Summary above it is what the canvas already shows.
  await treeItem(page, 'Crate').click();
  await expect(header(page, 'Crate')).toBeVisible();
  await settle(page);
  const afterSelection = await track.screenshot();
  expect(afterSelection.equals(withArm)).toBe(false);
  await repaintAll(page);
  expect((await track.screenshot()).equals(afterSelection)).toBe(true);
  // Crate added and taken away again: Summary and Arm (a shaded row) are kept, the row below is cleared.
  await treeItem(page, 'Arm').click();
  await treeItem(page, 'Crate').click({ modifiers: ['ControlOrMeta'] });
  await expect(header(page, 'Arm')).toBeVisible();
  await expect(header(page, 'Crate')).toBeVisible();
  await settle(page);
  await treeItem(page, 'Crate').click({ modifiers: ['ControlOrMeta'] });
  await expect(header(page, 'Crate')).toBeHidden();
  await settle(page);
  const armAgain = await track.screenshot();
  await repaintAll(page);
  expect((await track.screenshot()).equals(armAgain)).toBe(true);
});

test('screenshot: the dope sheet expanded to channel rows with some keys selected', async ({
  page,
}) => {
  await openDopeScene(page);
  await showChannels(page, 'Arm');
  await tree(page)
    .getByRole('treeitem', { name: 'Crate' })
    .click({ modifiers: ['Control'] });
  await expect(header(page, 'Crate')).toBeVisible();
  // Frame 20 across Arm's rows and Crate's key at 40.
  const a = await keyPoint(page, 'Arm', 17);
  const b = await keyPoint(page, 'Arm Rotation', 23);
  await page.mouse.move(a.x, a.y - 6);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y + 6, { steps: 4 });
  await page.mouse.up();
  await clickKey(page, 'Crate', 40, ['Shift']);
  await expect(status(page)).toHaveText('3 keys selected');
  await goToFrame(page, 30);
  await page.getByRole('img', { name: 'Viewport' }).hover({ position: { x: 5, y: 5 } });
  await page.getByLabel('Current frame').blur();
  await expect(page.getByRole('region', { name: 'Animation' })).toHaveScreenshot('dope-sheet.png');
});
