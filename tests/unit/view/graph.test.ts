// The viewport's document mirror, headless (three.js needs no WebGL to build
// geometry and object graphs): primitive orientation and sizes, geometry and
// material sharing, incremental sync, pose application, lights.

import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { eulerToQuat } from '../../../src/anim/index.ts';
import { Editor } from '../../../src/editor/index.ts';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  ROOT_ID,
  type Scene,
} from '../../../src/scene/index.ts';
import { nearestEuler } from '../../../src/view/gizmo.ts';
import { SceneGraph } from '../../../src/view/graph.ts';
import { MaterialCache } from '../../../src/view/materials.ts';
import { buildGeometry, GeometryCache } from '../../../src/view/primitives.ts';

function bounds(geometry: THREE.BufferGeometry): THREE.Box3 {
  geometry.computeBoundingBox();
  return geometry.boundingBox!;
}

function expectBox(box: THREE.Box3, min: number[], max: number[]): void {
  expect(box.min.toArray().map((v) => +v.toFixed(4) + 0)).toEqual(min);
  expect(box.max.toArray().map((v) => +v.toFixed(4) + 0)).toEqual(max);
}

describe('primitives', () => {
  test('the teapot fits the original modeler box: size is the half-width in X', () => {
    const box = bounds(buildGeometry({ kind: 'teapot', size: 2 }));
    expectBox(box, [-2, -1.024, -1.244], [2, 1.024, 1.244]);
  });

  test('the teapot spout points to +X (its tip rises above the middle, the handle does not)', () => {
    const position = buildGeometry({ kind: 'teapot', size: 1 }).getAttribute('position');
    const meanY = (keep: (x: number) => boolean): number => {
      let sum = 0;
      let n = 0;
      for (let i = 0; i < position.count; i++) {
        if (!keep(position.getX(i))) continue;
        sum += position.getY(i);
        n++;
      }
      return sum / n;
    };
    expect(meanY((x) => x > 0.9)).toBeGreaterThan(0.2);
    expect(meanY((x) => x < -0.9)).toBeLessThan(0.1);
  });

  test('a plane lies in XZ facing +Y, width along X and height along Z', () => {
    const geometry = buildGeometry({ kind: 'plane', width: 4, height: 2 });
    expectBox(bounds(geometry), [-2, 0, -1], [2, 0, 1]);
    const normal = geometry.getAttribute('normal');
    for (let i = 0; i < normal.count; i++) expect(normal.getY(i)).toBeCloseTo(1, 6);
  });

  test('cylinders and cones stand along Y, centred; the torus ring lies in XY', () => {
    expectBox(
      bounds(buildGeometry({ kind: 'cylinder', radiusTop: 1, radiusBottom: 1, height: 3 })),
      [-1, -1.5, -1],
      [1, 1.5, 1],
    );
    const cone = bounds(buildGeometry({ kind: 'cone', radius: 0.5, height: 2 }));
    expect([cone.min.y, cone.max.y]).toEqual([-1, 1]);
    const torus = bounds(buildGeometry({ kind: 'torus', radius: 1, tube: 0.25 }));
    expect(torus.max.z).toBeCloseTo(0.25, 6);
    expect(torus.max.x).toBeCloseTo(1.25, 6);
    expect(torus.max.y).toBeCloseTo(1.25, 2);
  });

  test('equal parameters share one geometry; a sweep frees those no longer asked for', () => {
    const cache = new GeometryCache();
    const a = cache.get({ kind: 'box', width: 1, height: 2, depth: 3 });
    expect(cache.get({ kind: 'box', width: 1, height: 2, depth: 3 })).toBe(a);
    let disposed = false;
    a.addEventListener('dispose', () => {
      disposed = true;
    });
    cache.mark();
    cache.get({ kind: 'sphere', radius: 1 });
    cache.sweep();
    expect(disposed).toBe(true);
    expect(cache.get({ kind: 'box', width: 1, height: 2, depth: 3 })).not.toBe(a);
  });

  test("materials: identical inputs share, the ambient term becomes emissive × the lights' ambient", () => {
    const cache = new MaterialCache();
    const material = {
      color: [0.9, 0, 0] as [number, number, number],
      ambient: [0.5, 0.5, 0.5] as [number, number, number],
      specular: [1, 1, 1] as [number, number, number],
      shininess: 40,
      opacity: 1,
    };
    const a = cache.get(material, [0.2, 0.2, 0.2], false);
    expect(cache.get({ ...material }, [0.2, 0.2, 0.2], false)).toBe(a);
    expect(a.emissive.r).toBeCloseTo(0.1, 6);
    expect(a.color.r).toBeCloseTo(0.9, 6);
    expect(a.transparent).toBe(false);
    expect(cache.get({ ...material, opacity: 0.5 }, [0.2, 0.2, 0.2], false).transparent).toBe(true);
    expect(cache.get(material, [0.2, 0.2, 0.2], true).side).toBe(THREE.DoubleSide);
  });
});

/** Root > Arm (box, translated and rotated) > Hand (sphere); no lights. */
function armScene(): { scene: Scene; arm: string; hand: string } {
  const scene = createScene({ name: 'Test' });
  const arm = createMesh(scene, 'box', 'Arm');
  arm.keys[0].translation = [1, 2, 3];
  arm.keys[0].rotation = [10, 20, 30];
  addNode(scene, ROOT_ID, arm);
  const hand = createMesh(scene, 'sphere', 'Hand');
  hand.keys[0].scale = [2, 2, 2];
  addNode(scene, arm.id, hand);
  return { scene, arm: arm.id, hand: hand.id };
}

function applyAll(editor: Editor, graph: SceneGraph): void {
  graph.sync(editor.scene);
  graph.bind(editor.compiled);
  graph.applyPoses(editor.sampleDisplay());
}

describe('SceneGraph', () => {
  test('mirrors the node tree and applies poses (T · R · S, q = qz·qy·qx) into the groups', () => {
    const { scene, arm, hand } = armScene();
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    const armGroup = graph.object(arm)!;
    expect(armGroup.parent).toBe(graph.object(ROOT_ID));
    expect(graph.object(hand)!.parent).toBe(armGroup);
    expect(armGroup.position.toArray()).toEqual([1, 2, 3]);
    const q = eulerToQuat([10, 20, 30]);
    expect(armGroup.quaternion.x).toBeCloseTo(q[0], 12);
    expect(armGroup.quaternion.w).toBeCloseTo(q[3], 12);
    // three's 'ZYX' Euler order is the same rotation.
    const e = new THREE.Quaternion().setFromEuler(
      new THREE.Euler(
        THREE.MathUtils.degToRad(10),
        THREE.MathUtils.degToRad(20),
        THREE.MathUtils.degToRad(30),
        'ZYX',
      ),
    );
    expect(armGroup.quaternion.angleTo(e)).toBeLessThan(1e-6);
    expect(graph.object(hand)!.scale.toArray()).toEqual([2, 2, 2]);
    expect(graph.pickables.map((o) => o.userData.nodeId)).toEqual([arm, hand]);
  });

  test('sync is incremental: a primitive change swaps the geometry, not the group', () => {
    const { scene, arm, hand } = armScene();
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    const group = graph.object(arm);
    const mesh = graph.mesh(arm)!;
    const oldGeometry = mesh.geometry;
    editor.setPrimitive(arm, { kind: 'box', width: 2, height: 1, depth: 1 });
    applyAll(editor, graph);
    expect(graph.object(arm)).toBe(group);
    expect(graph.mesh(arm)).toBe(mesh);
    expect(mesh.geometry).not.toBe(oldGeometry);
    // The hand's unchanged sphere keeps its geometry and material.
    const handMesh = graph.mesh(hand)!;
    const handGeometry = handMesh.geometry;
    editor.setMaterial(arm, { color: [0, 1, 0] });
    applyAll(editor, graph);
    expect(handMesh.geometry).toBe(handGeometry);
  });

  test('removed nodes leave the graph; moved nodes follow their new parent', () => {
    const { scene, arm, hand } = armScene();
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    editor.moveNode(hand, ROOT_ID);
    applyAll(editor, graph);
    expect(graph.object(hand)!.parent).toBe(graph.object(ROOT_ID));
    editor.removeNodes([arm]);
    applyAll(editor, graph);
    expect(graph.object(arm)).toBeUndefined();
    expect(graph.pickables.map((o) => o.userData.nodeId)).toEqual([hand]);
  });

  test('a drag preview shows up in the applied pose without touching the document', () => {
    const { scene, arm } = armScene();
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    editor.beginDrag(arm, 'Move Arm');
    editor.previewDrag({ translation: [5, 0, 0] });
    graph.applyPoses(editor.sampleDisplay());
    expect(graph.object(arm)!.position.x).toBe(5);
    editor.cancelDrag();
    graph.applyPoses(editor.sampleDisplay());
    expect(graph.object(arm)!.position.x).toBe(1);
  });

  test('lights: the fallback lights are on only while the document has none; colour × π', () => {
    const scene = createScene();
    addNode(scene, ROOT_ID, createGroup(scene, 'Empty'));
    const editor = new Editor({ scene });
    const camera = new THREE.Object3D();
    const graph = new SceneGraph(camera);
    applyAll(editor, graph);
    expect(graph.hasSceneLights).toBe(false);
    const headlight = camera.children.find((o) => o instanceof THREE.DirectionalLight)!;
    expect(headlight.visible).toBe(true);

    const id = editor.addNode({ type: 'light', light: 'point' }, ROOT_ID);
    editor.editState(id, { color: [1, 0.5, 0], intensity: 2 });
    applyAll(editor, graph);
    expect(graph.hasSceneLights).toBe(true);
    expect(headlight.visible).toBe(false);
    const lights = editor.sampleDisplayLights();
    graph.applyLight(0, lights[0], lights[1], lights[2], lights[3]);
    const point = graph.object(id)!.getObjectByProperty('type', 'PointLight') as THREE.PointLight;
    expect(point.intensity).toBeCloseTo(2 * Math.PI, 9);
    expect(point.color.g).toBeCloseTo(0.5, 9);
    expect(point.decay).toBe(0);
    // The light is clickable through its pick proxy.
    expect(graph.pickables.some((o) => o.userData.nodeId === id)).toBe(true);
  });

  test('a light node built by the scene factory gets a directional light aimed along local −Z', () => {
    const scene = createScene();
    const sun = createLight(scene, 'directional', 'Sun');
    addNode(scene, ROOT_ID, sun);
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    const group = graph.object(sun.id)!;
    group.updateMatrixWorld(true);
    const light = group.getObjectByProperty('type', 'DirectionalLight') as THREE.DirectionalLight;
    const from = new THREE.Vector3().setFromMatrixPosition(light.matrixWorld);
    const to = new THREE.Vector3().setFromMatrixPosition(light.target.matrixWorld);
    expect(to.sub(from).normalize().toArray()).toEqual([0, 0, -1]);
  });

  test('frame-all bounds skip a ground plane when there is anything else', () => {
    const scene = createScene();
    const ground = createMesh(scene, { kind: 'plane', width: 20, height: 20 }, 'Ground');
    addNode(scene, ROOT_ID, ground);
    addNode(scene, ROOT_ID, createMesh(scene, 'box', 'Box'));
    const editor = new Editor({ scene });
    const graph = new SceneGraph(new THREE.Object3D());
    applyAll(editor, graph);
    const box = graph.bounds(undefined, new THREE.Box3(), true);
    expect(box.max.x).toBeCloseTo(0.5, 9);
    expect(graph.bounds(undefined, new THREE.Box3()).max.x).toBeCloseTo(10, 9);
    expect(graph.bounds(ground.id, new THREE.Box3(), true).max.x).toBeCloseTo(10, 9);
  });
});

describe('gizmo rotation readout', () => {
  test('keeps the Euler triple nearest the previous one (no jump to the |b| ≤ 90 twin)', () => {
    // (0, 120, 0) comes back from quaternion → Euler as (180, 60, 180).
    expect(nearestEuler([180, 60, 180], [0, 118, 0])).toEqual([0, 120, 0]);
    // Past ±180 it keeps counting.
    expect(nearestEuler([0, 0, -170], [0, 0, 185])).toEqual([0, 0, 190]);
    expect(nearestEuler([10, 20, 30], [10, 20, 30])).toEqual([10, 20, 30]);
  });
});
