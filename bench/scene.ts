// Whole-scene playback: our compileScene(...).sample() plus applying the poses
// to Object3Ds, against three.js's AnimationMixer.update() on an
// AnimationClip holding the same keys, bound to an identical Object3D tree.
// Both advance by 1/60 s per step and wrap at the last key.

import {
  AnimationClip,
  AnimationMixer,
  type KeyframeTrack,
  Object3D,
  PropertyBinding,
  QuaternionKeyframeTrack,
  VectorKeyframeTrack,
} from 'three';
import { alignQuatHemispheres, eulerToQuat } from '../src/anim/index.ts';
import { type CompiledScene, compileScene, POSE_STRIDE } from '../src/scene/index.ts';
import type { BenchScene } from './data.ts';
import type { Iteration } from './harness.ts';

/**
 * Playback steps (frames at 60 Hz) per benchmark iteration. One: a frame
 * already takes 0.3–1.5 ms, and shorter iterations let the p50 skip those a
 * busy machine preempts.
 */
export const STEPS_PER_ITERATION = 1;
const DT_SEC = 1 / 60;

/** Consumes what the benchmarks write, so that none of it is dead code. */
export const sceneSink = { value: 0 };

/** One Object3D per compiled node except the root, parented as in the document. */
function buildObjects(compiled: CompiledScene): Object3D[] {
  const root = new Object3D();
  root.name = compiled.nodeIds[0];
  const objects: Object3D[] = [root];
  for (let i = 1; i < compiled.nodeIds.length; i++) {
    const object = new Object3D();
    object.name = compiled.nodeIds[i];
    objects[compiled.parentIndices[i]].add(object);
    objects.push(object);
  }
  return objects;
}

/** The document's keys as three.js tracks: times in seconds, rotations as quaternions via our eulerToQuat. */
function clipOf(bench: BenchScene, fps: number): AnimationClip {
  const tracks: KeyframeTrack[] = [];
  const q = new Float64Array(4);
  for (const node of bench.nodes) {
    if (PropertyBinding.sanitizeNodeName(node.id) !== node.id) {
      throw new Error(`node id '${node.id}' is not a valid three.js track node name`);
    }
    const n = node.keys.length;
    const times = new Float64Array(n);
    const position = new Float64Array(n * 3);
    const quaternion = new Float64Array(n * 4);
    const scale = new Float64Array(n * 3);
    node.keys.forEach((key, k) => {
      if (key.translation === undefined || key.rotation === undefined || key.scale === undefined) {
        throw new Error(`node '${node.id}' key ${key.frame} does not carry every channel`);
      }
      times[k] = key.frame / fps;
      position.set(key.translation, k * 3);
      quaternion.set(eulerToQuat(key.rotation, q), k * 4);
      scale.set(key.scale, k * 3);
    });
    alignQuatHemispheres(quaternion); // as our tracks do; three.js also flips per interval
    tracks.push(new VectorKeyframeTrack(`${node.id}.position`, times, position));
    tracks.push(new QuaternionKeyframeTrack(`${node.id}.quaternion`, times, quaternion));
    tracks.push(new VectorKeyframeTrack(`${node.id}.scale`, times, scale));
  }
  return new AnimationClip('bench', -1, tracks);
}

export interface ScenePlayers {
  nodeCount: number;
  trackCount: number;
  /** Our sample + apply to 1000 Object3Ds. */
  oursWithApply: Iteration;
  /** Our sample only (information: what the apply costs). */
  oursSampleOnly: Iteration;
  /** AnimationMixer.update. */
  three: Iteration;
  /** Largest |ours − three.js| over positions, quaternions (up to sign) and scales at one time. */
  maxPoseDiff(timeSec: number): number;
}

export function scenePlayers(bench: BenchScene): ScenePlayers {
  const fps = bench.scene.fps;
  const loopFrame = bench.keyFrames[bench.keyFrames.length - 1];
  const frameStep = DT_SEC * fps;

  const compiled = compileScene(bench.scene);
  const count = compiled.nodeIds.length;
  const buf = new Float64Array(count * POSE_STRIDE);
  const ourObjects = buildObjects(compiled);
  const apply = () => {
    for (let i = 1, o = POSE_STRIDE; i < count; i++, o += POSE_STRIDE) {
      const object = ourObjects[i];
      object.position.set(buf[o], buf[o + 1], buf[o + 2]);
      object.quaternion.set(buf[o + 3], buf[o + 4], buf[o + 5], buf[o + 6]);
      object.scale.set(buf[o + 7], buf[o + 8], buf[o + 9]);
    }
  };

  const threeObjects = buildObjects(compiled);
  const clip = clipOf(bench, fps);
  const mixer = new AnimationMixer(threeObjects[0]);
  mixer.clipAction(clip).play();
  if (Math.abs(clip.duration - loopFrame / fps) > 1e-6) {
    throw new Error(`clip duration ${clip.duration} s, expected ${loopFrame / fps} s`);
  }

  let frame = 0;
  const last = ourObjects[count - 1];
  const lastThree = threeObjects[count - 1];
  return {
    nodeCount: count - 1,
    trackCount: clip.tracks.length,
    oursWithApply: () => {
      for (let s = 0; s < STEPS_PER_ITERATION; s++) {
        frame += frameStep;
        if (frame >= loopFrame) frame -= loopFrame;
        compiled.sample(frame, 'linear', buf);
        apply();
      }
      sceneSink.value += last.position.x + last.quaternion.w;
    },
    oursSampleOnly: () => {
      for (let s = 0; s < STEPS_PER_ITERATION; s++) {
        frame += frameStep;
        if (frame >= loopFrame) frame -= loopFrame;
        compiled.sample(frame, 'linear', buf);
      }
      sceneSink.value += buf[buf.length - 1];
    },
    three: () => {
      for (let s = 0; s < STEPS_PER_ITERATION; s++) mixer.update(DT_SEC);
      sceneSink.value += lastThree.position.x + lastThree.quaternion.w;
    },
    maxPoseDiff(timeSec: number): number {
      mixer.setTime(timeSec);
      compiled.sample(timeSec * fps, 'linear', buf);
      apply();
      let diff = 0;
      for (let i = 1; i < count; i++) {
        const a = ourObjects[i];
        const b = threeObjects[i];
        const qa = a.quaternion;
        const qb = b.quaternion;
        const qSame = Math.max(
          Math.abs(qa.x - qb.x),
          Math.abs(qa.y - qb.y),
          Math.abs(qa.z - qb.z),
          Math.abs(qa.w - qb.w),
        );
        const qFlip = Math.max(
          Math.abs(qa.x + qb.x),
          Math.abs(qa.y + qb.y),
          Math.abs(qa.z + qb.z),
          Math.abs(qa.w + qb.w),
        );
        diff = Math.max(
          diff,
          a.position.distanceTo(b.position),
          a.scale.distanceTo(b.scale),
          Math.min(qSame, qFlip),
        );
      }
      return diff;
    },
  };
}
