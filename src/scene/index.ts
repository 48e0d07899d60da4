// Public face of the scene document (src/scene). Imports src/anim only —
// never three.js or the DOM — so it runs headless in Node.

// --- model, ids, keyframes, evaluation, compile (scene core) ---
export { type CompiledScene, compileScene, LIGHT_STRIDE, POSE_STRIDE } from './eval/compile.ts';
export {
  alignedHandle,
  channelHasHandles,
  fitCurve,
  isValidEasing,
  type KeyHandles,
  keyHandles,
  segmentInterpolation,
} from './eval/curves.ts';
export { evaluateNode, evaluateScene, stateAt } from './eval/evaluate.ts';
export { TrackCache } from './eval/track-cache.ts';
export { buildNodeTracks, type NodeTracks } from './eval/tracks.ts';
export {
  parseScene,
  SceneFormatError,
  type SceneFormatProblem,
  type SceneReadOptions,
  serializeScene,
} from './io/format.ts';
export { importLegacyScene, type LegacyImportOptions } from './io/legacy.ts';
export { exportLegacyScene, type LegacyExport } from './io/legacy-export.ts';
export {
  SCENE_FORMAT,
  SCENE_FORMAT_VERSION,
  SCENE_LIMITS,
  type SceneFileInput,
  SceneFileSchema,
  SceneNodeSchema,
  sceneJsonSchema,
  sceneJsonSchemaText,
} from './io/schema.ts';
export {
  assetBytes,
  base64ToBytes,
  bytesToBase64,
  glbJsonText,
  isGlb,
  type ModelNodeSummary,
  modelNodeSummary,
  sha256Hex,
  usedAssetKeys,
} from './model/assets.ts';
export {
  allowedInterpolations,
  CHANNEL_COMPONENTS,
  interpolationProblem,
  mirrorEasing,
  retimeCurves,
} from './model/curves.ts';
export { searchKeys } from './model/frames.ts';
export { newId, newIds, slugify } from './model/ids.ts';
export {
  hasKey,
  keyAll,
  keyframeList,
  keyNode,
  moveKey,
  moveKeyframe,
  removeKeyframe,
  unkeyNode,
} from './model/keys.ts';
export {
  formatLimit,
  type LimitedValue,
  rangeProblem,
  VALUE_LIMITS,
  type ValueRange,
} from './model/limits.ts';
export {
  completeFrameZeroKey,
  createGroup,
  createLight,
  createMesh,
  createScene,
  defaultLightParams,
  defaultMaterial,
  defaultPrimitive,
  defaultState,
  nodeChannels,
  ROOT_ID,
  type SceneInit,
} from './model/model.ts';
export type {
  DeepReadonly,
  ReadonlyKey,
  ReadonlyNodePose,
  ReadonlyNodeState,
  ReadonlyScene,
  ReadonlySceneNode,
} from './model/readonly.ts';
export {
  addNode,
  cloneNode,
  cloneScene,
  findNode,
  findParent,
  moveNode,
  nodePath,
  removeNode,
  walkNodes,
  walkSubtree,
} from './model/tree.ts';
export * from './model/types.ts';

// --- JSON format, schema, legacy import (scene I/O) ---
