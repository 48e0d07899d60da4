// Shared helpers for the shell's browser tests: a `test` that fails on any
// console error, locators by accessible name, and scenes built with the
// scene API (Node-runnable) and opened through the real file input.

import { test as base, expect, type Locator, type Page } from '@playwright/test';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  ROOT_ID,
  type Scene,
  type SceneNode,
  serializeScene,
} from '../../src/scene/index.ts';

/** Like Playwright's `test`, plus: every test fails if the page logged a console error or threw. */
export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: [
    async ({ page }, use) => {
      const errors: string[] = [];
      page.on('console', (m) => {
        if (m.type() === 'error') errors.push(m.text());
      });
      page.on('pageerror', (e) => errors.push(e.message));
      await use(errors);
      expect(errors, 'console errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

export function tree(page: Page): Locator {
  return page.getByRole('tree', { name: 'Scene' });
}

export function treeItem(page: Page, name: string): Locator {
  return tree(page).getByRole('treeitem', { name, exact: true });
}

/** The accessible names of the tree's rows, in order. */
export async function treeNames(page: Page): Promise<string[]> {
  return tree(page)
    .getByRole('treeitem')
    .evaluateAll((rows) => rows.map((r) => r.getAttribute('aria-label') ?? ''));
}

export async function openApp(page: Page): Promise<void> {
  await page.goto('/');
  await expect(tree(page)).toBeVisible();
  await expect(page.getByRole('img', { name: 'Viewport' })).toBeVisible();
}

/** Clicks through the menu bar: menu(page, 'File', 'Open sample', 'Robot arm'). */
export async function menu(page: Page, top: string, ...path: string[]): Promise<void> {
  await page.getByRole('menubar').getByRole('menuitem', { name: top, exact: true }).click();
  for (const name of path) {
    await page.getByRole('menu').getByRole('menuitem', { name, exact: true }).click();
  }
}

/** Opens `text` as if the user chose the file `fileName` in File ▸ Open…. */
export async function openText(page: Page, fileName: string, text: string): Promise<void> {
  await page.getByLabel('Open scene file').setInputFiles({
    name: fileName,
    mimeType: 'application/octet-stream',
    buffer: Buffer.from(text),
  });
}

export async function openScene(page: Page, scene: Scene): Promise<void> {
  await openText(page, `${scene.name}.json`, serializeScene(scene));
  await expect(page).toHaveTitle(`${scene.name}.json — Keyframe Editor`);
}

function place(node: SceneNode, x: number, y: number, z: number): SceneNode {
  node.keys[0].translation = [x, y, z];
  return node;
}

/**
 * A small known hierarchy:
 *   Base (group) ▸ Arm (box) ▸ Hand (sphere); Base ▸ Lamp (point light);
 *   Floor (plane); Crate (box)
 */
export function testScene(name = 'Test scene'): Scene {
  const scene = createScene({ name });
  const base = createGroup(scene, 'Base');
  addNode(scene, ROOT_ID, base);
  const arm = place(createMesh(scene, 'box', 'Arm'), 0, 1, 0);
  addNode(scene, base.id, arm);
  addNode(scene, arm.id, place(createMesh(scene, 'sphere', 'Hand'), 0, 1, 0));
  addNode(scene, base.id, place(createLight(scene, 'point', 'Lamp'), 2, 3, 2));
  addNode(scene, ROOT_ID, createMesh(scene, 'plane', 'Floor'));
  addNode(scene, ROOT_ID, place(createMesh(scene, 'box', 'Crate'), 2, 0.5, 0));
  return scene;
}

/** `count` boxes under `groups` groups (for the virtualisation test). */
export function bigScene(count: number, groups = 10): Scene {
  const scene = createScene({ name: 'Big scene' });
  const parents: string[] = [];
  for (let g = 0; g < groups; g++) {
    const group = createGroup(scene, `Group ${g}`);
    addNode(scene, ROOT_ID, group);
    parents.push(group.id);
  }
  for (let i = 0; i < count - groups; i++) {
    const box = place(
      createMesh(scene, 'box', `Box ${i}`),
      (i % 30) * 1.5,
      0,
      Math.floor(i / 30) * 1.5,
    );
    addNode(scene, parents[i % groups], box);
  }
  return scene;
}
