// The document's primitives and materials as glTF meshes and PBR materials.
//
// Geometry: exactly the triangles (and normals) the viewport draws, from
// src/geometry; a placeholder is its 12-edge wire box as a LINES primitive.
// One glTF mesh per distinct (primitive, material) pair, shared by its nodes.
//
// Materials (our Phong-style parameters → metallic-roughness PBR):
//   baseColorFactor = diffuse colour, alpha = opacity (alphaMode BLEND below 1)
//   metallicFactor  = 0 (a Phong surface is a dielectric)
//   roughnessFactor = √(2 / (shininess + 2)), the usual Blinn-Phong exponent →
//                     GGX roughness match (B. Walter et al. 2007, α² = 2/(n+2))
//   emissiveFactor  = ambient ⊙ scene ambient, the constant term the viewport
//                     adds (src/view/materials.ts), clamped to [0, 1]
//   doubleSided     = planes, as in the viewport
// The specular colour has no core-glTF equivalent and is left out.

import {
  type Accessor,
  type Buffer,
  type Document,
  Primitive as GltfPrimitive,
  type Material,
  type Mesh,
} from '@gltf-transform/core';
import type * as THREE from 'three';
import { buildGeometry, buildPlaceholderEdges, primitiveKey } from '../../geometry/index.ts';
import {
  type Color,
  type DeepReadonly,
  type MeshNode,
  type ReadonlyScene,
  walkNodes,
} from '../../scene/index.ts';

type ReadonlyMesh = DeepReadonly<MeshNode>;

function clamp01(value: number): number {
  return Number.isFinite(value) ? Math.min(1, Math.max(0, value)) : 0;
}

/** Sum of the lights' scene-wide ambient terms, as the viewport lights the scene. */
export function sceneAmbient(scene: ReadonlyScene): Color {
  const sum: Color = [0, 0, 0];
  for (const node of walkNodes(scene)) {
    const a = node.type === 'light' ? node.light.ambient : undefined;
    if (a === undefined) continue;
    for (let c = 0; c < 3; c++) sum[c] += a[c];
  }
  return sum;
}

/** GGX roughness for a Phong / Blinn-Phong exponent. */
export function roughnessFromShininess(shininess: number): number {
  const n = Number.isFinite(shininess) ? Math.max(0, shininess) : 0;
  return Math.sqrt(2 / (n + 2));
}

/** Builds and shares the glTF meshes of one export. */
export class MeshTable {
  readonly #document: Document;
  readonly #buffer: Buffer;
  readonly #ambient: Color;
  readonly #meshes = new Map<string, Mesh>();
  readonly #materials = new Map<string, Material>();
  readonly #geometries = new Map<
    string,
    { position: Accessor; normal?: Accessor; indices?: Accessor }
  >();

  constructor(document: Document, buffer: Buffer, scene: ReadonlyScene) {
    this.#document = document;
    this.#buffer = buffer;
    this.#ambient = sceneAmbient(scene);
  }

  meshFor(node: ReadonlyMesh): Mesh {
    const placeholder = node.primitive.kind === 'placeholder';
    const geometryKey = primitiveKey(node.primitive);
    const material = this.#materialFor(node, placeholder);
    const key = `${geometryKey}|${material.getName()}`;
    let mesh = this.#meshes.get(key);
    if (mesh !== undefined) return mesh;
    const accessors = this.#geometryFor(node, geometryKey, placeholder);
    const primitive = this.#document
      .createPrimitive()
      .setMode(placeholder ? GltfPrimitive.Mode.LINES : GltfPrimitive.Mode.TRIANGLES)
      .setAttribute('POSITION', accessors.position)
      .setMaterial(material);
    if (accessors.normal) primitive.setAttribute('NORMAL', accessors.normal);
    if (accessors.indices) primitive.setIndices(accessors.indices);
    mesh = this.#document.createMesh(node.primitive.kind).addPrimitive(primitive);
    this.#meshes.set(key, mesh);
    return mesh;
  }

  #geometryFor(node: ReadonlyMesh, key: string, placeholder: boolean) {
    let accessors = this.#geometries.get(key);
    if (accessors !== undefined) return accessors;
    const geometry = placeholder ? buildPlaceholderEdges() : buildGeometry(node.primitive);
    accessors = {
      position: this.#accessor(geometry.getAttribute('position') as THREE.BufferAttribute, 'VEC3'),
      normal: placeholder ? undefined : this.#normals(geometry),
      indices:
        geometry.index === null
          ? undefined
          : this.#document
              .createAccessor()
              .setType('SCALAR')
              .setArray(geometry.index.array as Uint16Array | Uint32Array)
              .setBuffer(this.#buffer),
    };
    geometry.dispose();
    this.#geometries.set(key, accessors);
    return accessors;
  }

  #accessor(attribute: THREE.BufferAttribute, type: 'VEC3'): Accessor {
    return this.#document
      .createAccessor()
      .setType(type)
      .setArray(Float32Array.from(attribute.array as Float32Array))
      .setBuffer(this.#buffer);
  }

  /**
   * The geometry's normals, each of unit length as glTF requires. A zero
   * normal (three's computeVertexNormals leaves one where all faces around a
   * vertex are degenerate, e.g. the teapot's lid tip) points away from the
   * origin instead, which is the outward direction at those pole vertices.
   */
  #normals(geometry: THREE.BufferGeometry): Accessor {
    const normal = geometry.getAttribute('normal').array;
    const position = geometry.getAttribute('position').array;
    const out = new Float32Array(normal.length);
    for (let i = 0; i < normal.length; i += 3) {
      let x = normal[i];
      let y = normal[i + 1];
      let z = normal[i + 2];
      if (Math.hypot(x, y, z) < 1e-6) {
        x = position[i];
        y = position[i + 1];
        z = position[i + 2];
        if (Math.hypot(x, y, z) < 1e-6) y = 1;
      }
      const length = Math.hypot(x, y, z);
      out[i] = x / length;
      out[i + 1] = y / length;
      out[i + 2] = z / length;
    }
    return this.#document.createAccessor().setType('VEC3').setArray(out).setBuffer(this.#buffer);
  }

  #materialFor(node: ReadonlyMesh, placeholder: boolean): Material {
    const m = node.material;
    const doubleSided = node.primitive.kind === 'plane';
    const emissive = m.ambient.map((a, c) => clamp01(a * this.#ambient[c])) as Color;
    const base = placeholder ? PLACEHOLDER_COLOR : m.color.map(clamp01);
    const opacity = placeholder ? 1 : clamp01(m.opacity);
    const roughness = roughnessFromShininess(m.shininess);
    const key = `${base.join(',')}|${opacity}|${roughness}|${emissive.join(',')}|${doubleSided}`;
    let material = this.#materials.get(key);
    if (material !== undefined) return material;
    material = this.#document
      .createMaterial(`material ${this.#materials.size + 1}`)
      .setBaseColorFactor([base[0], base[1], base[2], opacity])
      .setMetallicFactor(0)
      .setRoughnessFactor(roughness)
      .setEmissiveFactor(placeholder ? [0, 0, 0] : emissive)
      .setAlphaMode(opacity < 1 ? 'BLEND' : 'OPAQUE')
      .setDoubleSided(doubleSided);
    this.#materials.set(key, material);
    return material;
  }
}

/** The viewport's placeholder wire colour (#8b919e), in linear RGB. */
const PLACEHOLDER_COLOR: Color = [0.2582, 0.2831, 0.3419];
