// Builds the sample scenes in scenes/*.json with the document's own factories
// and writes them with serializeScene. Re-run after changing a sample:
//   npx tsx scripts/make-samples.ts
//
// Units: scene units ≈ metres, angles in degrees, colours given as sRGB hex
// and stored linear (the document's colour space).

import { writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  addNode,
  createGroup,
  createLight,
  createMesh,
  createScene,
  type LightKind,
  type LightNode,
  type Material,
  type MeshNode,
  type NodeState,
  type Primitive,
  parseScene,
  ROOT_ID,
  type Scene,
  type SceneNode,
  serializeScene,
  type Vec3,
} from '../src/scene/index.ts';

const outDir = resolve(dirname(fileURLToPath(import.meta.url)), '../scenes');

// ------------------------------------------------------------------ helpers

/** sRGB hex ('#f28c28') → linear RGB in [0, 1]. */
function srgb(hex: string): [number, number, number] {
  const n = Number.parseInt(hex.slice(1), 16);
  const channel = (c: number) => {
    const v = c / 255;
    const linear = v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
    return Math.round(linear * 1e4) / 1e4;
  };
  return [channel((n >> 16) & 255), channel((n >> 8) & 255), channel(n & 255)];
}

function material(hex: string, shininess = 40, specular = 0.3): Material {
  return {
    color: srgb(hex),
    ambient: [0, 0, 0],
    specular: [specular, specular, specular],
    shininess,
    opacity: 1,
  };
}

const round = (x: number, digits = 4) => Math.round(x * 10 ** digits) / 10 ** digits || 0;
const roundVec = (v: readonly number[]) => v.map((x) => round(x)) as Vec3;

/** Sets (or merges into) a node's key at `frame`, values rounded to 4 decimals. */
function key(node: SceneNode, frame: number, state: Partial<NodeState>): void {
  const rounded: Partial<NodeState> = {};
  for (const [channel, value] of Object.entries(state)) {
    (rounded as Record<string, unknown>)[channel] =
      typeof value === 'number' ? round(value) : roundVec(value as number[]);
  }
  const existing = node.keys.find((k) => k.frame === frame);
  if (existing) Object.assign(existing, rounded);
  else {
    node.keys.push({ frame, ...rounded });
    node.keys.sort((a, b) => a.frame - b.frame);
  }
}

function group(scene: Scene, parent: SceneNode | string, name: string, at: Vec3 = [0, 0, 0]) {
  const node = createGroup(scene, name);
  node.keys[0].translation = [...at];
  addNode(scene, typeof parent === 'string' ? parent : parent.id, node);
  return node;
}

function mesh(
  scene: Scene,
  parent: SceneNode | string,
  name: string,
  primitive: Primitive,
  mat: Material,
  at: Vec3 = [0, 0, 0],
  rotation: Vec3 = [0, 0, 0],
): MeshNode {
  const node = createMesh(scene, primitive, name);
  node.material = mat;
  node.keys[0].translation = [...at];
  node.keys[0].rotation = [...rotation];
  addNode(scene, typeof parent === 'string' ? parent : parent.id, node);
  return node;
}

function light(
  scene: Scene,
  kind: LightKind,
  name: string,
  state: Partial<NodeState>,
  params: Partial<LightNode['light']> = {},
): LightNode {
  const node = createLight(scene, kind, name);
  Object.assign(node.light, params);
  Object.assign(node.keys[0], state);
  addNode(scene, ROOT_ID, node);
  return node;
}

/** Euler angles [x, y, 0] (degrees) that turn the local −Z axis (where lights shine) toward `to` from `from`. */
function aim(from: Vec3, to: Vec3): Vec3 {
  const d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const len = Math.hypot(d[0], d[1], d[2]);
  const [dx, dy, dz] = d.map((x) => x / len);
  // R = Ry(yaw)·Rx(pitch) maps (0, 0, −1) to (−cos p·sin y, sin p, −cos p·cos y).
  const pitch = Math.asin(dy);
  const yaw = Math.atan2(-dx, -dz);
  return [round((pitch * 180) / Math.PI, 2), round((yaw * 180) / Math.PI, 2), 0];
}

// A tiny 2D rotation helper for the arm's plane, and 4×4 matrices for world
// positions (column vectors, local matrix T·Rz·Ry·Rx, the document convention).
type Mat4 = number[];
const identity = (): Mat4 => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
function multiply(a: Mat4, b: Mat4): Mat4 {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) out[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return out;
}
function localMatrix(t: Vec3, rotationDeg: Vec3): Mat4 {
  const [ax, ay, az] = rotationDeg.map((d) => (d * Math.PI) / 180);
  const rx = [
    1,
    0,
    0,
    0,
    0,
    Math.cos(ax),
    Math.sin(ax),
    0,
    0,
    -Math.sin(ax),
    Math.cos(ax),
    0,
    0,
    0,
    0,
    1,
  ];
  const ry = [
    Math.cos(ay),
    0,
    -Math.sin(ay),
    0,
    0,
    1,
    0,
    0,
    Math.sin(ay),
    0,
    Math.cos(ay),
    0,
    0,
    0,
    0,
    1,
  ];
  const rz = [
    Math.cos(az),
    Math.sin(az),
    0,
    0,
    -Math.sin(az),
    Math.cos(az),
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    0,
    0,
    1,
  ];
  const tm = identity();
  tm[12] = t[0];
  tm[13] = t[1];
  tm[14] = t[2];
  return multiply(tm, multiply(rz, multiply(ry, rx)));
}
const applyPoint = (m: Mat4, p: Vec3): Vec3 => [
  m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
  m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
  m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
];

// ------------------------------------------------------------------ robot arm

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

function makeRobotArm(): Scene {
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

// ------------------------------------------------------------------ pendulum chain

function makePendulumChain(): Scene {
  const scene = createScene({
    name: 'Pendulum chain',
    fps: 30,
    endFrame: 240,
    interpolation: 'catmull-rom',
  });
  mesh(
    scene,
    ROOT_ID,
    'Floor',
    { kind: 'plane', width: 10, height: 10 },
    material('#3d4350', 8, 0.05),
    [0, -0.01, 0],
  );
  light(
    scene,
    'spot',
    'Key Spot',
    {
      translation: [3, 7, 4],
      rotation: aim([3, 7, 4], [0, 2.5, 0]),
      color: srgb('#fff4e0'),
      intensity: 1.1,
    },
    { angleDeg: 35, penumbra: 0.4 },
  );
  light(scene, 'point', 'Rim', {
    translation: [-4, 4, -3],
    color: srgb('#8fb4ff'),
    intensity: 0.35,
  });
  light(scene, 'ambient', 'Ambient', { color: [1, 1, 1], intensity: 0.15 });

  mesh(
    scene,
    ROOT_ID,
    'Gantry Beam',
    { kind: 'box', width: 0.3, height: 0.16, depth: 3 },
    material('#30363f', 30, 0.3),
    [0, 5.6, 0],
  );
  // The beam runs along Z, so the chain swings (in the XY plane) between the posts, not into them.
  for (const z of [-1.4, 1.4]) {
    mesh(
      scene,
      ROOT_ID,
      z < 0 ? 'Back Post' : 'Front Post',
      { kind: 'cylinder', radiusTop: 0.07, radiusBottom: 0.09, height: 5.6 },
      material('#30363f', 30, 0.3),
      [0, 2.8, z],
    );
  }

  const LINKS = 5;
  const LINK = 0.95;
  const colours = ['#ffb703', '#fb8500', '#e85d04', '#d00000', '#9d0208'];
  // Joint 1 hangs from the beam; each further joint sits at the end of the previous link.
  const joints: SceneNode[] = [];
  let parent: SceneNode | string = ROOT_ID;
  for (let i = 0; i < LINKS; i++) {
    const joint: SceneNode = group(
      scene,
      parent,
      `Joint ${i + 1}`,
      i === 0 ? [0, 5.52, 0] : [0, -LINK, 0],
    );
    mesh(
      scene,
      joint,
      `Link ${i + 1}`,
      { kind: 'cylinder', radiusTop: 0.05, radiusBottom: 0.05, height: LINK - 0.16 },
      material('#b8c0cc', 80, 0.6),
      [0, -LINK / 2, 0],
    );
    mesh(
      scene,
      joint,
      `Knuckle ${i + 1}`,
      { kind: 'sphere', radius: 0.09 },
      material(colours[i], 60, 0.4),
    );
    joints.push(joint);
    parent = joint;
  }
  mesh(scene, parent, 'Bob', { kind: 'sphere', radius: 0.28 }, material('#2a9df4', 110, 0.8), [
    0,
    -LINK - 0.2,
    0,
  ]);

  // A travelling wave down the chain: each joint swings about Z with a phase
  // lag and growing amplitude, plus a smaller out-of-plane swing about X at a
  // different period, so the bob traces a slow figure-of-eight. Keys every 10
  // frames; Catmull-Rom makes the curve smooth between them.
  const PERIOD = 80; // frames; 3 full swings in 240
  for (let f = 0; f <= 240; f += 10) {
    const phase = (2 * Math.PI * f) / PERIOD;
    joints.forEach((joint, i) => {
      const swing = (i === 0 ? 22 : 6 + 2 * i) * Math.sin(phase - 0.55 * i);
      const sway = (i === 0 ? 8 : 3) * Math.sin((phase * 2) / 3 - 0.4 * i);
      key(joint, f, { rotation: [sway, 0, swing] });
    });
  }
  return scene;
}

// ------------------------------------------------------------------ light show

function makeLightShow(): Scene {
  const scene = createScene({
    name: 'Light show',
    fps: 30,
    endFrame: 240,
    interpolation: 'catmull-rom',
  });
  mesh(
    scene,
    ROOT_ID,
    'Stage',
    { kind: 'cylinder', radiusTop: 4, radiusBottom: 4.2, height: 0.3 },
    material('#2b2d33', 60, 0.4),
    [0, 0.15, 0],
  );
  mesh(
    scene,
    ROOT_ID,
    'Backdrop',
    { kind: 'box', width: 10, height: 5, depth: 0.2 },
    material('#1c1e24', 10, 0.05),
    [0, 2.5, -4.5],
  );
  const white = material('#e8e8e8', 100, 0.8);
  const props = group(scene, ROOT_ID, 'Props', [0, 0.3, 0]);
  mesh(scene, props, 'Teapot', { kind: 'teapot', size: 0.8 }, white, [0, 0.41, 0]);
  mesh(
    scene,
    props,
    'Left Sphere',
    { kind: 'sphere', radius: 0.5 },
    material('#d8d8d8', 120, 0.9),
    [-2, 0.5, 0.6],
  );
  mesh(
    scene,
    props,
    'Right Torus',
    { kind: 'torus', radius: 0.5, tube: 0.18 },
    material('#cfcfcf', 120, 0.9),
    [2, 0.68, 0.6],
    [0, -30, 0],
  );
  mesh(
    scene,
    props,
    'Back Cone',
    { kind: 'cone', radius: 0.45, height: 1.4 },
    material('#bdbdbd', 60, 0.5),
    [0, 0.7, -2],
  );

  const palette = ['#ff2d55', '#ffcc00', '#34c759', '#00c7ff', '#5856d6', '#ff2d55'].map(srgb);
  // Three spots on a truss, sweeping and cycling colours out of phase.
  const spots = [-3, 0, 3].map((x, i) => {
    const pos: Vec3 = [x, 6, 3];
    const spot = light(
      scene,
      'spot',
      `Spot ${i + 1}`,
      { translation: pos, rotation: aim(pos, [x * 0.3, 0.3, 0]), color: palette[i], intensity: 2 },
      { angleDeg: 22, penumbra: 0.35 },
    );
    return { spot, pos, x, i };
  });
  for (let f = 0; f <= 240; f += 20) {
    const step = f / 20;
    for (const { spot, pos, x, i } of spots) {
      const sweep = Math.sin((2 * Math.PI * (f + 40 * i)) / 120);
      const target: Vec3 = [x * 0.3 + 1.6 * sweep, 0.3, 0.8 * Math.cos((2 * Math.PI * f) / 120)];
      const colour = palette[(step + i) % (palette.length - 1)];
      const pulse = 1.2 + 1.3 * (0.5 + 0.5 * Math.sin((2 * Math.PI * (f + 30 * i)) / 60));
      key(spot, f, { rotation: aim(pos, target), color: colour, intensity: pulse });
    }
  }
  // A warm point light orbiting the teapot, breathing in intensity.
  const orbit = light(
    scene,
    'point',
    'Orbiting Light',
    { translation: [2.5, 1.5, 0], color: srgb('#ff9f43'), intensity: 0.8 },
    { distance: 0 },
  );
  for (let f = 0; f <= 240; f += 15) {
    const a = (2 * Math.PI * f) / 120;
    key(orbit, f, {
      translation: [2.5 * Math.cos(a), 1.5 + 0.4 * Math.sin(2 * a), 2.5 * Math.sin(a)],
      intensity: 0.5 + 0.6 * (0.5 + 0.5 * Math.cos(2 * a)),
    });
  }
  // A cool directional wash that fades out and back, shifting from blue to violet.
  const wash = light(scene, 'directional', 'Wash', {
    translation: [0, 6, 6],
    rotation: aim([0, 6, 6], [0, 0, 0]),
    color: srgb('#3a7bff'),
    intensity: 0.5,
  });
  key(wash, 80, { color: srgb('#7a3aff'), intensity: 0.05 });
  key(wash, 160, { color: srgb('#3a7bff'), intensity: 0.5 });
  key(wash, 240, { color: srgb('#3a7bff'), intensity: 0.5 });
  light(scene, 'ambient', 'House Lights', { color: [1, 1, 1], intensity: 0.06 });
  // The props turn slowly on the stage.
  // Quarter turns per key: rotations interpolate the short way, so no step may reach 180°.
  for (let f = 0; f <= 240; f += 60) key(props, f, { rotation: [0, (f / 60) * 90, 0] });
  return scene;
}

// ------------------------------------------------------------------ write

const samples: [string, Scene][] = [
  ['robot-arm.json', makeRobotArm()],
  ['pendulum-chain.json', makePendulumChain()],
  ['light-show.json', makeLightShow()],
];
for (const [file, scene] of samples) {
  const text = serializeScene(scene);
  const warnings: string[] = [];
  parseScene(text, { onWarning: (w) => warnings.push(w) }); // throws if the sample is invalid
  if (warnings.length > 0) throw new Error(`${file}: ${warnings.join('; ')}`);
  writeFileSync(resolve(outDir, file), text);
  console.log(`wrote scenes/${file}`);
}
