// A scene using every format-v2 field (curves of every mode, easing and handle
// shape; both rotation modes; an embedded model and a model mesh), shared by
// the v2 format tests and the loader fuzzer. Its canonical text is the
// golden file tests/fixtures/v2/every-field.json.

import { createHash } from 'node:crypto';
import { resolve } from 'node:path';
import fc from 'fast-check';
import {
  addNode,
  type Channel,
  type ChannelCurve,
  type ComponentHandles,
  createGroup,
  createLight,
  createMesh,
  createScene,
  HANDLE_TYPES,
  KEY_INTERPOLATIONS,
  type KeyEasing,
  type KeyInterpolation,
  keyNode,
  type RotationMode,
  type Scene,
} from '../../../src/scene/index.ts';
import { REPO } from './io-helpers.ts';

export const V2_FIXTURE = resolve(REPO, 'tests/fixtures/v2/every-field.json');

/** A stand-in .glb: the 12-byte header of an empty glTF binary (the loader does not decode it). */
export const TINY_GLB = Uint8Array.of(0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 12, 0, 0, 0);
export const TINY_GLB_HASH = createHash('sha256').update(TINY_GLB).digest('hex');
export const TINY_GLB_BASE64 = Buffer.from(TINY_GLB).toString('base64');

const pair = (dIn: number, vIn: number, dOut: number, vOut: number): ComponentHandles => ({
  in: [dIn, vIn],
  out: [dOut, vOut],
});

export function everyFieldScene(): Scene {
  const scene = createScene({ name: 'Every v2 field', fps: 24, endFrame: 48 });
  scene.interpolation = 'catmull-rom';

  const arm = createGroup(scene, 'Spinner');
  arm.rotationMode = 'euler';
  addNode(scene, 'root', arm);
  keyNode(arm, 12, { rotation: [0, 0, 720] });
  keyNode(arm, 24, { rotation: [0, 0, 270] });
  arm.keys[0].curves = {
    rotation: {
      interpolation: 'bezier',
      handleType: 'free',
      handles: [pair(-4, 0, 4, 0), pair(-4, 0, 4, 10), pair(-4, -30, 4, 240)],
    },
  };
  arm.keys[1].curves = { rotation: { interpolation: 'catmull-rom', easing: 'ease-in-out' } };
  arm.keys[2].curves = { rotation: { interpolation: 'constant' } };

  const box = createMesh(scene, 'box', 'Box');
  addNode(scene, arm.id, box);
  keyNode(box, 10, { translation: [2, 0, 0], rotation: [0, 90, 0] });
  keyNode(box, 20, { translation: [2, 3, -0.5], scale: [2, 2, 2] });
  box.keys[0].curves = {
    translation: { interpolation: 'bezier' },
    rotation: { interpolation: 'smooth', easing: [0.25, -0.5, 0.75, 1.5] },
    scale: { interpolation: 'linear', handleType: 'vector' },
  };
  box.keys[1].curves = {
    translation: {
      interpolation: 'bezier',
      handleType: 'aligned',
      handles: [pair(-3, -1, 3, 1), pair(-3, 0, 3, 0), pair(-0, 0, 0, 0)],
    },
    rotation: { interpolation: 'linear', easing: 'ease-out' },
  };
  box.keys[2].curves = { translation: { interpolation: 'auto', easing: 'ease-in' } };

  const lamp = createLight(scene, 'spot', 'Lamp');
  addNode(scene, 'root', lamp);
  keyNode(lamp, 30, { color: [1, 0.5, 0], intensity: 4 });
  lamp.keys[0].curves = {
    color: { interpolation: 'constant', easing: 'ease-in' },
    intensity: { interpolation: 'bezier', handleType: 'free', handles: [pair(-10, 0, 10, 2.5)] },
  };

  const model = createMesh(scene, 'box', 'Lamp model');
  model.primitive = { kind: 'model', asset: TINY_GLB_HASH, node: 1 };
  model.rotationMode = 'quaternion';
  addNode(scene, 'root', model);
  keyNode(model, 40, { rotation: [0, 180, 0] });
  model.keys[1].curves = { rotation: { interpolation: 'smooth' } };

  scene.assets = {
    [TINY_GLB_HASH]: { name: 'tiny.glb', mediaType: 'model/gltf-binary', data: TINY_GLB_BASE64 },
  };
  return scene;
}

// ---------------------------------------------------------------- random valid curves

const frameOffset = fc.double({ noNaN: true, min: 0, max: 1e6 });
const valueOffset = fc.oneof(
  fc.double({ noNaN: true, min: -1e7, max: 1e7 }),
  fc.constantFrom(0, -0, 1 / 3, -1e-300),
);
const componentHandles: fc.Arbitrary<ComponentHandles> = fc
  .tuple(frameOffset, valueOffset, frameOffset, valueOffset)
  .map(([dIn, vIn, dOut, vOut]) => ({ in: [-dIn, vIn], out: [dOut, vOut] }));

const easingArb: fc.Arbitrary<KeyEasing> = fc.oneof(
  fc.constantFrom<KeyEasing>('ease-in', 'ease-out', 'ease-in-out'),
  fc.tuple(
    fc.double({ noNaN: true, min: 0, max: 1 }),
    fc.double({ noNaN: true, min: -1000, max: 1000 }),
    fc.double({ noNaN: true, min: 0, max: 1 }),
    fc.double({ noNaN: true, min: -1000, max: 1000 }),
  ),
);

/** The interpolations a channel allows (scenes/README.md); the loader drops the others. */
export function allowedInterpolations(channel: Channel, mode: RotationMode): KeyInterpolation[] {
  return KEY_INTERPOLATIONS.filter((i) => {
    if (channel !== 'rotation') return i !== 'smooth';
    return mode === 'euler' ? i !== 'smooth' : i !== 'catmull-rom' && i !== 'bezier';
  });
}

/** A valid curve of `channel` under `mode`: any subset of the fields, handles of the right count. */
export function channelCurveArb(channel: Channel, mode: RotationMode): fc.Arbitrary<ChannelCurve> {
  const count = channel === 'intensity' ? 1 : 3;
  return fc.record(
    {
      interpolation: fc.constantFrom(...allowedInterpolations(channel, mode)),
      easing: easingArb,
      handleType: fc.constantFrom(...HANDLE_TYPES),
      handles: fc.array(componentHandles, { minLength: count, maxLength: count }),
    },
    { requiredKeys: [] },
  );
}
