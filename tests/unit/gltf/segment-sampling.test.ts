// Only the segments glTF cannot hold are sampled (keyed-curves.ts): a channel
// mixing exact segments (Linear, slerp, Catmull-Rom, Bezier at the thirds,
// holds) with eased / Smooth / free-timed ones keeps its exact segments as
// they are and gets sub-keys at the whole frames inside the others only. The
// sampler's key count says which segments were split; three.js playback (or,
// for light pointers, the file's samplers) matches evaluateScene at every
// frame and half frame of the exact segments and at every frame of the
// sampled ones. 30 fps: most key times round UP to float32 (a hold must still
// have jumped by its key's time). Validator-clean.

import validator from 'gltf-validator';
import { describe, expect, test } from 'vitest';
import { evaluateSampler, exportGlb } from '../../../src/gltf/index.ts';
import {
  addNode,
  type ChannelCurve,
  type ComponentHandles,
  createLight,
  createMesh,
  createScene,
  evaluateScene,
  type Interpolation,
  type Key,
  ROOT_ID,
  type Scene,
} from '../../../src/scene/index.ts';
import { glbJson, playbackWorst, pointerSamplers } from './helpers.ts';

const TOLERANCE = 1e-5;
const FPS = 30;

function sceneWith(
  keys: Key[],
  options: { interpolation?: Interpolation; euler?: boolean } = {},
): Scene {
  const endFrame = keys[keys.length - 1].frame;
  const scene = createScene({
    name: 'Segments',
    fps: FPS,
    endFrame,
    interpolation: options.interpolation ?? 'linear',
  });
  const box = createMesh(scene, 'box', 'Box');
  box.keys = keys;
  if (options.euler) box.rotationMode = 'euler';
  addNode(scene, ROOT_ID, box);
  return scene;
}

const rest: Pick<Key, 'translation' | 'rotation' | 'scale'> = {
  translation: [0, 0, 0],
  rotation: [0, 0, 0],
  scale: [1, 1, 1],
};

/** Frames from `from` to `to` (both included) in steps of `step`. */
function frames(from: number, to: number, step: number): number[] {
  const out: number[] = [];
  for (let f = from; f <= to + 1e-9; f += step) out.push(f);
  return out;
}

/** Free handles whose frames sit at the thirds of 10-frame segments, value offsets `dy` (out) / `dyIn` (in). */
function thirds(dy: readonly number[], dyIn: readonly number[]): ComponentHandles[] {
  return dy.map((d, c) => ({ in: [-10 / 3, dyIn[c]], out: [10 / 3, d] }));
}

/** The export, validator-clean, with each animated node path's sampler (interpolation, key count). */
async function exported(scene: Scene) {
  const { bytes, notes } = await exportGlb(scene);
  const report = await validator.validateBytes(bytes);
  expect(report.issues.messages.filter((m) => m.severity <= 1)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);
  expect(report.issues.numWarnings).toBe(0);
  const json = glbJson(bytes);
  const animation = json.animations[0];
  const samplers = new Map<string, { interpolation: string; keys: number }>();
  for (const channel of animation.channels) {
    const sampler = animation.samplers[channel.sampler];
    const target = channel.target.path === 'pointer' ? 'pointer' : channel.target.path;
    const name = target === 'pointer' ? `pointer ${channel.sampler}` : target;
    samplers.set(name, {
      interpolation: sampler.interpolation ?? 'LINEAR',
      keys: json.accessors[sampler.input].count,
    });
  }
  return { bytes, notes, samplers };
}

/** Worst playback error at the half frames of `exact` spans and the whole frames of `sampled` ones. */
async function worstOver(
  scene: Scene,
  bytes: Uint8Array,
  exact: [number, number][],
  sampled: [number, number][],
) {
  const atHalves = await playbackWorst(
    scene,
    bytes,
    exact.flatMap(([a, b]) => frames(a, b, 0.5)),
  );
  const atFrames = await playbackWorst(
    scene,
    bytes,
    sampled.flatMap(([a, b]) => frames(a, b, 1)),
  );
  return { atHalves, atFrames };
}

const curve = (c: ChannelCurve) => c;

describe('only the segments glTF cannot hold are sampled', () => {
  test('translation: Linear, eased, Bezier at the thirds → CUBICSPLINE, the eased segment split', async () => {
    const scene = sceneWith([
      { frame: 0, ...rest, curves: { translation: curve({ interpolation: 'linear' }) } },
      {
        frame: 10,
        translation: [3, 1, 0],
        curves: { translation: curve({ interpolation: 'linear', easing: 'ease-in-out' }) },
      },
      {
        frame: 20,
        translation: [-1, 2, 0],
        curves: {
          translation: curve({
            interpolation: 'bezier',
            handleType: 'free',
            handles: thirds([1.5, -2, 0.5], [0, 0, 0]),
          }),
        },
      },
      {
        frame: 30,
        translation: [2, 0, 1],
        curves: {
          translation: curve({ handleType: 'free', handles: thirds([0, 0, 0], [0.7, 1, -0.4]) }),
        },
      },
    ]);
    const { bytes, notes, samplers } = await exported(scene);
    // 4 keys + 9 sub-keys (frames 11 … 19) of the eased segment only.
    expect(samplers.get('translation')).toEqual({ interpolation: 'CUBICSPLINE', keys: 13 });
    expect(notes.join(' ')).toMatch(/^1 eased.* segment\(s\) were sampled at every frame/);
    const { atHalves, atFrames } = await worstOver(
      scene,
      bytes,
      [
        [0, 10],
        [20, 30],
      ],
      [[10, 20]],
    );
    console.log(`mixed translation: worst ${atHalves} (half frames), ${atFrames} (frames)`);
    expect(atHalves.value).toBeLessThanOrEqual(TOLERANCE);
    expect(atFrames.value).toBeLessThanOrEqual(TOLERANCE);
  });

  test('rotation: slerp, ease-in-out, Smooth, Constant → LINEAR, only the eased and Smooth segments split', async () => {
    const scene = sceneWith([
      { frame: 0, ...rest },
      { frame: 10, rotation: [90, 0, 0], curves: { rotation: curve({ easing: 'ease-in-out' }) } },
      {
        frame: 20,
        rotation: [90, 90, 0],
        curves: { rotation: curve({ interpolation: 'smooth' }) },
      },
      {
        frame: 30,
        rotation: [0, 45, 0],
        curves: { rotation: curve({ interpolation: 'constant' }) },
      },
      { frame: 40, rotation: [-60, 0, 30] },
    ]);
    const { bytes, notes, samplers } = await exported(scene);
    // 5 keys + 9 + 9 sub-keys (the eased and the Smooth segment) + 1 (the hold's end).
    expect(samplers.get('rotation')).toEqual({ interpolation: 'LINEAR', keys: 24 });
    expect(notes.join(' ')).toMatch(/^2 eased.* segment\(s\)/);
    const { atHalves, atFrames } = await worstOver(
      scene,
      bytes,
      [
        [0, 10],
        [30, 40],
      ],
      [[10, 30]],
    );
    console.log(`mixed rotation: worst ${atHalves} (half frames), ${atFrames} (frames)`);
    expect(atHalves.value).toBeLessThanOrEqual(TOLERANCE);
    expect(atFrames.value).toBeLessThanOrEqual(TOLERANCE);
  });

  for (const [interpolation, sampler] of [
    ['linear', 'LINEAR'],
    ['catmull-rom', 'CUBICSPLINE'],
  ] as const) {
    test(`a Constant segment among ${interpolation} ones: one extra key, exact at every half frame`, async () => {
      const constant = { translation: curve({ interpolation: 'constant' }) };
      const scene = sceneWith(
        [
          { frame: 0, ...rest },
          { frame: 10, translation: [2, 1, 0], curves: constant },
          { frame: 20, translation: [-1, 0, 3] },
          { frame: 30, translation: [1, 1, 1] },
        ],
        { interpolation },
      );
      const { bytes, notes, samplers } = await exported(scene);
      expect(samplers.get('translation')).toEqual({ interpolation: sampler, keys: 5 });
      expect(notes).toEqual([]);
      const worst = await playbackWorst(scene, bytes, frames(0, 30, 0.5));
      console.log(`Constant among ${interpolation}: worst ${worst}`);
      expect(worst.value).toBeLessThanOrEqual(TOLERANCE);
    });
  }

  test('every segment Constant → STEP whose jumps are done by their key times (rounded up in float32)', async () => {
    const constant = { translation: curve({ interpolation: 'constant' }) };
    const scene = sceneWith([
      { frame: 0, ...rest, curves: constant },
      { frame: 10, translation: [2, 1, 0], curves: constant },
      { frame: 20, translation: [-1, 0, 3] },
    ]);
    const { bytes, samplers } = await exported(scene);
    expect(samplers.get('translation')).toEqual({ interpolation: 'STEP', keys: 3 });
    const worst = await playbackWorst(scene, bytes, frames(0, 20, 0.5));
    expect(worst.value).toBeLessThanOrEqual(TOLERANCE);
  });

  test("an Euler-mode spin in a Catmull-Rom scene is sampled with the scene's interpolation", async () => {
    const scene = sceneWith(
      [
        { frame: 0, ...rest },
        { frame: 10, rotation: [0, 200, 0] },
        { frame: 20, rotation: [0, 500, 30] },
        { frame: 30, rotation: [0, 720, 0] },
      ],
      { interpolation: 'catmull-rom', euler: true },
    );
    const { bytes, notes, samplers } = await exported(scene);
    expect(samplers.get('rotation')).toEqual({ interpolation: 'LINEAR', keys: 31 });
    expect(notes.join(' ')).toMatch(/^3 eased.* segment\(s\)/);
    const worst = await playbackWorst(scene, bytes, frames(0, 30, 1));
    expect(worst.value).toBeLessThanOrEqual(TOLERANCE);
  });
});

describe('light colour and intensity keep their per-key curves', () => {
  test('eased colour split, Bezier colour and held intensity exact, rescaled (colour above 1)', async () => {
    const scene = createScene({
      name: 'Lamp',
      fps: FPS,
      endFrame: 30,
      interpolation: 'catmull-rom',
    });
    const lamp = createLight(scene, 'point', 'Lamp');
    const bezier = (dy: number[], dyIn: number[]) =>
      curve({ interpolation: 'bezier', handleType: 'free', handles: thirds(dy, dyIn) });
    lamp.keys = [
      {
        ...lamp.keys[0],
        color: [2, 0.5, 0.2],
        intensity: 1,
        curves: { color: curve({ interpolation: 'linear' }) },
      },
      {
        frame: 10,
        color: [0.2, 1.5, 0.4],
        intensity: 2,
        curves: {
          color: curve({ interpolation: 'linear', easing: 'ease-out' }),
          intensity: curve({ interpolation: 'constant' }),
        },
      },
      {
        frame: 20,
        color: [1, 1, 1],
        intensity: 0.5,
        curves: { color: bezier([0.6, -0.3, 0.2], [0, 0, 0]) },
      },
      {
        frame: 30,
        color: [0.5, 0.2, 1],
        intensity: 3,
        curves: { color: bezier([0, 0, 0], [0.4, 0.5, -0.2]) },
      },
    ];
    addNode(scene, ROOT_ID, lamp);
    const { bytes, notes } = await exported(scene);
    expect(notes.join(' ')).toMatch(/^1 eased.* segment\(s\)/);
    const samplers = await pointerSamplers(bytes);
    const color = samplers.get('/extensions/KHR_lights_punctual/lights/0/color')!;
    const intensity = samplers.get('/extensions/KHR_lights_punctual/lights/0/intensity')!;
    expect([color.interpolation, color.input.length]).toEqual(['CUBICSPLINE', 13]);
    expect([intensity.interpolation, intensity.input.length]).toEqual(['CUBICSPLINE', 5]);
    const worstAt = (checked: number[]) => {
      let worst = 0;
      const c = new Float64Array(3);
      const i = new Float64Array(1);
      for (const frame of checked) {
        evaluateSampler(color, frame / FPS, c);
        evaluateSampler(intensity, frame / FPS, i);
        const pose = evaluateScene(scene, frame, scene.interpolation).get(lamp.id)!;
        for (let k = 0; k < 3; k++) {
          const expected = pose.color![k] * pose.intensity! * Math.PI;
          worst = Math.max(worst, Math.abs(c[k] * i[0] - expected) / Math.max(1, expected));
        }
      }
      return worst;
    };
    // The held intensity alone, at every half frame: ours × π × 2 (the colour's largest component).
    let held = 0;
    for (const frame of frames(0, 30, 0.5)) {
      const expected = evaluateScene(scene, frame, scene.interpolation).get(lamp.id)!.intensity!;
      const value = evaluateSampler(intensity, frame / FPS, new Float64Array(1))[0];
      held = Math.max(held, Math.abs(value - expected * Math.PI * 2) / Math.max(1, expected));
    }
    expect(held).toBeLessThanOrEqual(TOLERANCE);
    const atHalves = worstAt([...frames(0, 10, 0.5), ...frames(20, 30, 0.5)]);
    const atFrames = worstAt(frames(10, 20, 1));
    console.log(
      `light: worst colour × intensity ${atHalves.toExponential(2)} (half frames), ${atFrames.toExponential(2)} (frames)`,
    );
    expect(atHalves).toBeLessThanOrEqual(TOLERANCE);
    expect(atFrames).toBeLessThanOrEqual(TOLERANCE);
  });
});
