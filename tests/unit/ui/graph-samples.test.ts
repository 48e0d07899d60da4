import { describe, expect, it } from 'vitest';
import { eulerToQuat } from '../../../src/anim/index.ts';
import {
  addNode,
  createLight,
  createMesh,
  createScene,
  evaluateScene,
  type Scene,
} from '../../../src/scene/index.ts';
import { plotRect, polylinePoints } from '../../../src/ui/animation/graph/draw.ts';
import {
  compatibleEuler,
  curveName,
  nodeCurves,
  sampleFrames,
  sampleNodeCurves,
} from '../../../src/ui/animation/graph/samples.ts';
import { frameAllWindow, xToFrame, yToValue } from '../../../src/ui/animation/graph/view.ts';

// The graph editor draws sampleNodeCurves' numbers: they must be the scene's evaluation.

function spinScene(interpolation: Scene['interpolation']): Scene {
  const scene = createScene({ name: 'Spin', fps: 30, endFrame: 60 });
  scene.interpolation = interpolation;
  const box = createMesh(scene, 'box', 'Box');
  box.id = 'box';
  box.keys[0].translation = [0, 1, 0];
  box.keys.push(
    { frame: 10, translation: [2, 3, -1], rotation: [0, 0, 170], scale: [1, 2, 1] },
    { frame: 20, rotation: [30, 10, 340] },
    { frame: 35, translation: [-4, 0, 5], rotation: [0, 80, 500], scale: [0.5, 1, 3] },
  );
  addNode(scene, 'root', box);
  const lamp = createLight(scene, 'point', 'Lamp');
  lamp.id = 'lamp';
  lamp.keys.push({ frame: 12, color: [0.2, 0.9, 0.4], intensity: 4 });
  addNode(scene, 'root', lamp);
  return scene;
}

/** |q·p| = 1 for the same rotation (q and −q are one rotation). */
function sameRotation(q: ArrayLike<number>, p: ArrayLike<number>): number {
  return Math.abs(Math.abs(q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3]) - 1);
}

describe('graph editor samples', () => {
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    it(`are evaluateScene at every sampled frame (${interpolation})`, () => {
      const scene = spinScene(interpolation);
      for (const node of [scene.root.children[0], scene.root.children[1]]) {
        const keyFrames = node.keys.map((k) => k.frame);
        const frames = sampleFrames(-5, 45, 400, keyFrames);
        const { values } = sampleNodeCurves(node, interpolation, frames);
        let compared = 0;
        for (let i = 0; i < frames.length; i++) {
          const pose = evaluateScene(scene, frames[i]).get(node.id)!;
          for (const c of [0, 1, 2]) {
            expect(Math.abs(values.translation![c][i] - pose.translation[c])).toBeLessThanOrEqual(
              1e-9,
            );
            expect(Math.abs(values.scale![c][i] - pose.scale[c])).toBeLessThanOrEqual(1e-9);
            if (pose.color)
              expect(Math.abs(values.color![c][i] - pose.color[c])).toBeLessThanOrEqual(1e-9);
          }
          if (pose.intensity !== undefined) {
            expect(Math.abs(values.intensity![0][i] - pose.intensity)).toBeLessThanOrEqual(1e-9);
          }
          const euler = [values.rotation![0][i], values.rotation![1][i], values.rotation![2][i]];
          expect(sameRotation(eulerToQuat(euler), pose.quaternion)).toBeLessThanOrEqual(1e-9);
          compared++;
        }
        expect(compared).toBe(frames.length);
        expect(frames.length).toBeGreaterThan(400);
      }
    });
  }

  it('follow per-key curves (Constant, Bezier, easing) and Euler mode, and so does the drawn polyline', () => {
    const scene = spinScene('catmull-rom');
    const box = scene.root.children[0];
    box.keys[0].curves = {
      translation: { interpolation: 'bezier' },
      scale: { interpolation: 'constant' },
    };
    box.keys[1].curves = {
      translation: { interpolation: 'linear', easing: 'ease-in-out' },
      rotation: { interpolation: 'bezier' },
    };
    box.rotationMode = 'euler';
    const frames = sampleFrames(
      0,
      40,
      300,
      box.keys.map((k) => k.frame),
    );
    const { values } = sampleNodeCurves(box, 'catmull-rom', frames);
    // What the panel draws: x, y through the view transform; mapping back gives the same numbers.
    const rect = plotRect(900, 300);
    const window = frameAllWindow(0, 40, -600, 600);
    const points = polylinePoints(window, rect, frames, values.rotation![2]);
    for (let i = 0; i < frames.length; i++) {
      const pose = evaluateScene(scene, frames[i]).get('box')!;
      for (const c of [0, 1, 2]) {
        expect(Math.abs(values.translation![c][i] - pose.translation[c])).toBeLessThanOrEqual(1e-9);
        expect(Math.abs(values.scale![c][i] - pose.scale[c])).toBeLessThanOrEqual(1e-9);
        // Euler mode: the curves are the interpolated angles themselves (500° stays 500°).
        expect(Math.abs(values.rotation![c][i] - pose.rotation[c])).toBeLessThanOrEqual(1e-9);
      }
      expect(Math.abs(xToFrame(window, rect, points[2 * i]) - frames[i])).toBeLessThanOrEqual(1e-9);
      expect(
        Math.abs(yToValue(window, rect, points[2 * i + 1]) - pose.rotation[2]),
      ).toBeLessThanOrEqual(1e-9);
    }
    // Constant holds the key's value until the next key, Euler 500° is kept.
    const between = frames.findIndex((f) => f > 9 && f < 10);
    expect(values.scale![1][between]).toBe(1);
    expect(values.scale![1][frames.indexOf(10)]).toBe(2);
    expect(values.rotation![2][frames.indexOf(35)]).toBe(500);
  });

  it('unwraps a spin past 180° into one continuous curve that meets the keys', () => {
    const scene = spinScene('linear');
    const box = scene.root.children[0];
    const frames = sampleFrames(
      0,
      40,
      800,
      box.keys.map((k) => k.frame),
    );
    const z = sampleNodeCurves(box, 'linear', frames).values.rotation![2];
    let biggestStep = 0;
    for (let i = 1; i < z.length; i++)
      biggestStep = Math.max(biggestStep, Math.abs(z[i] - z[i - 1]));
    // 800 samples over 40 frames: no slerp moves anywhere near 180° between two of them.
    expect(biggestStep).toBeLessThan(10);
    const at = (frame: number) => z[frames.indexOf(frame)];
    expect(at(0)).toBeCloseTo(0, 9);
    expect(at(10)).toBeCloseTo(170, 9);
    // 170° → 340° turns +170° (the short way is +170°): the curve keeps climbing, no jump to −20°.
    expect(at(20)).toBeGreaterThan(300);
  });

  it('does not depend on the frames on screen (the unwrap is anchored at the keys)', () => {
    const box = spinScene('linear').root.children[0];
    const keys = box.keys.map((k) => k.frame);
    const all = sampleFrames(0, 40, 400, keys);
    const late = sampleFrames(25, 40, 150, keys);
    const zAll = sampleNodeCurves(box, 'linear', all).values.rotation![2];
    const zLate = sampleNodeCurves(box, 'linear', late).values.rotation![2];
    const i = all.indexOf(35);
    const j = late.indexOf(35);
    expect(zLate[j]).toBeCloseTo(zAll[i], 9);
  });

  it('compatibleEuler picks the nearest equivalent triple', () => {
    const out = new Float64Array(3);
    expect([...compatibleEuler([0, 0, -170], [0, 0, 175], out)]).toEqual([0, 0, 190]);
    // The flipped triple (a+180, 180−b, c+180) of (180, 10, 180) is (360, 170, 360) ≈ (0, 170, 0).
    expect([...compatibleEuler([180, 10, 180], [0, 170, 0], out)]).toEqual([0, 170, 0]);
  });

  it('names the curves like the channel list does', () => {
    const scene = spinScene('linear');
    const names = nodeCurves(scene.root.children[1]).map((c) => curveName(c.channel, c.component));
    expect(names).toEqual([
      'Translation X',
      'Translation Y',
      'Translation Z',
      'Rotation X',
      'Rotation Y',
      'Rotation Z',
      'Scale X',
      'Scale Y',
      'Scale Z',
      'Color R',
      'Color G',
      'Color B',
      'Intensity',
    ]);
  });
});
