// The asset helpers (src/scene/model/assets.ts): the base64 codec against
// Node's Buffer at every length class, the SHA-256 key against node:crypto,
// and the .glb JSON-chunk summary the inspector shows.

import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  base64ToBytes,
  bytesToBase64,
  glbJsonText,
  isGlb,
  modelNodeSummary,
  sha256Hex,
} from '../../../src/scene/index.ts';

const LAMP = new Uint8Array(
  readFileSync(resolve(__dirname, '../../../scenes/models/desk-lamp.glb')),
);

describe('base64', () => {
  test('matches Buffer for lengths 0–7 and around the chunk sizes', () => {
    for (const length of [0, 1, 2, 3, 4, 5, 6, 7, 24575, 24576, 24577, 100_001]) {
      const bytes = Uint8Array.from({ length }, (_, i) => (i * 7919 + 13) & 255);
      const text = bytesToBase64(bytes);
      expect(text).toBe(Buffer.from(bytes).toString('base64'));
      expect(Buffer.from(base64ToBytes(text)).equals(Buffer.from(bytes))).toBe(true);
    }
  });

  test('round-trips any bytes', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 300 }), (bytes) => {
        const text = bytesToBase64(bytes);
        expect(text).toBe(Buffer.from(bytes).toString('base64'));
        expect([...base64ToBytes(text)]).toEqual([...bytes]);
      }),
    );
  });

  test('rejects what is not base64', () => {
    expect(() => base64ToBytes('no*base64')).toThrow();
  });
});

test('sha256Hex is the lower-case hex SHA-256', async () => {
  expect(await sha256Hex(LAMP)).toBe(createHash('sha256').update(LAMP).digest('hex'));
  expect(await sha256Hex(new Uint8Array())).toBe(
    'e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855',
  );
});

describe('.glb JSON chunk', () => {
  test('read from the header only; not a .glb → undefined', () => {
    expect(isGlb(LAMP)).toBe(true);
    expect(JSON.parse(glbJsonText(LAMP)!).asset.version).toBe('2.0');
    expect(isGlb(new TextEncoder().encode('{"asset":{}}'))).toBe(false);
    expect(glbJsonText(new Uint8Array(40))).toBeUndefined();
    expect(glbJsonText(LAMP.subarray(0, 30))).toBeUndefined();
  });

  test('modelNodeSummary: name and triangles of one node, from the base64 asset', () => {
    const asset = {
      name: 'desk-lamp.glb',
      mediaType: 'model/gltf-binary' as const,
      data: bytesToBase64(LAMP),
    };
    const json = JSON.parse(glbJsonText(LAMP)!);
    const shade = json.nodes.findIndex((n: { name: string }) => n.name === 'Shade');
    const accessor = json.meshes[json.nodes[shade].mesh].primitives[0].indices;
    expect(modelNodeSummary(asset, shade)).toEqual({
      name: 'Shade',
      triangles: json.accessors[accessor].count / 3,
    });
    // A node without a mesh draws no triangles; a node that is not there has no summary.
    expect(modelNodeSummary(asset, 0)).toEqual({ name: json.nodes[0].name, triangles: 0 });
    expect(modelNodeSummary(asset, 999)).toBeUndefined();
    expect(modelNodeSummary({ data: bytesToBase64(new Uint8Array(10)) }, 0)).toBeUndefined();
  });
});
