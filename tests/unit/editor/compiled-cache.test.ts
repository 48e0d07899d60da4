// The editor keeps each node's tracks between recompiles (src/scene
// TrackCache): a node whose keys did not change keeps its tracks, a retimed
// node shares its value arrays, an undo gets the old ones back. Whatever
// path a recompile takes, `editor.compiled` must sample exactly what a fresh
// compile of the same document samples. These tests run random edit
// sequences through the public Editor API and compare the two bit for bit.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Editor } from '../../../src/editor/index.ts';
import {
  compileScene,
  type Interpolation,
  keyNode,
  type Scene,
  walkNodes,
} from '../../../src/scene/index.ts';
import { makeEditor, sampleScene } from './helpers.ts';

/** The sample scene with every node keyed every 5 frames up to 40 (lights with colour and intensity). */
function keyedScene(): Scene {
  const scene = sampleScene();
  let n = 1;
  for (const node of walkNodes(scene)) {
    for (let frame = 0; frame <= 40; frame += 5) {
      n++;
      const state = {
        translation: [n % 7, (n * 3) % 5, -n % 4] as [number, number, number],
        rotation: [(n * 37) % 360, (n * 53) % 180, (n * 71) % 360] as [number, number, number],
        scale: [1 + (n % 3) / 4, 1, 1 + (n % 5) / 8] as [number, number, number],
      };
      if (node.type === 'light') {
        keyNode(node, frame, { ...state, color: [0.2, (n % 5) / 5, 1], intensity: 1 + (n % 4) });
      } else keyNode(node, frame, state);
    }
  }
  return scene;
}

const FRAMES = [0, 0.5, 2, 4.25, 7, 12.5, 19, 23.75, 31, 38.5, 40, 44, 61];

/** Fails unless the editor's (cached) compile samples exactly as a fresh one, poses and lights. */
function expectFreshCompile(editor: Editor, interpolation: Interpolation): void {
  const fresh = compileScene(editor.scene);
  const cached = editor.compiled;
  expect(cached.nodeIds).toEqual(fresh.nodeIds);
  for (const frame of FRAMES) {
    expect(
      cached.sample(frame, interpolation, new Float64Array(cached.nodeIds.length * 10)),
    ).toEqual(fresh.sample(frame, interpolation, new Float64Array(fresh.nodeIds.length * 10)));
    expect(
      cached.sampleLights(frame, interpolation, new Float64Array(cached.lightIds.length * 4)),
    ).toEqual(
      fresh.sampleLights(frame, interpolation, new Float64Array(fresh.lightIds.length * 4)),
    );
  }
}

type Step =
  | { kind: 'move'; from: number; to: number; node: number | null; delta: number }
  | { kind: 'delete'; frame: number; node: number }
  | { kind: 'key'; node: number; frame: number }
  | { kind: 'euler'; node: number }
  | { kind: 'curve'; node: number; frame: number }
  | { kind: 'undo' }
  | { kind: 'redo' };

const nodeArb = fc.integer({ min: 0, max: 5 });
const stepArb: fc.Arbitrary<Step> = fc.oneof(
  fc.record({
    kind: fc.constant('move' as const),
    from: fc.integer({ min: 1, max: 40 }),
    to: fc.integer({ min: 1, max: 40 }),
    node: fc.option(nodeArb, { nil: null }),
    delta: fc.integer({ min: -12, max: 12 }),
  }),
  fc.record({
    kind: fc.constant('delete' as const),
    frame: fc.integer({ min: 1, max: 40 }),
    node: nodeArb,
  }),
  fc.record({
    kind: fc.constant('key' as const),
    node: nodeArb,
    frame: fc.integer({ min: 0, max: 50 }),
  }),
  fc.record({ kind: fc.constant('euler' as const), node: nodeArb }),
  fc.record({
    kind: fc.constant('curve' as const),
    node: nodeArb,
    frame: fc.integer({ min: 0, max: 40 }),
  }),
  fc.constant({ kind: 'undo' as const }),
  fc.constant({ kind: 'redo' as const }),
);

function apply(editor: Editor, step: Step): void {
  const ids = editor.compiled.nodeIds.slice(1);
  const id = (i: number) => ids[i % ids.length];
  switch (step.kind) {
    case 'move': {
      const refs = editor.keyRefs({
        nodeIds: step.node === null ? undefined : [id(step.node)],
        fromFrame: Math.min(step.from, step.to),
        toFrame: Math.max(step.from, step.to),
      });
      editor.moveKeys(refs, step.delta);
      return;
    }
    case 'delete':
      editor.deleteKeys(
        editor.keyRefs({ nodeIds: [id(step.node)], fromFrame: step.frame, toFrame: step.frame }),
      );
      return;
    case 'key':
      editor.goToFrame(step.frame);
      editor.keyNodes([id(step.node)]);
      return;
    case 'euler':
      editor.setRotationMode(id(step.node), 'euler');
      return;
    case 'curve': {
      const refs = editor.keyRefs({
        nodeIds: [id(step.node)],
        fromFrame: step.frame,
        toFrame: step.frame,
      });
      editor.setKeyInterpolation(refs, { interpolation: 'constant' });
      return;
    }
    case 'undo':
      editor.undo();
      return;
    case 'redo':
      editor.redo();
      return;
  }
}

describe('the compiled scene after edits (tracks kept between recompiles)', () => {
  it('samples exactly as a fresh compile after any sequence of key edits, undo and redo', () => {
    fc.assert(
      fc.property(
        fc.array(stepArb, { minLength: 1, maxLength: 12 }),
        fc.constantFrom<Interpolation>('linear', 'catmull-rom'),
        (steps, interpolation) => {
          const { editor } = makeEditor({ scene: keyedScene() });
          expectFreshCompile(editor, interpolation);
          for (const step of steps) {
            apply(editor, step);
            expectFreshCompile(editor, interpolation);
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('moving every key between two frames (a retime of every node) and undoing it', () => {
    const { editor } = makeEditor({ scene: keyedScene() });
    const before = editor.compiled.sample(12.5, 'catmull-rom').slice();
    editor.moveKeys(editor.keyRefs({ fromFrame: 10, toFrame: 20 }), 2);
    expectFreshCompile(editor, 'catmull-rom');
    // The move changed the poses between the keys (the cached compile is not the old one).
    expect(editor.compiled.sample(12.5, 'catmull-rom')).not.toEqual(before);
    editor.undo();
    expectFreshCompile(editor, 'catmull-rom');
    expect(editor.compiled.sample(12.5, 'catmull-rom')).toEqual(before);
    editor.redo();
    expectFreshCompile(editor, 'linear');
  });

  it('keys moved past other keys (order changed) and keys keyed over', () => {
    const { editor } = makeEditor({ scene: keyedScene() });
    editor.moveKeys(editor.keyRefs({ fromFrame: 5, toFrame: 5 }), 12);
    expectFreshCompile(editor, 'catmull-rom');
    editor.goToFrame(22);
    editor.keyframeIt();
    expectFreshCompile(editor, 'linear');
    editor.undo();
    editor.undo();
    expectFreshCompile(editor, 'catmull-rom');
  });
});
