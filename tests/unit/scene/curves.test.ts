// Per-key curves in evaluation (format v2): every interpolation, easing and
// handle type through evaluateScene against hand-computed values, Euler
// rotation mode, compileScene = evaluateScene bit for bit, keyHandles = what
// evaluation uses, and how curves follow retimed / unkeyed keys.

import { describe, expect, it } from 'vitest';
import {
  cubicBezierEase,
  EASING_PRESETS,
  eulerToQuat,
  quatDot,
  slerp,
} from '../../../src/anim/index.ts';
import {
  addNode,
  type ChannelCurve,
  compileScene,
  createGroup,
  createLight,
  createScene,
  evaluateScene,
  type Key,
  keyAll,
  keyHandles,
  LIGHT_STRIDE,
  mirrorEasing,
  POSE_STRIDE,
  type RotationMode,
  retimeCurves,
  type Scene,
  type SceneNode,
  unkeyNode,
} from '../../../src/scene/index.ts';

const IDENTITY = { rotation: [0, 0, 0], scale: [1, 1, 1] } as const;

/** A scene with one group 'a' whose keys are `keys` (frame 0 completed with identity channels). */
function sceneWith(keys: Key[], rotationMode?: RotationMode): { scene: Scene; node: SceneNode } {
  const scene = createScene({ endFrame: 100 });
  const node = createGroup(scene, 'A');
  node.id = 'a';
  node.keys = keys.map((key) =>
    key.frame === 0 ? { translation: [0, 0, 0], ...IDENTITY, ...key } : key,
  ) as Key[];
  if (rotationMode !== undefined) node.rotationMode = rotationMode;
  addNode(scene, 'root', node);
  return { scene, node };
}

const poseAt = (scene: Scene, frame: number) => evaluateScene(scene, frame).get('a')!;
const x = (scene: Scene, frame: number) => poseAt(scene, frame).translation[0];
const tx = (frame: number, value: number, curve?: ChannelCurve): Key => ({
  frame,
  translation: [value, 0, 0],
  ...(curve ? { curves: { translation: curve } } : {}),
});

describe('interpolations of the segment leaving a key', () => {
  it('Constant holds the key until the next, exactly, and hits the next key on it', () => {
    const { scene } = sceneWith([tx(0, 0, { interpolation: 'constant' }), tx(10, 10), tx(20, 30)]);
    expect([x(scene, 0), x(scene, 5), x(scene, 9.999), x(scene, 10)]).toEqual([0, 0, 0, 10]);
    expect(x(scene, 15)).toBe(20); // the next segment is Auto (linear)
  });

  it('Linear and Catmull-Rom per key, whatever the scene says', () => {
    const keys = [tx(0, 0), tx(10, 10, { interpolation: 'linear' }), tx(20, 40), tx(30, 90)];
    const { scene } = sceneWith(keys);
    scene.interpolation = 'catmull-rom';
    expect(x(scene, 15)).toBe(25);
    scene.interpolation = 'linear';
    keys[2].curves = { translation: { interpolation: 'catmull-rom' } };
    // p0..p3 = 10, 40, 90, 90 at t = ½: weights (−1, 9, 9, −1)/16.
    expect(x(scene, 25)).toBeCloseTo((-10 + 9 * 40 + 9 * 90 - 90) / 16, 12);
  });

  it('Bezier with auto-clamped handles: flat at the ends and at extrema (3u² − 2u³)', () => {
    const bezier = { interpolation: 'bezier' } as const;
    const { scene } = sceneWith([tx(0, 0, bezier), tx(10, 10, bezier), tx(20, 0)]);
    expect(x(scene, 2.5)).toBeCloseTo(1.5625, 12);
    expect(x(scene, 5)).toBeCloseTo(5, 12);
    expect(x(scene, 15)).toBeCloseTo(5, 12);
    expect(x(scene, 17.5)).toBeCloseTo(1.5625, 12);
  });

  it('Bezier with stored handles, the next key’s in handle used whatever its interpolation', () => {
    const handles = (h: [number, number], into: [number, number]) =>
      [h, [0, 0], [0, 0]].map((out, c) => ({
        in: c === 0 ? into : [0, 0],
        out,
      })) as ChannelCurve['handles'];
    const { scene } = sceneWith([
      tx(0, 0, {
        interpolation: 'bezier',
        handleType: 'free',
        handles: handles([10 / 3, 5], [0, 0]),
      }),
      tx(10, 10, { handleType: 'aligned', handles: handles([1, 0], [-10 / 3, 0]) }),
    ]);
    // x linear in s; y = 3(1−u)²u·5 + 3(1−u)u²·10 + u³·10 at u = ½.
    expect(x(scene, 5)).toBeCloseTo(6.875, 12);
  });

  it('Bezier with vector handles is a straight line between vector keys', () => {
    const vector = { interpolation: 'bezier', handleType: 'vector' } as const;
    const { scene } = sceneWith([tx(0, 2, vector), tx(10, 12, { handleType: 'vector' })]);
    for (const f of [1, 2.5, 7.7]) expect(x(scene, f)).toBeCloseTo(2 + f, 12);
  });

  it('easing remaps the progress before the mode: ease-in on a linear segment', () => {
    const { scene } = sceneWith([tx(0, 0, { easing: 'ease-in' }), tx(10, 10)]);
    const [x1, y1, x2, y2] = EASING_PRESETS['ease-in'];
    expect(x(scene, 5)).toBe(10 * cubicBezierEase(x1, y1, x2, y2, 0.5));
    expect(x(scene, 10)).toBe(10);
    const custom = sceneWith([tx(0, 0, { easing: [0, 1, 0, 1] }), tx(10, 10)]).scene;
    expect(x(custom, 5)).toBeGreaterThan(9);
  });

  it('modes a channel does not allow evaluate as Auto', () => {
    const plain = sceneWith([tx(0, 0), tx(10, 10), tx(20, 0)]).scene;
    const odd = sceneWith([tx(0, 0, { interpolation: 'smooth' }), tx(10, 10), tx(20, 0)]).scene;
    const rot = (curve: ChannelCurve | undefined) =>
      sceneWith([
        { frame: 0, rotation: [0, 0, 0], ...(curve ? { curves: { rotation: curve } } : {}) },
        { frame: 10, rotation: [0, 0, 120] },
      ]).scene;
    for (const f of [3, 7.5, 15]) {
      expect(x(odd, f)).toBe(x(plain, f));
      expect(poseAt(rot({ interpolation: 'bezier' }), f)).toEqual(poseAt(rot(undefined), f));
      expect(poseAt(rot({ interpolation: 'catmull-rom' }), f)).toEqual(poseAt(rot(undefined), f));
    }
  });
});

describe('rotation in quaternion mode', () => {
  const rotation = (frame: number, deg: number, curve?: ChannelCurve): Key => ({
    frame,
    rotation: [0, 0, deg],
    ...(curve ? { curves: { rotation: curve } } : {}),
  });

  it('Constant holds the key’s rotation, reported in the user’s own angles', () => {
    const { scene } = sceneWith([
      rotation(0, 0),
      rotation(10, 200, { interpolation: 'constant' }),
      rotation(20, 0),
    ]);
    const pose = poseAt(scene, 15);
    expect(pose.rotation).toEqual([0, 0, 200]);
    expect(pose.quaternion).toEqual(poseAt(scene, 10).quaternion);
  });

  it('an eased slerp stays unit and on the shortest arc (0° → 270° turns −90°)', () => {
    const { scene } = sceneWith([rotation(0, 0, { easing: 'ease-in-out' }), rotation(10, 270)]);
    const a = eulerToQuat([0, 0, 0]);
    const b = eulerToQuat([0, 0, 270]);
    const [x1, y1, x2, y2] = EASING_PRESETS['ease-in-out'];
    for (let f = 0.5; f < 10; f += 0.5) {
      const q = poseAt(scene, f).quaternion;
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
      const expected = slerp(a, b, cubicBezierEase(x1, y1, x2, y2, f / 10));
      for (let k = 0; k < 4; k++) expect(q[k]).toBeCloseTo(expected[k], 15);
      // On the short arc: the Z angle stays within [−90°, 0°].
      const z = poseAt(scene, f).rotation[2];
      expect(z).toBeLessThanOrEqual(1e-9);
      expect(z).toBeGreaterThanOrEqual(-90 - 1e-9);
    }
  });

  it('an eased slerp between equal rotations (q and −q, 360° apart) does not move and is never NaN', () => {
    const { scene } = sceneWith([rotation(0, 0, { easing: [0.9, -1, 0.1, 2] }), rotation(10, 360)]);
    for (const f of [1, 5, 9]) {
      const q = poseAt(scene, f).quaternion;
      expect(Math.abs(Math.abs(quatDot(q, [0, 0, 0, 1])) - 1)).toBeLessThan(1e-15);
    }
  });

  it('an eased slerp over a half turn (180°) stays unit', () => {
    const { scene } = sceneWith([rotation(0, 0, { easing: 'ease-out' }), rotation(10, 180)]);
    for (const f of [0.1, 5, 9.9]) {
      const q = poseAt(scene, f).quaternion;
      expect(q.every(Number.isFinite)).toBe(true);
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
    }
  });

  it('Smooth passes through the keys and leaves slerp’s path in between', () => {
    const keys = [
      rotation(0, 0, { interpolation: 'smooth' }),
      rotation(10, 90, { interpolation: 'smooth' }),
      rotation(30, 0),
    ];
    keys[1].rotation = [0, 60, 90];
    const smooth = sceneWith(keys).scene;
    const slerped = sceneWith(keys.map(({ curves, ...key }) => key)).scene;
    expect(poseAt(smooth, 10).quaternion).toEqual(poseAt(slerped, 10).quaternion);
    expect(
      Math.abs(quatDot(poseAt(smooth, 5).quaternion, poseAt(slerped, 5).quaternion)),
    ).toBeLessThan(1 - 1e-6);
  });
});

describe('rotation in Euler mode', () => {
  const spin = (to: number, curve?: ChannelCurve) =>
    sceneWith(
      [
        { frame: 0, rotation: [0, 0, 0], ...(curve ? { curves: { rotation: curve } } : {}) },
        { frame: 40, rotation: [0, 0, to] },
      ],
      'euler',
    ).scene;

  /** The Z turn accumulated over frames 0..40 from the quaternions (unwrapped), in degrees. */
  function turned(scene: Scene): number {
    let total = 0;
    let previous = poseAt(scene, 0).quaternion;
    for (let f = 0.25; f <= 40; f += 0.25) {
      const q = poseAt(scene, f).quaternion;
      // Relative rotation conj(previous)·q about Z: its angle, signed.
      const w = previous[3] * q[3] + previous[2] * q[2];
      const z = previous[3] * q[2] - previous[2] * q[3];
      total += (2 * Math.atan2(z, w) * 180) / Math.PI;
      previous = q;
    }
    return total;
  }

  it('0° → 720° spins twice, where quaternion mode does not move', () => {
    const scene = spin(720);
    expect(turned(scene)).toBeCloseTo(720, 9);
    expect(poseAt(scene, 10).rotation).toEqual([0, 0, 180]);
    expect(poseAt(scene, 10).quaternion).toEqual(Array.from(eulerToQuat([0, 0, 180])));
    scene.root.children[0].rotationMode = 'quaternion';
    expect(turned(scene)).toBeCloseTo(0, 9);
  });

  it('0° → 270° turns the long way (+270°), quaternion mode the short way (−90°)', () => {
    const scene = spin(270);
    expect(turned(scene)).toBeCloseTo(270, 9);
    expect(poseAt(scene, 20).rotation).toEqual([0, 0, 135]);
    scene.root.children[0].rotationMode = 'quaternion';
    expect(turned(scene)).toBeCloseTo(-90, 9);
  });

  it('each angle interpolates by its own curve: constant, eased, Bezier in degrees', () => {
    expect(poseAt(spin(90, { interpolation: 'constant' }), 39).rotation).toEqual([0, 0, 0]);
    const eased = poseAt(spin(90, { easing: 'ease-in' }), 20).rotation[2];
    const [x1, y1, x2, y2] = EASING_PRESETS['ease-in'];
    expect(eased).toBe(90 * cubicBezierEase(x1, y1, x2, y2, 0.5));
    expect(poseAt(spin(90, { interpolation: 'bezier' }), 10).rotation[2]).toBeCloseTo(
      90 * 0.15625,
      12,
    );
  });

  it('keyHandles are in degrees there, and a quaternion rotation has none', () => {
    const scene = spin(90);
    const node = scene.root.children[0];
    expect(keyHandles(node, 'rotation', 0)?.handles[2]).toEqual({ in: [0, 0], out: [40 / 3, 0] });
    node.rotationMode = 'quaternion';
    expect(keyHandles(node, 'rotation', 0)).toBeUndefined();
  });
});

/** A v2 scene using every mode, easing and handle type, an Euler node and a light with curves. */
function everything(): Scene {
  const scene = createScene({ endFrame: 60 });
  const curves = (translation: ChannelCurve, rotation: ChannelCurve, scale: ChannelCurve) => ({
    translation,
    rotation,
    scale,
  });
  const a = createGroup(scene, 'Quaternion');
  a.keys = [
    {
      frame: 0,
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
      curves: curves(
        { interpolation: 'bezier' },
        { interpolation: 'smooth' },
        { interpolation: 'constant' },
      ),
    },
    {
      frame: 7,
      translation: [3, -2, 5],
      rotation: [40, 80, -30],
      scale: [2, 1, 1],
      curves: curves(
        { interpolation: 'bezier', handleType: 'vector', easing: 'ease-out' },
        { interpolation: 'smooth', easing: [0.2, 1.5, 0.8, -0.5] },
        { interpolation: 'catmull-rom' },
      ),
    },
    {
      frame: 20,
      translation: [-1, 4, 2],
      rotation: [170, 10, 250],
      scale: [1, 3, 1],
      curves: curves(
        { interpolation: 'constant' },
        { interpolation: 'constant' },
        { easing: 'ease-in-out' },
      ),
    },
    {
      frame: 31,
      translation: [6, 6, 6],
      rotation: [0, 0, 0],
      scale: [0.5, 1, 2],
      curves: curves(
        {
          interpolation: 'bezier',
          handleType: 'free',
          handles: [
            { in: [-2, 1], out: [20, -4] },
            { in: [0, 0], out: [1, 9] },
            { in: [-11, 0], out: [3, 0] },
          ],
        },
        { easing: 'ease-in' },
        { interpolation: 'linear' },
      ),
    },
    { frame: 50, translation: [0, 1, 0], rotation: [10, 20, 30], scale: [1, 1, 1] },
  ];
  const b = createGroup(scene, 'Euler');
  b.rotationMode = 'euler';
  b.keys = [
    {
      frame: 0,
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
      curves: {
        rotation: {
          interpolation: 'bezier',
          handleType: 'aligned',
          handles: [
            { in: [-1, 0], out: [5, 90] },
            { in: [0, 0], out: [2, 0] },
            { in: [0, 0], out: [1, -30] },
          ],
        },
      },
    },
    {
      frame: 12,
      rotation: [720, -45, 270],
      curves: { rotation: { interpolation: 'catmull-rom', easing: 'ease-in' } },
    },
    { frame: 40, rotation: [90, 0, -90], curves: { rotation: { interpolation: 'constant' } } },
    { frame: 45, rotation: [0, 360, 0] },
  ];
  const lamp = createLight(scene, 'spot', 'Lamp');
  lamp.keys = [
    {
      ...lamp.keys[0],
      curves: { color: { interpolation: 'bezier' }, intensity: { interpolation: 'constant' } },
    },
    {
      frame: 15,
      color: [1, 0.2, 0],
      intensity: 4,
      curves: { intensity: { interpolation: 'bezier', easing: 'ease-out' } },
    },
    { frame: 33, color: [0, 0.5, 1], intensity: 0.5 },
  ];
  addNode(scene, 'root', a);
  addNode(scene, a.id, b);
  addNode(scene, 'root', lamp);
  return scene;
}

describe('compileScene with curves', () => {
  it('equals evaluateScene bit for bit, poses and lights, in both scene interpolations', () => {
    const scene = everything();
    const compiled = compileScene(scene);
    for (const interpolation of ['linear', 'catmull-rom'] as const) {
      for (let frame = -2; frame <= 62; frame += 0.37) {
        const poses = evaluateScene(scene, frame, interpolation);
        const buf = compiled.sample(frame, interpolation);
        const lights = compiled.sampleLights(frame, interpolation);
        compiled.nodeIds.forEach((id, i) => {
          const p = poses.get(id)!;
          const want = [...p.translation, ...p.quaternion, ...p.scale];
          const got = Array.from(buf.subarray(i * POSE_STRIDE, (i + 1) * POSE_STRIDE));
          expect(
            got.every((v, k) => Object.is(v, want[k])),
            `${id} at ${frame}`,
          ).toBe(true);
        });
        compiled.lightIds.forEach((id, j) => {
          const p = poses.get(id)!;
          const want = [...p.color!, p.intensity!];
          const got = Array.from(lights.subarray(j * LIGHT_STRIDE, (j + 1) * LIGHT_STRIDE));
          expect(
            got.every((v, k) => Object.is(v, want[k])),
            `${id} at ${frame}`,
          ).toBe(true);
        });
      }
    }
  });

  it('samples into the caller’s buffer (no allocation)', () => {
    const compiled = compileScene(everything());
    const out = new Float64Array(compiled.nodeIds.length * POSE_STRIDE);
    expect(compiled.sample(12.5, 'linear', out)).toBe(out);
  });
});

describe('keyHandles', () => {
  it('are the handles evaluation uses: the Bezier rebuilt from them is the evaluated curve', () => {
    const scene = everything();
    const node = scene.root.children[0];
    const frames = [7, 20];
    const from = keyHandles(node, 'translation', frames[0])!;
    const to = keyHandles(node, 'translation', frames[1])!;
    expect(from.handleType).toBe('vector');
    expect(from.stored).toBe(false);
    const v0 = node.keys[1].translation!;
    const v1 = node.keys[2].translation!;
    const h = frames[1] - frames[0];
    for (let c = 0; c < 3; c++) {
      const [ox, oy] = from.handles[c].out;
      const [ix, iy] = to.handles[c].in;
      // Vector handles: x at ⅓ and ⅔, so x is linear in s; the ease-out remaps u first.
      for (const f of [8, 10.5, 13, 19]) {
        const [x1, y1, x2, y2] = EASING_PRESETS['ease-out'];
        const s = cubicBezierEase(x1, y1, x2, y2, (f - frames[0]) / h);
        expect(ox).toBeCloseTo(h / 3, 12);
        expect(ix).toBeCloseTo(-h / 3, 12);
        const y =
          (1 - s) ** 3 * v0[c] +
          3 * (1 - s) ** 2 * s * (v0[c] + oy) +
          3 * (1 - s) * s * s * (v1[c] + iy) +
          s ** 3 * v1[c];
        expect(evaluateScene(scene, f).get(node.id)!.translation[c]).toBeCloseTo(y, 12);
      }
    }
  });

  it('clamp stored frames into the neighbouring intervals (unclamped on request)', () => {
    const node = everything().root.children[0];
    const stored = keyHandles(node, 'translation', 31)!;
    expect(stored.stored).toBe(true);
    expect(stored.handles[0].out).toEqual([19, -4]); // 20 frames reach past the next key at 50
    expect(keyHandles(node, 'translation', 31, { clamped: false })!.handles[0].out).toEqual([
      20, -4,
    ]);
    expect(keyHandles(node, 'translation', 32)).toBeUndefined();
  });
});

describe('curves follow their keys in the document', () => {
  it('unkeying a channel drops its curve entry (and `curves` when empty)', () => {
    const { node } = sceneWith([
      tx(0, 0),
      {
        frame: 10,
        translation: [1, 0, 0],
        scale: [2, 2, 2],
        curves: { translation: { interpolation: 'constant' }, scale: { easing: 'ease-in' } },
      },
    ]);
    unkeyNode(node, 10, 'translation');
    expect(node.keys[1].curves).toEqual({ scale: { easing: 'ease-in' } });
    unkeyNode(node, 10, 'scale');
    expect(node.keys).toHaveLength(1);
  });

  it('keyAll over a key keeps its curves', () => {
    const { scene, node } = sceneWith([tx(0, 0), tx(10, 10, { interpolation: 'constant' })]);
    keyAll(scene, 10);
    expect(node.keys[1].curves).toEqual({ translation: { interpolation: 'constant' } });
  });

  it('retimeCurves: a move changes nothing; a scale stretches handle frames', () => {
    const curve: ChannelCurve = {
      interpolation: 'bezier',
      handleType: 'free',
      handles: [{ in: [-2, 1], out: [3, -1] }],
    };
    expect(retimeCurves([curve, undefined], 1)).toEqual([curve, undefined]);
    expect(retimeCurves([curve], 2)).toEqual([
      { ...curve, handles: [{ in: [-4, 1], out: [6, -1] }] },
    ]);
  });

  it('retimeCurves: a mirror hands each segment to the key that now leads it', () => {
    const a: ChannelCurve = {
      interpolation: 'constant',
      easing: 'ease-in',
      handleType: 'free',
      handles: [{ in: [-2, 1], out: [3, -1] }],
    };
    const b: ChannelCurve = { interpolation: 'bezier' };
    const c: ChannelCurve = { easing: [0.1, 0.2, 0.3, 0.4] };
    // Old order a, b, c; after the mirror a is last, c first.
    expect(retimeCurves([a, b, c], -1)).toEqual([
      {
        easing: [0.1, 0.2, 0.3, 0.4],
        handleType: 'free',
        handles: [{ in: [-3, -1], out: [2, 1] }],
      },
      { interpolation: 'constant', easing: 'ease-out' },
      { interpolation: 'bezier' },
    ]);
  });

  it('mirrorEasing plays an easing backwards', () => {
    expect(mirrorEasing('ease-in')).toBe('ease-out');
    expect(mirrorEasing('ease-in-out')).toBe('ease-in-out');
    const [x1, y1, x2, y2] = [0.1, 0.7, 0.3, 1.2];
    const m = mirrorEasing([x1, y1, x2, y2]) as number[];
    for (const t of [0.2, 0.5, 0.9]) {
      expect(cubicBezierEase(m[0], m[1], m[2], m[3], t)).toBeCloseTo(
        1 - cubicBezierEase(x1, y1, x2, y2, 1 - t),
        10,
      );
    }
  });
});
