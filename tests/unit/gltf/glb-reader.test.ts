// The importer's lean .glb reader, through readGltfModel: node matrices,
// normalised integer and sparse accessors, strided views, a file whose data
// sits in a second buffer (read through gltf-transform's rewrite), and
// broken references refused with a message.

import { Document, WebIO } from '@gltf-transform/core';
import { describe, expect, test } from 'vitest';
import { GltfImportError, readGltfModel } from '../../../src/gltf/index.ts';

const read = (bytes: Uint8Array) =>
  readGltfModel(bytes, 'test.glb', { fps: 10, interpolation: 'linear' });

/** A document with one node 'N' (under a scene) and an animation helper. */
function withNode() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const node = doc.createNode('N');
  doc.createScene().addChild(node);
  const animate = (
    path: 'translation' | 'rotation' | 'scale',
    times: Float32Array,
    output: Float32Array | Int16Array,
    options: { normalized?: boolean; sparse?: boolean; buffer?: typeof buffer } = {},
  ) => {
    const b = options.buffer ?? buffer;
    const input = doc.createAccessor().setType('SCALAR').setArray(times).setBuffer(b);
    const out = doc
      .createAccessor()
      .setType(path === 'rotation' ? 'VEC4' : 'VEC3')
      .setArray(output)
      .setNormalized(options.normalized === true)
      .setSparse(options.sparse === true)
      .setBuffer(b);
    const sampler = doc.createAnimationSampler().setInput(input).setOutput(out);
    doc
      .createAnimation()
      .addSampler(sampler)
      .addChannel(
        doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler),
      );
  };
  return { doc, node, buffer, animate };
}

/** A .glb of `json` and the binary chunk `bin` (both padded to 4 bytes, glTF 2.0 §4.4). */
function glbOf(json: object, bin: Uint8Array): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = Math.ceil(text.length / 4) * 4;
  const binLength = Math.ceil(bin.length / 4) * 4;
  const out = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(text, 20);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);
  out.set(bin, 28 + jsonLength);
  return out;
}

describe('the lean .glb reader', () => {
  test('a node matrix becomes the rest translation, rotation and scale', async () => {
    const { doc, node } = withNode();
    // T(1, 2, 3) · Rz(90°) · S(2, 2, 2), column-major.
    node.setMatrix([0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1]);
    const model = await read(await new WebIO().writeBinary(doc));
    const rest = model.roots[0].keys[0];
    expect(rest.translation).toEqual([1, 2, 3]);
    for (const s of rest.scale!) expect(s).toBeCloseTo(2, 12);
    expect(rest.rotation![2]).toBeCloseTo(90, 9);
  });

  test('normalised int16 rotations are decoded to unit quaternions', async () => {
    const { doc, animate } = withNode();
    const half = Math.round(Math.SQRT1_2 * 32767);
    // Identity, then 90° about Y.
    animate(
      'rotation',
      new Float32Array([0, 1]),
      new Int16Array([0, 0, 0, 32767, 0, half, 0, half]),
      {
        normalized: true,
      },
    );
    const model = await read(await new WebIO().writeBinary(doc));
    const keys = model.roots[0].keys;
    expect(keys.map((k) => k.frame)).toEqual([0, 10]);
    expect(keys[1].rotation![1]).toBeCloseTo(90, 3);
  });

  test('sparse accessors: the base values with the sparse ones put in', async () => {
    const { doc, animate } = withNode();
    // Mostly zeros, so gltf-transform writes it sparse: only key 2 moves.
    const values = new Float32Array(3 * 5);
    values.set([4, 5, 6], 6);
    animate('translation', new Float32Array([0, 1, 2, 3, 4]), values, { sparse: true });
    const bytes = await new WebIO().writeBinary(doc);
    const json = JSON.parse(
      new TextDecoder().decode(
        bytes.subarray(20, 20 + new DataView(bytes.buffer).getUint32(12, true)),
      ),
    );
    expect(json.accessors.some((a: { sparse?: unknown }) => a.sparse !== undefined)).toBe(true);
    const model = await read(bytes);
    const byFrame = new Map(model.roots[0].keys.map((k) => [k.frame, k.translation]));
    expect(byFrame.get(20)).toEqual([4, 5, 6]);
    expect(byFrame.get(10)).toEqual([0, 0, 0]);
  });

  test('data in a second buffer is read through the one-buffer rewrite; the asset is the original', async () => {
    const { doc, animate } = withNode();
    const second = doc.createBuffer('second');
    animate('translation', new Float32Array([0, 1]), new Float32Array([0, 0, 0, 7, 0, 0]), {
      buffer: second,
    });
    // Something in the first buffer too (a second animation, not imported).
    animate('scale', new Float32Array([0, 1]), new Float32Array([1, 1, 1, 2, 2, 2]));
    // A .glb with the first buffer as its binary chunk and the second as a data URI.
    const { json, resources } = await new WebIO().writeJSON(doc);
    const [main, extra] = json.buffers!;
    const bin = resources[main.uri!];
    delete main.uri;
    extra.uri = `data:application/octet-stream;base64,${Buffer.from(resources[extra.uri!]).toString('base64')}`;
    const glb = glbOf(json, bin);
    const model = await read(glb);
    expect(model.roots[0].keys.at(-1)!.translation).toEqual([7, 0, 0]);
    expect(model.asset.value.data).toBe(Buffer.from(glb).toString('base64'));
  });

  test('an animation of a node that is not there is refused as unreadable', async () => {
    const { doc, animate } = withNode();
    animate('translation', new Float32Array([0, 1]), new Float32Array([0, 0, 0, 1, 0, 0]));
    const bytes = await new WebIO().writeBinary(doc);
    const length = new DataView(bytes.buffer).getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
    json.animations[0].channels[0].target.node = 9; // one digit, as the 0 it replaces
    const text = new TextEncoder().encode(JSON.stringify(json).padEnd(length, ' '));
    const broken = new Uint8Array(bytes);
    broken.set(text.subarray(0, length), 20);
    await expect(read(broken)).rejects.toBeInstanceOf(GltfImportError);
    await expect(read(broken)).rejects.toThrow(/'test.glb' could not be read as glTF: .*node 9/);
  });
});
