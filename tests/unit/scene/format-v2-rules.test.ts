// Format version 2's rules (scenes/README.md): what the loader repairs with a
// warning — curves on channels a key does not carry, interpolations a channel
// does not allow, model meshes without their asset, unused assets — and what
// it refuses, naming the path.

import { describe, expect, it } from 'vitest';
import {
  interpolationProblem,
  type MeshNode,
  parseScene,
  serializeScene,
} from '../../../src/scene/index.ts';
import { expectFormatError, type LooseFile, validFile } from './io-helpers.ts';
import { TINY_GLB_BASE64, TINY_GLB_HASH } from './v2-helpers.ts';

const BOX_KEYS = 'root.children[0].keys';

/** validFile() as version 2 with `edit` applied to its box (root.children[0]). */
function v2File(edit: (box: LooseFile, file: LooseFile) => void = () => {}): LooseFile {
  const file = validFile();
  file.version = 2;
  edit(file.root.children[0], file);
  return file;
}

function parseWithWarnings(value: unknown) {
  const warnings: string[] = [];
  const scene = parseScene(value, { onWarning: (w) => warnings.push(w) });
  return { scene, warnings };
}

const asset = (data = TINY_GLB_BASE64) => ({
  name: 'lamp.glb',
  mediaType: 'model/gltf-binary',
  data,
});

/** validFile() with its box turned into a model mesh of `hash`, and `assets`. */
function modelFile(hash: string, assets: Record<string, unknown> | undefined): LooseFile {
  return v2File((box, file) => {
    box.primitive = { kind: 'model', asset: hash, node: 3 };
    if (assets !== undefined) file.assets = assets;
  });
}

describe('curves: repairs', () => {
  it('drops the curve of a channel the key does not carry, once per node', () => {
    const file = v2File((box) => {
      box.keys[1].curves = {
        rotation: { interpolation: 'constant' },
        translation: { interpolation: 'linear' },
        scale: { easing: 'ease-in' },
      };
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys[1].curves).toEqual({
      rotation: { interpolation: 'constant' },
    });
    expect(warnings).toEqual([
      `${BOX_KEYS}: dropped the curves of 2 channel(s) their keys do not carry (keys[1].curves.translation, keys[1].curves.scale)`,
    ]);
  });

  it("drops 'smooth' off a rotation, keeping the rest of the curve", () => {
    const file = v2File((box) => {
      box.keys[0].curves = { translation: { interpolation: 'smooth', easing: 'ease-out' } };
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys[0].curves).toEqual({ translation: { easing: 'ease-out' } });
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain("'smooth' is for rotations only");
    expect(warnings[0]).toContain('keys[0].curves.translation.interpolation');
  });

  it.each([
    ['quaternion', undefined, 'bezier', "needs the node's rotation mode Euler"],
    ['quaternion', 'quaternion', 'catmull-rom', "needs the node's rotation mode Euler"],
    ['euler', 'euler', 'smooth', "this node's rotation mode is Euler"],
  ])(
    'drops what a %s rotation (rotationMode %s) does not allow: %s',
    (_, mode, interpolation, why) => {
      const file = v2File((box) => {
        if (mode !== undefined) box.rotationMode = mode;
        box.keys[1].curves = { rotation: { interpolation } };
      });
      const { scene, warnings } = parseWithWarnings(file);
      // The entry had nothing else: it goes, and with it the key's curves.
      expect(scene.root.children[0].keys[1].curves).toBeUndefined();
      expect(warnings).toHaveLength(1);
      expect(warnings[0]).toContain(why);
      expect(warnings[0]).toContain("interpolate as 'auto'");
    },
  );

  it('words the rule as interpolationProblem does, which the editor shares', () => {
    expect(interpolationProblem('scale', 'smooth')).toBe("'smooth' is for rotations only");
    expect(interpolationProblem('rotation', 'bezier')).toContain('rotation mode Euler');
    expect(interpolationProblem('rotation', 'bezier', 'euler')).toBeNull();
    expect(interpolationProblem('rotation', 'smooth')).toBeNull();
    expect(interpolationProblem('intensity', 'catmull-rom')).toBeNull();
  });

  it('keeps what each rotation mode allows', () => {
    for (const [mode, allowed] of [
      ['quaternion', ['auto', 'constant', 'linear', 'smooth']],
      ['euler', ['auto', 'constant', 'linear', 'catmull-rom', 'bezier']],
    ] as const) {
      for (const interpolation of allowed) {
        const file = v2File((box) => {
          box.rotationMode = mode;
          box.keys[1].curves = { rotation: { interpolation } };
        });
        const { scene, warnings } = parseWithWarnings(file);
        expect(warnings).toEqual([]);
        expect(scene.root.children[0].keys[1].curves?.rotation?.interpolation).toBe(interpolation);
      }
    }
  });

  it('drops the curves of colour and intensity together with the channels on a non-light', () => {
    const file = v2File((box) => {
      box.keys[0].intensity = 2;
      box.keys[0].curves = { intensity: { interpolation: 'constant' } };
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.root.children[0].keys[0].curves).toBeUndefined();
    expect(warnings).toEqual([
      `${BOX_KEYS}: dropped the curves of 1 channel(s) their keys do not carry (keys[0].curves.intensity)`,
      `${BOX_KEYS}: removed color/intensity from 1 key(s) of a mesh (only lights animate them)`,
    ]);
  });

  it('removes empty and undefined-valued entries of an object input silently (they mean auto)', () => {
    const file = v2File((box) => {
      box.rotationMode = undefined;
      box.keys[0].curves = {
        translation: {},
        rotation: { easing: undefined, interpolation: 'linear' },
      };
      box.keys[1].curves = undefined;
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(warnings).toEqual([]);
    const box = scene.root.children[0];
    expect('rotationMode' in box).toBe(false);
    expect(box.keys[0].curves).toEqual({ rotation: { interpolation: 'linear' } });
    expect(Object.keys(box.keys[0].curves!.rotation!)).toEqual(['interpolation']);
    expect('curves' in box.keys[1]).toBe(false);
    expect(parseScene(serializeScene(scene))).toStrictEqual(scene);
  });

  it('reports unknown fields inside curves and assets with the others', () => {
    const file = modelFile(TINY_GLB_HASH, { [TINY_GLB_HASH]: { ...asset(), size: 12 } });
    const box = file.root.children[0];
    box.keys[0].curves = {
      position: { interpolation: 'linear' },
      rotation: { interpolation: 'linear', tension: 0.5 },
    };
    box.rotationMode = 'euler';
    box.keys[0].curves.rotation.handles = [0, 1, 2].map(() => ({ in: [0, 0], out: [0, 0], w: 1 }));
    const { warnings } = parseWithWarnings(file);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain('ignored 6 unknown field(s)');
    expect(warnings[0]).toContain('root.children[0].keys[0].curves.position');
    expect(warnings[0]).toContain('root.children[0].keys[0].curves.rotation.tension');
    expect(warnings[0]).toContain('root.children[0].keys[0].curves.rotation.handles[0].w');
  });
});

describe('curves: refused, naming the path', () => {
  const handles = (n: number) => Array.from({ length: n }, () => ({ in: [-1, 0], out: [1, 0] }));

  it.each([
    [
      'translation',
      2,
      'must hold 3 handle pairs (X, Y, Z), one per component of translation; got 2',
    ],
    ['scale', 1, 'must hold 3 handle pairs (X, Y, Z), one per component of scale; got 1'],
    ['rotation', 4, 'must hold 3 handle pairs (X, Y, Z), one per component of rotation; got 4'],
  ])('%s with %i handle pairs', (channel, count, message) => {
    const file = v2File((box) => {
      box.rotationMode = 'euler';
      box.keys[0].curves = { [channel]: { interpolation: 'bezier', handles: handles(count) } };
    });
    expectFormatError(
      () => parseScene(file),
      `${BOX_KEYS}[0].curves.${channel}.handles: ${message}`,
    );
  });

  it('intensity has one handle pair, a light colour three', () => {
    /** A file with a light whose frame-0 key has `curves` (and every channel when `complete`). */
    const withLamp = (curves: unknown, complete: boolean) =>
      v2File((_, f) => {
        const channels = { ...f.root.keys[0], color: [1, 1, 1], intensity: 1 };
        f.root.children.push({
          id: 'lamp',
          name: 'Lamp',
          type: 'light',
          light: { kind: 'point' },
          keys: [{ ...(complete ? channels : {}), frame: 0, curves }],
        });
      });
    const wrong = { intensity: { handles: handles(3) }, color: { handles: handles(1) } };
    const error = expectFormatError(() => parseScene(withLamp(wrong, false)));
    expect(error.problems.map((p) => `${p.path}: ${p.message}`)).toEqual([
      'root.children[1].keys[0].curves.color.handles: must hold 3 handle pairs (X, Y, Z), one per component of color; got 1',
      'root.children[1].keys[0].curves.intensity.handles: must hold one handle pair, one per component of intensity; got 3',
    ]);
    const right = { intensity: { handles: handles(1) }, color: { handles: handles(3) } };
    expect(parseWithWarnings(withLamp(right, true)).warnings).toEqual([]);
  });

  it.each([
    [
      { in: [1, 0], out: [1, 0] },
      'handles[0].in[0]',
      "the in-handle's frame offset must be from -1e6 to 0",
    ],
    [
      { in: [-1, 0], out: [-0.5, 0] },
      'handles[0].out[0]',
      "the out-handle's frame offset must be from 0 to 1e6",
    ],
    [
      { in: [-1e6 - 1, 0], out: [1, 0] },
      'handles[0].in[0]',
      "the in-handle's frame offset must be from -1e6 to 0",
    ],
    [
      { in: [-1, 1e8], out: [1, 0] },
      'handles[0].in[1]',
      'the value offset must be a number between -1e7 and 1e7',
    ],
    [
      { in: [-1, Number.NaN], out: [1, 0] },
      'handles[0].in[1]',
      'the value offset must be a number',
    ],
    [
      { in: [-1], out: [1, 0] },
      'handles[0].in',
      'expected [frame offset, value offset] (2 numbers)',
    ],
    [{ out: [1, 0] }, 'handles[0].in', 'expected [frame offset, value offset]'],
  ])('a bad handle %j', (bad, where, message) => {
    const file = v2File((box) => {
      box.keys[0].curves = { translation: { handles: [bad, ...handles(2)] } };
    });
    expectFormatError(
      () => parseScene(file),
      `${BOX_KEYS}[0].curves.translation.${where}: ${message}`,
    );
  });

  it.each([
    ['linear-ish', 'easing', 'expected "ease-in", "ease-out", "ease-in-out" or [x1, y1, x2, y2]'],
    [[1.5, 0, 0.5, 1], 'easing[0]', 'x1 and x2 must be numbers in [0, 1]'],
    [[0.5, 0, -0.1, 1], 'easing[2]', 'x1 and x2 must be numbers in [0, 1]'],
    [[0.5, 1e4, 0.5, 1], 'easing[1]', 'y1 and y2 must be numbers between -1000 and 1000'],
    [[0.5, 0, 0.5], 'easing', 'expected "ease-in"'],
    [null, 'easing', 'expected "ease-in"'],
  ])('a bad easing %j', (easing, where, message) => {
    const file = v2File((box) => {
      box.keys[0].curves = { scale: { easing } };
    });
    expectFormatError(() => parseScene(file), `${BOX_KEYS}[0].curves.scale.${where}: ${message}`);
  });

  it('an unknown interpolation, handle type or rotation mode', () => {
    const file = v2File((box) => {
      box.rotationMode = 'axis-angle';
      box.keys[0].curves = { scale: { interpolation: 'cubic', handleType: 'smooth' } };
    });
    const error = expectFormatError(() => parseScene(file));
    expect(error.problems.map((p) => p.path)).toEqual([
      'root.children[0].rotationMode',
      `${BOX_KEYS}[0].curves.scale.interpolation`,
      `${BOX_KEYS}[0].curves.scale.handleType`,
    ]);
    expect(error.message).toContain('expected "quaternion" or "euler", got "axis-angle"');
    expect(error.message).toContain('"auto" or "constant" or "linear"');
  });
});

describe('assets and model meshes', () => {
  it('keeps a model mesh and its asset', () => {
    const { scene, warnings } = parseWithWarnings(
      modelFile(TINY_GLB_HASH, { [TINY_GLB_HASH]: asset() }),
    );
    expect(warnings).toEqual([]);
    expect((scene.root.children[0] as MeshNode).primitive).toEqual({
      kind: 'model',
      asset: TINY_GLB_HASH,
      node: 3,
    });
    expect(scene.assets).toEqual({ [TINY_GLB_HASH]: asset() });
  });

  it('a model mesh whose asset is missing becomes a placeholder; nothing else is lost', () => {
    for (const assets of [undefined, {}, { ['0'.repeat(64)]: asset() }]) {
      const file = modelFile(TINY_GLB_HASH, assets);
      const { scene, warnings } = parseWithWarnings(file);
      const box = scene.root.children[0] as MeshNode;
      expect(box.primitive).toEqual({ kind: 'placeholder', sourceType: 'model' });
      expect(box.keys).toEqual(validFile().root.children[0].keys);
      expect(box.material).toEqual(validFile().root.children[0].material);
      expect(warnings[0]).toBe(
        `1 model mesh(es) refer to an embedded model the file does not contain (root.children[0] (asset ${TINY_GLB_HASH.slice(0, 12)}…)); they are drawn as placeholder boxes`,
      );
      expect(scene.assets).toBeUndefined();
    }
  });

  it('drops an asset no node uses, with a warning naming it', () => {
    const file = v2File((_, f) => {
      f.assets = { [TINY_GLB_HASH]: asset() };
    });
    const { scene, warnings } = parseWithWarnings(file);
    expect(scene.assets).toBeUndefined();
    expect(warnings).toEqual([
      'assets: dropped 1 embedded model(s) no node uses ("lamp.glb"); they are not kept when saving',
    ]);
  });

  it.each([
    ['Z2xURg=', 'not valid base64'],
    ['Z2xU*g==', 'not valid base64'],
    ['Z2xURg==\n', 'not valid base64'],
    ['Z2=xURg=', 'not valid base64'],
    ['', 'empty (an embedded model has bytes)'],
  ])('refuses invalid base64 %j', (data, message) => {
    const file = modelFile(TINY_GLB_HASH, { [TINY_GLB_HASH]: asset(data) });
    expectFormatError(() => parseScene(file), `assets["${TINY_GLB_HASH}"].data: ${message}`);
  });

  it('refuses an asset key that is not a SHA-256 hex digest, and a media type other than .glb', () => {
    const upper = TINY_GLB_HASH.toUpperCase();
    const file = modelFile(upper, { [upper]: asset() });
    expectFormatError(
      () => parseScene(file),
      `assets["${upper}"]: an asset key is the SHA-256 of its bytes: 64 lower-case hex digits`,
    );
    const gltf = modelFile(TINY_GLB_HASH, {
      [TINY_GLB_HASH]: { ...asset(), mediaType: 'model/gltf+json' },
    });
    expectFormatError(
      () => parseScene(gltf),
      `assets["${TINY_GLB_HASH}"].mediaType: expected "model/gltf-binary"`,
    );
  });

  it.each([
    [-1, 'must be >= 0, got -1'],
    [1.5, 'expected an integer'],
    ['0', 'expected a finite number, got "0"'],
  ])('refuses a model node index %j', (node, message) => {
    const file = modelFile(TINY_GLB_HASH, { [TINY_GLB_HASH]: asset() });
    file.root.children[0].primitive.node = node;
    expectFormatError(() => parseScene(file), `root.children[0].primitive.node: ${message}`);
  });
});
