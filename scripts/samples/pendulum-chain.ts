// pendulum-chain.json: five links swaying in a travelling wave.

import { createScene, ROOT_ID, type Scene, type SceneNode } from '../../src/scene/index.ts';
import { aim, group, key, light, material, mesh, srgb } from './build.ts';

export function makePendulumChain(): Scene {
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
