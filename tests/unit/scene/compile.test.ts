import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  addNode,
  compileScene,
  createGroup,
  createLight,
  createMesh,
  createScene,
  evaluateScene,
  type Interpolation,
  keyNode,
  LIGHT_STRIDE,
  type NodeState,
  POSE_STRIDE,
  type Scene,
  type SceneNode,
  walkNodes,
} from '../../../src/scene/index.ts';

const vec = (min: number, max: number) =>
  fc.tuple(
    fc.double({ min, max, noNaN: true }),
    fc.double({ min, max, noNaN: true }),
    fc.double({ min, max, noNaN: true }),
  );

/** A key at a random frame carrying a random (possibly empty) subset of channels. */
const keyArb = fc.record(
  {
    frame: fc.integer({ min: 1, max: 60 }),
    translation: vec(-100, 100),
    rotation: vec(-400, 400),
    scale: vec(0.1, 5),
    color: vec(0, 1),
    intensity: fc.double({ min: 0, max: 5, noNaN: true }),
  },
  { requiredKeys: ['frame'] },
);

const nodeArb = fc.record({
  parentPick: fc.nat(),
  type: fc.constantFrom('group', 'mesh', 'light'),
  keys: fc.array(keyArb, { maxLength: 6 }),
});

type NodeSpec = typeof nodeArb extends fc.Arbitrary<infer T> ? T : never;

/** Frames on keys (integers) and between them, before 0 and past the last key. */
const frameArb = fc.oneof(
  fc.integer({ min: -5, max: 70 }),
  fc.double({ min: -10, max: 80, noNaN: true }),
);

function buildScene(specs: NodeSpec[]): Scene {
  const scene = createScene();
  const nodes: SceneNode[] = [scene.root];
  for (const spec of specs) {
    const node =
      spec.type === 'group'
        ? createGroup(scene)
        : spec.type === 'mesh'
          ? createMesh(scene, 'sphere')
          : createLight(scene, 'spot');
    addNode(scene, nodes[spec.parentPick % nodes.length].id, node);
    nodes.push(node);
    for (const { frame, ...channels } of spec.keys) {
      const state: Partial<NodeState> = { ...channels };
      if (node.type !== 'light') {
        delete state.color;
        delete state.intensity;
      }
      if (Object.keys(state).length > 0) keyNode(node, frame, state);
    }
  }
  return scene;
}

/** Bit for bit: the compiled sampler and evaluateScene run the same src/anim kernels on the same tracks. */
function expectSame(actual: number, expected: number): void {
  expect(actual).toBe(expected);
}

function expectMatchesEvaluation(
  scene: Scene,
  frame: number,
  mode: Interpolation,
  buf: Float64Array,
) {
  const compiled = compileScene(scene);
  const poses = evaluateScene(scene, frame, mode);
  const out = compiled.sample(frame, mode, buf);
  compiled.nodeIds.forEach((id, i) => {
    const pose = poses.get(id)!;
    const expected = [...pose.translation, ...pose.quaternion, ...pose.scale];
    for (let c = 0; c < POSE_STRIDE; c++) {
      expectSame(out[i * POSE_STRIDE + c], expected[c]);
    }
  });
  const lights = compiled.sampleLights(frame, mode);
  compiled.lightIds.forEach((id, j) => {
    const pose = poses.get(id)!;
    const expected = [...pose.color!, pose.intensity!];
    for (let c = 0; c < LIGHT_STRIDE; c++) {
      expectSame(lights[j * LIGHT_STRIDE + c], expected[c]);
    }
  });
}

describe('compileScene', () => {
  it('matches evaluateScene on random scenes and frames', () => {
    const buf = new Float64Array(POSE_STRIDE * 40);
    fc.assert(
      fc.property(
        fc.array(nodeArb, { maxLength: 30 }),
        fc.array(frameArb, { minLength: 1, maxLength: 8 }),
        fc.constantFrom<Interpolation>('linear', 'catmull-rom'),
        (specs, frames, mode) => {
          const scene = buildScene(specs);
          for (const frame of frames) expectMatchesEvaluation(scene, frame, mode, buf);
        },
      ),
      { numRuns: 150 },
    );
  });

  it('matches evaluateScene while one compiled scene plays forward and scrubs around', () => {
    fc.assert(
      fc.property(
        fc.array(nodeArb, { minLength: 1, maxLength: 12 }),
        fc.array(frameArb, { minLength: 1, maxLength: 30 }),
        (specs, scrubs) => {
          const scene = buildScene(specs);
          const compiled = compileScene(scene);
          const frames = [...Array.from({ length: 70 }, (_, f) => f * 0.9), ...scrubs];
          for (const frame of frames) {
            const out = compiled.sample(frame, 'catmull-rom');
            const poses = evaluateScene(scene, frame, 'catmull-rom');
            compiled.nodeIds.forEach((id, i) => {
              const pose = poses.get(id)!;
              expectSame(out[i * POSE_STRIDE], pose.translation[0]);
              expectSame(out[i * POSE_STRIDE + 6], pose.quaternion[3]);
              expectSame(out[i * POSE_STRIDE + 9], pose.scale[2]);
            });
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('matches evaluateScene when scrubbing at random over long tracks (key index) of every spacing', () => {
    // Tracks of 64+ keys are located through src/anim's key index: with a
    // table (irregular frames) and without (a key every 2 frames).
    const scene = createScene({ endFrame: 2000 });
    let seed = 12345;
    const random = () => {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      return seed / 2147483648;
    };
    const irregular = createLight(scene, 'point', 'Irregular');
    const regular = createMesh(scene, 'box', 'Regular');
    addNode(scene, 'root', irregular);
    addNode(scene, 'root', regular);
    const keyed = (frame: number): NodeState => ({
      translation: [random() * 10 - 5, random(), frame],
      rotation: [random() * 360, random() * 90, random() * 720 - 360],
      scale: [0.5 + random(), 1, 1],
      color: [random(), random(), random()],
      intensity: random() * 3,
    });
    for (let frame = 0, k = 0; k < 300; k++) {
      keyNode(irregular, frame, keyed(frame));
      frame += 1 + Math.floor(random() * random() * 12);
    }
    for (let k = 0; k < 400; k++) {
      const { color, intensity, ...state } = keyed(2 * k);
      keyNode(regular, 2 * k, state);
    }
    const compiled = compileScene(scene);
    const frames: number[] = [-3, 0, 1e6];
    for (const node of [irregular, regular]) for (const key of node.keys) frames.push(key.frame);
    for (let n = 0; n < 400; n++) frames.push(random() * 1200 - 50, Math.floor(random() * 900));
    for (let i = frames.length - 1; i > 0; i--) {
      const j = Math.floor(random() * (i + 1));
      [frames[i], frames[j]] = [frames[j], frames[i]];
    }
    for (const mode of ['linear', 'catmull-rom'] as const) {
      for (const frame of frames) {
        const out = compiled.sample(frame, mode);
        const lights = compiled.sampleLights(frame, mode);
        const poses = evaluateScene(scene, frame, mode);
        compiled.nodeIds.forEach((id, i) => {
          const pose = poses.get(id)!;
          const expected = [...pose.translation, ...pose.quaternion, ...pose.scale];
          for (let c = 0; c < POSE_STRIDE; c++) expectSame(out[i * POSE_STRIDE + c], expected[c]);
        });
        const lamp = poses.get(irregular.id)!;
        expectSame(lights[3], lamp.intensity!);
      }
    }
  });

  it('lists nodes depth-first, root first, with parent indices and lights', () => {
    const scene = createScene();
    const a = createGroup(scene, 'A');
    const lamp = createLight(scene, 'point', 'Lamp');
    addNode(scene, 'root', a);
    addNode(scene, 'a', createMesh(scene, 'box'));
    addNode(scene, 'a', lamp);
    addNode(scene, 'root', createMesh(scene, 'cone'));
    const compiled = compileScene(scene);
    expect(compiled.nodeIds).toEqual(['root', 'a', 'box', 'lamp', 'cone']);
    expect(compiled.nodeIds).toEqual(walkNodes(scene).map((n) => n.id));
    expect([...compiled.parentIndices]).toEqual([-1, 0, 1, 1, 0]);
    expect(compiled.lightIds).toEqual(['lamp']);
    expect([...compiled.lightNodeIndices]).toEqual([3]);
  });

  it('writes into the given buffer and reuses its own otherwise', () => {
    const scene = createScene();
    const box = createMesh(scene, 'box');
    addNode(scene, 'root', box);
    keyNode(box, 10, { translation: [10, 0, 0] });
    const compiled = compileScene(scene);
    const out = new Float64Array(2 * POSE_STRIDE);
    expect(compiled.sample(5, 'linear', out)).toBe(out);
    expect(out[POSE_STRIDE]).toBe(5);
    const own = compiled.sample(2, 'linear');
    expect(compiled.sample(4, 'linear')).toBe(own);
    expect(own[POSE_STRIDE]).toBe(4);
    expect(out[POSE_STRIDE]).toBe(5);
    expect(() => compiled.sample(1, 'linear', new Float64Array(POSE_STRIDE))).toThrow(RangeError);
    expect(() => compiled.sample(Number.NaN, 'linear')).toThrow(RangeError);
    expect(() => compiled.sample(1, 'cubic' as never)).toThrow(TypeError);
    const lights = new Float64Array(0);
    expect(compiled.sampleLights(1, 'linear', lights)).toBe(lights);
  });

  it('is a snapshot: later edits need a recompile', () => {
    const scene = createScene();
    const box = createMesh(scene, 'box');
    addNode(scene, 'root', box);
    const compiled = compileScene(scene);
    keyNode(box, 0, { translation: [3, 0, 0] });
    expect(compiled.sample(0, 'linear')[POSE_STRIDE]).toBe(0);
    expect(compileScene(scene).sample(0, 'linear')[POSE_STRIDE]).toBe(3);
  });
});
