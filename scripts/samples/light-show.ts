// light-show.json: coloured lights changing over a small stage.

import { createScene, ROOT_ID, type Scene, type Vec3 } from '../../src/scene/index.ts';
import { aim, group, key, light, material, mesh, srgb } from './build.ts';

export function makeLightShow(): Scene {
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
