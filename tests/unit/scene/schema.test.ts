// scenes/scene.schema.json is generated from the zod schema the loader
// validates with; these tests tie the committed file to the code.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  parseScene,
  SCENE_FORMAT,
  SCENE_LIMITS,
  SceneFileSchema,
  sceneJsonSchema,
  sceneJsonSchemaText,
} from '../../../src/scene/index.ts';
import { REPO, readSample, SAMPLE_FILES, SCENES_DIR } from './io-helpers.ts';

const committed = readFileSync(resolve(SCENES_DIR, 'scene.schema.json'), 'utf8');
// biome-ignore lint/suspicious/noExplicitAny: walking a JSON Schema document
const schema: any = JSON.parse(committed);

describe('scenes/scene.schema.json', () => {
  it('is exactly what scripts/gen-schema.ts generates from the zod schema (run it if this fails)', () => {
    expect(committed).toBe(sceneJsonSchemaText());
    expect(JSON.parse(committed)).toEqual(sceneJsonSchema());
  });

  it('is a draft 2020-12 schema of the whole file', () => {
    expect(schema.$schema).toBe('https://json-schema.org/draft/2020-12/schema');
    expect(schema.type).toBe('object');
    expect(schema.required).toEqual([
      'format',
      'version',
      'name',
      'fps',
      'endFrame',
      'interpolation',
      'root',
    ]);
    expect(schema.properties.format.const).toBe(SCENE_FORMAT);
    expect(schema.properties.version.enum).toEqual([1, 2]);
    expect(schema.properties.root).toEqual({ $ref: '#/$defs/SceneNode' });
    expect(Object.keys(schema.$defs).sort()).toEqual([
      'Asset',
      'ComponentHandles',
      'Key',
      'KeyCurves',
      'LightParams',
      'Material',
      'Primitive',
      'SceneNode',
    ]);
  });

  it('describes the node types, keys and limits the loader enforces', () => {
    const nodeTypes = schema.$defs.SceneNode.oneOf.map(
      (n: { properties: { type: { const: string } } }) => n.properties.type.const,
    );
    expect(nodeTypes).toEqual(['group', 'mesh', 'light']);
    for (const variant of schema.$defs.SceneNode.oneOf) {
      expect(variant.properties.children.items).toEqual({ $ref: '#/$defs/SceneNode' });
      expect(variant.properties.keys.items).toEqual({ $ref: '#/$defs/Key' });
    }
    const kinds = schema.$defs.Primitive.oneOf.map(
      (p: { properties: { kind: { const: string } } }) => p.properties.kind.const,
    );
    expect(kinds).toEqual([
      'box',
      'sphere',
      'cylinder',
      'cone',
      'torus',
      'plane',
      'teapot',
      'placeholder',
      'model',
    ]);
    const frame = schema.$defs.Key.properties.frame;
    expect(frame).toMatchObject({ type: 'integer', minimum: 0, maximum: SCENE_LIMITS.maxFrame });
    expect(schema.$defs.Key.required).toEqual(['frame']);
    const rotation = schema.$defs.Key.properties.rotation;
    expect(rotation).toMatchObject({ type: 'array', minItems: 3, maxItems: 3 });
    expect(rotation.description).toContain('DEGREES');
    expect(schema.properties.fps).toMatchObject({
      minimum: SCENE_LIMITS.minFps,
      maximum: SCENE_LIMITS.maxFps,
    });
  });
});

describe('samples against the schema', () => {
  it.each(SAMPLE_FILES)(
    '%s validates against the zod schema the JSON Schema is generated from',
    (file) => {
      const result = SceneFileSchema.safeParse(JSON.parse(readSample(file)));
      expect(result.error?.issues ?? []).toEqual([]);
      expect(result.success).toBe(true);
    },
  );

  it('the README example is a valid scene', () => {
    const readme = readFileSync(resolve(REPO, 'scenes/README.md'), 'utf8');
    const example = /```json\n([\s\S]*?)```/.exec(readme);
    expect(example, 'README has a ```json example').not.toBeNull();
    const warnings: string[] = [];
    const scene = parseScene(example![1], { onWarning: (w) => warnings.push(w) });
    expect(warnings).toEqual([]);
    expect(SceneFileSchema.safeParse(JSON.parse(example![1])).success).toBe(true);
    expect(scene.root.children.length).toBeGreaterThan(0);
  });
});
