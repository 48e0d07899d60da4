// Public face of the scene document (src/scene). Imports src/anim only —
// never three.js or the DOM — so it runs headless in Node.

// --- model, ids, keyframes, evaluation, compile (scene core) ---
export { type CompiledScene, compileScene, LIGHT_STRIDE, POSE_STRIDE } from './compile.ts';
export { evaluateNode, evaluateScene, stateAt } from './evaluate.ts';
export {
  parseScene,
  SceneFormatError,
  type SceneFormatProblem,
  type SceneReadOptions,
  serializeScene,
} from './format.ts';
export { newId, newIds, slugify } from './ids.ts';
export {
  hasKey,
  keyAll,
  keyframeList,
  keyNode,
  moveKey,
  moveKeyframe,
  removeKeyframe,
  unkeyNode,
} from './keys.ts';
export { importLegacyScene, type LegacyImportOptions } from './legacy.ts';
export { exportLegacyScene, type LegacyExport } from './legacy-export.ts';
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
} from './model.ts';
export {
  SCENE_FORMAT,
  SCENE_FORMAT_VERSION,
  SCENE_LIMITS,
  type SceneFileInput,
  SceneFileSchema,
  SceneNodeSchema,
  sceneJsonSchema,
  sceneJsonSchemaText,
} from './schema.ts';
export { buildNodeTracks, type NodeTracks } from './tracks.ts';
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
} from './tree.ts';
export * from './types.ts';

// --- JSON format, schema, legacy import (scene I/O) ---
