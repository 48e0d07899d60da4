// Writes scenes/scene.schema.json from the zod definitions the loader
// validates with (src/scene/io/schema.ts), so the published JSON Schema cannot
// drift from the code: tests/unit/scene/schema.test.ts fails when the
// committed file differs from a fresh generation.
//
// Usage: npx tsx scripts/gen-schema.ts [--check]
//   --check  exit 1 (writing nothing) if the committed file is out of date.

import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { sceneJsonSchemaText } from '../src/scene/index.ts';

const target = resolve(dirname(fileURLToPath(import.meta.url)), '../scenes/scene.schema.json');
const fresh = sceneJsonSchemaText();

if (process.argv.includes('--check')) {
  let current = '';
  try {
    current = readFileSync(target, 'utf8');
  } catch {
    // missing counts as out of date
  }
  if (current !== fresh) {
    console.error(`${target} is out of date; run: npx tsx scripts/gen-schema.ts`);
    process.exit(1);
  }
  console.log(`${target} is up to date`);
} else {
  writeFileSync(target, fresh);
  console.log(`wrote ${target}`);
}
