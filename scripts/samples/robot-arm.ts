// robot-arm.json: the scene the editor opens with.

import { createScene, ROOT_ID, type Scene, type Vec3 } from '../../src/scene/index.ts';
import {
  aim,
  applyPoint,
  group,
  key,
  light,
  localMatrix,
  material,
  mesh,
  multiply,
  roundVec,
  srgb,
} from './build.ts';

// Arm geometry (scene units). Joints are groups placed at the pivot, meshes
// hang off them, so rotating a joint swings everything beyond it about the
// right point. Pitch joints rotate about Z (the arm works in its base's XY
// plane), the base yaws about Y, the wrist rolls about its own Y axis.
const SHOULDER_HEIGHT = 0.95;
const UPPER_ARM = 1.6;
const FOREARM = 1.3;
/** Wrist pivot to the grasp point between the fingertips. */
const GRASP = 0.56;
const BALL_RADIUS = 0.15;
const FINGER_OPEN = 0.3;
const FINGER_CLOSED = BALL_RADIUS + 0.04; // finger half-thickness 0.04: touching the ball

interface ArmPose {
  yaw: number;
  shoulder: number;
  elbow: number;
  wristPitch: number;
  wristRoll: number;
}

/**
 * Joint angles (degrees) that put the grasp point at (reach, height) in the
 * arm's plane with the gripper pointing straight down: two-link IK for the
 * wrist, elbow bent "up".
 */
function reachDown(reach: number, height: number): Omit<ArmPose, 'yaw' | 'wristRoll'> {
  const wx = reach;
  const wy = height + GRASP - SHOULDER_HEIGHT;
  const d = Math.hypot(wx, wy);
  const cosElbow = (d * d - UPPER_ARM ** 2 - FOREARM ** 2) / (2 * UPPER_ARM * FOREARM);
  const bend = Math.acos(Math.max(-1, Math.min(1, cosElbow)));
  // Angles from +Y, positive counter-clockwise about Z: a segment at angle θ points (−sin θ, cos θ).
  const toWrist = Math.atan2(-wx, wy);
  const inner = Math.atan2(FOREARM * Math.sin(bend), UPPER_ARM + FOREARM * Math.cos(bend));
  const shoulder = toWrist + inner; // elbow on the far side of the shoulder–wrist line: "elbow up"
  const elbow = -bend;
  const wristPitch = -Math.PI - shoulder - elbow; // total −180°: gripper straight down
  const deg = (r: number) => (r * 180) / Math.PI;
  return { shoulder: deg(shoulder), elbow: deg(elbow), wristPitch: deg(wristPitch) };
}

export function makeRobotArm(): Scene {
  const scene = createScene({ name: 'Robot arm', fps: 30, endFrame: 240, interpolation: 'linear' });
  scene.root.name = 'Root';

  mesh(
    scene,
    ROOT_ID,
    'Ground',
    { kind: 'plane', width: 14, height: 14 },
    material('#5b6470', 8, 0.05),
    [0, -0.01, 0],
  );
  light(scene, 'directional', 'Sun', {
    translation: [5, 8, 5],
    rotation: aim([5, 8, 5], [0, 0, 0]),
    color: srgb('#fff1dc'),
    intensity: 0.9,
  });
  light(scene, 'point', 'Fill', {
    translation: [-5, 3.5, 3],
    color: srgb('#9fb8ff'),
    intensity: 0.3,
  });
  light(scene, 'ambient', 'Sky', { color: srgb('#c8d4ff'), intensity: 0.18 });

  const orange = material('#f28c28', 60, 0.45);
  const graphite = material('#30363f', 30, 0.25);
  const steel = material('#a7b0ba', 90, 0.7);
  const rubber = material('#22262c', 10, 0.1);

  // The arm.
  const base = group(scene, ROOT_ID, 'Base');
  mesh(
    scene,
    base,
    'Base Plate',
    { kind: 'cylinder', radiusTop: 0.85, radiusBottom: 0.95, height: 0.3 },
    graphite,
    [0, 0.15, 0],
  );
  mesh(
    scene,
    base,
    'Turret',
    { kind: 'cylinder', radiusTop: 0.42, radiusBottom: 0.55, height: 0.5 },
    orange,
    [0, 0.55, 0],
  );
  const shoulder = group(scene, base, 'Shoulder', [0, SHOULDER_HEIGHT, 0]);
  mesh(
    scene,
    shoulder,
    'Shoulder Joint',
    { kind: 'cylinder', radiusTop: 0.3, radiusBottom: 0.3, height: 0.62 },
    steel,
    [0, 0, 0],
    [90, 0, 0],
  );
  mesh(
    scene,
    shoulder,
    'Upper Arm',
    { kind: 'box', width: 0.32, height: UPPER_ARM, depth: 0.36 },
    orange,
    [0, UPPER_ARM / 2, 0],
  );
  const elbow = group(scene, shoulder, 'Elbow', [0, UPPER_ARM, 0]);
  mesh(
    scene,
    elbow,
    'Elbow Joint',
    { kind: 'cylinder', radiusTop: 0.24, radiusBottom: 0.24, height: 0.5 },
    steel,
    [0, 0, 0],
    [90, 0, 0],
  );
  mesh(
    scene,
    elbow,
    'Forearm',
    { kind: 'box', width: 0.26, height: FOREARM, depth: 0.28 },
    orange,
    [0, FOREARM / 2, 0],
  );
  const wrist = group(scene, elbow, 'Wrist', [0, FOREARM, 0]);
  mesh(
    scene,
    wrist,
    'Wrist Joint',
    { kind: 'cylinder', radiusTop: 0.17, radiusBottom: 0.17, height: 0.18 },
    steel,
    [0, 0.09, 0],
  );
  mesh(
    scene,
    wrist,
    'Palm',
    { kind: 'box', width: 0.76, height: 0.1, depth: 0.3 },
    graphite,
    [0, 0.23, 0],
  );
  const fingers = [-1, 1].map((side) => {
    const finger = group(scene, wrist, side < 0 ? 'Left Finger' : 'Right Finger', [
      side * FINGER_OPEN,
      0.28,
      0,
    ]);
    mesh(
      scene,
      finger,
      side < 0 ? 'Left Finger Pad' : 'Right Finger Pad',
      { kind: 'box', width: 0.08, height: 0.36, depth: 0.22 },
      rubber,
      [0, 0.18, 0],
    );
    return { finger, side };
  });
  // The ball the arm carries: hidden (scale 0) until the grasp, then shown,
  // while the one on the pedestal is hidden — a swap at the frames where both
  // are at the same spot, since a node cannot change parent mid-animation.
  const carried = mesh(
    scene,
    wrist,
    'Carried Ball',
    { kind: 'sphere', radius: BALL_RADIUS },
    material('#1f9bf0', 120, 0.8),
    [0, GRASP, 0],
  );

  // Poses. A is straight ahead (+X), B is 110° round to the right.
  const reachA = 1.95;
  const reachB = 1.75;
  const pedestalA = 0.55;
  const pedestalB = 0.85;
  const yawB = -110; // B is round to the right, toward the default camera
  const downA = reachDown(reachA, pedestalA + BALL_RADIUS);
  const overA = reachDown(reachA, pedestalA + BALL_RADIUS + 0.5);
  const downB = reachDown(reachB, pedestalB + BALL_RADIUS);
  const overB = reachDown(reachB, pedestalB + BALL_RADIUS + 0.5);
  const home: ArmPose = { yaw: 20, shoulder: 12, elbow: -38, wristPitch: -30, wristRoll: 0 };
  const at = (p: Omit<ArmPose, 'yaw' | 'wristRoll'>, yaw: number, wristRoll: number): ArmPose => ({
    ...p,
    yaw,
    wristRoll,
  });
  /** Arm raised, leaning by `lean`°, the hand tipped the other way and rolled: one beat of a wave. */
  const wave = (lean: number, roll: number): ArmPose => ({
    yaw: 40,
    shoulder: lean,
    elbow: -10,
    wristPitch: -1.4 * lean,
    wristRoll: roll,
  });

  // frame → pose, finger opening (half-distance between fingers)
  const timeline: [number, ArmPose, number][] = [
    [0, home, FINGER_OPEN],
    [30, at(overA, 0, 0), FINGER_OPEN],
    [50, at(downA, 0, 0), FINGER_OPEN],
    [60, at(downA, 0, 0), FINGER_CLOSED],
    [85, at(overA, 0, 45), FINGER_CLOSED],
    [125, at(overB, yawB, 90), FINGER_CLOSED],
    [145, at(downB, yawB, 90), FINGER_CLOSED],
    [155, at(downB, yawB, 90), FINGER_OPEN],
    [170, at(overB, yawB, 90), FINGER_OPEN],
    [190, wave(-20, -50), FINGER_OPEN],
    [202, wave(16, 40), 0.18],
    [214, wave(-20, -50), FINGER_OPEN],
    [240, home, FINGER_OPEN],
  ];
  for (const [frame, pose, opening] of timeline) {
    key(base, frame, { rotation: [0, pose.yaw, 0] });
    key(shoulder, frame, { rotation: [0, 0, pose.shoulder] });
    key(elbow, frame, { rotation: [0, 0, pose.elbow] });
    key(wrist, frame, { rotation: [0, pose.wristRoll, pose.wristPitch] });
    for (const { finger, side } of fingers)
      key(finger, frame, { translation: [side * opening, 0.28, 0] });
  }

  /** World position of the grasp point for a pose (the carried ball's centre). */
  const graspPoint = (pose: ArmPose): Vec3 => {
    let m = localMatrix([0, 0, 0], [0, pose.yaw, 0]);
    m = multiply(m, localMatrix([0, SHOULDER_HEIGHT, 0], [0, 0, pose.shoulder]));
    m = multiply(m, localMatrix([0, UPPER_ARM, 0], [0, 0, pose.elbow]));
    m = multiply(m, localMatrix([0, FOREARM, 0], [0, pose.wristRoll, pose.wristPitch]));
    return roundVec(applyPoint(m, [0, GRASP, 0]));
  };
  const ballA = graspPoint(at(downA, 0, 0));
  const ballB = graspPoint(at(downB, yawB, 90));
  if (process.env.DEBUG_SAMPLES)
    console.log({ downA, overA, downB, overB, ballA, ballB, home: graspPoint(home) });

  const concrete = material('#c9c2b6', 20, 0.1);
  const pedestals: [string, Vec3, number, string][] = [
    ['Pedestal A', ballA, pedestalA, '#e0b341'],
    ['Pedestal B', ballB, pedestalB, '#5cb85c'],
  ];
  for (const [name, ball, height, stripe] of pedestals) {
    const p = group(scene, ROOT_ID, name, [ball[0], 0, ball[2]]);
    mesh(
      scene,
      p,
      `${name} Column`,
      { kind: 'cylinder', radiusTop: 0.26, radiusBottom: 0.32, height: height - 0.06 },
      concrete,
      [0, (height - 0.06) / 2, 0],
    );
    mesh(
      scene,
      p,
      `${name} Top`,
      { kind: 'cylinder', radiusTop: 0.34, radiusBottom: 0.34, height: 0.06 },
      material(stripe, 40, 0.2),
      [0, height - 0.03, 0],
    );
  }
  const ballOnA = mesh(
    scene,
    ROOT_ID,
    'Ball on A',
    { kind: 'sphere', radius: BALL_RADIUS },
    carried.material,
    ballA,
  );
  const ballOnB = mesh(
    scene,
    ROOT_ID,
    'Ball on B',
    { kind: 'sphere', radius: BALL_RADIUS },
    carried.material,
    ballB,
  );
  ballOnA.material = structuredClone(carried.material);
  ballOnB.material = structuredClone(carried.material);
  const shown: Vec3 = [1, 1, 1];
  // Not exactly 0: a singular matrix upsets normal matrices and picking downstream.
  const hidden: Vec3 = [0.001, 0.001, 0.001];
  // Swaps happen while the arm holds still (50–60 at A, 145–155 at B), so the
  // two balls of a swap are at the same spot on both frames.
  key(carried, 0, { scale: hidden });
  key(carried, 59, { scale: hidden });
  key(carried, 60, { scale: shown });
  key(carried, 145, { scale: shown });
  key(carried, 146, { scale: hidden });
  key(ballOnA, 59, { scale: shown });
  key(ballOnA, 60, { scale: hidden });
  key(ballOnA, 239, { scale: hidden });
  key(ballOnA, 240, { scale: shown });
  key(ballOnB, 0, { scale: hidden });
  key(ballOnB, 145, { scale: hidden });
  key(ballOnB, 146, { scale: shown });
  key(ballOnB, 239, { scale: shown });
  key(ballOnB, 240, { scale: hidden });
  return scene;
}
