// The rooms of src/ and the one direction their imports point (README "Layout"):
// anim ← scene ← geometry ← editor ← persist, view, gltf ← ui ← main.
// A folder may import only the folders listed for it (types included), and
// only through their index.ts, the folder's public face.

import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve, sep } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = resolve(__dirname, '../../../src');

/** Each top-level room and the rooms below it that it may import. */
const ALLOWED: Record<string, readonly string[]> = {
  anim: [],
  scene: ['anim'],
  geometry: ['anim', 'scene'],
  editor: ['anim', 'scene'],
  persist: ['anim', 'scene', 'editor'],
  gltf: ['anim', 'scene', 'geometry'],
  view: ['anim', 'scene', 'geometry', 'editor'],
  ui: ['anim', 'scene', 'editor'],
  'main.ts': ['anim', 'scene', 'geometry', 'editor', 'persist', 'gltf', 'view', 'ui'],
};

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|mts)$/.test(name) ? [path] : [];
  });
}

/** Relative module specifiers of `import … from` / `export … from` / `import('…')`. */
function importsOf(text: string): string[] {
  const found: string[] = [];
  for (const m of text.matchAll(/(?:from|import)\s*\(?\s*'(\.[^']*)'/g)) found.push(m[1]);
  return found;
}

function roomOf(path: string): string {
  return relative(SRC, path).split(sep)[0];
}

const edges = sourceFiles(SRC).flatMap((file) =>
  importsOf(readFileSync(file, 'utf8')).map((spec) => {
    const target = resolve(file, '..', spec);
    return { file: relative(SRC, file), spec, from: roomOf(file), to: roomOf(target), target };
  }),
);

describe('src/ import direction', () => {
  it('reads the tree (sanity: many cross-room imports)', () => {
    expect(edges.filter((e) => e.from !== e.to).length).toBeGreaterThan(20);
  });

  it('every room is known', () => {
    const rooms = new Set(edges.map((e) => e.from));
    expect([...rooms].filter((r) => !(r in ALLOWED))).toEqual([]);
  });

  it('no room imports a room above it (not even a type)', () => {
    const bad = edges
      .filter((e) => e.from !== e.to && !(ALLOWED[e.from] ?? []).includes(e.to))
      .map((e) => `${e.file} imports ${e.spec}`);
    expect(bad).toEqual([]);
  });

  it('other rooms are reached only through their index.ts', () => {
    const bad = edges
      .filter((e) => e.from !== e.to && relative(join(SRC, e.to), e.target) !== 'index.ts')
      .map((e) => `${e.file} imports ${e.spec}`);
    expect(bad).toEqual([]);
  });
});
