// What a file must be before we read it as a model: a glTF 2.0 asset, binary
// (.glb) or JSON (.gltf) with every buffer and image inside it, no required
// extension that three.js's GLTFLoader cannot decode by itself, at most
// 100 MB. Each refusal is a GltfImportError with a message that names the
// file and the problem, for the user.

import { glbJsonText, isGlb } from '../../scene/index.ts';

export class GltfImportError extends Error {
  override readonly name = 'GltfImportError';
}

/** Largest model file we take, in bytes. */
export const MAX_MODEL_BYTES = 100 * 1024 * 1024;

/**
 * Required extensions that three.js's GLTFLoader handles without an external
 * decoder (Draco, meshopt, KTX2 / Basis need one we do not ship).
 */
export const SUPPORTED_REQUIRED_EXTENSIONS: ReadonlySet<string> = new Set([
  'KHR_lights_punctual',
  'KHR_materials_unlit',
  'KHR_materials_emissive_strength',
  'KHR_materials_clearcoat',
  'KHR_materials_ior',
  'KHR_materials_specular',
  'KHR_materials_transmission',
  'KHR_materials_volume',
  'KHR_materials_sheen',
  'KHR_materials_iridescence',
  'KHR_materials_anisotropy',
  'KHR_materials_dispersion',
  'KHR_texture_transform',
  'KHR_mesh_quantization',
  'EXT_texture_webp',
  'EXT_texture_avif',
  'EXT_mesh_gpu_instancing',
]);

/** The parts of the glTF JSON the checks read. */
export interface GltfJson {
  asset?: { version?: string };
  buffers?: { uri?: string }[];
  images?: { uri?: string }[];
  extensionsRequired?: string[];
  [key: string]: unknown;
}

export interface CheckedFile {
  readonly binary: boolean;
  readonly json: GltfJson;
}

function megabytes(bytes: number): string {
  return `${(bytes / (1024 * 1024)).toFixed(1)} MB`;
}

/** Reads the JSON of a .glb or .gltf and checks it; throws GltfImportError. */
export function checkGltfFile(bytes: Uint8Array, fileName: string): CheckedFile {
  if (bytes.byteLength > MAX_MODEL_BYTES) {
    throw new GltfImportError(
      `'${fileName}' is ${megabytes(bytes.byteLength)}: models over ${megabytes(MAX_MODEL_BYTES)} are not imported.`,
    );
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const binary = isGlb(bytes);
  const json = binary ? glbJson(view, bytes, fileName) : gltfJson(bytes, fileName);
  const version = json.asset?.version;
  if (typeof version !== 'string' || !version.startsWith('2.')) {
    throw new GltfImportError(
      `'${fileName}' is glTF ${version ?? 'of no stated version'}: only glTF 2.0 can be imported.`,
    );
  }
  const external = [...(json.buffers ?? []), ...(json.images ?? [])]
    .map((entry) => entry.uri)
    .filter((uri): uri is string => typeof uri === 'string' && !uri.startsWith('data:'));
  if (external.length > 0) {
    throw new GltfImportError(
      `'${fileName}' needs ${external.map((uri) => `'${decodeURIComponent(uri)}'`).join(', ')}, ` +
        'which only a .gltf beside its files has: export the model as .glb (or with embedded buffers) and import that.',
    );
  }
  const unsupported = (json.extensionsRequired ?? []).filter(
    (name) => !SUPPORTED_REQUIRED_EXTENSIONS.has(name),
  );
  if (unsupported.length > 0) {
    throw new GltfImportError(
      `'${fileName}' requires ${unsupported.join(', ')}, which this editor cannot decode: ` +
        're-export the model without compression.',
    );
  }
  return { binary, json };
}

function notGltf(fileName: string): GltfImportError {
  return new GltfImportError(
    `'${fileName}' is not a glTF file (neither a binary .glb nor glTF JSON).`,
  );
}

function glbJson(view: DataView, bytes: Uint8Array, fileName: string): GltfJson {
  if (view.byteLength < 20 || view.getUint32(4, true) !== 2) {
    throw new GltfImportError(`'${fileName}' is a binary glTF of a version other than 2.`);
  }
  const text = glbJsonText(bytes);
  if (text === undefined) throw notGltf(fileName);
  return parseJson(text, fileName);
}

function gltfJson(bytes: Uint8Array, fileName: string): GltfJson {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw notGltf(fileName);
  }
  return parseJson(text, fileName);
}

function parseJson(text: string, fileName: string): GltfJson {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    throw notGltf(fileName);
  }
  if (typeof json !== 'object' || json === null || !('asset' in json)) throw notGltf(fileName);
  return json as GltfJson;
}
