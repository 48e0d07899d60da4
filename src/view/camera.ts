// Camera framing and the standard views. The camera always looks at the
// orbit target; a view is the direction from the target to the camera.

import * as THREE from 'three';

export type CameraView = 'perspective' | 'front' | 'back' | 'left' | 'right' | 'top' | 'bottom';

/** Direction from the target towards the camera for each view (Y up, front = +Z). */
const VIEW_DIRECTIONS: Record<CameraView, THREE.Vector3> = {
  // Three-quarter view from the front right, about 28° above the floor.
  perspective: new THREE.Vector3(1, 0.85, 1.35).normalize(),
  front: new THREE.Vector3(0, 0, 1),
  back: new THREE.Vector3(0, 0, -1),
  right: new THREE.Vector3(1, 0, 0),
  left: new THREE.Vector3(-1, 0, 0),
  // Not exactly vertical: OrbitControls keeps the polar angle off the poles anyway.
  top: new THREE.Vector3(0, 1, 1e-4).normalize(),
  bottom: new THREE.Vector3(0, -1, 1e-4).normalize(),
};

export const VIEW_LABELS: Record<CameraView, string> = {
  perspective: 'User Perspective',
  front: 'Front',
  back: 'Back',
  right: 'Right',
  left: 'Left',
  top: 'Top',
  bottom: 'Bottom',
};

export function viewDirection(view: CameraView): THREE.Vector3 {
  return VIEW_DIRECTIONS[view];
}

/** Margin around a framed object: its bounding sphere just fits the smaller screen extent. */
const FRAME_MARGIN = 1.1;
/** Smallest radius framed, so that a point (or an empty scene) gives a sensible view. */
const MIN_RADIUS = 0.25;

const sphere = new THREE.Sphere();
const offset = new THREE.Vector3();

/**
 * Places `camera` so that `box` fills the view, looking along `direction`
 * (target → camera; the current direction when omitted), and moves the
 * orbit `target` to the box centre. An empty box frames a 4-unit region
 * around the origin.
 */
export function frameBox(
  camera: THREE.PerspectiveCamera,
  target: THREE.Vector3,
  box: THREE.Box3,
  direction?: THREE.Vector3,
): void {
  if (box.isEmpty()) sphere.set(new THREE.Vector3(0, 0.5, 0), 2);
  else box.getBoundingSphere(sphere);
  // Framing never writes NaN or Infinity into the camera (that blanks the
  // view and the axis navigator): bounds that overflowed leave it as it was.
  const { x, y, z } = sphere.center;
  if (!(Number.isFinite(sphere.radius) && Number.isFinite(x + y + z))) return;
  const radius = Math.max(sphere.radius, MIN_RADIUS);
  const halfFovY = THREE.MathUtils.degToRad(camera.fov / 2);
  const halfFovX = Math.atan(Math.tan(halfFovY) * camera.aspect);
  const distance = (radius * FRAME_MARGIN) / Math.sin(Math.min(halfFovX, halfFovY));
  if (direction !== undefined) offset.copy(direction);
  else offset.subVectors(camera.position, target);
  if (offset.lengthSq() < 1e-12) offset.copy(VIEW_DIRECTIONS.perspective);
  offset.normalize().multiplyScalar(distance);
  target.copy(sphere.center);
  camera.position.copy(sphere.center).add(offset);
  fitClipPlanes(camera, distance);
  camera.lookAt(target);
}

/**
 * Near / far planes for a camera `distance` from its target: a ratio of 10⁴
 * keeps depth precision where the user looks, whether zoomed to a teapot's
 * spout or out over a whole scene; the far plane never cuts the floor grid.
 */
export function fitClipPlanes(camera: THREE.PerspectiveCamera, distance: number): void {
  const near = Math.max(1e-3, distance * 0.01);
  const far = Math.max(200, distance * 100);
  if (camera.near === near && camera.far === far) return;
  camera.near = near;
  camera.far = far;
  camera.updateProjectionMatrix();
}

/** Moves the camera around `target` to `view`, keeping its distance. */
export function setView(
  camera: THREE.PerspectiveCamera,
  target: THREE.Vector3,
  view: CameraView,
): void {
  const distance = Math.max(camera.position.distanceTo(target), 1e-3);
  camera.position.copy(target).addScaledVector(VIEW_DIRECTIONS[view], distance);
  camera.lookAt(target);
}
