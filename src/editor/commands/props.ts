// Field commands: a mesh's primitive and material, a light's parameters, and
// the scene settings (name, fps, end frame, interpolation, lighting). Each replaces the
// field with a new value object (never edits it in place), and carries a
// merge key so dragging a number field or a colour picker is one undo step.

import type {
  Interpolation,
  Lighting,
  LightParams,
  Material,
  Scene,
  SceneNode,
} from '../../scene/index.ts';
import { SCENE_LIMITS } from '../../scene/index.ts';
import type { Transaction } from './edits.ts';
import { requireNode } from './nodes.ts';
import { refuse } from './refusal.ts';
import type { CommandInfo } from './types.ts';
import {
  checkMaterial,
  isFiniteNumber,
  type PrimitivePatch,
  patchLightParams,
  patchPrimitive,
} from './validate.ts';

/** Highest frame rate accepted; beyond it frames are shorter than any display refresh. */

function sortedFields(patch: object): string {
  return Object.keys(patch).sort().join(',');
}

function sameJson(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** A kind change starts from that kind's defaults (patchPrimitive); same kind: the given fields change. */
export function setPrimitive(tx: Transaction, id: string, patch: PrimitivePatch): CommandInfo {
  const node = requireNode(tx, id);
  if (node.type !== 'mesh') refuse(`${node.name} is not a mesh`);
  const primitive = patchPrimitive(node.primitive, patch);
  if (!sameJson(node.primitive, primitive)) tx.setNodeFields(node, { primitive });
  return { label: `Change ${node.name} shape`, mergeKey: `primitive:${id}` };
}

export function setMaterial(tx: Transaction, id: string, patch: Partial<Material>): CommandInfo {
  const node = requireNode(tx, id);
  if (node.type !== 'mesh') refuse(`${node.name} is not a mesh`);
  checkMaterial(patch);
  const material: Material = { ...node.material, ...definedOnly(patch) };
  if (!sameJson(node.material, material)) tx.setNodeFields(node, { material });
  return { label: `Edit ${node.name} material`, mergeKey: `material:${id}:${sortedFields(patch)}` };
}

export function setLightParams(
  tx: Transaction,
  id: string,
  patch: Partial<LightParams>,
): CommandInfo {
  const node: SceneNode = requireNode(tx, id);
  if (node.type !== 'light') refuse(`${node.name} is not a light`);
  const light = patchLightParams(node.light, definedOnly(patch));
  if (!sameJson(node.light, light)) tx.setNodeFields(node, { light });
  return { label: `Edit ${node.name} light`, mergeKey: `light:${id}:${sortedFields(patch)}` };
}

export function setInterpolation(tx: Transaction, mode: Interpolation): CommandInfo {
  if (mode !== 'linear' && mode !== 'catmull-rom') refuse(`Unknown interpolation '${mode}'`);
  if (mode !== tx.scene.interpolation) tx.setSceneFields({ interpolation: mode });
  return { label: 'Set interpolation' };
}

export function setLighting(tx: Transaction, mode: Lighting): CommandInfo {
  if (mode !== 'classic' && mode !== 'physical') {
    refuse(`Unknown lighting '${String(mode)}': expected 'classic' or 'physical'`);
  }
  if (mode !== (tx.scene.lighting ?? 'physical')) tx.setSceneFields({ lighting: mode });
  return { label: `Set lighting to ${mode === 'classic' ? 'Classic' : 'Physical'}` };
}

export function setFps(tx: Transaction, fps: number): CommandInfo {
  // The file format's limits, so that every scene the editor makes can be saved and read back.
  const { minFps, maxFps } = SCENE_LIMITS;
  if (!(isFiniteNumber(fps) && fps >= minFps && fps <= maxFps)) {
    refuse(`Frame rate must be a number from ${minFps} to ${maxFps}, got ${fps}`);
  }
  if (fps !== tx.scene.fps) tx.setSceneFields({ fps });
  return { label: 'Set frame rate', mergeKey: 'scene:fps' };
}

/** End frame: a whole number >= 1. Keys past it are kept (they come back if the end grows again). */
export function setEndFrame(tx: Transaction, endFrame: number): CommandInfo {
  if (!(Number.isInteger(endFrame) && endFrame >= 1 && endFrame <= SCENE_LIMITS.maxFrame)) {
    refuse(`End frame must be a whole number from 1 to ${SCENE_LIMITS.maxFrame}, got ${endFrame}`);
  }
  if (endFrame !== tx.scene.endFrame) tx.setSceneFields({ endFrame });
  const lastKey = tx.store.keyframes().at(-1) ?? 0;
  const info: CommandInfo = { label: 'Set end frame', mergeKey: 'scene:endFrame' };
  if (lastKey > endFrame) {
    info.warning = `Keyframes after frame ${endFrame} (up to ${lastKey}) are kept but out of the timeline`;
  }
  return info;
}

export function setSceneName(tx: Transaction, name: string): CommandInfo {
  const trimmed = typeof name === 'string' ? name.trim() : '';
  if (trimmed === '') refuse('The scene name cannot be empty');
  if (trimmed !== tx.scene.name) tx.setSceneFields({ name: trimmed } satisfies Partial<Scene>);
  return { label: 'Rename scene', mergeKey: 'scene:name' };
}

/** `patch` without keys whose value is undefined (so they do not erase a field). */
function definedOnly<T extends object>(patch: T): Partial<T> {
  const out: Partial<T> = {};
  for (const [k, v] of Object.entries(patch)) {
    if (v !== undefined) (out as Record<string, unknown>)[k] = v;
  }
  return out;
}
