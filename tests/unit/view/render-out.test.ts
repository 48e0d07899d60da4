// The offscreen renderer's editor-furniture filter, headless: light icons and
// pick proxies are hidden, the lights themselves and the meshes are not.

import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import {
  addNode,
  createLight,
  createMesh,
  createScene,
  ROOT_ID,
} from '../../../src/scene/index.ts';
import { SceneGraph } from '../../../src/view/graph.ts';
import { hideLightIcons } from '../../../src/view/render-out.ts';

describe('hideLightIcons', () => {
  test('every light kind keeps shining, its icon is hidden; meshes stay visible', () => {
    const scene = createScene();
    addNode(scene, ROOT_ID, createMesh(scene, 'box', 'Box'));
    for (const kind of ['point', 'directional', 'spot', 'ambient'] as const) {
      addNode(scene, ROOT_ID, createLight(scene, kind, kind));
    }
    const graph = new SceneGraph(new THREE.Object3D());
    graph.sync(scene);
    hideLightIcons(graph.root);

    const shownUnderLights: string[] = [];
    const lights: THREE.Light[] = [];
    graph.root.traverseVisible((object) => {
      if (object instanceof THREE.Light) lights.push(object);
      let inLight = false;
      for (let o: THREE.Object3D | null = object; o !== null; o = o.parent) {
        if (o.name === 'light-content') inLight = true;
      }
      if (inLight && (object instanceof THREE.Mesh || object instanceof THREE.Line)) {
        shownUnderLights.push(object.type);
      }
    });
    expect(shownUnderLights).toEqual([]);
    // The four lights of the document (the fallback lights are off when the scene has its own).
    expect(lights.filter((l) => l.parent?.name === 'light-content')).toHaveLength(4);
    const box = graph.mesh(scene.root.children[0].id)!;
    expect(box.visible).toBe(true);
    graph.dispose();
  });
});
