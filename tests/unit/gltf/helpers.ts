// Shared by the glTF tests: the scenes to export (samples, legacy fixtures and
// the original course's files when present), three.js playback of .glb bytes
// in Node, and world-space comparison against evaluateScene.

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';
import { WebIO } from '@gltf-transform/core';
import { KHRLightsPunctual } from '@gltf-transform/extensions';
import * as THREE from 'three';
import { type GLTF, GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import {
  type GltfSampler,
  KHR_ANIMATION_POINTER,
  KHRAnimationPointer,
} from '../../../src/gltf/index.ts';
import {
  evaluateScene,
  type Interpolation,
  importLegacyScene,
  parseScene,
  type Scene,
  type SceneNode,
} from '../../../src/scene/index.ts';

export const REPO = resolve(__dirname, '../../..');
const CS4621 = resolve(REPO, '../shared/fixtures/cs4621');

export interface NamedScene {
  readonly label: string;
  readonly scene: Scene;
}

/** Every sample in scenes/ (all *.json files there). */
export function sampleScenes(): NamedScene[] {
  const dir = resolve(REPO, 'scenes');
  return readdirSync(dir)
    .filter((file) => file.endsWith('.json') && file !== 'scene.schema.json')
    .sort()
    .map((file) => ({
      label: `scenes/${file}`,
      scene: parseScene(readFileSync(resolve(dir, file), 'utf8')),
    }));
}

function legacyIn(dir: string, label: string): NamedScene[] {
  return readdirSync(dir)
    .filter((file) => file.endsWith('.txt'))
    .sort()
    .map((file) => ({
      label: `${label}/${file}`,
      scene: importLegacyScene(readFileSync(resolve(dir, file), 'utf8'), {
        name: basename(file, '.txt'),
        onWarning: () => {},
      }),
    }));
}

/** The legacy fixtures in tests/fixtures/legacy. */
export function legacyFixtureScenes(): NamedScene[] {
  return legacyIn(resolve(REPO, 'tests/fixtures/legacy'), 'tests/fixtures/legacy');
}

/** The original course's scene and animation files, or [] (with a loud note) when absent. */
export function courseScenes(): NamedScene[] {
  if (!existsSync(CS4621)) {
    console.warn(`SKIPPED: ${CS4621} not found — the CS 4621 legacy files are not exported here.`);
    return [];
  }
  return ['scene', 'animation'].flatMap((sub) => legacyIn(resolve(CS4621, sub), `cs4621/${sub}`));
}

/** Parses .glb bytes with three's GLTFLoader, as a three.js app would. */
export function loadWithThree(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolvePromise, reject) =>
    new GLTFLoader().parse(buffer as ArrayBuffer, '', resolvePromise, reject),
  );
}

/** A three.js player of the file's first animation, clamped at its end (not looping). */
export function playerOf(gltf: GLTF): { root: THREE.Object3D; setTime(timeSec: number): void } {
  const root = gltf.scene;
  const mixer = new THREE.AnimationMixer(root);
  const clip = gltf.animations[0];
  const action = clip === undefined ? undefined : mixer.clipAction(clip);
  action?.setLoop(THREE.LoopOnce, 1);
  if (action) action.clampWhenFinished = true;
  return {
    root,
    setTime(timeSec) {
      // A LoopOnce action pauses itself at its end: restart it for every seek.
      action?.reset().play();
      mixer.setTime(timeSec);
      root.updateMatrixWorld(true);
    },
  };
}

/** Objects of a loaded glTF by the document id the exporter put in `extras.id`. */
export function objectsById(root: THREE.Object3D): Map<string, THREE.Object3D> {
  const byId = new Map<string, THREE.Object3D>();
  root.traverse((object) => {
    const id = object.userData.id;
    if (typeof id === 'string') byId.set(id, object);
  });
  return byId;
}

export interface WorldPose {
  readonly position: THREE.Vector3;
  readonly quaternion: THREE.Quaternion;
  readonly scale: THREE.Vector3;
}

/** Every node's world pose from evaluateScene (double precision), by id. */
export function evaluatedWorldPoses(
  scene: Scene,
  frame: number,
  interpolation: Interpolation,
): Map<string, WorldPose> {
  const poses = evaluateScene(scene, frame, interpolation);
  const out = new Map<string, WorldPose>();
  const visit = (node: SceneNode, parent: THREE.Matrix4) => {
    const pose = poses.get(node.id)!;
    const local = new THREE.Matrix4().compose(
      new THREE.Vector3(...pose.translation),
      new THREE.Quaternion(...pose.quaternion),
      new THREE.Vector3(...pose.scale),
    );
    const world = parent.clone().multiply(local);
    out.set(node.id, decompose(world));
    for (const child of node.children) visit(child, world);
  };
  visit(scene.root, new THREE.Matrix4());
  return out;
}

export function decompose(matrix: THREE.Matrix4): WorldPose {
  const pose = {
    position: new THREE.Vector3(),
    quaternion: new THREE.Quaternion(),
    scale: new THREE.Vector3(),
  };
  matrix.decompose(pose.position, pose.quaternion, pose.scale);
  return pose;
}

/** Differences: position and scale relative to max(1, |expected|); rotation as an angle in radians. */
export interface PoseError {
  position: number;
  rotationRad: number;
  scale: number;
}

export function poseError(actual: WorldPose, expected: WorldPose): PoseError {
  return {
    position:
      actual.position.distanceTo(expected.position) / Math.max(1, expected.position.length()),
    rotationRad: angleBetweenRad(actual.quaternion, expected.quaternion),
    scale: actual.scale.distanceTo(expected.scale) / Math.max(1, expected.scale.length()),
  };
}

/**
 * The rotation angle between two rotations given as (not necessarily unit)
 * quaternions: 2·atan2(|a − b|, |a + b|) on unit, same-hemisphere a and b,
 * accurate for tiny angles (2·acos(a·b) is not: it loses half the digits).
 */
export function angleBetweenRad(a: THREE.Quaternion, b: THREE.Quaternion): number {
  const p = a.clone().normalize();
  const q = b.clone().normalize();
  if (p.dot(q) < 0) q.set(-q.x, -q.y, -q.z, -q.w);
  const diff = Math.hypot(p.x - q.x, p.y - q.y, p.z - q.z, p.w - q.w);
  const sum = Math.hypot(p.x + q.x, p.y + q.y, p.z + q.z, p.w + q.w);
  return 2 * Math.atan2(diff, sum);
}

/** Keeps the largest error seen and where. */
export class WorstError {
  value = 0;
  where = '';
  note(value: number, where: () => string): void {
    if (value > this.value || Number.isNaN(value)) {
      this.value = value;
      this.where = where();
    }
  }
  toString(): string {
    return `${this.value.toExponential(2)} (${this.where || 'no error'})`;
  }
}

/** The JSON chunk of a .glb (header 12 bytes, then chunk length, type 'JSON', data). */
export function glbJson(bytes: Uint8Array) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const length = view.getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
}

/**
 * Worst world-pose error (relative position and scale, rotation in radians)
 * of three.js playing `bytes` against evaluateScene at each of `frames`.
 */
export async function playbackWorst(
  scene: Scene,
  bytes: Uint8Array,
  frames: Iterable<number>,
): Promise<WorstError> {
  const player = playerOf(await loadWithThree(bytes));
  const objects = objectsById(player.root);
  const worst = new WorstError();
  for (const frame of frames) {
    player.setTime(frame / scene.fps);
    for (const [id, pose] of evaluatedWorldPoses(scene, frame, scene.interpolation)) {
      const object = objects.get(id)!;
      const error = poseError(decompose(object.matrixWorld), pose);
      worst.note(Math.max(error.position, error.rotationRad, error.scale), () => `frame ${frame}`);
    }
  }
  return worst;
}

/** The file's KHR_animation_pointer channels as evaluable samplers, by pointer. */
export async function pointerSamplers(bytes: Uint8Array): Promise<Map<string, GltfSampler>> {
  const json = glbJson(bytes);
  const io = new WebIO().registerExtensions([KHRLightsPunctual, KHRAnimationPointer]);
  const document = await io.readBinary(bytes);
  const accessors = document.getRoot().listAccessors();
  const numbers = (index: number) => Float64Array.from(accessors[index].getArray()!);
  const animation = json.animations[0];
  const samplers = new Map<string, GltfSampler>();
  for (const channel of animation.channels) {
    if (channel.target.path !== 'pointer') continue;
    const pointer: string = channel.target.extensions[KHR_ANIMATION_POINTER].pointer;
    const def = animation.samplers[channel.sampler];
    samplers.set(pointer, {
      interpolation: def.interpolation ?? 'LINEAR',
      input: numbers(def.input),
      output: numbers(def.output),
      stride: pointer.endsWith('/color') ? 3 : 1,
      quaternion: false,
    });
  }
  return samplers;
}
