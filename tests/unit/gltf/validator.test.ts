// Every export passes the Khronos glTF-Validator with 0 errors and 0 warnings
// (infos allowed: the validator says its KHR_animation_pointer support is
// incomplete), and carries what the header of export/document.ts promises.

import validator from 'gltf-validator';
import { describe, expect, test } from 'vitest';
import { evaluateSampler, exportGlb, KHR_ANIMATION_POINTER } from '../../../src/gltf/index.ts';
import { evaluateScene, walkNodes } from '../../../src/scene/index.ts';
import {
  courseScenes,
  glbJson,
  legacyFixtureScenes,
  pointerSamplers,
  sampleScenes,
} from './helpers.ts';

const scenes = [...sampleScenes(), ...legacyFixtureScenes(), ...courseScenes()];

describe('gltf-validator', () => {
  for (const { label, scene } of scenes) {
    for (const interpolation of ['linear', 'catmull-rom'] as const) {
      test(`${label}, ${interpolation}: 0 errors, 0 warnings`, async () => {
        const { bytes } = await exportGlb(scene, { interpolation });
        const report = await validator.validateBytes(bytes);
        const serious = report.issues.messages.filter((m) => m.severity <= 1);
        expect(serious).toEqual([]);
        expect(report.issues.numErrors).toBe(0);
        expect(report.issues.numWarnings).toBe(0);
      });
    }
  }
});

describe('what the file holds', () => {
  test('every node, by name and id; lights animated through KHR_animation_pointer', async () => {
    const { scene } = sampleScenes().find((s) => s.label.endsWith('light-show.json'))!;
    const { bytes } = await exportGlb(scene);
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    const json = glbJson(bytes);
    const nodes = [...walkNodes(scene)];
    expect(json.nodes.map((n: { extras: { id: string } }) => n.extras.id).sort()).toEqual(
      nodes.map((n) => n.id).sort(),
    );
    const lights = json.extensions.KHR_lights_punctual.lights;
    expect(lights.length).toBe(
      nodes.filter((n) => n.type === 'light' && n.light.kind !== 'ambient').length,
    );
    const pointers: string[] = json.animations[0].channels
      .filter((c: { target: { path: string } }) => c.target.path === 'pointer')
      .map(
        (c: { target: { extensions: Record<string, { pointer: string }> } }) =>
          c.target.extensions[KHR_ANIMATION_POINTER].pointer,
      );
    expect(pointers.length).toBeGreaterThan(0);
    for (const pointer of pointers) {
      const match = /^\/extensions\/KHR_lights_punctual\/lights\/(\d+)\/(color|intensity)$/.exec(
        pointer,
      );
      expect(match, pointer).not.toBeNull();
      expect(Number(match![1])).toBeLessThan(lights.length);
    }
    // Each light sits on the node of its own name (the index the pointers use).
    for (const node of json.nodes) {
      const index = node.extensions?.KHR_lights_punctual?.light;
      if (index !== undefined) expect(lights[index].name).toBe(node.name);
    }
    expect(json.extensionsUsed).toContain(KHR_ANIMATION_POINTER);
  });

  test('cubic mode writes CUBICSPLINE, linear mode LINEAR (rotations always LINEAR)', async () => {
    const { scene } = sampleScenes().find((s) => s.label.endsWith('robot-arm.json'))!;
    for (const [interpolation, vector] of [
      ['linear', 'LINEAR'],
      ['catmull-rom', 'CUBICSPLINE'],
    ] as const) {
      const json = glbJson((await exportGlb(scene, { interpolation })).bytes);
      const animation = json.animations[0];
      for (const channel of animation.channels) {
        const expected = channel.target.path === 'rotation' ? 'LINEAR' : vector;
        expect(animation.samplers[channel.sampler].interpolation).toBe(expected);
      }
    }
  });
});

describe('light colour and intensity through KHR_animation_pointer', () => {
  // three.js does not play the pointer, so the file's samplers are evaluated
  // here (src/gltf's glTF sampler evaluator) against evaluateScene.
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    test(`light-show, ${interpolation}: colour × intensity equal ours × π at every half frame`, async () => {
      const { scene } = sampleScenes().find((s) => s.label.endsWith('light-show.json'))!;
      const { bytes } = await exportGlb(scene, { interpolation });
      const json = glbJson(bytes);
      const samplers = await pointerSamplers(bytes);
      const lights = json.extensions.KHR_lights_punctual.lights;
      const nodeOfLight = new Map<number, string>();
      for (const node of json.nodes) {
        const index = node.extensions?.KHR_lights_punctual?.light;
        if (index !== undefined) nodeOfLight.set(index, node.extras.id);
      }
      let worst = 0;
      const out = new Float64Array(4);
      for (let half = 0; half <= 2 * scene.endFrame; half++) {
        const frame = half / 2;
        const poses = evaluateScene(scene, frame, interpolation);
        lights.forEach((light: { color?: number[]; intensity?: number }, index: number) => {
          const prefix = `/extensions/KHR_lights_punctual/lights/${index}`;
          const color = samplers.get(`${prefix}/color`);
          const intensity = samplers.get(`${prefix}/intensity`);
          const c = color
            ? [...evaluateSampler(color, frame / scene.fps, out).subarray(0, 3)]
            : (light.color ?? [1, 1, 1]);
          const i = intensity
            ? evaluateSampler(intensity, frame / scene.fps, out)[0]
            : (light.intensity ?? 1);
          const pose = poses.get(nodeOfLight.get(index)!)!;
          for (let k = 0; k < 3; k++) {
            const expected = pose.color![k] * pose.intensity! * Math.PI;
            worst = Math.max(
              worst,
              Math.abs(c[k] * i - expected) / Math.max(1, Math.abs(expected)),
            );
          }
        });
      }
      console.log(
        `light-show ${interpolation}: worst light colour × intensity error ${worst.toExponential(2)}`,
      );
      expect(samplers.size).toBeGreaterThan(0);
      expect(worst).toBeLessThan(1e-5);
    });
  }
});
