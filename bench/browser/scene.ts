// The scene the browser benchmark opens: built with the scene API in Node,
// serialised with serializeScene and handed to the editor's file input.
//
// 100 groups under the root, 9 meshes each (the first three directly under
// the group, each later one under the mesh three before it, so up to 5
// levels deep): 1000 nodes below the root, as in the Node bench's whole-scene
// case. Every node is keyed KEYS_PER_NODE times on translation, rotation and
// scale (random walks), every KEY_SPACING frames, but the nodes' key grids
// are staggered by (node index mod KEY_SPACING) frames, so the scene has
// KEYS_PER_NODE × KEY_SPACING distinct keyframes, one on every frame: 1000
// options in the keyframe list and 1000 summary diamonds, while each track
// still has 100 keys (101 where frame 0 is not on the node's grid).
//
// Values are rounded to 3 decimals (what a user types or a gizmo snaps to);
// full float64 random digits would double the file without changing the
// work the editor does per frame.

import {
  addNode,
  createGroup,
  createMesh,
  createScene,
  keyNode,
  ROOT_ID,
  type Scene,
  type SceneNode,
  serializeScene,
  type Vec3,
} from '../../src/scene/index.ts';

export const GROUPS = 100;
export const MESHES_PER_GROUP = 9;
export const NODE_COUNT = GROUPS * (1 + MESHES_PER_GROUP);
export const KEYS_PER_NODE = 100;
/** Frames between two keys of one node; also the number of stagger offsets. */
export const KEY_SPACING = 10;
export const FPS = 30;

export interface BenchSceneOptions {
  /** Keys per node (each keys all three channels); default KEYS_PER_NODE. */
  keysPerNode?: number;
  name?: string;
  seed?: number;
}

/** mulberry32, uniform in [0, 1): reproducible data, nothing more. */
function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const round3 = (v: number): number => Math.round(v * 1000) / 1000;

/** The benchmark scene (see the header): keysPerNode × KEY_SPACING keyframes, the same for the same seed. */
export function benchScene(options: BenchSceneOptions = {}): Scene {
  const keysPerNode = options.keysPerNode ?? KEYS_PER_NODE;
  const random = seededRandom(options.seed ?? 4621);
  const scene = createScene({
    name: options.name ?? 'Browser bench',
    fps: FPS,
    endFrame: keysPerNode * KEY_SPACING,
    interpolation: 'linear',
  });
  let index = 0;
  /** Keys `node` along a random walk around `home` (groups on a 10 × 10 grid, 4 units apart). */
  const keyWalk = (node: SceneNode, home: Vec3, step: number) => {
    const offset = index++ % KEY_SPACING;
    const t: Vec3 = [...home];
    const r: Vec3 = [0, 0, 0];
    for (let k = 0; k < keysPerNode; k++) {
      for (let c = 0; c < 3; c++) {
        t[c] += step * (2 * random() - 1);
        r[c] += 40 * random() - 20;
      }
      const s = 0.6 + 0.4 * random();
      // Frame 0 always has a key (createGroup / createMesh made it); the
      // staggered grid starts at `offset` and overwrites it when offset is 0.
      keyNode(node, offset + k * KEY_SPACING, {
        translation: t.map(round3) as Vec3,
        rotation: r.map(round3) as Vec3,
        scale: [round3(s), round3(s), round3(s)],
      });
    }
  };
  for (let g = 0; g < GROUPS; g++) {
    const group = createGroup(scene, `Group ${g}`);
    addNode(scene, ROOT_ID, group);
    keyWalk(group, [(g % 10) * 4 - 18, 0, Math.floor(g / 10) * 4 - 18], 0.3);
    const meshes: SceneNode[] = [];
    for (let m = 0; m < MESHES_PER_GROUP; m++) {
      const mesh = createMesh(scene, m % 2 === 0 ? 'box' : 'sphere', `Mesh ${g}.${m}`);
      addNode(scene, m < 3 ? group.id : meshes[m - 3].id, mesh);
      keyWalk(mesh, [m < 3 ? m - 1 : 0, 1, 0], 0.1);
      meshes.push(mesh);
    }
  }
  return scene;
}

/** The scene as the JSON text a user would open. */
export function benchSceneText(options?: BenchSceneOptions): string {
  return serializeScene(benchScene(options));
}
