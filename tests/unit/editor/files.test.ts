import { describe, expect, it } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import {
  addNode,
  createMesh,
  createScene,
  parseScene,
  SceneFormatError,
  serializeScene,
} from '../../../src/scene/index.ts';
import { makeEditor, Recorder, sampleScene, snapshot } from './helpers.ts';

function otherSceneText(): string {
  const scene = createScene({ name: 'Teapots', fps: 24, endFrame: 100 });
  addNode(scene, 'root', createMesh(scene, 'teapot', 'Pot'));
  return serializeScene(scene);
}

/** A small animated file in the original modeler's format: a cube keyed at 0 and 20. */
const LEGACY_TEXT = `frames: {0: 0, 20: 20}
root:
  name: Root
  type: SceneNode
  translation: [0.0, 0.0, 0.0]
  rotation: [0.0, 0.0, 0.0]
  scaling: [1.0, 1.0, 1.0]
  children:
  - name: Cube
    type: MeshNodeKeyframeable
    translation: [0.0, 0.0, 0.0]
    rotation: [0.0, 0.0, 0.0]
    scaling: [1.0, 1.0, 1.0]
    mesh: {type: Cube}
    material: {type: PhongMaterial, ambient: [0.0, 0.0, 0.0, 1.0], diffuse: [0.9, 0.0, 0.0, 1.0], specular: [1.0, 1.0, 1.0, 1.0], shininess: 40.0}
    children: []
    frames:
      0: {name: Cube, type: MeshNode, translation: [0.0, 0.0, 0.0], rotation: [0.0, 0.0, 0.0], scaling: [1.0, 1.0, 1.0], children: []}
      20: {name: Cube, type: MeshNode, translation: [2.0, 0.0, 0.0], rotation: [0.0, 0.0, 0.0], scaling: [1.0, 1.0, 1.0], children: []}
`;

/** Everything a failed open must leave alone. */
function state(editor: Editor) {
  return {
    doc: snapshot(editor),
    undoLabel: editor.undoLabel,
    undoDepth: editor.undoDepth,
    redoLabel: editor.redoLabel,
    dirty: editor.dirty,
    frame: editor.frame,
    selection: [...editor.selection],
    pending: [...editor.pendingIds],
    fileName: editor.fileName,
    sourceName: editor.sourceName,
  };
}

describe('openFile', () => {
  it('opens a JSON scene as one undoable, clean step and resets the ephemeral state', () => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'Crate');
    editor.select('box');
    editor.goToFrame(12);
    editor.editState('wrist', { scale: [2, 2, 2] });
    const before = snapshot(editor);
    const text = otherSceneText();
    events.clear();

    editor.openFile('teapots.json', text);
    expect(editor.scene).toStrictEqual(parseScene(text));
    expect(editor.undoLabel).toBe('Open teapots.json');
    expect(editor.dirty).toBe(false);
    expect(editor.fileName).toBe('Teapots.json');
    expect(editor.sourceName).toBe('teapots.json');
    expect(editor.selection).toEqual([]);
    expect(editor.frame).toBe(0);
    expect(editor.pendingIds).toEqual([]);
    expect(events.of('document')).toEqual([{ reason: 'Open teapots.json', keysOnly: false }]);
    expect(events.of('file')).toEqual([{ name: 'teapots.json', dirty: false }]);
    expect(events.of('notice')).toEqual([]);

    editor.undo();
    expect(snapshot(editor)).toBe(before);
    expect(editor.dirty).toBe(true);
    editor.redo();
    expect(editor.dirty).toBe(false);
  });

  it('reads JSON by content whatever the extension', () => {
    const { editor } = makeEditor();
    editor.openFile('download.dat', `  ${otherSceneText()}`);
    expect(editor.scene.name).toBe('Teapots');
  });

  it('imports the legacy format by extension, naming the scene after the file', () => {
    const { editor } = makeEditor();
    editor.openFile('wobble.txt', LEGACY_TEXT);
    expect(editor.scene.name).toBe('wobble');
    expect(editor.keyframes()).toEqual([0, 20]);
    expect(editor.undoLabel).toBe('Open wobble.txt');
    const cube = editor.scene.root.children[0];
    expect(cube).toMatchObject({ name: 'Cube', type: 'mesh' });
    editor.goToFrame(10);
    expect(editor.poseOf(cube.id).translation[0]).toBeCloseTo(1, 12);
  });

  it('turns loader warnings into one notice', () => {
    const { editor, events } = makeEditor();
    const file = JSON.parse(otherSceneText());
    const pot = file.root.children[0];
    pot.keys = [
      { frame: 5, translation: [1, 0, 0] },
      { frame: 2, scale: [2, 2, 2] },
    ];
    editor.openFile('repaired.json', JSON.stringify(file));
    const notices = events.of('notice');
    expect(notices).toHaveLength(1);
    expect(notices[0].level).toBe('warning');
    expect(notices[0].message).toMatch(/^repaired\.json opened with \d+ warnings: /);
    expect(editor.undoLabel).toBe('Open repaired.json');
  });

  it.each([
    ['broken JSON', 'bad.json', '{ "format": '],
    ['JSON of the wrong shape', 'bad.json', '{"name": 3}'],
    ['not YAML', 'bad.txt', 'root: [unclosed'],
    ['YAML without a scene', 'bad.yaml', 'just: a map'],
    ['empty', 'empty.txt', ''],
  ])('rethrows a SceneFormatError for %s and changes nothing', (_what, name, text) => {
    const { editor, events } = makeEditor();
    editor.renameNode('box', 'Crate');
    editor.goToFrame(7);
    editor.select(['wrist', 'box']);
    editor.editState('box', { translation: [1, 1, 1] });
    const before = state(editor);
    const doc = structuredClone(editor.scene);
    events.clear();
    expect(() => editor.openFile(name, text)).toThrow(SceneFormatError);
    expect(state(editor)).toEqual(before);
    expect(editor.scene).toStrictEqual(doc);
    expect(events.log).toEqual([]);
  });
});

describe('save', () => {
  it('returns the serialized document under a sanitized scene name and marks it clean', () => {
    const { editor, events } = makeEditor();
    editor.setSceneName('Arm: v2/final?');
    expect(editor.dirty).toBe(true);
    events.clear();
    const { fileName, text } = editor.save();
    expect(fileName).toBe('Arm- v2-final-.json');
    expect(parseScene(text)).toStrictEqual(editor.scene);
    expect(editor.dirty).toBe(false);
    expect(events.of('file')).toEqual([{ name: 'Arm- v2-final-.json', dirty: false }]);
  });
});

describe('the document file (sourceName)', () => {
  it('is the file opened, whatever the scene inside is called, and Save keeps it', () => {
    const { editor, events } = makeEditor();
    const scene = parseScene(otherSceneText());
    scene.name = 'Untitled';
    editor.openFile('saved1.json', serializeScene(scene));
    expect(editor.sourceName).toBe('saved1.json');
    expect(editor.fileName).toBe('Untitled.json');
    events.clear();
    editor.renameNode(editor.scene.root.children[0].id, 'Renamed');
    expect(editor.save().fileName).toBe('saved1.json');
    expect(events.of('file').at(-1)).toEqual({ name: 'saved1.json', dirty: false });
  });

  it('follows the document through undo and redo of an Open', () => {
    const { editor } = makeEditor();
    editor.openFile('first.json', otherSceneText());
    editor.openFile('second.txt', LEGACY_TEXT);
    expect(editor.sourceName).toBe('second.txt');
    editor.undo();
    expect(editor.sourceName).toBe('first.json');
    editor.redo();
    expect(editor.sourceName).toBe('second.txt');
  });

  it('Save As names it; a legacy file saves as .json; a new scene is named after itself until saved', () => {
    const { editor } = makeEditor();
    editor.openFile('house.txt', LEGACY_TEXT);
    expect(editor.sourceName).toBe('house.txt');
    expect(editor.save().fileName).toBe('house.json');
    expect(editor.sourceName).toBe('house.json');
    expect(editor.save('Crane v1.2').fileName).toBe('Crane v1.2.json');
    expect(editor.sourceName).toBe('Crane v1.2.json');
    editor.newScene();
    expect(editor.sourceName).toBe('Untitled.json');
    editor.setSceneName('Walk cycle');
    expect(editor.sourceName).toBe('Walk cycle.json');
    expect(editor.save().fileName).toBe('Walk cycle.json');
    editor.setSceneName('Run cycle');
    expect(editor.save().fileName).toBe('Walk cycle.json');
  });

  it('follows undo and redo of Open and New (the name is part of the step)', () => {
    const clock = new ManualClock();
    const editor = new Editor({ scene: sampleScene(), clock, fileName: 'arm.json' });
    const events = new Recorder(editor);
    editor.openFile('other.json', otherSceneText());
    expect(editor.sourceName).toBe('other.json');
    editor.undo();
    expect(editor.sourceName).toBe('arm.json');
    expect(events.of('file').at(-1)?.name).toBe('arm.json');
    editor.redo();
    expect(editor.sourceName).toBe('other.json');
    editor.newScene();
    expect(editor.sourceName).toBe('Untitled.json');
    editor.undo();
    expect(editor.sourceName).toBe('other.json');
  });
});

describe('newScene', () => {
  it('replaces the document with an empty one, undoably', () => {
    const { editor } = makeEditor();
    const before = snapshot(editor);
    editor.select('box');
    editor.newScene();
    expect(editor.compiled.nodeIds).toEqual(['root']);
    expect(editor.selection).toEqual([]);
    expect(editor.dirty).toBe(false);
    expect(editor.undoLabel).toBe('New scene');
    editor.undo();
    expect(snapshot(editor)).toBe(before);
  });
});
