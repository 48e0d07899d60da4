// Builds the sample glTF models in scenes/models/ with our own exporter.
// Re-run after changing one:   npx tsx scripts/make-models.ts

import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { exportGlb } from '../src/gltf/index.ts';
import { makeDeskLamp } from './samples/desk-lamp.ts';

const outDir = resolve(dirname(fileURLToPath(import.meta.url)), '../scenes/models');
mkdirSync(outDir, { recursive: true });
for (const [file, scene] of [['desk-lamp.glb', makeDeskLamp()]] as const) {
  const { bytes, notes } = await exportGlb(scene);
  if (notes.length > 0) throw new Error(`${file}: ${notes.join('; ')}`);
  writeFileSync(resolve(outDir, file), bytes);
  console.log(`wrote scenes/models/${file} (${(bytes.length / 1024).toFixed(0)} KiB)`);
}
