// Phong materials from the document's materials, shared between meshes whose
// materials are identical (same key), disposed when no mesh uses them.
//
// The original modeler's ambient term is material.ambient × the scene-wide
// ambient carried by its lights (LightParams.ambient), a constant colour added
// to the shading. three.js adds `emissive` exactly so (it is not scaled by the
// lights or by 1/π), hence emissive = ambient ⊙ sceneAmbient.
//
// Colours are linear RGB (src/scene/types.ts), which is three's working
// colour space: Color.setRGB takes them as they are.

import * as THREE from 'three';
import type { Color, DeepReadonly, Lighting, Material } from '../scene/index.ts';
import { buildClassicMaterial } from './classic-material.ts';

function clamp01(value: number): number {
  return Number.isFinite(value) ? Math.min(1, Math.max(0, value)) : 0;
}

/** A string that is equal for material inputs that build the same three.js material. */
export function materialKey(
  material: DeepReadonly<Material>,
  sceneAmbient: Color,
  doubleSided: boolean,
): string {
  const c = material.color;
  const s = material.specular;
  const e = emissiveOf(material, sceneAmbient);
  return `${c[0]},${c[1]},${c[2]}|${s[0]},${s[1]},${s[2]}|${material.shininess}|${material.opacity}|${e[0]},${e[1]},${e[2]}|${doubleSided ? 2 : 1}`;
}

function emissiveOf(material: DeepReadonly<Material>, sceneAmbient: Color): Color {
  const a = material.ambient;
  return [a[0] * sceneAmbient[0], a[1] * sceneAmbient[1], a[2] * sceneAmbient[2]];
}

export function buildMaterial(
  material: DeepReadonly<Material>,
  sceneAmbient: Color,
  doubleSided: boolean,
): THREE.MeshPhongMaterial {
  const [r, g, b] = material.color;
  const [sr, sg, sb] = material.specular;
  const [er, eg, eb] = emissiveOf(material, sceneAmbient);
  const opacity = clamp01(material.opacity);
  return new THREE.MeshPhongMaterial({
    color: new THREE.Color().setRGB(r, g, b),
    specular: new THREE.Color().setRGB(sr, sg, sb),
    emissive: new THREE.Color().setRGB(er, eg, eb),
    // three's Phong exponent means the same as the original's; 0 makes pow() undefined on some GPUs.
    shininess: Math.max(1, Number.isFinite(material.shininess) ? material.shininess : 1),
    opacity,
    transparent: opacity < 1,
    // A see-through surface must not hide what is behind it when drawn first.
    depthWrite: opacity >= 1,
    side: doubleSided ? THREE.DoubleSide : THREE.FrontSide,
  });
}

/** Materials by lighting + materialKey; mark() / sweep() as in GeometryCache. */
export class MaterialCache {
  readonly #byKey = new Map<string, THREE.Material>();
  readonly #used = new Set<string>();

  get(
    material: DeepReadonly<Material>,
    sceneAmbient: Color,
    doubleSided: boolean,
  ): THREE.MeshPhongMaterial;
  get(
    material: DeepReadonly<Material>,
    sceneAmbient: Color,
    doubleSided: boolean,
    lighting: Lighting,
  ): THREE.Material;
  get(
    material: DeepReadonly<Material>,
    sceneAmbient: Color,
    doubleSided: boolean,
    lighting: Lighting = 'physical',
  ): THREE.Material {
    const key = `${lighting}|${materialKey(material, sceneAmbient, doubleSided)}`;
    this.#used.add(key);
    let built = this.#byKey.get(key);
    if (built === undefined) {
      built =
        lighting === 'classic'
          ? buildClassicMaterial(material, sceneAmbient, doubleSided)
          : buildMaterial(material, sceneAmbient, doubleSided);
      this.#byKey.set(key, built);
    }
    return built;
  }

  mark(): void {
    this.#used.clear();
  }

  sweep(): void {
    for (const [key, material] of this.#byKey) {
      if (this.#used.has(key)) continue;
      material.dispose();
      this.#byKey.delete(key);
    }
  }

  dispose(): void {
    for (const material of this.#byKey.values()) material.dispose();
    this.#byKey.clear();
  }
}
