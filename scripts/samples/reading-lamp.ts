// The "Reading lamp" sample (scenes/reading-lamp.json): the desk lamp model
// (scenes/models/desk-lamp.glb) IMPORTED as a user would import it — through
// readGltfModel and modelToSceneNodes, its .glb stored in scene.assets and
// its parts as 'model' meshes — then posed and animated like any node: it
// swivels to the book, leans in, switches on (a warm point light at the
// bulb, added under the model's Head), and turns back. Shows that imported
// parts are ordinary nodes of the outliner, gizmo and timeline.

import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { modelToSceneNodes, readGltfModel } from '../../src/gltf/index.ts';
import {
  addNode,
  createLight,
  createScene,
  ROOT_ID,
  type Scene,
  type SceneNode,
  walkSubtree,
} from '../../src/scene/index.ts';
import { aim, key, light, material, mesh, srgb } from './build.ts';

const LAMP = resolve(dirname(fileURLToPath(import.meta.url)), '../../scenes/models/desk-lamp.glb');

export async function makeReadingLamp(): Promise<Scene> {
  const scene = createScene({
    name: 'Reading lamp',
    fps: 30,
    endFrame: 150,
    interpolation: 'catmull-rom',
  });
  mesh(
    scene,
    ROOT_ID,
    'Desk',
    { kind: 'box', width: 6, height: 0.2, depth: 3.4 },
    material('#8a5a3c', 20, 0.1),
    [0, -0.1, 0],
  );
  mesh(
    scene,
    ROOT_ID,
    'Book',
    { kind: 'box', width: 1.1, height: 0.16, depth: 0.8 },
    material('#2f5d8a', 30, 0.15),
    [1.3, 0.08, 0.7],
    [0, 18, 0],
  );
  light(scene, 'directional', 'Window', {
    translation: [-4, 6, 5],
    rotation: aim([-4, 6, 5], [0, 0, 0]),
    color: srgb('#dfe8ff'),
    intensity: 0.7,
  });
  light(scene, 'ambient', 'Room', { color: srgb('#c8d4ff'), intensity: 0.2 });

  const model = await readGltfModel(new Uint8Array(readFileSync(LAMP)), 'desk-lamp.glb', {
    fps: scene.fps,
    interpolation: scene.interpolation,
  });
  const { group, assets } = modelToSceneNodes(model);
  scene.assets = assets;
  group.name = 'Desk lamp';
  group.keys[0].translation = [-1.4, 0, -0.6];
  addNode(scene, ROOT_ID, group);
  const part = (name: string): SceneNode => {
    const found = [...walkSubtree(group)].find((n) => n.name === name);
    if (found === undefined) throw new Error(`desk-lamp.glb has no '${name}'`);
    return found;
  };

  // The model's own idle nod is replaced by this scene's animation.
  const head = part('Head');
  head.keys = head.keys.filter((k) => k.frame === 0);
  const poses: [string, number, number, number, number][] = [
    // node,       frame 0, 45 (to the book), 105 (leaning in), 150 (back)
    // The book lies 64° from the lamp's forward (+Z) toward +X: the swivel turns +64° about Y.
    // Leaning in (+X tips forward): the bulb ends ~2.2 forward and ~1.8 above the desk.
    ['Swivel', 0, 64, 64, 0],
    ['Shoulder', 25, 45, 75, 25],
    ['Elbow', -70, -60, -47, -70],
    ['Head', 10, 30, 60, 10],
  ];
  const frames = [0, 45, 105, 150];
  for (const [name, ...angles] of poses) {
    const axis = name === 'Swivel' ? 1 : 0;
    angles.forEach((angle, i) => {
      const rotation: [number, number, number] = [0, 0, 0];
      rotation[axis] = angle;
      key(part(name), frames[i], { rotation });
    });
  }

  // The bulb's light rides with the head; it comes on as the lamp reaches the book.
  const bulb = createLight(scene, 'point', 'Bulb light');
  bulb.light.distance = 0;
  Object.assign(bulb.keys[0], {
    translation: [0, -0.2, 0.45],
    color: srgb('#ffd59a'),
    intensity: 0,
  });
  addNode(scene, head.id, bulb);
  key(bulb, 40, { intensity: 0 });
  key(bulb, 55, { intensity: 1.4 });
  key(bulb, 120, { intensity: 1.4 });
  key(bulb, 140, { intensity: 0 });
  return scene;
}
