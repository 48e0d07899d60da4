// The three.js mirror of the document's node tree.
//
// Every document node is one THREE.Group carrying the node's local transform
// (position / quaternion / scale = T · R · S; three's quaternion is the
// document's, q = qz·qy·qx). Its first child is the node's *content* (a Mesh,
// a placeholder wire box, a light rig, or nothing for groups) with an identity
// matrix that is never recomposed; the node's children's groups follow.
// Keeping content apart from the transform group means a primitive or
// material change swaps one child and leaves the hierarchy alone. A 'model'
// mesh's content is a group of the imported glTF node's own meshes
// (model-assets.ts), each pickable as the scene node; until its asset has
// decoded it is the placeholder box.
//
// sync() reconciles the graph with the document incrementally (O(n), cheap
// string keys; unchanged nodes keep their objects). applyPoses() writes a
// compiled pose buffer into the existing groups: no allocation, no lookups.

import * as THREE from 'three';
import {
  type Color,
  type CompiledScene,
  type DeepReadonly,
  type Lighting,
  type LightNode,
  type MeshNode,
  POSE_STRIDE,
  type ReadonlyScene,
  type ReadonlySceneNode,
  type SceneNode,
} from '../scene/index.ts';
import { buildLightRig, type LightRig, lightKey, NODE_ID, PICK_ONLY } from './lights.ts';
import { MaterialCache } from './materials.ts';
import { type ModelAssets, sharedModelAssets } from './model-assets.ts';
import { GeometryCache } from './primitives.ts';

interface Entry {
  readonly id: string;
  readonly type: SceneNode['type'];
  readonly group: THREE.Group;
  /** Meshes and placeholders: the drawn object. */
  mesh: THREE.Mesh | null;
  /** Placeholders: the wire box drawn instead of the (invisible, pickable) mesh. */
  wire: THREE.LineSegments | null;
  /** 'model' meshes once their asset has decoded: the glTF node's meshes (mesh is null then). */
  model: THREE.Group | null;
  /** Asset key and glTF node `model` draws. */
  modelKey: string;
  light: LightRig | null;
  /** A plane primitive (see bounds' skipPlanes). */
  plane: boolean;
  /** Pass number of the last sync that saw this node. */
  seen: number;
}

/** Drawn for meshes we cannot build: the shell's --text-dim. */
const PLACEHOLDER_COLOR = 0x8b919e;

/** When the scene has no lights, these keep models readable; see SceneGraph.hasSceneLights. */
const FALLBACK_SKY = 0xdfe6f2;
const FALLBACK_GROUND = 0x3a3d44;

export class SceneGraph {
  /** Parent of the root node's group; add it to the rendered scene. */
  readonly root = new THREE.Group();
  /** Objects to raycast (meshes and light pick proxies), each tagged with userData.nodeId. */
  readonly pickables: THREE.Object3D[] = [];

  readonly #entries = new Map<string, Entry>();
  readonly #geometries = new GeometryCache();
  readonly #materials = new MaterialCache();
  readonly #placeholderMaterial = new THREE.LineBasicMaterial({
    color: PLACEHOLDER_COLOR,
    transparent: true,
    opacity: 0.9,
  });
  // Never drawn, but raycast: a placeholder is picked through its solid box.
  readonly #hiddenMaterial = new THREE.MeshBasicMaterial({ visible: false });
  readonly #fallback: THREE.Group;
  #pass = 0;
  #hasSceneLights = false;
  readonly #models: ModelAssets;
  readonly #onModelReady: () => void;
  /** The assets of the scene being synced, and the keys this graph draws from (retained in #models). */
  #sceneAssets: ReadonlyScene['assets'];
  #assetsInUse = new Set<string>();
  #assetsSeen = new Set<string>();

  /** Groups in compiled.nodeIds order (null for an id the graph does not know). */
  #byIndex: (THREE.Group | null)[] = [];
  /** Light rigs in compiled.lightIds order. */
  #lightsByIndex: (LightRig | null)[] = [];
  #compiled: CompiledScene | null = null;

  /** `onModelReady`: an imported model has decoded, sync again to draw it. */
  constructor(
    headlightParent: THREE.Object3D,
    onModelReady: () => void = () => {},
    models: ModelAssets = sharedModelAssets,
  ) {
    this.#models = models;
    this.#onModelReady = onModelReady;
    this.root.name = 'document';
    // A faint sky/ground fill plus a headlight riding on the camera, used only
    // while the document has no lights of its own: the original rendered with
    // the scene's lights only, but a black viewport helps nobody.
    this.#fallback = new THREE.Group();
    this.#fallback.name = 'fallback-lights';
    const hemisphere = new THREE.HemisphereLight(FALLBACK_SKY, FALLBACK_GROUND, 0.45 * Math.PI);
    this.#fallback.add(hemisphere);
    this.root.add(this.#fallback);
    // From above left of and behind the viewer (camera space), so faces facing the camera still shade apart.
    const headlight = new THREE.DirectionalLight(0xffffff, 0.8 * Math.PI);
    headlight.position.set(-1, 1.5, 1);
    headlight.target.position.set(0, 0, -1);
    headlight.name = 'headlight';
    headlight.add(headlight.target);
    headlightParent.add(headlight);
    this.#headlight = headlight;
  }

  readonly #headlight: THREE.DirectionalLight;

  /** Whether the document has light nodes (if not, the fallback lights are on). */
  get hasSceneLights(): boolean {
    return this.#hasSceneLights;
  }

  /** The group standing for node `id`. */
  object(id: string): THREE.Group | undefined {
    return this.#entries.get(id)?.group;
  }

  /** The drawn mesh of node `id` (meshes and placeholders). */
  mesh(id: string): THREE.Mesh | undefined {
    return this.#entries.get(id)?.mesh ?? undefined;
  }

  /** Reconciles the graph with `scene`: adds, removes, reparents and rebuilds changed content. */
  sync(scene: ReadonlyScene): void {
    const pass = ++this.#pass;
    this.#geometries.mark();
    this.#materials.mark();
    const lighting = scene.lighting ?? 'physical';
    const sceneAmbient = this.#sceneAmbient(scene, lighting);
    this.pickables.length = 0;
    this.#sceneAssets = scene.assets;
    this.#assetsSeen = new Set();
    // Iterative pre-order walk: deep chains do not overflow the stack.
    const stack: [ReadonlySceneNode, THREE.Object3D][] = [[scene.root, this.root]];
    while (stack.length > 0) {
      const [node, parent] = stack.pop()!;
      const entry = this.#syncNode(node, sceneAmbient, lighting, pass);
      if (entry.group.parent !== parent) parent.add(entry.group);
      if (entry.mesh !== null) this.pickables.push(entry.mesh);
      if (entry.model !== null) this.pickables.push(...entry.model.children);
      if (entry.light !== null) this.pickables.push(entry.light.pick);
      for (let i = node.children.length - 1; i >= 0; i--) {
        stack.push([node.children[i], entry.group]);
      }
    }
    for (const [id, entry] of this.#entries) {
      if (entry.seen === pass) continue;
      entry.group.removeFromParent();
      this.#clearContent(entry);
      this.#entries.delete(id);
    }
    this.#geometries.sweep();
    this.#materials.sweep();
    this.#retainAssets(this.#assetsSeen);
    this.#fallback.visible = !this.#hasSceneLights;
    this.#headlight.visible = !this.#hasSceneLights;
    this.#compiled = null;
  }

  /**
   * The lights' scene-wide ambient terms combined: their sum (Physical), or
   * per channel the largest (Classic: the original shader took ONE ambient
   * intensity, and all lights of a modeler file carry the same one).
   */
  #sceneAmbient(scene: ReadonlyScene, lighting: Lighting): Color {
    const combine = lighting === 'classic' ? Math.max : (x: number, y: number) => x + y;
    const sum: Color = [0, 0, 0];
    let lights = 0;
    const stack: ReadonlySceneNode[] = [scene.root];
    while (stack.length > 0) {
      const node = stack.pop()!;
      if (node.type === 'light') {
        lights++;
        const a = node.light.ambient;
        if (a !== undefined) {
          sum[0] = combine(sum[0], a[0]);
          sum[1] = combine(sum[1], a[1]);
          sum[2] = combine(sum[2], a[2]);
        }
      }
      for (const child of node.children) stack.push(child);
    }
    this.#hasSceneLights = lights > 0;
    return sum;
  }

  #syncNode(node: ReadonlySceneNode, sceneAmbient: Color, lighting: Lighting, pass: number): Entry {
    let entry = this.#entries.get(node.id);
    if (entry !== undefined && entry.type !== node.type) {
      entry.group.removeFromParent();
      this.#clearContent(entry);
      this.#entries.delete(node.id);
      entry = undefined;
    }
    if (entry === undefined) {
      const group = new THREE.Group();
      group.userData[NODE_ID] = node.id;
      entry = {
        id: node.id,
        type: node.type,
        group,
        mesh: null,
        wire: null,
        model: null,
        modelKey: '',
        light: null,
        plane: false,
        seen: 0,
      };
      this.#entries.set(node.id, entry);
    }
    entry.seen = pass;
    entry.group.name = node.name;
    if (node.type === 'mesh') this.#syncMesh(entry, node, sceneAmbient, lighting);
    else if (node.type === 'light') this.#syncLight(entry, node);
    return entry;
  }

  #syncMesh(
    entry: Entry,
    node: DeepReadonly<MeshNode>,
    sceneAmbient: Color,
    lighting: Lighting,
  ): void {
    if (node.primitive.kind === 'model' && this.#syncModel(entry, node)) return;
    this.#clearModel(entry);
    const placeholder = node.primitive.kind === 'placeholder' || node.primitive.kind === 'model';
    entry.plane = node.primitive.kind === 'plane';
    const geometry = this.#geometries.get(node.primitive);
    const material = placeholder
      ? this.#hiddenMaterial
      : this.#materials.get(node.material, sceneAmbient, entry.plane, lighting);
    let mesh = entry.mesh;
    if (mesh === null) {
      mesh = new THREE.Mesh(geometry, material);
      mesh.matrixAutoUpdate = false;
      mesh.userData[NODE_ID] = node.id;
      entry.mesh = mesh;
      entry.group.add(mesh);
    } else {
      mesh.geometry = geometry;
      mesh.material = material;
    }
    mesh.userData[PICK_ONLY] = placeholder;
    if (placeholder && entry.wire === null) {
      const wire = new THREE.LineSegments(
        this.#geometries.placeholderEdges(),
        this.#placeholderMaterial,
      );
      wire.matrixAutoUpdate = false;
      entry.wire = wire;
      entry.group.add(wire);
    } else if (!placeholder && entry.wire !== null) {
      entry.wire.removeFromParent();
      entry.wire = null;
    }
  }

  /**
   * Draws a 'model' mesh's glTF node once its asset has decoded (its own
   * materials, whatever the lighting: they are lit by the same lights);
   * false while it loads, or when the asset is missing or cannot be drawn.
   */
  #syncModel(entry: Entry, node: DeepReadonly<MeshNode>): boolean {
    if (node.primitive.kind !== 'model') return false;
    const { asset: key, node: gltfNode } = node.primitive;
    const asset = this.#sceneAssets?.[key];
    if (asset === undefined) return false;
    this.#assetsSeen.add(key);
    const modelKey = `${key}#${gltfNode}`;
    if (entry.model !== null && entry.modelKey === modelKey) return true;
    const built = this.#models.instance(key, asset, gltfNode, this.#onModelReady);
    if (built === 'loading' || built === null) return false;
    this.#clearModel(entry);
    entry.mesh?.removeFromParent();
    entry.wire?.removeFromParent();
    entry.mesh = null;
    entry.wire = null;
    entry.plane = false;
    built.matrixAutoUpdate = false;
    for (const part of built.children) part.userData[NODE_ID] = node.id;
    entry.model = built;
    entry.modelKey = modelKey;
    entry.group.add(built);
    return true;
  }

  #clearModel(entry: Entry): void {
    entry.model?.removeFromParent();
    entry.model = null;
    entry.modelKey = '';
  }

  /** Tells the shared model cache which assets this graph now draws from. */
  #retainAssets(keys: Set<string>): void {
    for (const key of keys) if (!this.#assetsInUse.has(key)) this.#models.retain(key);
    for (const key of this.#assetsInUse) if (!keys.has(key)) this.#models.release(key);
    this.#assetsInUse = keys;
  }

  #syncLight(entry: Entry, node: DeepReadonly<LightNode>): void {
    if (entry.light !== null && entry.light.key === lightKey(node.light)) return;
    if (entry.light !== null) {
      entry.light.root.removeFromParent();
      entry.light.dispose();
    }
    const rig = buildLightRig(node.light, node.id);
    rig.root.matrixAutoUpdate = false;
    entry.light = rig;
    entry.group.add(rig.root);
  }

  #clearContent(entry: Entry): void {
    this.#clearModel(entry);
    entry.mesh?.removeFromParent();
    entry.wire?.removeFromParent();
    if (entry.light !== null) {
      entry.light.root.removeFromParent();
      entry.light.dispose();
    }
    entry.mesh = null;
    entry.wire = null;
    entry.light = null;
  }

  /** Re-indexes the graph after a recompile (call after sync(), before applyPoses). */
  bind(compiled: CompiledScene): void {
    if (compiled === this.#compiled) return;
    this.#compiled = compiled;
    this.#byIndex = compiled.nodeIds.map((id) => this.#entries.get(id)?.group ?? null);
    this.#lightsByIndex = compiled.lightIds.map((id) => this.#entries.get(id)?.light ?? null);
  }

  /** Whether bind() has seen `compiled` since the last sync. */
  isBound(compiled: CompiledScene): boolean {
    return this.#compiled === compiled;
  }

  /** Writes a pose buffer (POSE_STRIDE per node, bind()'s order) into the groups. */
  applyPoses(buffer: Float64Array): void {
    const groups = this.#byIndex;
    for (let i = 0, o = 0; i < groups.length; i++, o += POSE_STRIDE) {
      const group = groups[i];
      if (group === null) continue;
      group.position.set(buffer[o], buffer[o + 1], buffer[o + 2]);
      group.quaternion.set(buffer[o + 3], buffer[o + 4], buffer[o + 5], buffer[o + 6]);
      group.scale.set(buffer[o + 7], buffer[o + 8], buffer[o + 9]);
    }
  }

  /** Light ids in bind()'s order, for sampling their colours. */
  get lightIds(): readonly string[] {
    return this.#compiled?.lightIds ?? [];
  }

  /** Sets light `index` (in lightIds order): colour linear RGB, intensity in document units. */
  applyLight(index: number, r: number, g: number, b: number, intensity: number): void {
    this.#lightsByIndex[index]?.setColor(r, g, b, intensity);
  }

  /**
   * The world-space bounds of what node `id` (the whole document when
   * undefined) draws: meshes only, because light icons far away would make
   * "frame all" useless; lights only when the subtree has no mesh. With
   * `skipPlanes`, plane primitives count only when nothing else is there: a
   * 14-unit ground plane under a 3-unit robot is a stage, not the subject.
   * Returns `box` (empty when there is nothing).
   */
  bounds(id: string | undefined, box: THREE.Box3, skipPlanes = false): THREE.Box3 {
    box.makeEmpty();
    const start = id === undefined ? this.root : this.object(id);
    if (start === undefined) return box;
    start.updateWorldMatrix(true, true);
    const planes = new THREE.Box3();
    const lights = new THREE.Box3();
    start.traverse((object) => {
      if (!(object instanceof THREE.Group)) return;
      const entry = this.#entries.get(object.userData[NODE_ID] as string);
      if (entry === undefined || entry.group !== object) return;
      if (entry.mesh !== null) {
        const geometry = entry.mesh.geometry;
        if (geometry.boundingBox === null) geometry.computeBoundingBox();
        scratchBox.copy(geometry.boundingBox!).applyMatrix4(entry.mesh.matrixWorld);
        (skipPlanes && entry.plane ? planes : box).union(scratchBox);
      } else if (entry.model !== null) {
        for (const part of entry.model.children as THREE.Mesh[]) {
          if (part.geometry.boundingBox === null) part.geometry.computeBoundingBox();
          box.union(scratchBox.copy(part.geometry.boundingBox!).applyMatrix4(part.matrixWorld));
        }
      } else if (entry.light !== null) {
        lights.expandByPoint(scratchPoint.setFromMatrixPosition(object.matrixWorld));
      }
    });
    if (box.isEmpty()) box.copy(planes);
    if (box.isEmpty() && !lights.isEmpty()) box.copy(lights).expandByScalar(0.5);
    return box;
  }

  dispose(): void {
    for (const entry of this.#entries.values()) this.#clearContent(entry);
    this.#retainAssets(new Set());
    this.#entries.clear();
    this.#geometries.dispose();
    this.#materials.dispose();
    this.#placeholderMaterial.dispose();
    this.#hiddenMaterial.dispose();
    this.#headlight.removeFromParent();
    this.#headlight.dispose();
    this.root.clear();
  }
}

const scratchBox = new THREE.Box3();
const scratchPoint = new THREE.Vector3();
