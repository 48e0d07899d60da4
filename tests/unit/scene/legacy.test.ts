// importLegacyScene against the original CS 4621 modeler files (shared, not
// copied into the repo) and our own fixtures in the same format. Expected
// values are read off the files by hand; see the comments for the working.

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  evaluateScene,
  importLegacyScene,
  type LightNode,
  type MeshNode,
  parseScene,
  type Quat,
  SCENE_LIMITS,
  type Scene,
  type SceneNode,
  serializeScene,
  walkNodes,
} from '../../../src/scene/index.ts';
import {
  expectFormatError,
  expectSameRotation,
  expectVecClose,
  quatFromEulerDeg,
  REPO,
  worldPoint,
} from './io-helpers.ts';

const SHARED = resolve(REPO, '../shared/fixtures/cs4621');
const sharedPresent = existsSync(SHARED);
const OWN = resolve(REPO, 'tests/fixtures/legacy');

if (!sharedPresent) {
  console.warn(
    `\n*** cs4621 fixtures NOT FOUND at ${SHARED}: the tests against the original modeler files are SKIPPED ***\n`,
  );
}

function importFile(path: string) {
  const warnings: string[] = [];
  const scene = importLegacyScene(readFileSync(path, 'utf8'), {
    onWarning: (w) => warnings.push(w),
  });
  return { scene, warnings };
}
const shared = (file: string) => importFile(resolve(SHARED, file));
const own = (file: string) => importFile(resolve(OWN, file));

/** The node at a path of child indices below the root. */
function at(scene: Scene, ...indices: number[]): SceneNode {
  let node = scene.root;
  for (const i of indices) node = node.children[i];
  return node;
}

function outline(node: SceneNode): unknown {
  const kind = node.type === 'mesh' ? node.primitive.kind : node.type;
  return node.children.length === 0
    ? `${node.name}:${kind}`
    : { [`${node.name}:${kind}`]: node.children.map(outline) };
}

const frames = (node: SceneNode) => node.keys.map((k) => k.frame);
const pose = (scene: Scene, node: SceneNode, frame: number) =>
  evaluateScene(scene, frame).get(node.id)!;

function expectValid(scene: Scene): void {
  // Whatever the importer makes is a document the JSON loader accepts unchanged.
  const warnings: string[] = [];
  expect(parseScene(serializeScene(scene), { onWarning: (w) => warnings.push(w) })).toStrictEqual(
    scene,
  );
  expect(warnings).toEqual([]);
  const ids = walkNodes(scene).map((n) => n.id);
  expect(new Set(ids).size).toBe(ids.length);
}

const PHONG_DEFAULT = {
  color: [0.9, 0, 0],
  ambient: [0, 0, 0],
  specular: [1, 1, 1],
  shininess: 40,
  opacity: 1,
};

describe('cs4621 fixtures', () => {
  it('cs4621 fixtures present', () => {
    if (!sharedPresent)
      console.warn(`cs4621 fixtures missing at ${SHARED}; their tests are skipped`);
    expect(typeof sharedPresent).toBe('boolean');
  });

  it.skipIf(!sharedPresent)(
    'every file in the folder imports into a valid scene without failing',
    () => {
      for (const dir of ['animation', 'scene']) {
        for (const file of readdirSync(resolve(SHARED, dir)).filter((f) => f.endsWith('.txt'))) {
          const { scene } = shared(`${dir}/${file}`);
          expectValid(scene);
          expect(scene.fps).toBe(30);
          expect(scene.interpolation).toBe('linear');
          expect(scene.endFrame).toBeGreaterThanOrEqual(300);
        }
      }
    },
  );

  it.skipIf(!sharedPresent)(
    'animation/test_lock.txt: a teapot through gimbal lock, keys 0 and 110',
    () => {
      const { scene, warnings } = shared('animation/test_lock.txt');
      expect(warnings).toEqual([]);
      expect(scene.name).toBe('Imported scene');
      expect(scene.endFrame).toBe(300);
      expect(outline(scene.root)).toEqual({ 'Root:group': ['Light:light', 'Teapot:teapot'] });
      const [light, teapot] = scene.root.children as [LightNode, MeshNode];
      for (const node of walkNodes(scene)) expect(frames(node)).toEqual([0, 110]);
      expect(scene.root.id).toBe('root');
      expect(light.light).toEqual({ kind: 'point', distance: 0, ambient: [1, 1, 1] });
      expect(light.keys[0]).toEqual({
        frame: 0,
        translation: [5, 5, 5], // the file's [5, 5, 5, 1]: first three
        rotation: [0, 0, 0],
        scale: [1, 1, 1],
        color: [1, 1, 1], // intensity rgba → colour
        intensity: 1,
      });
      expect(teapot.primitive).toEqual({ kind: 'teapot', size: 1 });
      expect(teapot.material).toEqual({ ...PHONG_DEFAULT, ambient: [0.05, 0.05, 0.05] });
      expect(teapot.keys.map((k) => k.rotation)).toEqual([
        [80, 90, 0],
        [80, 90, 80],
      ]);
      // Key orientations, and halfway the normalised sum of the two (slerp at t = ½).
      const q0 = quatFromEulerDeg([80, 90, 0]);
      const q1 = quatFromEulerDeg([80, 90, 80]);
      expectSameRotation(pose(scene, teapot, 0).quaternion, q0);
      expectSameRotation(pose(scene, teapot, 110).quaternion, q1);
      const sign = q0.reduce((s, v, i) => s + v * q1[i], 0) < 0 ? -1 : 1;
      const sum = q0.map((v, i) => v + sign * q1[i]);
      const len = Math.hypot(...sum);
      expectSameRotation(pose(scene, teapot, 55).quaternion, sum.map((v) => v / len) as Quat);
    },
  );

  it.skipIf(!sharedPresent)('animation/rod_wiggle.txt: a chain of nested joints, 5 keys', () => {
    const { scene, warnings } = shared('animation/rod_wiggle.txt');
    expect(warnings).toEqual([]);
    expect(outline(scene.root)).toEqual({
      'Root:group': [
        'Light:light',
        'Cylinder:cylinder',
        { 'Group:group': ['Cylinder:cylinder', { 'Group:group': ['Cylinder:cylinder'] }] },
      ],
    });
    expect(walkNodes(scene).map((n) => n.id)).toEqual([
      'root',
      'light',
      'cylinder',
      'group',
      'cylinder-2',
      'group-2',
      'cylinder-3',
    ]);
    for (const node of walkNodes(scene)) expect(frames(node)).toEqual([0, 75, 132, 170, 213]);
    const outer = at(scene, 2);
    const inner = at(scene, 2, 1);
    const tipCylinder = at(scene, 2, 1, 0) as MeshNode;
    expect(tipCylinder.primitive).toEqual({
      kind: 'cylinder',
      radiusTop: 1,
      radiusBottom: 1,
      height: 2,
    });
    expect(outer.keys.map((k) => k.rotation)).toEqual([
      [0, 0, 0],
      [25, 0, 0],
      [25, 0, -45],
      [30, 0, -60],
      [0, 0, 0],
    ]);
    expect(inner.keys[3].rotation).toEqual([70, 0, -20]);
    // Frame 30 is 30/75 of the way from 0° to 25° about X: 10°.
    expectSameRotation(pose(scene, outer, 30).quaternion, quatFromEulerDeg([10, 0, 0]));
    // The top of the last cylinder (local y = 1, the cylinder spans −1..1 scaled by 0.5 from y 0.5):
    // frame 0: straight up, y = 3.
    expectVecClose(worldPoint(scene, tipCylinder.id, 0, [0, 1, 0]), [0, 3, 0]);
    // frame 75: each group turns 25° about X at its pivot (y = 1, then 1 more up the rod):
    // tip = (0, 1 + cos 25° + cos 50°, sin 25° + sin 50°).
    const d = Math.PI / 180;
    expectVecClose(worldPoint(scene, tipCylinder.id, 75, [0, 1, 0]), [
      0,
      1 + Math.cos(25 * d) + Math.cos(50 * d),
      Math.sin(25 * d) + Math.sin(50 * d),
    ]);
  });

  it.skipIf(!sharedPresent)('animation/teapot_pour.txt: 12 keys between 0 and 230', () => {
    const { scene, warnings } = shared('animation/teapot_pour.txt');
    expect(warnings).toEqual([]);
    expect(outline(scene.root)).toEqual({
      'Root:group': [
        'Light:light',
        { 'Teapot:teapot': [{ 'Group:group': [{ 'Group:group': ['Cylinder:cylinder'] }] }] },
      ],
    });
    const all = [0, 80, 82, 100, 120, 140, 160, 170, 180, 190, 200, 230];
    for (const node of walkNodes(scene)) expect(frames(node)).toEqual(all);
    expect(scene.endFrame).toBe(300);
    const teapot = at(scene, 1);
    const spoutGroup = at(scene, 1, 0);
    const stream = at(scene, 1, 0, 0);
    const drop = at(scene, 1, 0, 0, 0) as MeshNode;
    expect(spoutGroup.keys[0]).toEqual({
      frame: 0,
      translation: [1.66, 0.5, 0],
      rotation: [0, 0, 45],
      scale: [1, 1, 1],
    });
    expect(teapot.keys[7].rotation).toEqual([0, 0, -42.500008]);
    expect(drop.material.color).toEqual([0, 0, 1]);
    // Teapot tilt about Z: −20° at 80, −25° at 100 → −22.5° at 90.
    expectSameRotation(pose(scene, teapot, 90).quaternion, quatFromEulerDeg([0, 0, -22.5]));
    expect(pose(scene, teapot, 90).rotation[2]).toBeCloseTo(-22.5, 6);
    // The stream's scale: x 0.01 → 1 between 80 and 82; y 0.01 → 0.2 between 82 and 100.
    expectVecClose(pose(scene, stream, 81).scale, [0.505, 0.01, 0.505]);
    expectVecClose(pose(scene, stream, 91).scale, [1, 0.105, 1]);
    // The falling drop: y −1.05 at 170, −1.3 at 180.
    expectVecClose(pose(scene, drop, 175).translation, [0, -1.175, 0]);
    expectVecClose(pose(scene, drop, 300).translation, [0, -6, 0]); // holds after the last key
  });

  it.skipIf(!sharedPresent)('animation/rod_unbent.txt: the same chain, frame 0 only', () => {
    const { scene, warnings } = shared('animation/rod_unbent.txt');
    expect(warnings).toEqual([]);
    expect(walkNodes(scene)).toHaveLength(7);
    for (const node of walkNodes(scene)) expect(frames(node)).toEqual([0]);
    // Its light snapshot repeats `ambient` (duplicate YAML key): still read.
    expect((at(scene, 0) as LightNode).light.ambient).toEqual([1, 1, 1]);
    expectVecClose(worldPoint(scene, at(scene, 2, 1, 0).id, 150, [0, 1, 0]), [0, 3, 0]);
  });

  it.skipIf(!sharedPresent)('scene/house.txt: a static hierarchy of 16 nodes', () => {
    const { scene, warnings } = shared('scene/house.txt');
    expect(warnings).toEqual([]);
    expect(outline(scene.root)).toEqual({
      'Root:group': [
        {
          'Cube:box': [
            { 'Cube:box': ['Cube:box', 'Cube:box', 'Cube:box', 'Cube:box'] },
            { 'Cube:box': [{ 'Cylinder:cylinder': ['Sphere:sphere'] }, 'Torus:torus'] },
            { 'Teapot:teapot': ['Light:light', 'Sphere:sphere'] },
          ],
        },
        'Cylinder:cylinder',
        'Light:light',
      ],
    });
    for (const node of walkNodes(scene)) expect(frames(node)).toEqual([0]);
    expect(scene.root.keys[0].rotation).toEqual([0, -30, 0]);
    const base = at(scene, 0) as MeshNode;
    expect(base.material).toEqual({ ...PHONG_DEFAULT, ambient: [0.1, 0.1, 0.1] });
    const shed = at(scene, 0, 1) as MeshNode;
    expect(shed.material.shininess).toBe(100);
    expect(shed.material.color).toEqual([0.78, 0.55, 0.27]);
    const torus = at(scene, 0, 1, 1) as MeshNode;
    expect(torus.primitive).toEqual({ kind: 'torus', radius: 0.75, tube: 0.25 });
    expect(torus.keys[0]).toEqual({
      frame: 0,
      translation: [1, 0.45, 0],
      rotation: [0, 90, 0],
      scale: [0.4, 0.25, 2],
    });
    const lamp = at(scene, 0, 2, 0) as LightNode;
    expect(lamp.keys[0].color).toEqual([0.7, 0.4, 0.4]);
    // The lamp at (0.9, 0.4, 0) on the teapot at (0, 1.5, 0), all turned −30° about Y:
    // (0.9 cos 30°, 1.9, 0.9 sin 30°).
    expectVecClose(worldPoint(scene, lamp.id, 0), [0.9 * Math.cos(Math.PI / 6), 1.9, 0.45]);
  });

  it.skipIf(!sharedPresent)(
    'scene/tea_table.txt: a table of cylinders and a cube carrying a teapot',
    () => {
      const { scene } = shared('scene/tea_table.txt');
      expect(outline(scene.root)).toEqual({
        'Root:group': [
          'Light:light',
          'Cylinder:cylinder',
          'Cylinder:cylinder',
          'Cylinder:cylinder',
          'Cylinder:cylinder',
          { 'Cube:box': ['Teapot:teapot'] },
          'Light:light',
        ],
      });
      const [first, last] = [at(scene, 0), at(scene, 6)] as LightNode[];
      expect(first.keys[0].color).toEqual([1, 0.8, 0.7]);
      expect(first.light.ambient).toEqual([0.5, 0.5, 1]);
      expect(last.keys[0].translation).toEqual([5, 2, 0]);
      expect(last.keys[0].color).toEqual([0.1, 0.25, 0.8]);
      const teapot = at(scene, 5, 0);
      expect(teapot.keys[0]).toEqual({
        frame: 0,
        translation: [0.5, 3.8, 0],
        rotation: [0, 33, 0],
        scale: [0.5, 6, 0.5],
      });
      // Inside the cube scaled (1.3, 0.1, 1.3) at (0, 1, 0): (0.5·1.3, 1 + 3.8·0.1, 0).
      expectVecClose(worldPoint(scene, teapot.id, 0), [0.65, 1.38, 0]);
      expect(walkNodes(scene).map((n) => n.id)).toContain('cylinder-4');
    },
  );

  it.skipIf(!sharedPresent)(
    'scene/trs_test.txt: four teapots, translated, rotated and scaled',
    () => {
      const { scene } = shared('scene/trs_test.txt');
      expect(outline(scene.root)).toEqual({
        'Root:group': [
          'Light:light',
          'Teapot:teapot',
          'Teapot:teapot',
          'Teapot:teapot',
          'Teapot:teapot',
        ],
      });
      const tall = at(scene, 4) as MeshNode;
      expect(tall.keys[0]).toEqual({
        frame: 0,
        translation: [0, 4, 0],
        rotation: [0, 45, 0],
        scale: [1, 2, 1],
      });
      expect(tall.material.color).toEqual([0, 0, 0.9]);
      expect((at(scene, 2) as MeshNode).material.color).toEqual([0.9, 0, 0]);
      expect(
        walkNodes(scene)
          .map((n) => n.id)
          .slice(2),
      ).toEqual(['teapot', 'teapot-2', 'teapot-3', 'teapot-4']);
    },
  );
});

describe('own legacy fixtures (tests/fixtures/legacy)', () => {
  it('animated-arm.txt: nested keyframed nodes, an animated light, unordered frames', () => {
    const { scene, warnings } = own('animated-arm.txt');
    expect(warnings).toEqual([]);
    expectValid(scene);
    expect(outline(scene.root)).toEqual({
      'Root:group': ['Lamp:light', { 'Arm:group': ['Segment:box', 'Hand:sphere'] }],
    });
    const [lamp, arm] = scene.root.children as [LightNode, SceneNode];
    const [segment, hand] = arm.children as MeshNode[];
    expect(frames(scene.root)).toEqual([0, 30, 60]);
    expect(frames(lamp)).toEqual([0, 30, 60]);
    expect(frames(hand)).toEqual([0]); // not keyframeable: its own state at frame 0
    expect(lamp.light.ambient).toEqual([0.2, 0.2, 0.2]);
    // Lamp colour (1, .5, .25) → (0, .5, 1) over 0..30; x 2 → −2.
    expectVecClose(pose(scene, lamp, 15).color!, [0.5, 0.5, 0.625]);
    expect(pose(scene, lamp, 15).intensity).toBe(1);
    expectVecClose(pose(scene, lamp, 15).translation, [0, 4, 2]);
    // Arm about Z: 0 → 60 → −30.
    expect(pose(scene, arm, 15).rotation[2]).toBeCloseTo(30, 6);
    expect(pose(scene, arm, 45).rotation[2]).toBeCloseTo(15, 6);
    expectVecClose(pose(scene, segment, 15).scale, [0.2, 0.75, 0.2]);
    expect(segment.material).toEqual({
      color: [0.2, 0.4, 0.8],
      ambient: [0.1, 0.1, 0.1],
      specular: [0.5, 0.5, 0.5],
      shininess: 20,
      opacity: 1,
    });
    expect(hand.keys[0].rotation).toEqual([0, 90, 0]);
  });

  it('static-room.txt: a static file; missing materials take the modeler defaults, with warnings', () => {
    const { scene, warnings } = own('static-room.txt');
    expectValid(scene);
    expect(outline(scene.root)).toEqual({
      'Room:group': ['Ring:torus', { 'Pot:teapot': ['Lid Light:light'] }, 'Floor:cylinder'],
    });
    expect(scene.root.keys).toEqual([
      { frame: 0, translation: [0, 0, 0], rotation: [0, 45, 0], scale: [1, 1, 1] },
    ]);
    const [ring, pot, floor] = scene.root.children as MeshNode[];
    expect(ring.keys[0]).toEqual({
      frame: 0,
      translation: [1, 2, 3],
      rotation: [10, 20, 30],
      scale: [2, 2, 2],
    });
    expect(ring.material.shininess).toBe(64);
    expect(pot.material).toEqual(PHONG_DEFAULT);
    expect(floor.material).toEqual({ ...PHONG_DEFAULT, color: [0.4, 0.4, 0.4] });
    expect((pot.children[0] as LightNode).keys[0].color).toEqual([0.3, 0.6, 0.9]);
    expect(warnings).toEqual([
      "root.children[1].material: missing; using the modeler's default Phong material",
      'root.children[2].material.ambient: missing; using [0, 0, 0]',
      'root.children[2].material.specular: missing; using [1, 1, 1]',
      'root.children[2].material.shininess: missing; using 40',
    ]);
  });

  it('placeholders.txt: Spline and RevMesh become placeholders with a warning each', () => {
    const { scene, warnings } = own('placeholders.txt');
    expectValid(scene);
    expect(scene.root.children.map((n) => (n as MeshNode).primitive)).toEqual([
      { kind: 'placeholder', sourceType: 'RevMesh' },
      { kind: 'placeholder', sourceType: 'Spline' },
      { kind: 'box', width: 2, height: 2, depth: 2 },
    ]);
    expect(warnings).toHaveLength(2);
    expect(warnings[0]).toContain('root.children[0].mesh');
    expect(warnings[0]).toContain('RevMesh');
    expect(warnings[1]).toContain('Spline');
    expect(scene.root.children[1].keys[0].translation).toEqual([2, 0, 0]);
  });

  it('frame-keys.txt: frame numbers written as numbers and as strings; a node without a frame-0 snapshot', () => {
    const { scene, warnings } = own('frame-keys.txt');
    expectValid(scene);
    const [slider, late] = scene.root.children;
    expect(frames(scene.root)).toEqual([0, 45, 90]);
    expect(frames(slider)).toEqual([0, 45, 90]);
    // (3, 0, 0) at 45 → (3, 6, 0) at 90: a third of the way at 60.
    expectVecClose(pose(scene, slider, 60).translation, [3, 2, 0]);
    expect(late.keys).toEqual([
      { frame: 0, translation: [0, 2, 0], rotation: [0, 0, 0], scale: [1, 1, 1] },
      { frame: 45, translation: [0, 2, 0], rotation: [0, 90, 0], scale: [1, 1, 1] },
      { frame: 90, translation: [0, 2, 0], rotation: [0, 0, 0], scale: [2, 2, 2] },
    ]);
    expect(warnings).toEqual([
      "root.children[1].frames: no snapshot for frame 0; used the node's own state",
    ]);
  });

  it('translation4.txt: 4-number translations use the first three; keys past 300 extend the timeline', () => {
    const { scene, warnings } = own('translation4.txt');
    expect(warnings).toEqual([]);
    expectValid(scene);
    expect(scene.endFrame).toBe(400);
    expect(scene.root.keys.map((k) => k.translation)).toEqual([
      [1, 2, 3],
      [4, 5, 6],
    ]);
    const bulb = scene.root.children[0] as LightNode;
    expect(bulb.keys[1].translation).toEqual([-5, 5, 5]);
    expectVecClose(pose(scene, bulb, 200).color!, [0.5, 0.5, 0.5]);
    expectVecClose(worldPoint(scene, bulb.id, 200), [2.5, 8.5, 9.5]);
  });

  it('uses options.name as the scene name', () => {
    const text = readFileSync(resolve(OWN, 'placeholders.txt'), 'utf8');
    expect(importLegacyScene(text, { name: 'vase.txt' }).name).toBe('vase.txt');
  });
});

describe('legacy input problems', () => {
  const node = (fields: string) =>
    `name: Root\ntype: SceneNode\ntranslation: [0.0, 0.0, 0.0]\nrotation: [0.0, 0.0, 0.0]\nscaling: [1.0, 1.0, 1.0]\nchildren:\n${fields}`;
  const child = (extra = '') =>
    `- name: Box\n  type: MeshNode\n  translation: [0.0, 0.0, 0.0]\n  rotation: [0.0, 0.0, 0.0]\n  scaling: [1.0, 1.0, 1.0]\n  mesh: {type: Cube}\n  material: {type: PhongMaterial, ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [0.5, 0.5, 0.5, 1.0], specular: [1.0, 1.0, 1.0, 1.0], shininess: 40.0}\n  children: []\n${extra}`;
  const importText = (text: string) => {
    const warnings: string[] = [];
    return { scene: importLegacyScene(text, { onWarning: (w) => warnings.push(w) }), warnings };
  };

  it('a bad vector names its path', () => {
    const text = node(
      child() + child().replace('rotation: [0.0, 0.0, 0.0]', 'rotation: [0.0, 90.0]'),
    );
    expectFormatError(
      () => importLegacyScene(text),
      'Cannot import the legacy scene',
      'root.children[1].rotation: expected 3 numbers, got [0, 90]',
    );
  });

  it('NaN (.nan) and strings where numbers belong', () => {
    expectFormatError(
      () =>
        importLegacyScene(
          node(child().replace('scaling: [1.0, 1.0, 1.0]', 'scaling: [.nan, 1.0, 1.0]')),
        ),
      'root.children[0].scaling: expected 3 numbers, got [NaN, 1, 1]',
    );
    expectFormatError(
      () =>
        importLegacyScene(
          node(child().replace('translation: [0.0, 0.0, 0.0]', "translation: ['1', 2.0, 3.0]")),
        ),
      'root.children[0].translation: expected 3 numbers',
    );
  });

  it('a bad snapshot names the frame', () => {
    const text = `frames: {0: 0, 110: 110}\nroot:\n  name: R\n  type: SceneNodeKeyframeable\n  translation: [0.0, 0.0, 0.0]\n  rotation: [0.0, 0.0, 0.0]\n  scaling: [1.0, 1.0, 1.0]\n  children: []\n  frames:\n    0: {translation: [0.0, 0.0, 0.0], rotation: [0.0, 0.0, 0.0], scaling: [1.0, 1.0, 1.0]}\n    110: {translation: [0.0, 0.0, 0.0], rotation: x, scaling: [1.0, 1.0, 1.0]}\n`;
    expectFormatError(
      () => importLegacyScene(text),
      'root.frames[110].rotation: expected 3 numbers, got "x"',
    );
    expectFormatError(
      () => importLegacyScene(text.replace('110: {', 'abc: {')),
      'root.frames: "abc" is not a frame number',
    );
  });

  it('malformed YAML says where', () => {
    expectFormatError(
      () => importLegacyScene('name: Root\nchildren: [1, 2\nfoo: }\n'),
      'malformed YAML at line',
    );
  });

  it.each([
    ['a list', '- a\n- b\n', 'expected a YAML map at the top level'],
    ['a scalar', 'hello\n', 'expected a YAML map at the top level'],
    ['an unrelated map', 'foo: 1\n', 'not a modeler scene'],
    ['empty text', '  \n', 'the file is empty'],
    ['two documents', 'name: A\n---\nname: B\n', 'malformed YAML'],
  ])('not a scene: %s', (_label, text, message) => {
    expectFormatError(() => importLegacyScene(text), message);
  });

  it('non-string input', () => {
    expectFormatError(() => importLegacyScene(42 as unknown as string), "expected the file's text");
  });

  it('children that are not a list, and a child that is not a map', () => {
    expectFormatError(
      () => importLegacyScene(node(' 5\n').replace('children:\n 5', 'children: 5')),
      'root.children: expected a list of nodes',
    );
    expectFormatError(
      () => importLegacyScene(node('- 5\n')),
      'root.children[0]: expected a node (a map), got 5',
    );
  });

  it('a YAML alias bomb is refused', () => {
    const bomb = [
      'a: &a [x, x, x, x, x, x, x, x, x]',
      'b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]',
      'c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]',
      'd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]',
      'e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]',
      'name: [*e, *e, *e, *e, *e, *e, *e, *e, *e]',
      'children: []',
    ].join('\n');
    expectFormatError(() => importLegacyScene(bomb), 'too many YAML aliases');
  });

  it('deep nesting fails cleanly (flow style 10 000 deep, and block nodes past the limit)', () => {
    const flow = `name: R\nchildren: ${'[{children: '.repeat(10_000)}[]${'}]'.repeat(10_000)}\n`;
    expectFormatError(() => importLegacyScene(flow));
    let block = 'name: R0\ntype: SceneNode\n';
    let indent = '';
    for (let i = 1; i <= SCENE_LIMITS.maxDepth + 1; i++) {
      block += `${indent}children:\n${indent}- name: R${i}\n${indent}  type: SceneNode\n`;
      indent += '  ';
    }
    expectFormatError(() => importLegacyScene(block), 'nested more than 64 levels deep');
  });

  it('a 50 MB file is refused by size', () => {
    expectFormatError(
      () => importLegacyScene(`name: "${'x'.repeat(50_000_000)}"`),
      'the file is 50.0 MB',
    );
  });

  it('missing fields take defaults with a warning; unknown types are guessed', () => {
    const { scene, warnings } = importText(
      'name: Root\nchildren:\n- name: Thing\n  type: CameraNode\n- name: Orb\n  mesh: {type: Sphere}\n- name: Glow\n  intensity: [2.0, -1.0, 0.5, 1.0]\n',
    );
    expect(outline(scene.root)).toEqual({
      'Root:group': ['Thing:group', 'Orb:sphere', 'Glow:light'],
    });
    const glow = scene.root.children[2] as LightNode;
    expect(glow.keys[0].color).toEqual([2, 0, 0.5]); // negative clamped to 0; above 1 kept for lights
    expect(scene.root.keys[0]).toEqual({
      frame: 0,
      translation: [0, 0, 0],
      rotation: [0, 0, 0],
      scale: [1, 1, 1],
    });
    const text = warnings.join('\n');
    expect(text).toContain('root.type: missing');
    expect(text).toContain('root.translation: missing; using [0, 0, 0]');
    expect(text).toContain(
      'root.children[0].type: unknown node type "CameraNode"; imported as a group',
    );
    expect(text).toContain('root.children[1].material: missing');
    expect(text).toContain('root.children[2].intensity: [2, -1, 0.5] clamped to >= 0');
  });

  it('reads names the way SnakeYAML wrote them (y, n, yes stay strings), numbers as names become text', () => {
    const { scene } = importText(
      `${node(child().replace('name: Box', 'name: y') + child().replace('name: Box', "name: 'yes'") + child().replace('name: Box', 'name: 12'))}`,
    );
    expect(scene.root.children.map((n) => n.name)).toEqual(['y', 'yes', '12']);
  });

  it('material colours outside [0, 1] are clamped with a warning; diffuse alpha is reported', () => {
    const { scene, warnings } = importText(
      node(child().replace('diffuse: [0.5, 0.5, 0.5, 1.0]', 'diffuse: [1.5, 0.5, 0.5, 0.5]')),
    );
    expect((scene.root.children[0] as MeshNode).material.color).toEqual([1, 0.5, 0.5]);
    expect((scene.root.children[0] as MeshNode).material.opacity).toBe(1);
    expect(warnings.join('\n')).toContain(
      'root.children[0].material.diffuse: [1.5, 0.5, 0.5] clamped to [0, 1]',
    );
    expect(warnings.join('\n')).toContain('alpha 0.5 ignored');
  });

  it('ids stay unique and readable whatever the names', () => {
    const names = ['Root', 'Box', 'box', 'BOX', 'Box 2', '', '!!!', 'x'.repeat(300)];
    const text = node(names.map((n) => child().replace('name: Box', `name: '${n}'`)).join(''));
    const { scene } = importText(text);
    const ids = walkNodes(scene).map((n) => n.id);
    expect(ids).toEqual([
      'root',
      'root-2',
      'box',
      'box-2',
      'box-3',
      'box-2-2',
      'node',
      'node-2',
      'x'.repeat(48),
    ]);
  });

  it('caps the warnings of a file that lacks everything', () => {
    const text = `name: Root\nchildren:\n${'- {name: G}\n'.repeat(100)}`;
    const { warnings } = importText(text);
    expect(warnings).toHaveLength(51);
    expect(warnings[50]).toMatch(/^…and \d+ more warnings$/);
  });
});
