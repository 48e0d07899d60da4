import { describe, expect, it } from 'vitest';
import {
  addNode,
  buildNodeTracks,
  compileScene,
  createMesh,
  createScene,
  type Key,
  keyNode,
  type SceneNode,
  TrackCache,
} from '../../../src/scene/index.ts';

function keyedMesh(scene = createScene()): SceneNode {
  const node = createMesh(scene, 'box', 'Box');
  for (let frame = 0; frame <= 90; frame += 10) {
    keyNode(node, frame, {
      translation: [frame / 10, 0, -frame / 20],
      rotation: [frame * 2, 0, frame],
      scale: [1, 1 + frame / 100, 1],
    });
  }
  return node;
}

/** The key list with the keys at `frames` moved by `delta` (new key objects, the same value objects). */
function retimed(keys: readonly Key[], frames: readonly number[], delta: number): Key[] {
  return keys.map((key) =>
    frames.includes(key.frame) ? { ...key, frame: key.frame + delta } : key,
  );
}

describe('TrackCache', () => {
  it('returns the same tracks while the key list is the same', () => {
    const cache = new TrackCache();
    const node = keyedMesh();
    const tracks = cache.tracks(node);
    expect(cache.tracks(node)).toBe(tracks);
    expect(tracks).toEqual(buildNodeTracks(node));
  });

  it('builds a retimed key list from the last build: new times, the same value arrays', () => {
    const cache = new TrackCache();
    const node = keyedMesh();
    const before = cache.tracks(node);
    node.keys = retimed(node.keys, [30, 40], 2);
    const after = cache.tracks(node);
    expect(Array.from(after.translation.times)).toEqual([0, 10, 20, 32, 42, 50, 60, 70, 80, 90]);
    expect(after.translation.values).toBe(before.translation.values);
    expect(after.rotation.values).toBe(before.rotation.values);
    expect(after).toEqual(buildNodeTracks(node));
  });

  it('rebuilds a changed key list number for number as buildNodeTracks does', () => {
    const cache = new TrackCache();
    const node = keyedMesh();
    cache.tracks(node);
    // Order changed (frame 20 moves past 30 and 40), one key gone, one new.
    const keys = retimed(node.keys, [20], 25).filter((key) => key.frame !== 60);
    keys.push({ frame: 95, translation: [1, 2, 3], rotation: [10, 20, 30], scale: [2, 2, 2] });
    node.keys = keys.sort((a, b) => a.frame - b.frame);
    expect(cache.tracks(node)).toEqual(buildNodeTracks(node));
    // Per-key curves: the general build.
    node.keys = node.keys.map((key) =>
      key.frame === 10 ? { ...key, curves: { translation: { interpolation: 'constant' } } } : key,
    );
    expect(cache.tracks(node)).toEqual(buildNodeTracks(node));
    node.rotationMode = 'euler';
    expect(cache.tracks(node).eulerRotation).toBeDefined();
    expect(cache.tracks(node)).toEqual(buildNodeTracks(node));
  });

  it('lets compileScene reuse the tracks of nodes that did not change', () => {
    const scene = createScene();
    const a = keyedMesh(scene);
    const b = keyedMesh(scene);
    addNode(scene, 'root', a);
    addNode(scene, 'root', b);
    const cache = new TrackCache();
    compileScene(scene, cache);
    const kept = cache.tracks(b);
    a.keys = retimed(a.keys, [50], -3);
    const compiled = compileScene(scene, cache);
    expect(cache.tracks(b)).toBe(kept);
    const fresh = compileScene(scene);
    for (const frame of [0, 12.5, 47, 49, 88]) {
      expect(compiled.sample(frame, 'catmull-rom', new Float64Array(30))).toEqual(
        fresh.sample(frame, 'catmull-rom', new Float64Array(30)),
      );
    }
  });
});
