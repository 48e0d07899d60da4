// exportLegacyScene: every original modeler file (shared) and our own legacy
// fixtures go export → import with the same evaluation; our own scenes keep
// their geometry where the format can say it and list what it cannot.

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  addNode,
  createLight,
  createMesh,
  createScene,
  evaluateScene,
  exportLegacyScene,
  importLegacyScene,
  keyframeList,
  keyNode,
  type MeshNode,
  type NodePose,
  type Scene,
  type SceneNode,
  walkNodes,
} from '../../../src/scene/index.ts';
import { byName, expectSameRotation, expectVecClose, REPO, worldPoint } from './io-helpers.ts';

const SHARED = resolve(REPO, '../shared/fixtures/cs4621');
const OWN = resolve(REPO, 'tests/fixtures/legacy');
const sharedFiles = existsSync(SHARED)
  ? ['animation', 'scene'].flatMap((dir) =>
      readdirSync(resolve(SHARED, dir))
        .filter((f) => f.endsWith('.txt'))
        .map((f) => resolve(SHARED, dir, f)),
    )
  : [];
if (sharedFiles.length === 0) {
  console.warn(
    `\n*** cs4621 fixtures NOT FOUND at ${SHARED}: the export round trips of the original modeler files are SKIPPED ***\n`,
  );
}
const ownFiles = readdirSync(OWN)
  .filter((f) => f.endsWith('.txt'))
  .map((f) => resolve(OWN, f));

function importQuiet(text: string): Scene {
  return importLegacyScene(text, { onWarning: () => {} });
}

/** A light's emitted colour: what the original renderer used (colour × intensity). */
function emitted(pose: NodePose): number[] | undefined {
  if (pose.color === undefined) return undefined;
  const i = pose.intensity ?? 1;
  return pose.color.map((c) => c * i);
}

/** Every node's pose in the two scenes matches, walked in document order, at `frames`. */
function expectSameEvaluation(a: Scene, b: Scene, frames: readonly number[]): void {
  const nodesA = walkNodes(a);
  const nodesB = walkNodes(b);
  expect(nodesB.map((n) => n.name)).toEqual(nodesA.map((n) => n.name));
  for (const frame of frames) {
    const posesA = evaluateScene(a, frame);
    const posesB = evaluateScene(b, frame);
    nodesA.forEach((nodeA, i) => {
      const pa = posesA.get(nodeA.id)!;
      const pb = posesB.get(nodesB[i].id)!;
      expectVecClose(pb.translation, pa.translation, 9);
      expectSameRotation(pb.quaternion, pa.quaternion, 9);
      expectVecClose(pb.scale, pa.scale, 9);
      if (emitted(pa) !== undefined) expectVecClose(emitted(pb)!, emitted(pa)!, 9);
    });
  }
}

/** Every keyframe, three points inside each interval between them (one fractional) and one past the last. */
function sampleFrames(scene: Scene): number[] {
  const keys = keyframeList(scene);
  const frames = [...keys, keys.at(-1)! + 2];
  for (let i = 0; i + 1 < keys.length; i++) {
    const span = keys[i + 1] - keys[i];
    for (const t of [0.25, 0.5, 0.77]) frames.push(keys[i] + span * t);
  }
  return frames;
}

function mesh(node: SceneNode): MeshNode {
  expect(node.type).toBe('mesh');
  return node as MeshNode;
}

describe('exportLegacyScene round trips (export → import evaluates the same)', () => {
  const files = [...sharedFiles, ...ownFiles];
  it.each(files.map((f) => [f.slice(REPO.length - 5), f]))('%s', (_label, path) => {
    const original = importQuiet(readFileSync(path, 'utf8'));
    const exported = exportLegacyScene(original);
    const again = importQuiet(exported.text);
    expectSameEvaluation(original, again, sampleFrames(original));
    expect(keyframeList(again)).toEqual(keyframeList(original));
    // Meshes keep their shape and material; a placeholder (no geometry) is the one loss.
    walkNodes(original).forEach((node, i) => {
      const copy = walkNodes(again)[i];
      if (node.type === 'mesh' && node.primitive.kind !== 'placeholder') {
        expect(mesh(copy).primitive).toEqual(node.primitive);
        expect(mesh(copy).material).toEqual(node.material);
      } else if (node.type !== 'mesh') expect(copy.type).toBe(node.type);
    });
    const placeholders = walkNodes(original).filter(
      (n) => n.type === 'mesh' && n.primitive.kind === 'placeholder',
    );
    // Nothing else is lost; a file keyed past the original's timeline (0–300) is told so.
    const expected: string[] = [];
    const last = keyframeList(original).at(-1)!;
    if (last > 300)
      expected.push(expect.stringContaining(`keyframes after frame 300 (up to ${last})`));
    if (placeholders.length > 0) expected.push(expect.stringContaining('a placeholder'));
    expect(exported.dropped).toEqual(expected);
    // Exporting the re-imported scene writes the same file.
    expect(exportLegacyScene(again).text).toBe(exported.text);
  });

  it('has every fixture to run', () => {
    expect(ownFiles.length).toBeGreaterThanOrEqual(5);
  });
});

describe('exportLegacyScene of scenes made here', () => {
  function sampleScene(): Scene {
    const scene = createScene({ name: 'Made here' });
    const box = createMesh(scene, 'box', 'Box');
    box.primitive = { kind: 'box', width: 1, height: 0.5, depth: 3 };
    box.material = { ...box.material, color: [0.8, 0.4, 0.15] };
    addNode(scene, scene.root.id, box);
    keyNode(box, 0, { translation: [1, 2, 3], rotation: [10, 20, 30], scale: [1, 2, 1] });
    keyNode(box, 40, { translation: [-1, 0, 5] });
    keyNode(box, 80, { rotation: [0, 200, 0] });
    // A sized mesh with a child: the child must not inherit the size.
    const arm = createMesh(scene, 'cylinder', 'Arm');
    arm.primitive = { kind: 'cylinder', radiusTop: 0.25, radiusBottom: 0.25, height: 3 };
    addNode(scene, scene.root.id, arm);
    keyNode(arm, 0, { translation: [0, 1, 0], rotation: [0, 0, 45], scale: [1, 1, 1] });
    const hand = createMesh(scene, 'sphere', 'Hand');
    addNode(scene, arm.id, hand);
    keyNode(hand, 0, { translation: [0, 1.5, 0], rotation: [0, 0, 0], scale: [1, 1, 1] });
    keyNode(hand, 80, { translation: [0, 2, 0] });
    const lamp = createLight(scene, 'point', 'Lamp');
    addNode(scene, scene.root.id, lamp);
    keyNode(lamp, 0, { translation: [5, 5, 5], color: [1, 0.5, 0.25], intensity: 2 });
    return scene;
  }

  it('keeps world-space geometry of sized meshes, partial keys and lights (linear)', () => {
    const scene = sampleScene();
    const exported = exportLegacyScene(scene);
    const again = importQuiet(exported.text);
    expect(keyframeList(again)).toEqual([0, 40, 80]);
    const box = byName(again, 'Box');
    expect(mesh(box).primitive).toEqual({ kind: 'box', width: 2, height: 2, depth: 2 });
    expect(mesh(box).material.color).toEqual([0.8, 0.4, 0.15]);
    for (const frame of [0, 13, 40, 57.5, 80, 90]) {
      // The unit cube's corner lands where the 1 × 0.5 × 3 box's corner was.
      expectVecClose(
        worldPoint(again, box.id, frame, [1, 1, 1]),
        worldPoint(scene, byName(scene, 'Box').id, frame, [0.5, 0.25, 1.5]),
        9,
      );
      // The hand's centre follows the arm's transform, not the arm's size.
      expectVecClose(
        worldPoint(again, byName(again, 'Hand').id, frame),
        worldPoint(scene, byName(scene, 'Hand').id, frame),
        9,
      );
    }
    const arms = walkNodes(again).filter((n) => n.name === 'Arm');
    expect(arms.map((n) => n.type)).toEqual(['group', 'mesh']);
    expectVecClose(
      worldPoint(again, arms[1].id, 0, [1, 1, 1]),
      worldPoint(scene, byName(scene, 'Arm').id, 0, [0.25, 1.5, 0.25]),
      9,
    );
    const lamp = evaluateScene(again, 0).get(byName(again, 'Lamp').id)!;
    expect(emitted(lamp)).toEqual([2, 1, 0.5]);
    expect(exported.dropped).toEqual([
      'a sized mesh with children became a group (its transform) holding the mesh (its size): "Arm"',
    ]);
  });

  it('lists what the format cannot say', () => {
    const scene = sampleScene();
    scene.fps = 24;
    scene.interpolation = 'catmull-rom';
    const cone = createMesh(scene, 'cone', 'Cone');
    addNode(scene, scene.root.id, cone);
    const glass = byName(scene, 'Box') as MeshNode;
    glass.material = { ...glass.material, opacity: 0.5 };
    const sun = createLight(scene, 'directional', 'Sun');
    addNode(scene, scene.root.id, sun);
    const fill = createLight(scene, 'ambient', 'Fill');
    addNode(scene, scene.root.id, fill);
    keyNode(byName(scene, 'Box'), 400, { translation: [0, 0, 0] });
    const { text, dropped } = exportLegacyScene(scene);
    const all = dropped.join('\n');
    expect(all).toContain('the frame rate (24 fps');
    expect(all).toContain('keyframes after frame 300 (up to 400)');
    expect(all).toContain('Catmull-Rom');
    expect(all).toContain('curves between keys differ slightly');
    expect(all).toContain(
      'a cone has no counterpart; exported as an empty node (children kept): "Cone"',
    );
    expect(all).toContain('transparency');
    expect(all).toContain('a directional light became a point light at its position: "Sun"');
    expect(all).toContain(
      'an ambient light became a dark light carrying it as its ambient term: "Fill"',
    );
    // The ambient light's colour × intensity (0.3) becomes the ambient term; it emits nothing.
    const again = importQuiet(text);
    const fillAgain = byName(again, 'Fill');
    expect(fillAgain.type === 'light' && fillAgain.light.ambient).toEqual([0.3, 0.3, 0.3]);
    expect(emitted(evaluateScene(again, 0).get(fillAgain.id)!)).toEqual([0, 0, 0]);
    expect(byName(again, 'Cone').type).toBe('group');
  });

  it('writes names SnakeYAML would misread as quoted strings, and reads them back exactly', () => {
    const scene = createScene();
    const names = [
      'yes',
      'Off',
      '123',
      '1.5',
      'a: b',
      '#tag',
      ' lead',
      'trail ',
      'Ünï "q" \\',
      '🙂',
      'x\ny',
    ];
    for (const name of names) addNode(scene, scene.root.id, createMesh(scene, 'sphere', name));
    const { text } = exportLegacyScene(scene);
    expect(text).toContain('name: "yes"');
    expect(text).toMatch(/^[\n -~]*$/); // plain ASCII, whatever the names
    const again = importQuiet(text);
    expect(again.root.children.map((n) => n.name)).toEqual(names);
  });

  it('writes every number as a YAML 1.1 float (with a point)', () => {
    const scene = createScene();
    const tiny = createMesh(scene, 'box', 'Tiny');
    addNode(scene, scene.root.id, tiny);
    keyNode(tiny, 0, {
      translation: [1e-7, -0, 987654], // the largest coordinate is 1e6 (VALUE_LIMITS)
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
    });
    const { text } = exportLegacyScene(scene);
    expect(text).toContain('translation: [1.0e-7, -0.0, 987654.0]');
    expect(text).toContain('scaling: [0.5, 0.5, 0.5]');
    const pose = evaluateScene(importQuiet(text), 0).get(byName(importQuiet(text), 'Tiny').id);
    expect(pose?.translation).toEqual([1e-7, -0, 987654]);
  });
});
