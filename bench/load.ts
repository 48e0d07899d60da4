// Loading: parseScene (JSON.parse + schema validation + semantic checks +
// repairs) against a bare JSON.parse of the same text, the floor any loader
// pays.

import { parseScene } from '../src/scene/index.ts';
import type { Iteration } from './harness.ts';

export const loadSink = { value: 0 };

export interface Loaders {
  parseScene: Iteration;
  jsonParse: Iteration;
}

export function loaders(text: string): Loaders {
  return {
    parseScene: () => {
      loadSink.value += parseScene(text).root.children.length;
    },
    jsonParse: () => {
      loadSink.value += (
        JSON.parse(text) as { root: { children: unknown[] } }
      ).root.children.length;
    },
  };
}
