// The motion path's geometry and the onion skin's frames, headless: the path's
// points are the world origins that evaluateScene gives at each frame
// (composed here independently with gl-matrix in double precision), and
// neither overlay is rebuilt by playback.

import { mat4 } from 'gl-matrix';
import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import {
  addNode,
  compileScene,
  createGroup,
  createMesh,
  createScene,
  evaluateScene,
  type Interpolation,
  type Scene,
} from '../../../src/scene/index.ts';
import { SceneGraph } from '../../../src/view/graph.ts';
import { MotionPath, motionPathOrigins } from '../../../src/view/motion-path.ts';
import { OnionSkin, onionFrames } from '../../../src/view/onion-skin.ts';

/** Root ─ Arm (moves, turns 0→90° about Y, scaled ×2 in X) ─ Hand (keyed translations). */
function rotatedParentScene(): Scene {
  const scene = createScene({ name: 'Path', fps: 24, endFrame: 40 });
  const arm = createGroup(scene, 'Arm');
  arm.id = 'arm';
  arm.keys[0].scale = [2, 1, 1];
  arm.keys.push({ frame: 30, translation: [1, 2, 0], rotation: [10, 90, 0] });
  const hand = createMesh(scene, 'box', 'Hand');
  hand.id = 'hand';
  hand.keys[0].translation = [1, 0, 0];
  hand.keys.push({ frame: 10, translation: [1, 1, 0] });
  hand.keys.push({ frame: 25, translation: [0, 1, 3] });
  hand.keys.push({ frame: 40, translation: [2, 0, -1] });
  addNode(scene, 'root', arm);
  addNode(scene, 'arm', hand);
  return scene;
}

/** The world origin of `id` at `frame`, composed from evaluateScene's local poses. */
function expectedOrigin(scene: Scene, id: string, frame: number, interpolation: Interpolation) {
  const poses = evaluateScene(scene, frame, interpolation);
  const chain: string[] = [];
  const parents = new Map<string, string>();
  const visit = (node: Scene['root']) => {
    for (const child of node.children) {
      parents.set(child.id, node.id);
      visit(child);
    }
  };
  visit(scene.root);
  for (let at: string | undefined = id; at !== undefined; at = parents.get(at)) chain.unshift(at);
  let world = mat4.identity(new Array(16) as unknown as mat4);
  for (const nodeId of chain) {
    const pose = poses.get(nodeId)!;
    const local = mat4.fromRotationTranslationScale(
      new Array(16) as unknown as mat4,
      pose.quaternion,
      pose.translation,
      pose.scale,
    );
    world = mat4.multiply(new Array(16) as unknown as mat4, world, local);
  }
  return [world[12], world[13], world[14]];
}

describe('motionPathOrigins', () => {
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    test(`equals the evaluated world origin at every frame, child of a rotated parent (${interpolation})`, () => {
      const scene = rotatedParentScene();
      const compiled = compileScene(scene);
      const index = compiled.nodeIds.indexOf('hand');
      const points = motionPathOrigins(compiled, interpolation, index, 0, 40);
      expect(points.length).toBe(41 * 3);
      let maxError = 0;
      for (let frame = 0; frame <= 40; frame++) {
        const expected = expectedOrigin(scene, 'hand', frame, interpolation);
        for (let c = 0; c < 3; c++) {
          maxError = Math.max(maxError, Math.abs(points[frame * 3 + c] - expected[c]));
        }
      }
      expect(maxError).toBeLessThanOrEqual(1e-9);
      // The parent's rotation matters: at frame 30 the child's +X offset points along world −Z.
      expect(points[30 * 3 + 2]).toBeLessThan(-0.5);
    });
  }

  test('a sub-range starts at its first frame', () => {
    const scene = rotatedParentScene();
    const compiled = compileScene(scene);
    const index = compiled.nodeIds.indexOf('hand');
    const all = motionPathOrigins(compiled, 'linear', index, 0, 40);
    const part = motionPathOrigins(compiled, 'linear', index, 12, 18);
    expect(Array.from(part)).toEqual(Array.from(all.subarray(36, 57)));
  });
});

describe('onionFrames', () => {
  test('the nearest keyframe on each side, or none', () => {
    expect(onionFrames([0, 10, 25], 12, 40, 'keys')).toEqual({ before: 10, after: 25 });
    expect(onionFrames([0, 10, 25], 10, 40, 'keys')).toEqual({ before: 0, after: 25 });
    expect(onionFrames([0, 10, 25], 30, 40, 'keys')).toEqual({ before: 25, after: null });
  });

  test('±N frames, clamped to the timeline', () => {
    expect(onionFrames([], 12, 40, 5)).toEqual({ before: 7, after: 17 });
    expect(onionFrames([], 3, 40, 5)).toEqual({ before: null, after: 8 });
  });
});

describe('redrawn on document and selection changes only, not per frame of playback', () => {
  function setUp() {
    const clock = new ManualClock(0);
    const editor = new Editor({ scene: rotatedParentScene(), clock });
    const element = Object.assign(new EventTarget(), { dataset: {} }) as unknown as HTMLElement;
    const canvas = new EventTarget() as unknown as HTMLCanvasElement;
    const path = new MotionPath(editor, element, canvas, () => {});
    const graph = new SceneGraph(new THREE.Object3D());
    graph.sync(editor.scene);
    graph.bind(editor.compiled);
    const onion = new OnionSkin(editor, graph);
    return { editor, clock, path, onion, graph };
  }

  test('the motion path', () => {
    const { editor, clock, path } = setUp();
    path.set(true);
    editor.select('hand');
    expect(path.update()).toBe(true);
    expect(path.update()).toBe(false);
    editor.play();
    path.update(); // the playback event
    const rebuilds = path.rebuilds;
    for (let i = 0; i < 30; i++) {
      clock.tick(1000 / 24);
      path.update();
    }
    expect(editor.frame).toBeGreaterThan(20);
    expect(path.rebuilds).toBe(rebuilds);
    editor.stop();
    editor.setKeyTranslation('hand', 10, [0, 0, 0], { preview: true });
    expect(path.update()).toBe(true);
  });

  test('±N frames: the path covers the frames around the stopped playhead and follows it', () => {
    const { editor, path } = setUp();
    const pointCount = () => (path.scene.children[0] as THREE.Line).geometry.drawRange.count;
    path.set(true);
    editor.select('hand');
    path.update();
    expect(pointCount()).toBe(41);
    path.setRange(10);
    editor.goToFrame(20);
    expect(path.update()).toBe(true);
    expect(pointCount()).toBe(21);
    editor.goToFrame(35); // clamped to the end frame: 25..40
    expect(path.update()).toBe(true);
    expect(pointCount()).toBe(16);
    path.setRange(0); // not a range: ignored
    expect(path.range).toBe(10);
  });

  test('the onion skin: ghosts of the subtree at the neighbouring keys, hidden while playing', () => {
    const { editor, clock, onion } = setUp();
    onion.set(true);
    editor.select('hand');
    editor.goToFrame(12);
    expect(onion.update()).toBe(true);
    expect(onion.frames).toEqual({ before: 10, after: 25 });
    expect(onion.root.children.length).toBe(2);
    expect(onion.root.visible).toBe(true);
    editor.play();
    onion.update();
    expect(onion.root.visible).toBe(false);
    const rebuilds = onion.rebuilds;
    for (let i = 0; i < 10; i++) {
      clock.tick(1000 / 24);
      onion.update();
    }
    expect(onion.rebuilds).toBe(rebuilds);
  });
});
