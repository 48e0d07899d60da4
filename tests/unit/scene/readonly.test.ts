// The read-only functions of src/scene take deeply read-only documents: the
// types say so (a ReadonlyScene compiles where they are called, and writing
// through one does not), and a deeply frozen scene proves at run time that
// they never write.

import { describe, expect, it } from 'vitest';
import {
  addNode,
  cloneScene,
  compileScene,
  createLight,
  createMesh,
  createScene,
  type DeepReadonly,
  defaultState,
  evaluateNode,
  evaluateScene,
  findNode,
  findParent,
  hasKey,
  keyframeList,
  keyNode,
  nodeChannels,
  nodePath,
  parseScene,
  type ReadonlyScene,
  type ReadonlySceneNode,
  serializeScene,
  stateAt,
  walkNodes,
  walkSubtree,
} from '../../../src/scene/index.ts';

function deepFreeze<T>(value: T): DeepReadonly<T> {
  if (typeof value === 'object' && value !== null && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const child of Object.values(value)) deepFreeze(child);
  }
  return value as DeepReadonly<T>;
}

function frozenScene(): ReadonlyScene {
  const scene = createScene({ name: 'Frozen' });
  const box = createMesh(scene, 'box', 'Box');
  const lamp = createLight(scene, 'spot', 'Lamp');
  addNode(scene, 'root', box);
  addNode(scene, box.id, lamp);
  keyNode(box, 12, { translation: [1, 2, 3], rotation: [0, 90, 0] });
  keyNode(lamp, 6, { intensity: 3, color: [1, 0, 0] });
  return deepFreeze(scene);
}

describe('read-only documents', () => {
  it('evaluate, compile, serialise and look up a deeply frozen scene without writing to it', () => {
    const scene = frozenScene();
    const before = serializeScene(scene);
    const box = findNode(scene, 'box') as ReadonlySceneNode;
    expect(box.name).toBe('Box');
    expect(evaluateScene(scene, 6).get('box')!.translation).toEqual([0.5, 1, 1.5]);
    expect(evaluateNode(box, 12, 'linear').translation).toEqual([1, 2, 3]);
    expect(stateAt(box, 12, 'catmull-rom').rotation).toEqual([0, 90, 0]);
    expect(compileScene(scene).sample(12, 'linear').subarray(10, 13)).toEqual(
      new Float64Array([1, 2, 3]),
    );
    expect(keyframeList(scene)).toEqual([0, 6, 12]);
    expect(hasKey(box, 12, 'rotation')).toBe(true);
    expect(walkNodes(scene).map((n) => n.id)).toEqual(['root', 'box', 'lamp']);
    expect(walkSubtree(box).length).toBe(2);
    expect(findParent(scene, 'lamp')?.parent.id).toBe('box');
    expect(nodePath(scene, 'lamp')?.map((n) => n.id)).toEqual(['root', 'box', 'lamp']);
    expect(nodeChannels(box)).toContain('translation');
    expect(defaultState(box).scale).toEqual([1, 1, 1]);
    // A mutable copy is a plain Scene again, and the frozen original is unchanged.
    const copy = cloneScene(scene);
    copy.name = 'Thawed';
    expect(parseScene(serializeScene(copy)).name).toBe('Thawed');
    expect(serializeScene(scene)).toBe(before);
  });

  it('are enforced by the compiler, all the way down', () => {
    const scene = frozenScene();
    const box = findNode(scene, 'box')!;
    // Each line below must be a type error; at run time the frozen objects also refuse.
    expect(() => {
      // @ts-expect-error: name is read-only
      scene.name = 'x';
    }).toThrow(TypeError);
    expect(() => {
      // @ts-expect-error: keys is a read-only array
      box.keys.push({ frame: 3 });
    }).toThrow(TypeError);
    expect(() => {
      // @ts-expect-error: a key's translation is a read-only tuple
      box.keys[0].translation![0] = 9;
    }).toThrow(TypeError);
  });
});
