// A lean reader of what the importer needs from a .glb: the JSON and the
// accessors of the binary chunk, decoded straight into Float64Arrays
// (normalised integers mapped as glTF 2.0 §3.11 says, sparse accessors
// applied). gltf-transform's full Document costs most of a 10 MB import (a
// graph node with events per property); we read only nodes and animations,
// and the viewport draws the meshes from the bytes with three.js.
//
// A .glb whose accessors use a buffer other than its binary chunk is
// refused with UnsupportedLayout: the caller rewrites it with gltf-transform
// (one buffer) and reads that.

import { glbJsonText } from '../../scene/index.ts';

/** The parts of the glTF JSON the importer reads (glTF 2.0 §5). */
export interface GltfFile {
  scene?: number;
  scenes?: { nodes?: number[] }[];
  nodes?: {
    name?: string;
    mesh?: number;
    children?: number[];
    matrix?: number[];
    translation?: number[];
    rotation?: number[];
    scale?: number[];
  }[];
  animations?: {
    name?: string;
    channels?: { sampler?: number; target?: { node?: number; path?: string } }[];
    samplers?: { input?: number; output?: number; interpolation?: string }[];
  }[];
  accessors?: {
    bufferView?: number;
    byteOffset?: number;
    componentType?: number;
    normalized?: boolean;
    count?: number;
    type?: string;
    sparse?: {
      count: number;
      indices: { bufferView: number; byteOffset?: number; componentType: number };
      values: { bufferView: number; byteOffset?: number };
    };
  }[];
  bufferViews?: {
    buffer?: number;
    byteOffset?: number;
    byteLength?: number;
    byteStride?: number;
  }[];
  skins?: unknown[];
}

/** The file needs the full reader (e.g. data in a second buffer). */
export class UnsupportedLayout extends Error {}

/** A broken reference or range: the file is not valid glTF. */
export class MalformedGltf extends Error {}

const COMPONENTS: Record<number, { bytes: number; read: (view: DataView, at: number) => number }> =
  {
    5120: { bytes: 1, read: (v, at) => Math.max(v.getInt8(at) / 127, -1) },
    5121: { bytes: 1, read: (v, at) => v.getUint8(at) / 255 },
    5122: { bytes: 2, read: (v, at) => Math.max(v.getInt16(at, true) / 32767, -1) },
    5123: { bytes: 2, read: (v, at) => v.getUint16(at, true) / 65535 },
    5125: { bytes: 4, read: (v, at) => v.getUint32(at, true) },
    5126: { bytes: 4, read: (v, at) => v.getFloat32(at, true) },
  };
/** Integer components read as they are (indices, or a non-normalised accessor). */
const RAW: Record<number, (view: DataView, at: number) => number> = {
  5120: (v, at) => v.getInt8(at),
  5121: (v, at) => v.getUint8(at),
  5122: (v, at) => v.getInt16(at, true),
  5123: (v, at) => v.getUint16(at, true),
  5125: (v, at) => v.getUint32(at, true),
  5126: (v, at) => v.getFloat32(at, true),
};
const ELEMENT_SIZES: Record<string, number> = {
  SCALAR: 1,
  VEC2: 2,
  VEC3: 3,
  VEC4: 4,
  MAT2: 4,
  MAT3: 9,
  MAT4: 16,
};

const BIN_CHUNK = 0x004e4942; // 'BIN\0'

export class GlbReader {
  readonly json: GltfFile;
  readonly #bin: DataView | null;

  /** `bytes` is a .glb that checkGltfFile accepted. */
  constructor(bytes: Uint8Array) {
    const text = glbJsonText(bytes);
    if (text === undefined) throw new MalformedGltf('no JSON chunk');
    this.json = JSON.parse(text) as GltfFile;
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const binAt = 20 + ((view.getUint32(12, true) + 3) & ~3);
    this.#bin =
      binAt + 8 <= bytes.byteLength && view.getUint32(binAt + 4, true) === BIN_CHUNK
        ? new DataView(bytes.buffer, bytes.byteOffset + binAt + 8, view.getUint32(binAt, true))
        : null;
  }

  /** Accessor `index` as numbers, `size` per element (normalised integers mapped to [−1, 1] / [0, 1]). */
  accessor(index: number): { values: Float64Array; size: number } {
    const accessor = this.json.accessors?.[index];
    const size = ELEMENT_SIZES[accessor?.type ?? ''];
    const component = COMPONENTS[accessor?.componentType ?? 0];
    if (accessor === undefined || size === undefined || component === undefined)
      throw new MalformedGltf(`accessor ${index} is missing or of an unknown type`);
    const count = accessor.count ?? 0;
    const values = new Float64Array(count * size);
    const read = accessor.normalized === true ? component.read : RAW[accessor.componentType!];
    if (accessor.bufferView !== undefined) {
      const elementBytes = component.bytes * size;
      const { view, offset, stride } = this.#view(accessor.bufferView, elementBytes);
      const start = offset + (accessor.byteOffset ?? 0);
      if (count > 0 && start + (count - 1) * stride + elementBytes > view.byteLength)
        throw new MalformedGltf(`accessor ${index} runs past its buffer view`);
      const absolute = view.byteOffset + start;
      if (accessor.componentType === 5126 && stride === elementBytes && absolute % 4 === 0) {
        // Tightly packed, aligned float32 (what animation data nearly always is): one copy.
        values.set(new Float32Array(view.buffer, absolute, count * size));
      } else {
        for (let e = 0, o = 0; e < count; e++) {
          const at = start + e * stride;
          for (let c = 0; c < size; c++) values[o++] = read(view, at + c * component.bytes);
        }
      }
    }
    const sparse = accessor.sparse;
    if (sparse !== undefined) {
      const indexRead = RAW[sparse.indices.componentType];
      const ii = this.#view(sparse.indices.bufferView, 4);
      const vv = this.#view(sparse.values.bufferView, 4);
      const indexBytes = COMPONENTS[sparse.indices.componentType]?.bytes ?? 4;
      for (let s = 0; s < sparse.count; s++) {
        const target = indexRead(
          ii.view,
          ii.offset + (sparse.indices.byteOffset ?? 0) + s * indexBytes,
        );
        if (target >= count)
          throw new MalformedGltf(`accessor ${index}: sparse index out of range`);
        const at = vv.offset + (sparse.values.byteOffset ?? 0) + s * size * component.bytes;
        for (let c = 0; c < size; c++)
          values[target * size + c] = read(vv.view, at + c * component.bytes);
      }
    }
    return { values, size };
  }

  #view(index: number, elementBytes: number): { view: DataView; offset: number; stride: number } {
    const bufferView = this.json.bufferViews?.[index];
    if (bufferView === undefined) throw new MalformedGltf(`buffer view ${index} is missing`);
    if ((bufferView.buffer ?? 0) !== 0 || this.#bin === null) throw new UnsupportedLayout();
    const offset = bufferView.byteOffset ?? 0;
    const length = bufferView.byteLength ?? 0;
    if (offset + length > this.#bin.byteLength)
      throw new MalformedGltf(`buffer view ${index} runs past the binary chunk`);
    const view = new DataView(this.#bin.buffer, this.#bin.byteOffset + offset, length);
    return { view, offset: 0, stride: bufferView.byteStride ?? elementBytes };
  }
}
