// Public face of src/geometry: the document's mesh primitives as three.js
// BufferGeometry (three.js core only, Node-runnable). Used by src/view (the
// viewport draws it) and src/gltf (the exporter writes it), so both show the
// same triangles.
export {
  buildGeometry,
  buildPlaceholderEdges,
  PLACEHOLDER_SIZE,
  primitiveKey,
} from './primitives.ts';
