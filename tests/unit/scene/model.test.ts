import { describe, expect, it } from 'vitest';
import {
  addNode,
  cloneNode,
  cloneScene,
  createGroup,
  createLight,
  createMesh,
  createScene,
  defaultMaterial,
  defaultPrimitive,
  evaluateNode,
  findNode,
  findParent,
  type GroupNode,
  moveNode,
  newId,
  nodePath,
  type PrimitiveKind,
  removeNode,
  type Scene,
  type SceneNode,
  slugify,
  walkNodes,
} from '../../../src/scene/index.ts';

const IDENTITY = { translation: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1] };

function group(id: string, children: SceneNode[] = []): GroupNode {
  return { id, name: id, type: 'group', keys: [{ frame: 0, ...IDENTITY }], children } as GroupNode;
}

/** root ─ a ─ a1, a2;  root ─ b */
function sampleScene(): Scene {
  const scene = createScene();
  addNode(scene, 'root', group('a', [group('a1'), group('a2')]));
  addNode(scene, 'root', group('b'));
  return scene;
}

const ids = (scene: Scene) => walkNodes(scene).map((n) => n.id);

describe('createScene', () => {
  it('has the documented defaults and a keyed identity root', () => {
    const scene = createScene();
    expect(scene).toMatchObject({
      name: 'Untitled',
      fps: 30,
      endFrame: 300,
      interpolation: 'linear',
    });
    expect(scene.root).toEqual({
      id: 'root',
      name: 'Root',
      type: 'group',
      keys: [{ frame: 0, ...IDENTITY }],
      children: [],
    });
  });

  it('takes overrides and rejects a bad fps or end frame', () => {
    const scene = createScene({
      name: 'Walk',
      fps: 24,
      endFrame: 48,
      interpolation: 'catmull-rom',
    });
    expect(scene).toMatchObject({
      name: 'Walk',
      fps: 24,
      endFrame: 48,
      interpolation: 'catmull-rom',
    });
    expect(() => createScene({ fps: 0 })).toThrow(RangeError);
    expect(() => createScene({ endFrame: 2.5 })).toThrow(RangeError);
  });
});

describe('node factories', () => {
  it('makes meshes with default sizes, names, material and a frame-0 key', () => {
    const scene = createScene();
    const box = createMesh(scene, 'box');
    expect(box).toMatchObject({ type: 'mesh', name: 'Box', id: 'box', children: [] });
    expect(box.primitive).toEqual({ kind: 'box', width: 1, height: 1, depth: 1 });
    expect(box.keys).toEqual([{ frame: 0, ...IDENTITY }]);
    expect(box.material).toEqual(defaultMaterial());
    expect(defaultMaterial()).toMatchObject({
      ambient: [0, 0, 0],
      specular: [0.3, 0.3, 0.3],
      shininess: 40,
      opacity: 1,
    });
    expect(createMesh(scene, 'sphere').primitive).toEqual({ kind: 'sphere', radius: 0.5 });
    expect(createMesh(scene, 'torus').primitive).toEqual({ kind: 'torus', radius: 0.5, tube: 0.2 });
    expect(createMesh(scene, 'plane').primitive).toEqual({ kind: 'plane', width: 2, height: 2 });
    expect(createMesh(scene, 'teapot', 'Tea').name).toBe('Tea');
    expect(defaultPrimitive('cylinder')).toEqual({
      kind: 'cylinder',
      radiusTop: 0.5,
      radiusBottom: 0.5,
      height: 1,
    });
    expect(defaultPrimitive('cone')).toEqual({ kind: 'cone', radius: 0.5, height: 1 });
  });

  it('copies a given primitive instead of sharing it', () => {
    const scene = createScene();
    const primitive = { kind: 'sphere' as const, radius: 3 };
    const mesh = createMesh(scene, primitive);
    expect(mesh.primitive).toEqual(primitive);
    expect(mesh.primitive).not.toBe(primitive);
    expect(mesh.name).toBe('Sphere');
  });

  it('makes lights with white colour, kind-dependent intensity and spot parameters', () => {
    const scene = createScene();
    const point = createLight(scene, 'point');
    expect(point.name).toBe('Point Light');
    expect(point.keys[0]).toEqual({ frame: 0, ...IDENTITY, color: [1, 1, 1], intensity: 1 });
    expect(createLight(scene, 'ambient').keys[0].intensity).toBe(0.3);
    expect(createLight(scene, 'spot').light).toEqual({
      kind: 'spot',
      angleDeg: 30,
      penumbra: 0.2,
      distance: 0,
    });
    expect(createGroup(scene)).toMatchObject({ type: 'group', name: 'Group' });
  });
});

describe('ids', () => {
  it('are readable slugs with counters', () => {
    const scene = createScene();
    expect([newId(scene, 'Box'), newId(scene, 'Box'), newId(scene, 'Box')]).toEqual([
      'box',
      'box-2',
      'box-3',
    ]);
    expect(slugify('Point Light')).toBe('point-light');
    expect(slugify('Été #1')).toBe('ete-1');
    expect(slugify('***')).toBe('node');
    expect(newId(scene, 'Root')).not.toBe('root');
  });

  it('stay unique over 2000 created nodes, added or not', () => {
    const scene = createScene();
    const kinds: PrimitiveKind[] = ['box', 'sphere', 'cone', 'torus'];
    const seen = new Set<string>(['root']);
    for (let i = 0; i < 2000; i++) {
      const node = i % 5 === 4 ? createLight(scene, 'point') : createMesh(scene, kinds[i % 4]);
      expect(seen.has(node.id)).toBe(false);
      seen.add(node.id);
      if (i % 2 === 0) addNode(scene, 'root', node);
    }
    expect(seen.size).toBe(2001);
    expect(new Set(ids(scene)).size).toBe(walkNodes(scene).length);
  });

  it('avoid ids already in a hand-built document and never reuse a removed id', () => {
    const scene = createScene();
    scene.root.children.push(group('box'), group('box-2'));
    const fresh = createMesh(scene, 'box');
    expect(fresh.id).toBe('box-3');
    addNode(scene, 'root', fresh);
    removeNode(scene, 'box-3');
    expect(createMesh(scene, 'box').id).toBe('box-4');
  });
});

describe('lookup and traversal', () => {
  it('walks depth-first pre-order, root first', () => {
    expect(ids(sampleScene())).toEqual(['root', 'a', 'a1', 'a2', 'b']);
  });

  it('finds nodes, parents and paths', () => {
    const scene = sampleScene();
    expect(findNode(scene, 'a2')?.id).toBe('a2');
    expect(findNode(scene, 'nope')).toBeUndefined();
    const found = findParent(scene, 'a2');
    expect(found?.parent.id).toBe('a');
    expect(found?.index).toBe(1);
    expect(findParent(scene, 'root')).toBeUndefined();
    expect(nodePath(scene, 'a1')?.map((n) => n.id)).toEqual(['root', 'a', 'a1']);
    expect(nodePath(scene, 'nope')).toBeUndefined();
  });
});

describe('addNode', () => {
  it('appends by default and inserts at an index', () => {
    const scene = sampleScene();
    addNode(scene, 'a', group('x'));
    addNode(scene, 'a', group('y'), 0);
    expect(findNode(scene, 'a')?.children.map((n) => n.id)).toEqual(['y', 'a1', 'a2', 'x']);
  });

  it('keys a later-added node at frame 0 with every channel, keeping its animation', () => {
    const scene = createScene();
    const light = createLight(scene, 'point');
    light.keys = [
      { frame: 10, translation: [1, 2, 3], intensity: 4 },
      { frame: 20, rotation: [0, 90, 0], translation: [5, 5, 5] },
    ];
    const child = group('child');
    child.keys = [];
    light.children.push(child);
    const before = [0, 10, 15, 20, 25].map((f) => evaluateNode(light, f, 'linear'));
    addNode(scene, 'root', light);
    expect(light.keys[0]).toEqual({
      frame: 0,
      translation: [1, 2, 3],
      rotation: [0, 90, 0],
      scale: [1, 1, 1],
      color: [1, 1, 1],
      intensity: 4,
    });
    expect(light.keys.map((k) => k.frame)).toEqual([0, 10, 20]);
    // The filled values are copies, not aliases of the later keys.
    expect(light.keys[0].translation).not.toBe(light.keys[1].translation);
    expect(child.keys).toEqual([{ frame: 0, ...IDENTITY }]);
    const after = [0, 10, 15, 20, 25].map((f) => evaluateNode(light, f, 'linear'));
    expect(after).toEqual(before);
  });

  it('completes a frame-0 key that lacks channels and sorts unsorted keys', () => {
    const scene = createScene();
    const node = group('g');
    node.keys = [
      { frame: 8, scale: [2, 2, 2] },
      { frame: 0, translation: [1, 0, 0] },
    ];
    addNode(scene, 'root', node);
    expect(node.keys).toEqual([
      { frame: 0, translation: [1, 0, 0], rotation: [0, 0, 0], scale: [2, 2, 2] },
      { frame: 8, scale: [2, 2, 2] },
    ]);
  });

  it('stores a key at frame −0 as frame 0', () => {
    const scene = createScene();
    const node = group('g');
    node.keys[0].frame = -0;
    addNode(scene, 'root', node);
    expect(Object.is(node.keys[0].frame, 0)).toBe(true);
  });

  it('rejects an unknown parent, a present id, a repeated id, a bad index or bad frames', () => {
    const scene = sampleScene();
    const snapshot = cloneScene(scene);
    expect(() => addNode(scene, 'nope', group('x'))).toThrow(/Parent node 'nope'/);
    expect(() => addNode(scene, 'root', group('a1'))).toThrow(/'a1' is already in the scene/);
    expect(() => addNode(scene, 'root', group('x', [group('x')]))).toThrow(/'x' twice/);
    expect(() => addNode(scene, 'root', group('x'), 5)).toThrow(RangeError);
    const bad = group('x');
    bad.keys.push({ frame: 1.5, scale: [1, 1, 1] });
    expect(() => addNode(scene, 'root', bad)).toThrow(RangeError);
    expect(scene).toEqual(snapshot);
  });
});

describe('removeNode', () => {
  it('detaches a subtree and says where it was, so it can be put back', () => {
    const scene = sampleScene();
    const original = cloneScene(scene);
    const removed = removeNode(scene, 'a');
    expect(removed.parentId).toBe('root');
    expect(removed.index).toBe(0);
    expect(removed.node.children.map((n) => n.id)).toEqual(['a1', 'a2']);
    expect(ids(scene)).toEqual(['root', 'b']);
    addNode(scene, removed.parentId, removed.node, removed.index);
    expect(scene).toEqual(original);
  });

  it('refuses the root and unknown ids', () => {
    const scene = sampleScene();
    expect(() => removeNode(scene, 'root')).toThrow(/root/);
    expect(() => removeNode(scene, 'nope')).toThrow(/'nope'/);
  });
});

describe('moveNode', () => {
  it('reparents keeping the local keys, and reorders within a parent', () => {
    const scene = sampleScene();
    const a1 = findNode(scene, 'a1')!;
    a1.keys[0].translation = [1, 2, 3];
    const keys = structuredClone(a1.keys);
    expect(moveNode(scene, 'a1', 'b')).toEqual({ parentId: 'a', index: 0 });
    expect(ids(scene)).toEqual(['root', 'a', 'a2', 'b', 'a1']);
    expect(findNode(scene, 'a1')?.keys).toEqual(keys);
    // Index counts after removal: moving 'a' to index 1 of root puts it after 'b'.
    moveNode(scene, 'a', 'root', 1);
    expect(scene.root.children.map((n) => n.id)).toEqual(['b', 'a']);
  });

  it('rejects cycles, the root, unknown ids and bad indices, leaving the scene unchanged', () => {
    const scene = sampleScene();
    const snapshot = cloneScene(scene);
    expect(() => moveNode(scene, 'a', 'a1')).toThrow(/own subtree/);
    expect(() => moveNode(scene, 'a', 'a')).toThrow(/own subtree/);
    expect(() => moveNode(scene, 'root', 'b')).toThrow(/root/);
    expect(() => moveNode(scene, 'nope', 'b')).toThrow(/'nope'/);
    expect(() => moveNode(scene, 'a1', 'nope')).toThrow(/'nope'/);
    expect(() => moveNode(scene, 'a1', 'a', 2)).toThrow(RangeError);
    expect(scene).toEqual(snapshot);
  });
});

describe('cloning', () => {
  it('cloneScene is deep', () => {
    const scene = sampleScene();
    const copy = cloneScene(scene);
    expect(copy).toEqual(scene);
    findNode(copy, 'a1')!.keys[0].translation![0] = 9;
    expect(findNode(scene, 'a1')!.keys[0].translation![0]).toBe(0);
  });

  it('cloneNode copies a subtree with fresh unique ids that can be added', () => {
    const scene = sampleScene();
    const copy = cloneNode(scene, 'a');
    const copyIds = walkNodes({ ...scene, root: copy }).map((n) => n.id);
    expect(copyIds).toHaveLength(3);
    for (const id of copyIds) expect(findNode(scene, id)).toBeUndefined();
    expect(copy.children.map((n) => n.name)).toEqual(['a1', 'a2']);
    expect(copy.keys).toEqual(findNode(scene, 'a')!.keys);
    addNode(scene, 'root', copy);
    expect(new Set(ids(scene)).size).toBe(8);
    expect(() => cloneNode(scene, 'nope')).toThrow(/'nope'/);
  });
});
