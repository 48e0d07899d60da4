// Embedded binary files (Scene.assets, format v2): the one base64 codec, the
// content hash that names an asset, and a cheap look into a .glb asset's JSON
// chunk (what its nodes and meshes are) without decoding the binary chunk.
// Every room that touches asset bytes (gltf import / export, view, persist,
// the inspector) goes through these. Node- and browser-runnable (atob / btoa,
// crypto.subtle).

import type { ReadonlyScene } from './readonly.ts';
import type { Asset } from './types.ts';

const BASE64_ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
/** Character codes of the alphabet, by 6-bit value. */
const BASE64_CODES = Uint8Array.from(BASE64_ALPHABET, (c) => c.charCodeAt(0));
const PAD = 61; // '='

/**
 * The bytes as standard, padded base64. A table lookup into a byte buffer
 * decoded as ASCII once: btoa needs a binary string first, which costs
 * several times more (and a 10 MB model is a normal import).
 */
export function bytesToBase64(bytes: Uint8Array): string {
  const out = new Uint8Array(Math.ceil(bytes.length / 3) * 4);
  const whole = bytes.length - (bytes.length % 3);
  let o = 0;
  for (let i = 0; i < whole; i += 3) {
    const n = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out[o++] = BASE64_CODES[n >> 18];
    out[o++] = BASE64_CODES[(n >> 12) & 63];
    out[o++] = BASE64_CODES[(n >> 6) & 63];
    out[o++] = BASE64_CODES[n & 63];
  }
  const rest = bytes.length - whole;
  if (rest > 0) {
    const n = (bytes[whole] << 16) | (rest === 2 ? bytes[whole + 1] << 8 : 0);
    out[o++] = BASE64_CODES[n >> 18];
    out[o++] = BASE64_CODES[(n >> 12) & 63];
    out[o++] = rest === 2 ? BASE64_CODES[(n >> 6) & 63] : PAD;
    out[o++] = PAD;
  }
  return new TextDecoder('latin1').decode(out);
}

/** Decodes standard base64 (throws on other input, as atob does). */
export function base64ToBytes(base64: string): Uint8Array<ArrayBuffer> {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

/** The lower-case hex SHA-256 of the bytes: an asset's key in Scene.assets. */
export async function sha256Hex(bytes: Uint8Array): Promise<string> {
  const digest = new Uint8Array(await crypto.subtle.digest('SHA-256', bytes as BufferSource));
  return Array.from(digest, (b) => b.toString(16).padStart(2, '0')).join('');
}

/** The asset's file bytes. */
export function assetBytes(asset: Pick<Asset, 'data'>): Uint8Array<ArrayBuffer> {
  return base64ToBytes(asset.data);
}

const GLB_MAGIC = 0x46546c67; // 'glTF' little-endian
const GLB_HEADER_BYTES = 20; // 12-byte file header + the first chunk's 8-byte header
const JSON_CHUNK = 0x4e4f534a; // 'JSON'

/**
 * The text of a .glb's JSON chunk, or undefined when `bytes` is not a version-2
 * .glb whose first chunk is JSON (glTF 2.0 §4.4). Reads the header only.
 */
export function glbJsonText(bytes: Uint8Array): string | undefined {
  if (bytes.byteLength < GLB_HEADER_BYTES) return undefined;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== GLB_MAGIC || view.getUint32(4, true) !== 2) return undefined;
  const length = view.getUint32(12, true);
  if (view.getUint32(16, true) !== JSON_CHUNK || GLB_HEADER_BYTES + length > bytes.byteLength)
    return undefined;
  return new TextDecoder().decode(bytes.subarray(GLB_HEADER_BYTES, GLB_HEADER_BYTES + length));
}

/** Whether the bytes start with the .glb magic ('glTF'). */
export function isGlb(bytes: Uint8Array): boolean {
  return (
    bytes.byteLength >= 4 &&
    new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC
  );
}

/** What the inspector says about one glTF node of a model asset. */
export interface ModelNodeSummary {
  /** The node's name in the file ('' when unnamed). */
  name: string;
  /** Triangles of the node's own mesh (all primitives; strips and fans counted as triangles). */
  triangles: number;
}

interface GltfJsonLite {
  nodes?: { name?: string; mesh?: number }[];
  meshes?: {
    primitives?: { mode?: number; indices?: number; attributes?: { POSITION?: number } }[];
  }[];
  accessors?: { count?: number }[];
}

// Parsed JSON chunks by asset object: assets are replaced, never mutated, so identity is a safe key.
const summaries = new WeakMap<object, GltfJsonLite | null>();

/** Triangles a primitive of `mode` (glTF: 4 triangles, 5 strip, 6 fan) with `count` indices draws. */
function trianglesOf(mode: number, count: number): number {
  if (mode === 4) return Math.floor(count / 3);
  if (mode === 5 || mode === 6) return Math.max(0, count - 2);
  return 0;
}

/**
 * Name and triangle count of glTF node `node` of a .glb asset, from its JSON
 * chunk only (base64-decoded up to the chunk's end, parsed once per asset);
 * undefined when the asset or the node is not there.
 */
export function modelNodeSummary(
  asset: Pick<Asset, 'data'>,
  node: number,
): ModelNodeSummary | undefined {
  let json = summaries.get(asset);
  if (json === undefined) {
    json = readJsonChunk(asset.data);
    summaries.set(asset, json);
  }
  const entry = json?.nodes?.[node];
  if (json === null || entry === undefined) return undefined;
  let triangles = 0;
  for (const primitive of json.meshes?.[entry.mesh ?? -1]?.primitives ?? []) {
    const accessor = primitive.indices ?? primitive.attributes?.POSITION;
    const count = accessor === undefined ? 0 : (json.accessors?.[accessor]?.count ?? 0);
    triangles += trianglesOf(primitive.mode ?? 4, count);
  }
  return { name: entry.name ?? '', triangles };
}

function readJsonChunk(base64: string): GltfJsonLite | null {
  try {
    // Decode the header first, then only as far as the JSON chunk reaches (4 chars = 3 bytes).
    const header = base64ToBytes(base64.slice(0, 28));
    if (header.byteLength < GLB_HEADER_BYTES) return null;
    const length = new DataView(header.buffer).getUint32(12, true);
    const chars = Math.ceil((GLB_HEADER_BYTES + length) / 3) * 4;
    const text = glbJsonText(base64ToBytes(base64.slice(0, chars)));
    return text === undefined ? null : (JSON.parse(text) as GltfJsonLite);
  } catch {
    return null;
  }
}

/**
 * The asset keys that some 'model' mesh of the scene draws from. Iterative,
 * visiting each node object once, so a tree that contains itself (which the
 * writer then reports) cannot loop forever.
 */
export function usedAssetKeys(scene: ReadonlyScene): Set<string> {
  const used = new Set<string>();
  const stack = [scene.root];
  const seen = new Set<object>();
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (seen.has(node)) continue;
    seen.add(node);
    if (node.type === 'mesh' && node.primitive.kind === 'model') used.add(node.primitive.asset);
    for (const child of node.children) stack.push(child);
  }
  return used;
}
