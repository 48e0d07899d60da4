// Public face of the scene document (src/scene). Imports src/anim only —
// never three.js or the DOM — so it runs headless in Node.
export * from './types.ts';
// --- model, ids, keyframes, evaluation, compile (scene core) ---
// --- JSON format, schema, legacy import (scene I/O) ---
