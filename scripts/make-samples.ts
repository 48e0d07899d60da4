// Builds the sample scenes in scenes/*.json with the document's own factories
// and writes them with serializeScene. Re-run after changing a sample:
//   npx tsx scripts/make-samples.ts
//
// Units: scene units ≈ metres, angles in degrees, colours given as sRGB hex
// and stored linear (the document's colour space).

import { writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseScene, type Scene, serializeScene } from '../src/scene/index.ts';
import { makeLightShow } from './samples/light-show.ts';
import { makePendulumChain } from './samples/pendulum-chain.ts';
import { makeReadingLamp } from './samples/reading-lamp.ts';
import { makeRobotArm } from './samples/robot-arm.ts';

const outDir = resolve(dirname(fileURLToPath(import.meta.url)), '../scenes');

const samples: [string, Scene][] = [
  ['robot-arm.json', makeRobotArm()],
  ['pendulum-chain.json', makePendulumChain()],
  ['light-show.json', makeLightShow()],
  // Imports scenes/models/desk-lamp.glb (make-models.ts writes it).
  ['reading-lamp.json', await makeReadingLamp()],
];
for (const [file, scene] of samples) {
  const text = serializeScene(scene);
  const warnings: string[] = [];
  parseScene(text, { onWarning: (w) => warnings.push(w) }); // throws if the sample is invalid
  if (warnings.length > 0) throw new Error(`${file}: ${warnings.join('; ')}`);
  writeFileSync(resolve(outDir, file), text);
  console.log(`wrote scenes/${file}`);
}
