// Format version 2 (scenes/README.md): key curves, node rotationMode, embedded
// assets and model meshes — written compactly, read back exactly, repaired or
// refused with the path named; and version-1 files read unchanged.

import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  addNode,
  type Channel,
  type ChannelCurve,
  createGroup,
  createLight,
  createMesh,
  createScene,
  evaluateScene,
  type Key,
  type MeshNode,
  nodeChannels,
  parseScene,
  type RotationMode,
  type Scene,
  type SceneNode,
  serializeScene,
  walkNodes,
} from '../../../src/scene/index.ts';
import { REPO, readSample, SAMPLE_FILES } from './io-helpers.ts';
import {
  channelCurveArb,
  everyFieldScene,
  TINY_GLB_BASE64,
  TINY_GLB_HASH,
  V2_FIXTURE,
} from './v2-helpers.ts';

function parseQuietly(input: unknown): Scene {
  const warnings: string[] = [];
  const scene = parseScene(input, { onWarning: (w) => warnings.push(w) });
  expect(warnings).toEqual([]);
  return scene;
}

// ------------------------------------------------------------------ random v2 scenes

const OTHER_HASH = 'ab'.repeat(32);

interface KeyPlan {
  frame: number;
  channels: Partial<Record<Channel, ChannelCurve | null>>;
}

function nodePlan(light: boolean) {
  const channels: readonly Channel[] = light
    ? ['translation', 'rotation', 'scale', 'color', 'intensity']
    : ['translation', 'rotation', 'scale'];
  return fc
    .constantFrom<RotationMode | undefined>(undefined, 'quaternion', 'euler')
    .chain((rotationMode) => {
      const curveOrNot = (channel: Channel) =>
        fc.option(channelCurveArb(channel, rotationMode ?? 'quaternion'), { nil: null });
      const keyChannels = fc.record(
        Object.fromEntries(channels.map((c) => [c, curveOrNot(c)])) as Record<
          Channel,
          fc.Arbitrary<ChannelCurve | null>
        >,
        { requiredKeys: [] },
      );
      return fc.record({
        rotationMode: fc.constant(rotationMode),
        keys: fc
          .tuple(
            fc.uniqueArray(fc.integer({ min: 1, max: 1000 }), { maxLength: 4 }),
            fc.array(keyChannels, { minLength: 5, maxLength: 5 }),
            keyChannels,
          )
          .map(([frames, rest, first]): KeyPlan[] => [
            // The frame-0 key carries every channel; curves on some of them.
            {
              frame: 0,
              channels: { ...Object.fromEntries(channels.map((c) => [c, null])), ...first },
            },
            ...[...frames].sort((a, b) => a - b).map((frame, i) => ({ frame, channels: rest[i] })),
          ]),
      });
    });
}

const v2SceneArb: fc.Arbitrary<Scene> = fc
  .record({
    interpolation: fc.constantFrom('linear' as const, 'catmull-rom' as const),
    nodes: fc.array(
      fc.oneof(
        fc.record({ kind: fc.constant('group' as const), plan: nodePlan(false) }),
        fc.record({ kind: fc.constant('box' as const), plan: nodePlan(false) }),
        fc.record({ kind: fc.constant('light' as const), plan: nodePlan(true) }),
        fc.record({
          kind: fc.constant('model' as const),
          plan: nodePlan(false),
          asset: fc.constantFrom(TINY_GLB_HASH, OTHER_HASH),
          gltfNode: fc.nat(40),
        }),
      ),
      { maxLength: 5 },
    ),
  })
  .map(({ interpolation, nodes }) => {
    const scene = createScene({ interpolation });
    const assets: NonNullable<Scene['assets']> = {};
    for (const spec of nodes) {
      let node: SceneNode;
      if (spec.kind === 'group') node = createGroup(scene, 'G');
      else if (spec.kind === 'light') node = createLight(scene, 'point', 'L');
      else node = createMesh(scene, 'box', spec.kind === 'model' ? 'M' : 'B');
      if (spec.kind === 'model') {
        (node as MeshNode).primitive = { kind: 'model', asset: spec.asset, node: spec.gltfNode };
        assets[spec.asset] = {
          name: `${spec.asset.slice(0, 4)}.glb`,
          mediaType: 'model/gltf-binary',
          data: TINY_GLB_BASE64,
        };
      }
      if (spec.plan.rotationMode !== undefined) node.rotationMode = spec.plan.rotationMode;
      const base = node.keys[0];
      node.keys = spec.plan.keys.map(({ frame, channels }) => {
        const key: Key = { frame };
        const curves: Key['curves'] = {};
        for (const channel of nodeChannels(node)) {
          if (!(channel in channels)) continue;
          (key as unknown as Record<string, unknown>)[channel] = structuredClone(base[channel]);
          const curve = channels[channel];
          if (curve && Object.keys(curve).length > 0) curves[channel] = structuredClone(curve);
        }
        if (Object.keys(curves).length > 0) key.curves = curves;
        return key;
      });
      addNode(scene, 'root', node);
    }
    if (Object.keys(assets).length > 0) scene.assets = assets;
    return structuredClone(scene);
  });

// ------------------------------------------------------------------ writing and reading

describe('format version 2: writing and reading back', () => {
  it('the golden file is the writer’s text for a scene with every v2 field, and reads back exactly', () => {
    const golden = readFileSync(V2_FIXTURE, 'utf8');
    expect(serializeScene(everyFieldScene())).toBe(golden);
    expect(parseQuietly(golden)).toStrictEqual(everyFieldScene());
    expect(JSON.parse(golden).version).toBe(2);
  });

  it('round-trips random scenes with curves of every mode, easing and handle shape, rotation modes and models (fast-check)', () => {
    let withCurves = 0;
    fc.assert(
      fc.property(v2SceneArb, (scene) => {
        const text = serializeScene(scene);
        const back = parseQuietly(text);
        expect(back).toStrictEqual(scene);
        expect(serializeScene(back)).toBe(text);
        if (walkNodes(scene).some((n) => n.keys.some((k) => k.curves))) withCurves += 1;
      }),
      { numRuns: 200, seed: 11 },
    );
    expect(withCurves).toBeGreaterThan(100);
  });

  it('writes a curve compactly: only its fields, one line per channel when it fits', () => {
    const text = serializeScene(everyFieldScene());
    expect(text).toContain('"rotation": { "interpolation": "constant" }\n');
    expect(text).toContain(
      '"rotation": { "interpolation": "smooth", "easing": [0.25, -0.5, 0.75, 1.5] },\n',
    );
    expect(text).toContain('"handles": [{ "in": [-10, 0], "out": [10, 2.5] }]');
    expect(text).toContain('"rotationMode": "euler",\n');
  });

  it('a key without curves, or with empty ones, is written exactly as in version 1', () => {
    const scene = createScene();
    const plain = serializeScene(scene);
    scene.root.keys[0].curves = {};
    expect(serializeScene(scene)).toBe(plain);
    scene.root.keys[0].curves = { translation: {}, rotation: undefined };
    expect(serializeScene(scene)).toBe(plain);
    expect(plain).not.toContain('curves');
  });

  it('does not write the curve of a channel the key does not carry (e.g. left by unkeying it)', () => {
    const scene = everyFieldScene();
    const spinner = scene.root.children[0];
    delete spinner.keys[1].rotation; // the key at frame 12 keeps no channel but its curve
    spinner.keys[1].translation = [0, 1, 0];
    const back = parseQuietly(serializeScene(scene));
    expect(back.root.children[0].keys[1]).toEqual({ frame: 12, translation: [0, 1, 0] });
  });

  it('writes only the assets a model mesh uses, after the node tree', () => {
    const scene = everyFieldScene();
    scene.assets![OTHER_HASH] = {
      name: 'unused.glb',
      mediaType: 'model/gltf-binary',
      data: 'AAAA',
    };
    const text = serializeScene(scene);
    expect(text).not.toContain(OTHER_HASH);
    expect(text.indexOf('"assets"')).toBeGreaterThan(text.indexOf('"root"'));
    const noModel = createScene();
    noModel.assets = { [TINY_GLB_HASH]: scene.assets![TINY_GLB_HASH] };
    expect(serializeScene(noModel)).not.toContain('assets');
  });

  it('lays curves out exactly as the repository’s formatter (Biome) does, however deep and long', () => {
    const scene = everyFieldScene();
    let parent = scene.root;
    const long = [1 / 3, -123456.78901234567, 2.5, -1e-7];
    for (let depth = 0; depth < 14; depth++) {
      const node = createGroup(scene, `Level ${depth}`);
      addNode(scene, parent.id, node);
      node.rotationMode = 'euler';
      node.keys[0].curves = {
        translation: {
          interpolation: 'bezier',
          easing: [0.1 * (depth % 10), long[depth % 4], 0.5, long[(depth + 1) % 4]],
        },
        rotation: {
          handleType: 'free',
          handles: [0, 1, 2].map((j) => ({
            in: [-Math.abs(long[(depth + j) % 4]), long[j]],
            out: [Math.abs(long[j]), long[(depth * j) % 4]],
          })),
        },
        scale: { easing: 'ease-in' },
      };
      parent = node;
    }
    const text = serializeScene(scene);
    const biome = resolve(REPO, 'node_modules/.bin/biome');
    const formatted = execFileSync(biome, ['format', '--stdin-file-path=scenes/check.json'], {
      input: text,
      encoding: 'utf8',
    });
    expect(formatted).toBe(text);
    expect(text).toMatch(/"easing": \[\n/); // the long ones were filled over lines
  });
});

// ------------------------------------------------------------------ version 1

describe('version 1 files', () => {
  it.each(SAMPLE_FILES)(
    '%s as version 1 reads to the same scene, with no v2 field, evaluating identically',
    (file) => {
      const v2 = readSample(file);
      const v1 = v2.replace('"version": 2,', '"version": 1,');
      expect(v1).not.toBe(v2);
      const fromV1 = parseQuietly(v1);
      expect(fromV1).toStrictEqual(parseQuietly(v2));
      expect(fromV1.assets).toBeUndefined();
      for (const node of walkNodes(fromV1)) {
        expect(node.rotationMode).toBeUndefined();
        for (const key of node.keys) expect(key.curves).toBeUndefined();
      }
      for (const frame of [0, 7.5, 33, fromV1.endFrame]) {
        expect(evaluateScene(fromV1, frame)).toStrictEqual(evaluateScene(parseQuietly(v2), frame));
      }
      // Saving writes version 2, and nothing else changes.
      expect(serializeScene(fromV1)).toBe(v2);
    },
  );
});
