// The "Classic" look (scene.lighting = 'classic'): the CS 4621 (2013)
// modeler's per-pixel Blinn-Phong, evaluated exactly as its shader did
// (scenes/README.md, "Lighting"):
//
//   colour = ka·A + Σᵢ Iᵢ·(kd·max(0, N·Lᵢ) + ks·max(0, N·Hᵢ)^shininess)
//
// in eye space, with a light's terms added only where N·Lᵢ ≥ 0 (the original
// shader's test), no distance fall-off, and the sum written to the screen as
// it is: no sRGB encoding, no tone mapping (the original's colours were
// display values). ka, kd, ks are the document's material colours as given;
// A is the lights' ambient term (LightParams.ambient, per channel the largest:
// see SceneGraph) plus ambient lights.
//
// The lights are three's own (lights.ts builds them, the renderer uploads
// their view-space positions / directions), so one set of lights serves both
// looks. lights.ts multiplies every intensity by π for three's physically
// based Lambert term; the formula above has no 1/π, so the shader divides by π.

import * as THREE from 'three';
import type { Color, DeepReadonly, Material } from '../scene/index.ts';

const vertexShader = /* glsl */ `
varying vec3 vNormal;
varying vec3 vViewPosition;

void main() {
  vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
  vViewPosition = -mvPosition.xyz;
  vNormal = normalMatrix * normal;
  gl_Position = projectionMatrix * mvPosition;
}
`;

const fragmentShader = /* glsl */ `
#include <common>
#include <lights_pars_begin>

uniform vec3 kAmbient;
uniform vec3 kDiffuse;
uniform vec3 kSpecular;
uniform float shininess;
uniform vec3 sceneAmbient;
uniform float opacity;

varying vec3 vNormal;
varying vec3 vViewPosition;

// One light's diffuse + specular term for unit vectors N (normal), L (to the light), V (to the eye).
vec3 blinnPhong(vec3 N, vec3 L, vec3 V, vec3 intensity) {
  float dotNL = dot(N, L);
  if (dotNL < 0.0) return vec3(0.0);
  vec3 H = normalize(L + V);
  float dotNH = max(dot(N, H), 0.0);
  float highlight = dotNH > 0.0 ? pow(dotNH, shininess) : 0.0;
  return intensity * (kDiffuse * min(dotNL, 1.0) + kSpecular * highlight);
}

void main() {
  vec3 N = normalize(vNormal) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(vViewPosition);
  vec3 colour = kAmbient * (sceneAmbient + ambientLightColor / PI);
  #if NUM_POINT_LIGHTS > 0
  for (int i = 0; i < NUM_POINT_LIGHTS; i++) {
    vec3 L = normalize(pointLights[i].position + vViewPosition);
    colour += blinnPhong(N, L, V, pointLights[i].color / PI);
  }
  #endif
  #if NUM_DIR_LIGHTS > 0
  for (int i = 0; i < NUM_DIR_LIGHTS; i++) {
    colour += blinnPhong(N, directionalLights[i].direction, V, directionalLights[i].color / PI);
  }
  #endif
  #if NUM_SPOT_LIGHTS > 0
  for (int i = 0; i < NUM_SPOT_LIGHTS; i++) {
    vec3 L = normalize(spotLights[i].position + vViewPosition);
    float cone = getSpotAttenuation(spotLights[i].coneCos, spotLights[i].penumbraCos, dot(L, spotLights[i].direction));
    colour += blinnPhong(N, L, V, spotLights[i].color * (cone / PI));
  }
  #endif
  gl_FragColor = vec4(colour, opacity);
}
`;

function finite(value: number, fallback: number): number {
  return Number.isFinite(value) ? value : fallback;
}

/** A Classic (2013 Blinn-Phong) material; `sceneAmbient` is the lights' summed ambient term (A). */
export function buildClassicMaterial(
  material: DeepReadonly<Material>,
  sceneAmbient: Color,
  doubleSided: boolean,
): THREE.ShaderMaterial {
  const opacity = Math.min(1, Math.max(0, finite(material.opacity, 1)));
  // Plain vectors, not THREE.Color: the numbers reach the shader exactly as the document holds them.
  const vec = (c: Readonly<Color>) => new THREE.Vector3(c[0], c[1], c[2]);
  return new THREE.ShaderMaterial({
    name: 'classic-blinn-phong',
    lights: true,
    uniforms: THREE.UniformsUtils.merge([
      THREE.UniformsLib.lights,
      {
        kAmbient: { value: vec(material.ambient) },
        kDiffuse: { value: vec(material.color) },
        kSpecular: { value: vec(material.specular) },
        shininess: { value: Math.max(0, finite(material.shininess, 1)) },
        sceneAmbient: { value: vec(sceneAmbient) },
        opacity: { value: opacity },
      },
    ]),
    vertexShader,
    fragmentShader,
    transparent: opacity < 1,
    depthWrite: opacity >= 1,
    side: doubleSided ? THREE.DoubleSide : THREE.FrontSide,
  });
}
