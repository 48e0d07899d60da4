import { describe, expect, it } from 'vitest';
import {
  addNode,
  cloneScene,
  createGroup,
  createLight,
  createMesh,
  createScene,
  findNode,
  hasKey,
  keyAll,
  keyframeList,
  keyNode,
  moveKey,
  moveKeyframe,
  type NodeState,
  nodeChannels,
  removeKeyframe,
  type Scene,
  stateAt,
  unkeyNode,
} from '../../../src/scene/index.ts';

/** root, a box moving +x 0→10 over frames 0→10, and a light dimming 1→0 over 0→20. */
function animated(): Scene {
  const scene = createScene();
  const box = createMesh(scene, 'box');
  const lamp = createLight(scene, 'point', 'Lamp');
  addNode(scene, 'root', box);
  addNode(scene, 'root', lamp);
  keyNode(box, 10, { translation: [10, 0, 0] });
  keyNode(lamp, 20, { intensity: 0 });
  return scene;
}

const frames = (scene: Scene, id: string) => findNode(scene, id)!.keys.map((k) => k.frame);

describe('keyframeList', () => {
  it('is the sorted union of all key frames and always has 0', () => {
    const scene = animated();
    keyNode(findNode(scene, 'box')!, 5, { scale: [2, 2, 2] });
    expect(keyframeList(scene)).toEqual([0, 5, 10, 20]);
    expect(keyframeList(createScene())).toEqual([0]);
  });
});

describe('keyAll', () => {
  it('keys every node with a full snapshot of its evaluated state', () => {
    const scene = animated();
    keyAll(scene, 5);
    expect(frames(scene, 'root')).toEqual([0, 5]);
    expect(findNode(scene, 'box')!.keys[1]).toEqual({
      frame: 5,
      translation: [5, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
    });
    expect(findNode(scene, 'lamp')!.keys[1]).toEqual({
      frame: 5,
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
      color: [1, 1, 1],
      intensity: 0.75,
    });
  });

  it('uses the given (edited) states, copied, and evaluates what is missing', () => {
    const scene = animated();
    const edited: NodeState = { translation: [7, 8, 9], rotation: [0, 45, 0], scale: [3, 3, 3] };
    // A light's state without colour and intensity: those come from evaluation.
    const lampState: NodeState = { translation: [1, 1, 1], rotation: [0, 0, 0], scale: [1, 1, 1] };
    const states = new Map([
      ['box', edited],
      ['lamp', lampState],
    ]);
    keyAll(scene, 10, states);
    const boxKey = findNode(scene, 'box')!.keys[1];
    expect(boxKey).toEqual({ frame: 10, ...edited });
    expect(boxKey.translation).not.toBe(edited.translation);
    expect(findNode(scene, 'lamp')!.keys[1]).toMatchObject({
      translation: [1, 1, 1],
      color: [1, 1, 1],
      intensity: 0.5,
    });
    expect(frames(scene, 'box')).toEqual([0, 10]);
  });

  it('snapshots with the scene interpolation', () => {
    const scene = animated();
    scene.interpolation = 'catmull-rom';
    const box = findNode(scene, 'box')!;
    keyNode(box, 20, { translation: [30, 0, 0] });
    const expected = stateAt(box, 15, 'catmull-rom');
    expect(expected.translation[0]).not.toBeCloseTo(20, 3); // not the linear value
    keyAll(scene, 15);
    expect(box.keys[2]).toEqual({ frame: 15, ...expected });
  });

  it('stores frame −0 as frame 0', () => {
    const scene = animated();
    keyAll(scene, -0);
    keyNode(findNode(scene, 'box')!, -0, { scale: [2, 2, 2] });
    for (const id of ['root', 'box', 'lamp']) {
      expect(Object.is(findNode(scene, id)!.keys[0].frame, 0)).toBe(true);
    }
    expect(findNode(scene, 'box')!.keys[0].scale).toEqual([2, 2, 2]);
  });

  it('rejects a bad frame or a bad state value without changing the scene', () => {
    const scene = animated();
    const snapshot = cloneScene(scene);
    expect(() => keyAll(scene, -1)).toThrow(RangeError);
    expect(() => keyAll(scene, 2.5)).toThrow(RangeError);
    const bad = { translation: [Number.NaN, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] };
    expect(() => keyAll(scene, 3, new Map([['box', bad as NodeState]]))).toThrow(TypeError);
    expect(scene).toEqual(snapshot);
  });
});

describe('removeKeyframe', () => {
  it('removes the frame from every node and returns what it removed', () => {
    const scene = animated();
    keyAll(scene, 10);
    const removed = removeKeyframe(scene, 10);
    expect([...removed.keys()]).toEqual(['root', 'box', 'lamp']);
    expect(removed.get('box')?.translation).toEqual([10, 0, 0]);
    expect(keyframeList(scene)).toEqual([0, 20]);
    expect(removeKeyframe(scene, 99).size).toBe(0);
  });

  it('never removes frame 0', () => {
    const scene = animated();
    expect(() => removeKeyframe(scene, 0)).toThrow(RangeError);
    expect(() => removeKeyframe(scene, 0)).toThrow(/Frame 0 cannot be removed/);
    expect(() => removeKeyframe(scene, -3)).toThrow(RangeError);
  });
});

describe('moveKeyframe', () => {
  it('moves the frame in every node, keeping keys sorted', () => {
    const scene = animated();
    moveKeyframe(scene, 10, 30);
    expect(frames(scene, 'box')).toEqual([0, 30]);
    expect(frames(scene, 'lamp')).toEqual([0, 20]);
    expect(findNode(scene, 'box')!.keys[1].translation).toEqual([10, 0, 0]);
    moveKeyframe(scene, 20, 40);
    moveKeyframe(scene, 30, 50);
    expect(keyframeList(scene)).toEqual([0, 40, 50]);
  });

  it('refuses frame 0, a missing source, or an existing target', () => {
    const scene = animated();
    const snapshot = cloneScene(scene);
    expect(() => moveKeyframe(scene, 0, 5)).toThrow(/Frame 0 cannot be moved/);
    expect(() => moveKeyframe(scene, 10, 0)).toThrow(/already a keyframe/);
    expect(() => moveKeyframe(scene, 10, 20)).toThrow(/already a keyframe/);
    expect(() => moveKeyframe(scene, 11, 12)).toThrow(/no keyframe at frame 11/);
    expect(() => moveKeyframe(scene, 10, 1.5)).toThrow(RangeError);
    expect(scene).toEqual(snapshot);
  });
});

describe('per-node keys', () => {
  it('keyNode inserts sorted and merges into an existing key', () => {
    const scene = createScene();
    const node = createGroup(scene);
    keyNode(node, 20, { scale: [2, 2, 2] });
    keyNode(node, 10, { translation: [1, 2, 3] });
    keyNode(node, 10, { rotation: [0, 0, 90] });
    keyNode(node, 10, { translation: [4, 5, 6] });
    expect(node.keys.map((k) => k.frame)).toEqual([0, 10, 20]);
    expect(node.keys[1]).toEqual({ frame: 10, translation: [4, 5, 6], rotation: [0, 0, 90] });
  });

  it('keyNode rejects channels the node lacks, bad values, empty states and bad frames', () => {
    const scene = createScene();
    const mesh = createMesh(scene, 'cone');
    const light = createLight(scene, 'spot');
    expect(() => keyNode(mesh, 5, { color: [1, 0, 0] })).toThrow(/no channel 'color'/);
    expect(() => keyNode(mesh, 5, { translation: [1, 2] as never })).toThrow(TypeError);
    expect(() => keyNode(light, 5, { intensity: Number.POSITIVE_INFINITY })).toThrow(TypeError);
    expect(() => keyNode(mesh, 5, {})).toThrow(/at least one channel/);
    expect(() => keyNode(mesh, -1, { scale: [1, 1, 1] })).toThrow(RangeError);
    expect(mesh.keys).toHaveLength(1);
    keyNode(light, 5, { color: [1, 0, 0], intensity: 2 });
    expect(light.keys[1]).toEqual({ frame: 5, color: [1, 0, 0], intensity: 2 });
  });

  it('unkeyNode removes a channel, the key with its last channel, or the whole key', () => {
    const scene = createScene();
    const node = createGroup(scene);
    keyNode(node, 10, { translation: [1, 0, 0], scale: [2, 2, 2] });
    keyNode(node, 20, { rotation: [0, 10, 0] });
    expect(unkeyNode(node, 10, 'translation')).toBe(true);
    expect(node.keys[1]).toEqual({ frame: 10, scale: [2, 2, 2] });
    expect(unkeyNode(node, 10, 'translation')).toBe(false);
    expect(unkeyNode(node, 10, 'scale')).toBe(true);
    expect(node.keys.map((k) => k.frame)).toEqual([0, 20]);
    expect(unkeyNode(node, 20)).toBe(true);
    expect(unkeyNode(node, 20)).toBe(false);
    expect(() => unkeyNode(node, 0)).toThrow(/Frame 0 cannot be removed/);
    expect(() => unkeyNode(node, 0, 'scale')).toThrow(RangeError);
    expect(node.keys).toHaveLength(1);
  });

  it('moveKey moves one node key and refuses frame 0, a missing key or a taken frame', () => {
    const scene = createScene();
    const node = createGroup(scene);
    keyNode(node, 10, { translation: [1, 0, 0] });
    keyNode(node, 20, { translation: [2, 0, 0] });
    moveKey(node, 10, 30);
    expect(node.keys.map((k) => [k.frame, k.translation?.[0]])).toEqual([
      [0, 0],
      [20, 2],
      [30, 1],
    ]);
    expect(() => moveKey(node, 0, 5)).toThrow(/Frame 0 cannot be moved/);
    expect(() => moveKey(node, 20, 30)).toThrow(/already has a key/);
    expect(() => moveKey(node, 20, 0)).toThrow(/already has a key/);
    expect(() => moveKey(node, 15, 16)).toThrow(/no key at frame 15/);
  });

  it('hasKey and nodeChannels', () => {
    const scene = createScene();
    const mesh = createMesh(scene, 'box');
    const light = createLight(scene, 'directional');
    keyNode(mesh, 7, { rotation: [1, 2, 3] });
    expect(hasKey(mesh, 7)).toBe(true);
    expect(hasKey(mesh, 7, 'rotation')).toBe(true);
    expect(hasKey(mesh, 7, 'scale')).toBe(false);
    expect(hasKey(mesh, 8)).toBe(false);
    expect(hasKey(mesh, 6.5)).toBe(false);
    expect(hasKey(light, 0, 'intensity')).toBe(true);
    expect(nodeChannels(mesh)).toEqual(['translation', 'rotation', 'scale']);
    expect(nodeChannels(light)).toEqual(['translation', 'rotation', 'scale', 'color', 'intensity']);
  });
});
