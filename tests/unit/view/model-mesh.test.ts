// 'model' meshes in the viewport's graph, headless: the placeholder box while
// the asset decodes, then the glTF node's OWN meshes (not its children's)
// with the file's materials, pickable as the scene node; one decode per
// asset however many nodes and graphs draw it.

import { Document, WebIO } from '@gltf-transform/core';
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { describe, expect, test, vi } from 'vitest';
import { Editor } from '../../../src/editor/index.ts';
import { modelToSceneNodes, readGltfModel } from '../../../src/gltf/index.ts';
import { type MeshNode, POSE_STRIDE, type Scene, walkNodes } from '../../../src/scene/index.ts';
import { SceneGraph } from '../../../src/view/graph.ts';
import { ModelAssets } from '../../../src/view/model-assets.ts';

/** A parent node with a two-primitive mesh (1 + 2 triangles) and a child with a 4-triangle mesh. */
async function nestedModel(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const triangles = (count: number) => {
    const positions = new Float32Array(count * 9);
    for (let t = 0; t < count; t++) positions.set([t, 0, 0, t + 1, 0, 0, t, 1, 0], t * 9);
    const accessor = doc.createAccessor().setType('VEC3').setArray(positions).setBuffer(buffer);
    return doc.createPrimitive().setAttribute('POSITION', accessor);
  };
  const red = doc.createMaterial('Red').setBaseColorFactor([1, 0, 0, 1]).setMetallicFactor(0.5);
  const parentMesh = doc
    .createMesh('Parent mesh')
    .addPrimitive(triangles(1).setMaterial(red))
    .addPrimitive(triangles(2));
  const child = doc.createNode('Child').setMesh(doc.createMesh().addPrimitive(triangles(4)));
  const parent = doc
    .createNode('Parent')
    .setMesh(parentMesh)
    .setTranslation([5, 0, 0])
    .addChild(child);
  doc.createScene().addChild(parent);
  return new WebIO().writeBinary(doc);
}

async function importInto(editor: Editor, bytes: Uint8Array, name: string) {
  const model = await readGltfModel(bytes, name, { fps: 30, interpolation: 'linear' });
  const { group, assets } = modelToSceneNodes(model);
  editor.insertNodes(group, undefined, `Import ${name}`, assets);
  const meshes = [...walkNodes(editor.scene)].filter((n): n is MeshNode => n.type === 'mesh');
  return new Map(meshes.map((m) => [m.name, m]));
}

function triangleCount(object: THREE.Object3D): number {
  let count = 0;
  object.traverse((o) => {
    if (o instanceof THREE.Mesh)
      count += (o.geometry.index?.count ?? o.geometry.attributes.position.count) / 3;
  });
  return count;
}

/** Resolves when the graph asks to be synced again (the asset has decoded). */
function graphWithReady(models: ModelAssets) {
  let ready: () => void = () => {};
  const decoded = new Promise<void>((resolve) => {
    ready = resolve;
  });
  const graph = new SceneGraph(new THREE.Object3D(), () => ready(), models);
  return { graph, decoded };
}

describe("a 'model' mesh in the graph", () => {
  test('placeholder until decoded, then only its own meshes, pickable as the scene node', async () => {
    const editor = new Editor();
    const nodes = await importInto(editor, await nestedModel(), 'nested.glb');
    const parent = nodes.get('Parent')!;
    const child = nodes.get('Child')!;
    const { graph, decoded } = graphWithReady(new ModelAssets());
    graph.sync(editor.scene);
    // Loading: the placeholder's pick box stands in (drawn as a wire box).
    expect(graph.mesh(parent.id)).toBeDefined();
    await decoded;
    graph.sync(editor.scene);
    expect(graph.mesh(parent.id)).toBeUndefined();
    const parentGroup = graph.object(parent.id)!;
    // The parent's own two primitives (1 + 2 triangles), not the child's 4.
    const own = parentGroup.children.filter((c) => c !== graph.object(child.id));
    expect(own.reduce((sum, c) => sum + triangleCount(c), 0)).toBe(3);
    expect(triangleCount(graph.object(child.id)!)).toBe(4);
    // Not offset by the glTF node's own translation: the scene node carries it.
    for (const part of own.flatMap((c) => c.children)) {
      expect(part.matrix.equals(new THREE.Matrix4())).toBe(true);
    }
    // Every drawn part picks the scene node it belongs to.
    const parentParts = graph.pickables.filter((p) => p.userData.nodeId === parent.id);
    expect(parentParts.length).toBe(2);
    expect(graph.pickables.filter((p) => p.userData.nodeId === child.id).length).toBe(1);
    // The file's PBR material is kept.
    const materials = parentParts.map((p) => (p as THREE.Mesh).material as THREE.Material);
    const red = materials.find((m) => m.name === 'Red') as THREE.MeshStandardMaterial;
    expect(red).toBeInstanceOf(THREE.MeshStandardMaterial);
    expect(red.metalness).toBe(0.5);
    // Bounds: the parent's 3-unit-wide mesh at x = 5 (its key), the child's 4 units beyond.
    const compiled = editor.compiled;
    graph.bind(compiled);
    graph.applyPoses(
      compiled.sample(0, 'linear', new Float64Array(compiled.nodeIds.length * POSE_STRIDE)),
    );
    const box = graph.bounds(parent.id, new THREE.Box3());
    expect(box.min.x).toBeCloseTo(5, 5);
    expect(box.max.x).toBeCloseTo(9, 5);
  });

  test('decoded once per asset, for every node and every graph that draws it', async () => {
    const parse = vi.spyOn(GLTFLoader.prototype, 'parse');
    const editor = new Editor();
    const bytes = await nestedModel();
    await importInto(editor, bytes, 'a.glb');
    await importInto(editor, bytes, 'b.glb');
    const models = new ModelAssets();
    const first = graphWithReady(models);
    const second = graphWithReady(models);
    first.graph.sync(editor.scene);
    second.graph.sync(editor.scene);
    await Promise.all([first.decoded, second.decoded]);
    first.graph.sync(editor.scene);
    second.graph.sync(editor.scene);
    expect(parse).toHaveBeenCalledTimes(1);
    expect(first.graph.pickables.length).toBe(2 * 3);
    parse.mockRestore();
  });

  test('a model whose asset is missing or cannot be decoded stays a placeholder', async () => {
    const editor = new Editor();
    const nodes = await importInto(editor, await nestedModel(), 'nested.glb');
    const parent = nodes.get('Parent')!;
    const scene = structuredClone(editor.scene) as Scene;
    const key = Object.keys(scene.assets!)[0];
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    scene.assets![key] = { ...scene.assets![key], data: btoa('not a glb at all') };
    const { graph, decoded } = graphWithReady(new ModelAssets());
    graph.sync(scene);
    await decoded;
    graph.sync(scene);
    expect(graph.mesh(parent.id)).toBeDefined();
    expect(warn).toHaveBeenCalledOnce();
    warn.mockRestore();
    delete scene.assets;
    graph.sync(scene);
    expect(graph.mesh(parent.id)).toBeDefined();
  });
});
