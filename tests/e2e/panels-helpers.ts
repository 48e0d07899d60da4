// Shared steps of the inspector and animation-panel specs: open the app,
// read the robot-arm sample in Node as the reference, pick nodes to test with,
// drive the frame box and read inspector fields as numbers.

import { readFileSync } from 'node:fs';
import { expect, type Locator, type Page } from '@playwright/test';
import {
  evaluateScene,
  type Interpolation,
  type NodePose,
  parseScene,
  type Scene,
  type SceneNode,
  walkNodes,
} from '../../src/scene/index.ts';

export const SAMPLE_PATH = new URL('../../scenes/robot-arm.json', import.meta.url);

/** The sample the app opens on start, parsed by the same code the app uses. */
export function loadSample(): Scene {
  return parseScene(readFileSync(SAMPLE_PATH, 'utf8'));
}

/** Opens the app and records console errors; call `expectNoErrors()` at the end. */
export async function openApp(page: Page): Promise<{ expectNoErrors(): void }> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await expect(page.getByRole('slider', { name: 'Frame' })).toBeVisible();
  await expect(page.getByRole('option', { name: 'Frame 0', exact: true })).toBeVisible();
  return {
    expectNoErrors() {
      expect(errors).toEqual([]);
    },
  };
}

/** Every node that is not the root, in tree order. */
export function nodesOf(scene: Scene): SceneNode[] {
  return [...walkNodes(scene)].filter((n) => n !== scene.root);
}

/** Keys of `node` that carry `channel`, sorted. */
export function channelKeyFrames(node: SceneNode, channel: keyof NodePose): number[] {
  return node.keys
    .filter((k) => (k as unknown as Record<string, unknown>)[channel] !== undefined)
    .map((k) => k.frame);
}

/** A node whose name is unique in the scene (so the tree item is unambiguous). */
export function hasUniqueName(scene: Scene, node: SceneNode): boolean {
  return nodesOf(scene).filter((n) => n.name === node.name).length === 1;
}

/**
 * A node with a translation or rotation animated over at least two keys, plus
 * an integer frame strictly between two of its keys that is not itself a
 * keyframe of the scene: where the inspector must show an in-between pose.
 */
export function animatedNode(scene: Scene): {
  node: SceneNode;
  channel: 'translation' | 'rotation';
  keyFrame: number;
  between: number;
} {
  const keyframes = new Set(nodesOf(scene).flatMap((n) => n.keys.map((k) => k.frame)));
  for (const channel of ['translation', 'rotation'] as const) {
    for (const node of nodesOf(scene)) {
      if (!hasUniqueName(scene, node)) continue;
      const frames = channelKeyFrames(node, channel);
      for (let i = 0; i + 1 < frames.length; i++) {
        const a = frames[i];
        const b = frames[i + 1];
        // A third of the way: away from the midpoint, where Catmull-Rom with
        // symmetric tangents can coincide with linear.
        const between = Math.round(a + (b - a) / 3);
        if (between <= a || between >= b || keyframes.has(between)) continue;
        const linear = evaluateScene(scene, between, 'linear').get(node.id)![channel];
        const before = evaluateScene(scene, a, 'linear').get(node.id)![channel];
        if (linear.some((v, j) => Math.abs(v - before[j]) > 0.05)) {
          return { node, channel, keyFrame: b, between };
        }
      }
    }
  }
  throw new Error('The sample has no node with an animated translation or rotation');
}

/**
 * A node and an in-between frame where Catmull-Rom and linear interpolation
 * give visibly different translation or scale (rotation slerps in both
 * modes), and a key frame of that channel.
 */
export function cubicNode(scene: Scene): { node: SceneNode; keyFrame: number; between: number } {
  const keyframes = new Set(nodesOf(scene).flatMap((n) => n.keys.map((k) => k.frame)));
  for (const node of nodesOf(scene)) {
    if (!hasUniqueName(scene, node)) continue;
    for (const channel of ['translation', 'scale'] as const) {
      const frames = channelKeyFrames(node, channel);
      for (let i = 0; i + 1 < frames.length; i++) {
        const between = Math.round(frames[i] + (frames[i + 1] - frames[i]) / 3);
        if (between <= frames[i] || keyframes.has(between)) continue;
        const linear = poseAt(scene, node.id, between, 'linear')[channel];
        const cubic = poseAt(scene, node.id, between, 'catmull-rom')[channel];
        if (linear.some((v, j) => Math.abs(v - cubic[j]) > 0.01)) {
          return { node, keyFrame: frames[i + 1], between };
        }
      }
    }
  }
  throw new Error('The sample has no translation or scale where Catmull-Rom differs from linear');
}

export function poseAt(
  scene: Scene,
  id: string,
  frame: number,
  interpolation: Interpolation = scene.interpolation,
): NodePose {
  return evaluateScene(scene, frame, interpolation).get(id)!;
}

export async function selectNode(page: Page, name: string): Promise<void> {
  const item = page
    .getByRole('tree', { name: 'Scene' })
    .getByRole('treeitem', { name, exact: true });
  await item.first().click();
  await expect(page.getByRole('textbox', { name: 'Name', exact: true })).toHaveValue(name);
}

export function frameBox(page: Page): Locator {
  return page.getByLabel('Current frame', { exact: true });
}

/** Types `frame` into the frame box and presses Enter. */
export async function goToFrame(page: Page, frame: number): Promise<void> {
  const box = frameBox(page);
  await box.fill(String(frame));
  await box.press('Enter');
  await expect(page.getByRole('slider', { name: 'Frame' })).toHaveAttribute(
    'aria-valuenow',
    String(frame),
  );
}

export function field(page: Page, name: string): Locator {
  return page.getByLabel(name, { exact: true });
}

const AXES = ['X', 'Y', 'Z'] as const;
const LABELS = { translation: 'Translation', rotation: 'Rotation', scale: 'Scale' } as const;

/** The inspector's transform fields read as numbers, e.g. { 'Translation X': 1.25, ... }. */
export async function readTransform(page: Page): Promise<Record<string, number>> {
  const out: Record<string, number> = {};
  for (const channel of ['translation', 'rotation', 'scale'] as const) {
    for (const axis of AXES) {
      const name = `${LABELS[channel]} ${axis}`;
      out[name] = Number(await field(page, name).inputValue());
    }
  }
  return out;
}

/** Waits until the inspector shows `pose` (translation, rotation, scale) to 3 decimals. */
export async function expectTransform(page: Page, pose: NodePose): Promise<void> {
  for (const channel of ['translation', 'rotation', 'scale'] as const) {
    for (let i = 0; i < 3; i++) {
      const name = `${LABELS[channel]} ${AXES[i]}`;
      const expected = pose[channel][i];
      await expect
        .poll(async () => Number(await field(page, name).inputValue()), { message: name })
        .toBeCloseTo(expected, 2.5);
    }
  }
}

/** `value` as the inspector shows it: exactly three decimals. */
export function shown(value: number): string {
  const text = value.toFixed(3);
  return text === '-0.000' ? '0.000' : text;
}
