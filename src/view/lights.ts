// A light node's three.js content: the light itself plus a small unlit icon
// (drawn in the light's colour) with an invisible, larger pick proxy, so that a
// light can be seen and clicked in the viewport.
//
// Conventions (the viewport's; the original modeler only had point lights):
// - point lights sit at the node's origin;
// - directional and spot lights shine along the node's local −Z axis, as in
//   glTF's KHR_lights_punctual and Blender, so rotating the node aims them;
// - no distance attenuation (decay 0), as in the original's fixed-function
//   lighting; `distance` 0 means infinite range.
// - intensities are multiplied by π: three's physically based Lambert term
//   divides by π, the original's (kd · I · N·L) did not.

import * as THREE from 'three';
import type { DeepReadonly, LightParams } from '../scene/index.ts';

const ICON_RADIUS = 0.07;
const PICK_RADIUS = 0.22;
const DIRECTION_LENGTH = 0.8;

/** The key under userData that marks an Object3D as standing for a document node. */
export const NODE_ID = 'nodeId';
/** The key under userData that marks an invisible pick proxy (never outlined or drawn). */
export const PICK_ONLY = 'pickOnly';

/** The parts of a light node's content the viewport updates every frame. */
export interface LightRig {
  readonly root: THREE.Group;
  readonly light: THREE.Light;
  /** Invisible, raycast for picking. */
  readonly pick: THREE.Mesh;
  /** Key of the parameters it was built from (see lightKey). */
  readonly key: string;
  /** Sets colour (linear RGB, may exceed 1) and intensity (the document's units). */
  setColor(r: number, g: number, b: number, intensity: number): void;
  dispose(): void;
}

export function lightKey(params: DeepReadonly<LightParams>): string {
  return `${params.kind}|${params.distance ?? 0}|${params.angleDeg ?? 30}|${params.penumbra ?? 0}`;
}

const sharedPickGeometry = new THREE.SphereGeometry(PICK_RADIUS, 8, 6);
// Never drawn, but raycast: Raycaster ignores `visible` of materials.
const sharedPickMaterial = new THREE.MeshBasicMaterial({ visible: false });
const sharedCoreGeometry = new THREE.SphereGeometry(ICON_RADIUS, 12, 8);

/** Line segments of a circle of `radius` in the XY plane. */
function circlePoints(radius: number, z: number, segments: number, out: number[]): void {
  for (let i = 0; i < segments; i++) {
    const a0 = (i / segments) * Math.PI * 2;
    const a1 = ((i + 1) / segments) * Math.PI * 2;
    out.push(Math.cos(a0) * radius, Math.sin(a0) * radius, z);
    out.push(Math.cos(a1) * radius, Math.sin(a1) * radius, z);
  }
}

function iconLines(params: DeepReadonly<LightParams>): number[] {
  const points: number[] = [];
  switch (params.kind) {
    case 'point': {
      // Three rings around the core: reads as a "bulb" from any side.
      const r = ICON_RADIUS * 2.2;
      circlePoints(r, 0, 24, points);
      for (let i = 0; i < 24; i++) {
        const a0 = (i / 24) * Math.PI * 2;
        const a1 = ((i + 1) / 24) * Math.PI * 2;
        points.push(Math.cos(a0) * r, 0, Math.sin(a0) * r, Math.cos(a1) * r, 0, Math.sin(a1) * r);
        points.push(0, Math.cos(a0) * r, Math.sin(a0) * r, 0, Math.cos(a1) * r, Math.sin(a1) * r);
      }
      break;
    }
    case 'directional': {
      // A disc facing −Z with parallel rays along −Z.
      const r = ICON_RADIUS * 2.2;
      circlePoints(r, 0, 24, points);
      for (let i = 0; i < 4; i++) {
        const a = (i / 4) * Math.PI * 2 + Math.PI / 4;
        points.push(Math.cos(a) * r, Math.sin(a) * r, 0);
        points.push(Math.cos(a) * r, Math.sin(a) * r, -DIRECTION_LENGTH * 0.6);
      }
      points.push(0, 0, 0, 0, 0, -DIRECTION_LENGTH);
      break;
    }
    case 'spot': {
      // The cone's outline: apex at the origin, opening along −Z.
      const angle = THREE.MathUtils.degToRad(Math.min(89, Math.max(1, params.angleDeg ?? 30)));
      const length = DIRECTION_LENGTH * 0.75;
      const r = Math.tan(angle) * length;
      circlePoints(r, -length, 32, points);
      for (let i = 0; i < 4; i++) {
        const a = (i / 4) * Math.PI * 2;
        points.push(0, 0, 0, Math.cos(a) * r, Math.sin(a) * r, -length);
      }
      points.push(0, 0, 0, 0, 0, -DIRECTION_LENGTH);
      break;
    }
    case 'ambient': {
      // A small sun: short rays around the core.
      for (let i = 0; i < 8; i++) {
        const a = (i / 8) * Math.PI * 2;
        const c = Math.cos(a);
        const s = Math.sin(a);
        points.push(c * ICON_RADIUS * 1.6, s * ICON_RADIUS * 1.6, 0);
        points.push(c * ICON_RADIUS * 2.8, s * ICON_RADIUS * 2.8, 0);
      }
      break;
    }
  }
  return points;
}

function buildLight(params: DeepReadonly<LightParams>, root: THREE.Group): THREE.Light {
  const distance = Math.max(0, params.distance ?? 0);
  switch (params.kind) {
    case 'point':
      return new THREE.PointLight(0xffffff, 1, distance, 0);
    case 'directional': {
      const light = new THREE.DirectionalLight(0xffffff, 1);
      // three puts directional and spot lights at (0, 1, 0) by default: here they sit at the node.
      light.position.set(0, 0, 0);
      light.target.position.set(0, 0, -1);
      root.add(light.target);
      return light;
    }
    case 'spot': {
      const angle = THREE.MathUtils.degToRad(Math.min(89.9, Math.max(0.1, params.angleDeg ?? 30)));
      const light = new THREE.SpotLight(0xffffff, 1, distance, angle, params.penumbra ?? 0, 0);
      light.position.set(0, 0, 0);
      light.target.position.set(0, 0, -1);
      root.add(light.target);
      return light;
    }
    case 'ambient':
      return new THREE.AmbientLight(0xffffff, 1);
    default:
      throw new TypeError(`Unknown light kind '${String(params.kind satisfies never as unknown)}'`);
  }
}

/** Builds a light node's content; `nodeId` tags the pick proxy. */
export function buildLightRig(params: DeepReadonly<LightParams>, nodeId: string): LightRig {
  const root = new THREE.Group();
  root.name = 'light-content';
  const light = buildLight(params, root);
  root.add(light);

  const iconMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, toneMapped: false });
  const lineMaterial = new THREE.LineBasicMaterial({
    color: 0xffffff,
    transparent: true,
    opacity: 0.75,
    toneMapped: false,
  });
  const core = new THREE.Mesh(sharedCoreGeometry, iconMaterial);
  const lineGeometry = new THREE.BufferGeometry();
  lineGeometry.setAttribute('position', new THREE.Float32BufferAttribute(iconLines(params), 3));
  const lines = new THREE.LineSegments(lineGeometry, lineMaterial);
  const pick = new THREE.Mesh(sharedPickGeometry, sharedPickMaterial);
  pick.userData[NODE_ID] = nodeId;
  pick.userData[PICK_ONLY] = true;
  root.add(core, lines, pick);

  const shown = new THREE.Color();
  return {
    root,
    light,
    pick,
    key: lightKey(params),
    setColor(r, g, b, intensity) {
      light.color.setRGB(r, g, b);
      light.intensity = Math.max(0, intensity) * Math.PI;
      // The icon shows the hue at full brightness, never black (an "off" light stays visible).
      const peak = Math.max(r, g, b);
      if (peak > 1e-6) shown.setRGB(r / peak, g / peak, b / peak);
      else shown.setRGB(0.35, 0.35, 0.35);
      if (intensity <= 0) shown.multiplyScalar(0.4);
      iconMaterial.color.copy(shown);
      lineMaterial.color.copy(shown);
    },
    dispose() {
      iconMaterial.dispose();
      lineMaterial.dispose();
      lineGeometry.dispose();
      light.dispose();
    },
  };
}
