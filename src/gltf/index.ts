// Public face of src/gltf: glTF 2.0 interchange.
//
//   const { bytes, notes } = await exportGlb(scene);            // .glb bytes (Node or browser)
//   const { bytes } = await exportGlb(scene, { interpolation: 'linear' });
//
// What is exact and what is not: see the README's "glTF" section and the
// headers of export/document.ts (nodes, lights) and export/curves.ts
// (samplers). Imports src/scene, src/anim and src/geometry (three.js core,
// no DOM), so it runs in Node.
export { KHR_ANIMATION_POINTER, KHRAnimationPointer } from './export/animation-pointer.ts';
export {
  type ChannelKeys,
  type SamplerData,
  type SamplerInterpolation,
  type SegmentMode,
  samplerFor,
} from './export/curves.ts';
export {
  buildGltfDocument,
  exportGlb,
  type GltfExport,
  type GltfExportOptions,
} from './export/document.ts';
export { roughnessFromShininess } from './export/meshes.ts';
export { checkGltfFile, GltfImportError, MAX_MODEL_BYTES } from './import/check.ts';
export {
  type GltfModel,
  type GltfReadOptions,
  type ImportedNodes,
  type ModelNode,
  modelToSceneNodes,
  readGltfModel,
} from './import/model.ts';
export { evaluateSampler, type GltfSampler } from './import/sampler.ts';
