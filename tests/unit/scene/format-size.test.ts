// The text-size limit with embedded models (SCENE_LIMITS, scenes/README.md
// "Limits"): a file may exceed the plain 48 MB only by its models' base64,
// each model up to 100 MiB decoded (the glTF importer's limit) and 200 MiB in
// all. These tests build real 100 MiB-sized strings (about a second each).

import { afterEach, describe, expect, it, vi } from 'vitest';
import {
  addNode,
  createMesh,
  createScene,
  type MeshNode,
  parseScene,
  SCENE_LIMITS,
  type Scene,
  serializeScene,
} from '../../../src/scene/index.ts';
import { expectFormatError, validFile } from './io-helpers.ts';

const MIB = 1024 * 1024;

/** Base64 of `bytes` zero bytes (all 'A', padded). */
function zeros(bytes: number): string {
  const padding = (3 - (bytes % 3)) % 3;
  return 'A'.repeat(Math.ceil(bytes / 3) * 4 - padding) + '='.repeat(padding);
}

/** A scene with one model mesh per entry of `data`, each with its own asset. */
function sceneWithModels(data: readonly string[]): Scene {
  const scene = createScene({ name: 'Models' });
  scene.assets = {};
  data.forEach((d, i) => {
    const hash = i.toString(16).padStart(64, '0');
    const mesh = createMesh(scene, 'box', `Model ${i}`) as MeshNode;
    mesh.primitive = { kind: 'model', asset: hash, node: 0 };
    addNode(scene, 'root', mesh);
    scene.assets![hash] = { name: `m${i}.glb`, mediaType: 'model/gltf-binary', data: d };
  });
  return scene;
}

describe('the text limit with embedded models', () => {
  afterEach(() => vi.restoreAllMocks());

  it('reads back a scene holding a 100 MiB model (a 139.8-million-character file)', () => {
    expect(SCENE_LIMITS.maxAssetBytes).toBe(100 * MIB);
    const data = zeros(100 * MIB);
    expect(data.length).toBe(139_810_136);
    const text = serializeScene(sceneWithModels([data]));
    expect(text.length).toBeGreaterThan(SCENE_LIMITS.maxTextLength);
    const warnings: string[] = [];
    const back = parseScene(text, { onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
    const [asset] = Object.values(back.assets!);
    expect(asset.data.length).toBe(data.length);
    expect(asset.data === data).toBe(true);
  });

  it('refuses a model one byte over 100 MiB, giving its size', () => {
    const scene = sceneWithModels([zeros(100 * MIB + 1)]);
    expectFormatError(
      () => parseScene({ format: 'keyframe-editor-scene', version: 2, ...scene }),
      '.data: the model is 104,857,601 bytes; the limit is 100 MiB (104,857,600 bytes)',
    );
  });

  it('refuses models of more than 200 MiB in all', () => {
    const seventy = zeros(70 * MIB); // one string, shared by the three assets
    const scene = sceneWithModels([seventy, seventy, seventy]);
    expectFormatError(
      () => parseScene({ format: 'keyframe-editor-scene', version: 2, ...scene }),
      'assets: the embedded models are 210.0 MiB in all; the limit is 200 MiB',
    );
  });

  it('holds the rest of an asset-bearing file to the plain 48 MB', () => {
    const file = { ...validFile(), version: 2, pad: 'x'.repeat(49_000_000), assets: {} };
    expectFormatError(
      () => parseScene(JSON.stringify(file)),
      'the file is 49.0 MB without its embedded models; the limit is 48.0 MB',
    );
  });

  it('refuses, unparsed, a text longer than the plain limit plus the largest models', () => {
    const parse = vi.spyOn(JSON, 'parse');
    const huge = `{"assets": "${'x'.repeat(330_000_000)}"}`;
    expectFormatError(() => parseScene(huge), 'the file is 330.0 MB');
    expect(parse).not.toHaveBeenCalled();
  });

  it('refuses, unparsed, a text over 48 MB that holds no models', () => {
    const parse = vi.spyOn(JSON, 'parse');
    expectFormatError(
      () => parseScene(`{"pad": "${'x'.repeat(60_000_000)}"}`),
      'the file is 60.0 MB',
      'the limit is 48 MB',
    );
    expect(parse).not.toHaveBeenCalled();
  });
});
