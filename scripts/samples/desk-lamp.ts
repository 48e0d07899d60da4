// The desk lamp model (scenes/models/desk-lamp.glb): a jointed lamp built from
// our primitives, exported with our glTF exporter. Joints are groups at the
// hinge points, so rotating a joint swings everything above it:
//   Desk Lamp → Base (cylinder) → Swivel (Y) → Shoulder (X) → Lower Arm
//             → Elbow (X) → Upper Arm → Head (X) → Shade (cone), Bulb (sphere)
// Units: scene units ≈ metres × 10 (the base is 1.2 wide). The model carries a
// short idle animation of its own (a nod, frames 0–60 at 30 fps) so that
// importing it shows keys too.

import { createScene, ROOT_ID, type Scene } from '../../src/scene/index.ts';
import { group, key, material, mesh } from './build.ts';

export function makeDeskLamp(): Scene {
  const scene = createScene({ name: 'Desk lamp', fps: 30, endFrame: 60, interpolation: 'linear' });
  scene.root.name = 'Desk Lamp';
  const metal = material('#d8dde6', 80, 0.6);
  const dark = material('#2b2f36', 30, 0.2);
  mesh(
    scene,
    ROOT_ID,
    'Base',
    { kind: 'cylinder', radiusTop: 0.55, radiusBottom: 0.6, height: 0.12 },
    dark,
    [0, 0.06, 0],
  );
  const swivel = group(scene, ROOT_ID, 'Swivel', [0, 0.12, 0]);
  const shoulder = group(scene, swivel, 'Shoulder', [0, 0.08, 0]);
  mesh(scene, shoulder, 'Shoulder Hinge', { kind: 'sphere', radius: 0.1 }, dark);
  mesh(
    scene,
    shoulder,
    'Lower Arm',
    { kind: 'cylinder', radiusTop: 0.04, radiusBottom: 0.04, height: 1.6 },
    metal,
    [0, 0.8, 0],
  );
  const elbow = group(scene, shoulder, 'Elbow', [0, 1.6, 0]);
  mesh(scene, elbow, 'Elbow Hinge', { kind: 'sphere', radius: 0.08 }, dark);
  mesh(
    scene,
    elbow,
    'Upper Arm',
    { kind: 'cylinder', radiusTop: 0.035, radiusBottom: 0.035, height: 1.4 },
    metal,
    [0, 0.7, 0],
  );
  const head = group(scene, elbow, 'Head', [0, 1.4, 0]);
  mesh(scene, head, 'Head Hinge', { kind: 'sphere', radius: 0.07 }, dark);
  // The shade opens downward-forward: a cone turned so its apex points back up the arm.
  mesh(
    scene,
    head,
    'Shade',
    { kind: 'cone', radius: 0.35, height: 0.5 },
    material('#e0553a', 50, 0.4),
    [0, 0, 0.2],
    [-120, 0, 0],
  );
  mesh(
    scene,
    head,
    'Bulb',
    { kind: 'sphere', radius: 0.1 },
    material('#fff3c4', 10, 0.1),
    [0, -0.12, 0.34],
  );
  // The rest pose: arm leaning forward, elbow folded back, head looking down.
  key(shoulder, 0, { rotation: [25, 0, 0] });
  key(elbow, 0, { rotation: [-70, 0, 0] });
  key(head, 0, { rotation: [10, 0, 0] });
  // Idle: a nod of the head.
  key(head, 30, { rotation: [35, 0, 0] });
  key(head, 60, { rotation: [10, 0, 0] });
  return scene;
}
