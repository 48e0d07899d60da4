// Import: export → import gives the same poses at every frame (cubic
// channels come back as Bezier keys, key for key); STEP / LINEAR / CUBICSPLINE
// become constant / linear / Bezier keys exactly; what is resampled says so;
// bad input is refused with a clear message.

import { Document, WebIO } from '@gltf-transform/core';
import { describe, expect, test } from 'vitest';
import {
  evaluateSampler,
  exportGlb,
  GltfImportError,
  MAX_MODEL_BYTES,
  modelToSceneNodes,
  readGltfModel,
} from '../../../src/gltf/index.ts';
import {
  addNode,
  createScene,
  evaluateScene,
  findNode,
  type Interpolation,
  type ReadonlySceneNode,
  ROOT_ID,
  type Scene,
  walkNodes,
} from '../../../src/scene/index.ts';
import {
  angleBetweenRad,
  evaluatedWorldPoses,
  legacyFixtureScenes,
  sampleScenes,
  WorstError,
} from './helpers.ts';

const TOLERANCE = 1e-5;

/** `source` exported and imported into a fresh scene with the same fps and interpolation. */
async function roundTrip(source: Scene, interpolation: Interpolation) {
  const { bytes } = await exportGlb(source, { interpolation });
  const model = await readGltfModel(bytes, `${source.name}.glb`, {
    fps: source.fps,
    interpolation,
  });
  const target = createScene({ fps: source.fps, interpolation, endFrame: source.endFrame });
  const { group, gltfNodes } = modelToSceneNodes(model);
  addNode(target, ROOT_ID, group);
  return { model, target, gltfNodes };
}

const worst = {
  position: new WorstError(),
  rotationRad: new WorstError(),
  scale: new WorstError(),
};

describe('export → import round trip', () => {
  const scenes = [...sampleScenes(), ...legacyFixtureScenes()];
  for (const { label, scene } of scenes) {
    for (const interpolation of ['linear', 'catmull-rom'] as const) {
      test(`${label}, ${interpolation}: same world poses at every frame`, async () => {
        const { model, target, gltfNodes } = await roundTrip(scene, interpolation);
        const original = [...walkNodes(scene)];
        expect(gltfNodes.size).toBe(original.length);
        // Every channel comes back key for key (cubic ones as Bezier keys): nothing resampled.
        expect(model.warnings.join(' ')).not.toMatch(/resampled/);
        const transformFrames = (n: ReadonlySceneNode) =>
          n.keys.filter((k) => k.translation || k.rotation || k.scale).map((k) => k.frame);
        for (const [id, index] of gltfNodes) {
          expect(transformFrames(findNode(target, id)!)).toEqual(transformFrames(original[index]));
        }
        for (let frame = 0; frame <= scene.endFrame; frame++) {
          const expected = evaluatedWorldPoses(scene, frame, interpolation);
          const actual = evaluatedWorldPoses(target, frame, interpolation);
          for (const [id, index] of gltfNodes) {
            const a = actual.get(id)!;
            const e = expected.get(original[index].id)!;
            const where = () => `${label} ${interpolation} frame ${frame} ${original[index].id}`;
            const position = a.position.distanceTo(e.position) / Math.max(1, e.position.length());
            const rotation = angleBetweenRad(a.quaternion, e.quaternion);
            const scale = a.scale.distanceTo(e.scale) / Math.max(1, e.scale.length());
            worst.position.note(position, where);
            worst.rotationRad.note(rotation, where);
            worst.scale.note(scale, where);
            if (position > TOLERANCE || rotation > TOLERANCE || scale > TOLERANCE) {
              expect.fail(`${where()}: position ${position}, rotation ${rotation}, scale ${scale}`);
            }
          }
        }
      });
    }
  }

  test('worst round-trip errors (printed)', () => {
    console.log(
      `glTF round trip, worst: position ${worst.position}, rotation ${worst.rotationRad} rad, scale ${worst.scale}`,
    );
    expect(worst.rotationRad.value).toBeLessThanOrEqual(TOLERANCE);
  });

  test('the model keeps names, hierarchy and glTF node indices', async () => {
    const { scene } = sampleScenes().find((s) => s.label.endsWith('robot-arm.json'))!;
    const { target, gltfNodes } = await roundTrip(scene, 'linear');
    const group = target.root.children[0];
    expect(group.name).toBe(scene.name);
    expect(group.children[0].name).toBe(scene.root.name);
    const original = [...walkNodes(scene)];
    for (const node of walkNodes(target)) {
      const index = gltfNodes.get(node.id);
      if (index !== undefined) expect(node.name).toBe(original[index].name);
    }
  });
});

/** A .glb with one node animated by the given sampler. */
async function glbWithSampler(
  times: number[],
  values: number[],
  interpolation: 'STEP' | 'LINEAR' | 'CUBICSPLINE',
) {
  const document = new Document();
  const buffer = document.createBuffer();
  const node = document.createNode('Mover');
  document.createScene().addChild(node);
  const input = document
    .createAccessor()
    .setType('SCALAR')
    .setArray(new Float32Array(times))
    .setBuffer(buffer);
  const output = document
    .createAccessor()
    .setType('VEC3')
    .setArray(new Float32Array(values))
    .setBuffer(buffer);
  const sampler = document
    .createAnimationSampler()
    .setInput(input)
    .setOutput(output)
    .setInterpolation(interpolation);
  document
    .createAnimation('move')
    .addSampler(sampler)
    .addChannel(
      document
        .createAnimationChannel()
        .setTargetNode(node)
        .setTargetPath('translation')
        .setSampler(sampler),
    );
  return new WebIO().writeBinary(document);
}

/** The model of `bytes` imported into a scene at `fps`; `id`: the scene node of its first glTF node. */
async function importedAt(
  bytes: Uint8Array,
  name: string,
  fps: number,
  interpolation: Interpolation,
) {
  const model = await readGltfModel(bytes, name, { fps, interpolation });
  const scene = createScene({ fps, interpolation, endFrame: 100 });
  const { group, gltfNodes } = modelToSceneNodes(model);
  addNode(scene, ROOT_ID, group);
  const id = [...gltfNodes].find(([, index]) => index === 0)![0];
  return { scene, id, model };
}

function xAt(scene: Scene, id: string, frame: number): number {
  return evaluateScene(scene, frame).get(id)!.translation[0];
}

describe('what is resampled', () => {
  test('LINEAR keys on whole frames are taken as they are, without a warning', async () => {
    const bytes = await glbWithSampler([0, 1], [0, 0, 0, 3, 0, 0], 'LINEAR');
    const model = await readGltfModel(bytes, 'move.glb', { fps: 30, interpolation: 'linear' });
    expect(model.warnings).toEqual([]);
    expect(model.roots[0].keys.map((k) => k.frame)).toEqual([0, 30]);
    expect(model.lastFrame).toBe(30);
  });

  test('key times between frames are resampled, with how many and the worst deviation', async () => {
    // 0.51 s at 10 fps is frame 5.1; the curve bends there, so frames 5 and 6 cut the corner.
    const bytes = await glbWithSampler([0, 0.51, 1], [0, 0, 0, 5.1, 0, 0, 0, 0, 0], 'LINEAR');
    const model = await readGltfModel(bytes, 'move.glb', { fps: 10, interpolation: 'linear' });
    expect(model.warnings).toHaveLength(1);
    expect(model.warnings[0]).toMatch(
      /1 key time\(s\) of 'move.glb' were not whole frames at 10 fps/,
    );
    const deviation = Number(/between frames ([\d.e-]+) scene units/.exec(model.warnings[0])![1]);
    // Our frame-5 and frame-6 keys are 5 and 4; the peak 5.1 is missed by 0.1 + 0.1·0.1/0.49·… ≈ 0.18.
    expect(deviation).toBeGreaterThan(0.1);
    expect(deviation).toBeLessThan(0.2);
    expect(model.roots[0].keys.map((k) => k.frame)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  });
  test('STEP becomes constant keys, key for key: exact at every frame', async () => {
    const bytes = await glbWithSampler([0, 1], [1, 0, 0, 2, 0, 0], 'STEP');
    const { scene, id, model } = await importedAt(bytes, 'step.glb', 10, 'linear');
    expect(model.warnings).toEqual([]);
    const keys = findNode(scene, id)!.keys;
    expect(keys.map((k) => [k.frame, k.translation?.[0], k.curves?.translation])).toEqual([
      [0, 1, { interpolation: 'constant' }],
      [10, 2, { interpolation: 'constant' }],
    ]);
    expect(xAt(scene, id, 9.5)).toBe(1);
    expect(xAt(scene, id, 10)).toBe(2);
  });

  test('LINEAR in a Catmull-Rom scene becomes linear keys (no resampling)', async () => {
    const bytes = await glbWithSampler([0, 1, 2], [0, 0, 0, 3, 0, 0, 1, 0, 0], 'LINEAR');
    const { scene, id, model } = await importedAt(bytes, 'move.glb', 10, 'catmull-rom');
    expect(model.warnings).toEqual([]);
    const keys = findNode(scene, id)!.keys;
    expect(keys.map((k) => k.frame)).toEqual([0, 10, 20]);
    expect(keys.every((k) => k.curves?.translation?.interpolation === 'linear')).toBe(true);
    expect(xAt(scene, id, 5)).toBeCloseTo(1.5, 12);
    expect(xAt(scene, id, 15)).toBeCloseTo(2, 12);
  });

  test('a channel whose first key is after frame 0 holds its first value until then', async () => {
    const bytes = await glbWithSampler([0.5, 1], [2, 0, 0, 4, 0, 0], 'LINEAR');
    const { scene, id } = await importedAt(bytes, 'late.glb', 10, 'catmull-rom');
    const rest = findNode(scene, id)!.keys[0];
    expect(rest.curves?.translation).toEqual({ interpolation: 'constant' });
    for (const frame of [0, 2.5, 4.9]) expect(xAt(scene, id, frame)).toBe(2);
  });
});

describe('CUBICSPLINE → Bezier keys with handles converted exactly', () => {
  // Keys at 0, 1 and 3 s (frames 0, 10, 30 at 10 fps); per key: in-tangent, value, out-tangent.
  const times = [0, 1, 3];
  const triples = [
    [0, 0, 0],
    [0, 0, 0],
    [6, -3, 1],
    [-2, 1, 0],
    [5, 2, 1],
    [4, 1, 0],
    [7, 0, 0],
    [1, 1, 1],
    [0, 0, 0],
  ];

  test('handles: out = (D/3, m_out·D/3), in = (−D/3, −m_in·D/3), m = tangent / fps', async () => {
    const bytes = await glbWithSampler(times, triples.flat(), 'CUBICSPLINE');
    const { scene, id, model } = await importedAt(bytes, 'cubic.glb', 10, 'linear');
    expect(model.warnings).toEqual([]);
    const keys = findNode(scene, id)!.keys;
    expect(keys.map((k) => k.frame)).toEqual([0, 10, 30]);
    const middle = keys[1].curves!.translation!;
    expect(middle.interpolation).toBe('bezier');
    // Key 1: in-tangent (-2, 1, 0)/s over the 10 frames before, out-tangent (4, 1, 0)/s over the 20 after.
    const expected = [
      { in: [-10 / 3, (2 / 10) * (10 / 3)], out: [20 / 3, (4 / 10) * (20 / 3)] },
      { in: [-10 / 3, (-1 / 10) * (10 / 3)], out: [20 / 3, (1 / 10) * (20 / 3)] },
      { in: [-10 / 3, 0], out: [20 / 3, 0] },
    ];
    middle.handles!.forEach((h, c) => {
      expect(h.in[0]).toBeCloseTo(expected[c].in[0], 12);
      expect(h.in[1]).toBeCloseTo(expected[c].in[1], 6);
      expect(h.out[0]).toBeCloseTo(expected[c].out[0], 12);
      expect(h.out[1]).toBeCloseTo(expected[c].out[1], 6);
    });
    // Different in and out tangents: the handles are free.
    expect(middle.handleType).toBe('free');
  });

  test('the Bezier keys are the Hermite curve at every frame and half frame (≤ 1e-6)', async () => {
    const bytes = await glbWithSampler(times, triples.flat(), 'CUBICSPLINE');
    const { scene, id } = await importedAt(bytes, 'cubic.glb', 10, 'linear');
    const io = new WebIO();
    const source = (await io.readBinary(bytes)).getRoot().listAnimations()[0].listSamplers()[0];
    const sampler = {
      interpolation: 'CUBICSPLINE' as const,
      input: source.getInput()!.getArray()!,
      output: source.getOutput()!.getArray()!,
      stride: 3,
      quaternion: false,
    };
    const out = new Float64Array(3);
    let worst = 0;
    for (let half = 0; half <= 60; half++) {
      const frame = half / 2;
      const ours = evaluateScene(scene, frame).get(id)!.translation;
      evaluateSampler(sampler, frame / 10, out);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(ours[c] - out[c]));
    }
    expect(worst).toBeLessThanOrEqual(1e-6);
  });

  test('our own Catmull-Rom export comes back as Catmull-Rom keys, even into a linear scene', async () => {
    const { scene } = sampleScenes().find((s) => s.label.endsWith('robot-arm.json'))!;
    const { bytes } = await exportGlb(scene, { interpolation: 'catmull-rom' });
    const model = await readGltfModel(bytes, 'arm.glb', {
      fps: scene.fps,
      interpolation: 'linear',
    });
    const target = createScene({
      fps: scene.fps,
      interpolation: 'linear',
      endFrame: scene.endFrame,
    });
    const { group, gltfNodes } = modelToSceneNodes(model);
    addNode(target, ROOT_ID, group);
    const curves = [...walkNodes(target)].flatMap((n) =>
      n.keys.flatMap((k) => Object.values(k.curves ?? {})),
    );
    expect(curves.some((c) => c.interpolation === 'catmull-rom')).toBe(true);
    expect(curves.every((c) => c.handles === undefined)).toBe(true);
    const original = [...walkNodes(scene)];
    let worst = 0;
    for (let frame = 0; frame <= scene.endFrame; frame += 0.5) {
      const expected = evaluatedWorldPoses(scene, frame, 'catmull-rom');
      const actual = evaluatedWorldPoses(target, frame, 'linear');
      for (const [id, index] of gltfNodes) {
        const e = expected.get(original[index].id)!.position;
        worst = Math.max(worst, actual.get(id)!.position.distanceTo(e) / Math.max(1, e.length()));
      }
    }
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
  });

  test('equal in- and out-tangents give aligned handles', async () => {
    const smooth = [
      0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5, 2, 2, 2, 0, 0, 0, 1, 1, 1, 0, 0, 0,
    ];
    const bytes = await glbWithSampler(times, smooth, 'CUBICSPLINE');
    const { scene, id } = await importedAt(bytes, 'smooth.glb', 10, 'linear');
    expect(findNode(scene, id)!.keys[1].curves!.translation!.handleType).toBe('aligned');
  });
});

describe('bad input is refused with a clear message', () => {
  const read = (bytes: Uint8Array, name: string) =>
    readGltfModel(bytes, name, { fps: 30, interpolation: 'linear' });
  const text = (value: unknown) => new TextEncoder().encode(JSON.stringify(value));

  test('a file that is not glTF', async () => {
    await expect(read(new TextEncoder().encode('hello'), 'notes.glb')).rejects.toThrow(
      "'notes.glb' is not a glTF file",
    );
  });

  test('a .gltf whose buffer is an external .bin', async () => {
    const json = { asset: { version: '2.0' }, buffers: [{ uri: 'lamp.bin', byteLength: 4 }] };
    await expect(read(text(json), 'lamp.gltf')).rejects.toThrow(/needs 'lamp.bin'/);
  });

  test('a required extension we cannot decode (Draco)', async () => {
    const json = {
      asset: { version: '2.0' },
      extensionsUsed: ['KHR_draco_mesh_compression'],
      extensionsRequired: ['KHR_draco_mesh_compression'],
    };
    await expect(read(text(json), 'draco.gltf')).rejects.toThrow(
      /requires KHR_draco_mesh_compression, which this editor cannot decode/,
    );
  });

  test('glTF 1.0', async () => {
    await expect(read(text({ asset: { version: '1.0' } }), 'old.gltf')).rejects.toThrow(
      /only glTF 2.0/,
    );
  });

  test('a model over 100 MB', async () => {
    const big = new Uint8Array(MAX_MODEL_BYTES + 1);
    await expect(read(big, 'huge.glb')).rejects.toThrow(/models over 100.0 MB are not imported/);
  });

  test('every refusal is a GltfImportError', async () => {
    await expect(read(new Uint8Array(3), 'x.glb')).rejects.toBeInstanceOf(GltfImportError);
  });
});
