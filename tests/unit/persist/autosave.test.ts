// Autosave, headless: a fake key-value store (structured clones, like
// IndexedDB, and able to fail), fake timers and a fake tab registry (fakes.ts).

import { describe, expect, it } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import { restoreCandidates, startAutosave } from '../../../src/persist/index.ts';
import {
  addNode,
  createMesh,
  createScene,
  type Scene,
  SceneFormatError,
  serializeScene,
} from '../../../src/scene/index.ts';
import { sampleScene } from '../editor/helpers.ts';
import { FakeStore, FakeTabs, FakeTimers, openTab, setup } from './fakes.ts';

/** 'count' boxes with 'keys' keys each. */
function bigScene(count: number, keys: number): Scene {
  const scene = createScene({ name: 'Big', endFrame: keys * 2 });
  for (let i = 0; i < count; i++) {
    const box = createMesh(scene, 'box', `Box ${i}`);
    for (let k = 1; k < keys; k++) {
      box.keys.push({
        frame: k * 2,
        translation: [i, k, -k],
        rotation: [k, 0, 0],
        scale: [1, 1, 1],
      });
    }
    addNode(scene, 'root', box);
  }
  return scene;
}

describe('debounced saving', () => {
  it('writes once, about 600 ms after the last change of a burst', async () => {
    const { store, timers, editor } = await setup();
    for (let i = 0; i < 5; i++) {
      editor.renameNode('box', `Crate ${i}`);
      await timers.advance(100);
    }
    expect(store.saves).toBe(0);
    await timers.advance(450);
    expect(store.saves).toBe(0);
    await timers.advance(100);
    expect(store.saves).toBe(1);
    await timers.advance(5000);
    expect(store.saves).toBe(1);
    const [manifest] = store.manifests();
    expect(manifest.dirty).toBe(true);
    expect(manifest.ids).toContain('box');
  });

  it('saves at least once a second while changes keep coming', async () => {
    const { store, timers, editor } = await setup();
    for (let i = 0; i < 10; i++) {
      editor.renameNode('box', `Crate ${i}`);
      await timers.advance(300);
    }
    // 3 s of edits 300 ms apart: a pure debounce would not have written yet.
    expect(store.saves).toBeGreaterThanOrEqual(2);
    const times = store.manifests().map((m) => m.savedAt);
    expect(times.length).toBe(1);
  });

  it('flush() writes at once and the timer then has nothing left to do', async () => {
    const { store, timers, editor, autosave } = await setup();
    editor.renameNode('box', 'Crate');
    expect(autosave.pending).toBe(true);
    await autosave.flush({ urgent: true });
    expect(store.saves).toBe(1);
    expect(autosave.pending).toBe(false);
    expect(timers.waiting).toBe(0);
    await timers.advance(2000);
    expect(store.saves).toBe(1);
  });

  it('a change made as a save completes is saved too', async () => {
    let again = true;
    const { store, timers, editor, autosave } = await setup({
      autosave: {
        onSaved: () => {
          if (!again) return;
          again = false;
          // Runs before the finished save's promise has settled.
          queueMicrotask(() => {
            editor.renameNode('wrist', 'Hand');
            void autosave.flush();
          });
        },
      },
    });
    editor.renameNode('box', 'Crate');
    await autosave.flush();
    await timers.advance(2000);
    expect(store.saves).toBe(2);
    const probe = await startAutosave({
      store,
      presence: new FakeTabs().presence('probe'),
      newSlot: () => 'probe',
    });
    expect(serializeScene(probe.restored!.scene)).toBe(serializeScene(editor.scene));
  });

  it('a flush with nothing unsaved writes nothing', async () => {
    const { store, autosave } = await setup();
    await autosave.flush();
    expect(store.transactions).toEqual([]);
  });

  it('records the file name, the dirty state, a timestamp and the slot', async () => {
    const { store, timers, editor, start } = await setup();
    editor.setSceneName('Crane');
    await timers.advance(1000);
    expect(store.manifests()).toEqual([
      expect.objectContaining({
        slot: start.slot,
        fileName: 'Crane.json',
        dirty: true,
        savedAt: 1_700_000_000_600,
      }),
    ]);
    // Save marks it clean without a document change: that is saved too.
    editor.save();
    await timers.advance(1000);
    expect(store.manifests()[0].dirty).toBe(false);
  });

  it('a rejected file changes nothing and schedules no write', async () => {
    const { store, timers, editor, autosave } = await setup();
    editor.renameNode('box', 'Crate');
    await autosave.flush();
    const before = structuredClone([...store.data]);
    const transactions = store.transactions.length;
    expect(() => editor.openFile('broken.json', '{ "format": ')).toThrow(SceneFormatError);
    expect(() => editor.openFile('broken.yaml', 'root: [unclosed')).toThrow(SceneFormatError);
    expect(autosave.pending).toBe(false);
    await timers.advance(5000);
    expect(store.transactions.length).toBe(transactions);
    expect([...store.data]).toEqual(before);
    expect(editor.undoLabel).toBe('Rename Box');
  });
});

describe('what is written', () => {
  it('a change to one node rewrites that node only, and drops its old record', async () => {
    const { store, timers, editor } = await setup({ scene: bigScene(50, 10) });
    editor.renameNode(editor.scene.root.children[0].id, 'First');
    await timers.advance(1000);
    expect(store.transactions.at(-1)!.puts.length).toBe(51 + 1); // every node + the manifest
    const node = editor.scene.root.children[7].id;
    editor.goToFrame(4);
    editor.editState(node, { translation: [9, 9, 9] });
    await timers.advance(1000);
    const last = store.transactions.at(-1)!;
    expect(last.puts.length).toBe(2); // that node + the manifest
    expect(last.deletes.length).toBe(1);
    expect(store.data.size).toBe(51 + 1);
  });

  it('what is stored always reads back as the document, through any command', async () => {
    const { store, timers, editor, autosave } = await setup();
    const other = createScene({ name: 'Other' });
    addNode(other, 'root', createMesh(other, 'torus', 'Ring'));
    const steps: ((e: Editor) => void)[] = [
      (e) => e.renameNode('box', 'Crate'),
      (e) => e.editState('wrist', { rotation: [10, 20, 30] }),
      (e) => e.addNode({ type: 'light', light: 'spot' }, 'upper'),
      (e) => e.setMaterial('box', { color: [1, 0, 0] }),
      (e) => e.setPrimitive('box', { kind: 'sphere', radius: 2 }),
      (e) => e.setLightParams('lamp', { kind: 'directional' }),
      (e) => e.moveNode('wrist', 'root', 0),
      (e) => e.groupNodes(['box', 'lamp']),
      (e) => e.duplicateNodes(['arm']),
      (e) => {
        e.goToFrame(12);
        e.editState('upper', { translation: [1, 2, 3] });
        e.keyframeIt();
      },
      (e) => e.moveKeyframe(12, 20),
      (e) => e.removeKeyframe(30),
      (e) => e.removeNodes(['upper']),
      (e) => e.setFps(24),
      (e) => e.setEndFrame(90),
      (e) => e.setInterpolation('catmull-rom'),
      (e) => e.setLighting('classic'),
      (e) => e.undo(),
      (e) => e.undo(),
      (e) => e.undo(),
      (e) => e.redo(),
      (e) => e.openFile('other.json', serializeScene(other)),
      (e) => e.undo(),
      (e) => e.newScene(),
      (e) => e.undo(),
      (e) => e.undo(),
      (e) => e.redo(),
    ];
    for (const step of steps) {
      step(editor);
      await autosave.flush();
      const probe = await startAutosave({
        store,
        presence: new FakeTabs().presence('probe'),
        newSlot: () => 'probe',
      });
      expect(serializeScene(probe.restored!.scene)).toBe(serializeScene(editor.scene));
      expect(probe.restored!.dirty).toBe(editor.dirty);
    }
    await timers.advance(5000);
    // Only the records of the last snapshot are left.
    const [manifest] = store.manifests();
    expect(store.data.size).toBe(manifest.records.length + 1);
  });

  it('a large change is written in slices, one task each, the manifest last', async () => {
    const { store, timers, editor } = await setup({
      scene: bigScene(40, 50),
      autosave: { sliceCost: 500 },
    });
    editor.setSceneName('Sliced');
    await timers.advance(600);
    // 41 records of ~50 keys at 500 per slice: several transactions, only the last with the manifest.
    const writes = store.transactions;
    expect(writes.length).toBeGreaterThan(3);
    expect(writes.slice(0, -1).every((t) => !t.puts.some((k) => k.endsWith('/manifest')))).toBe(
      true,
    );
    expect(writes.at(-1)!.puts.some((k) => k.endsWith('/manifest'))).toBe(true);
    expect(store.saves).toBe(1);
  });

  it('a save cut short keeps the previous snapshot readable', async () => {
    const { store, timers, editor, autosave } = await setup({
      scene: bigScene(40, 50),
      autosave: { sliceCost: 500 },
    });
    editor.setSceneName('First');
    await timers.advance(2000);
    const first = serializeScene(editor.scene);
    // Replace every node (Open), and let the third slice of its save fail.
    editor.openFile('big.json', serializeScene(bigScene(40, 50)));
    store.failAt = store.transactions.length + 2;
    await timers.advance(2000);
    const probe = await startAutosave({
      store,
      presence: new FakeTabs().presence('probe'),
      newSlot: () => 'probe',
    });
    expect(serializeScene(probe.restored!.scene)).toBe(first);
    // The next save completes and collects the orphaned records.
    store.failAt = null;
    editor.setSceneName('Second');
    void autosave.flush(); // a sliced save: its slices wait for timer tasks
    await timers.advance(2000);
    const [manifest] = store.manifests();
    expect(manifest.scene.name).toBe('Second');
    expect(store.data.size).toBe(manifest.records.length + 1);
  });
});

describe('storage problems', () => {
  it('a full store is reported once; editing goes on and a later change saves again', async () => {
    const { store, timers, editor, problems } = await setup();
    const quota = Object.assign(new Error('The quota has been exceeded.'), {
      name: 'QuotaExceededError',
    });
    store.failWith = quota;
    for (const id of ['box', 'wrist', 'upper', 'lamp']) {
      editor.renameNode(id, `Renamed ${id}`);
      await timers.advance(1000);
    }
    expect(store.transactions.length).toBe(4);
    expect(problems).toEqual([{ kind: 'full', message: expect.stringContaining('full') }]);
    expect(editor.node('lamp')?.name).toBe('Renamed lamp');
    editor.undo();
    expect(editor.node('lamp')?.name).toBe('Lamp');
    expect(editor.undoLabel).toBe('Rename UpperArm');
    store.failWith = null;
    editor.renameNode('arm', 'Crane');
    await timers.advance(1000);
    expect(store.saves).toBe(1);
    expect(problems.length).toBe(1);
  });

  it('no store: reported once at start, and editing works without writes', async () => {
    const tabs = new FakeTabs();
    const timers = new FakeTimers();
    const { editor, problems, start } = await openTab(null, tabs, timers, 'A');
    expect(start.slot).toBeNull();
    expect(problems).toEqual([{ kind: 'unavailable', message: expect.any(String) }]);
    editor.renameNode('box', 'Crate');
    await timers.advance(2000);
    expect(editor.node('box')?.name).toBe('Crate');
    expect(problems.length).toBe(1);
  });

  it('a store that cannot be read counts as unavailable', async () => {
    const store = new FakeStore();
    store.unreadable = true;
    const { problems, start } = await openTab(store, new FakeTabs(), new FakeTimers(), 'A');
    expect(start.problem?.kind).toBe('unavailable');
    expect(problems.length).toBe(1);
    expect(store.transactions).toEqual([]);
  });
});

describe('restoring', () => {
  it('restores the last document of a closed tab, dirty, with its file name', async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.openFile('arm.json', serializeScene(sampleScene()));
    editor.renameNode('box', 'Crate');
    await timers.advance(1000);
    tabs.close('A');

    const next = await openTab(store, tabs, timers, 'B');
    expect(next.start.restored).toMatchObject({ fileName: 'arm.json', dirty: true });
    expect(next.editor.node('box')?.name).toBe('Crate');
    expect(next.start.slot).toBe(store.manifests()[0].slot);
    // Restored work is in no file: the unsaved-changes guard applies.
    expect(next.editor.dirty).toBe(true);
    expect(next.editor.sourceName).toBe('arm.json');
  });

  it("restores per-key curves and a node's Euler rotation mode", async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.openFile('arm.json', serializeScene(sampleScene()));
    editor.setRotationMode('box', 'euler');
    expect(editor.node('box')?.rotationMode).toBe('euler');
    const ref = { nodeId: 'box', channel: 'translation', frame: 0 } as const;
    editor.setKeyInterpolation([ref], { interpolation: 'constant', easing: 'ease-in' });
    expect(editor.node('box')?.keys[0].curves?.translation?.interpolation).toBe('constant');
    await timers.advance(1000);
    // Only the mode changed after the first write: it must reach the store too.
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    expect(next.editor.node('box')?.rotationMode).toBe('euler');
    expect(serializeScene(next.editor.scene)).toBe(serializeScene(editor.scene));
  });

  it('restores a clean document as clean', async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.openFile('arm.json', serializeScene(sampleScene()));
    await timers.advance(1000);
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    expect(next.start.restored?.dirty).toBe(false);
    expect(next.editor.dirty).toBe(false);
  });

  it('nothing to restore before the first change', async () => {
    const { store, tabs, timers } = await setup();
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    expect(next.start.restored).toBeNull();
  });

  it('the restored tab continues the same slot and only rewrites what changes', async () => {
    const { store, tabs, timers, editor } = await setup({ scene: bigScene(30, 5) });
    editor.setSceneName('Big one');
    await timers.advance(1000);
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    next.editor.renameNode(next.editor.scene.root.children[3].id, 'Renamed');
    await timers.advance(1000);
    expect(store.transactions.at(-1)!.puts.length).toBe(2);
    expect(store.manifests().length).toBe(1);
  });

  it('"Start fresh" (withoutSaving) keeps the restored work stored until the next change', async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.renameNode('box', 'Crate');
    await timers.advance(1000);
    tabs.close('A');
    const next = await openTab(store, tabs, timers, 'B');
    const fresh = createScene({ name: 'Fresh' });
    next.autosave.withoutSaving(() => next.editor.openFile('fresh.json', serializeScene(fresh)));
    await timers.advance(5000);
    expect(store.manifests()[0].scene.name).toBe('Robot Arm');
    // Undo brings the restored work back, still dirty.
    next.editor.undo();
    expect(next.editor.node('box')?.name).toBe('Crate');
    expect(next.editor.dirty).toBe(true);
    next.editor.redo();
    next.editor.setSceneName('Fresh start');
    await timers.advance(1000);
    expect(store.manifests()[0].scene.name).toBe('Fresh start');
  });

  it('withoutSaving still saves the changes made before it', async () => {
    const { store, editor, autosave } = await setup();
    editor.renameNode('box', 'Crate');
    autosave.withoutSaving(() => editor.newScene());
    await autosave.flush();
    expect(store.manifests()[0].ids).toContain('box');
  });

  it('an unreadable slot is left alone and the tab starts in a new one', async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.renameNode('box', 'Crate');
    await timers.advance(1000);
    tabs.close('A');
    const [manifest] = store.manifests();
    store.data.set(manifest.records[1], { name: 42 });
    const unreadable: string[] = [];
    const start = await startAutosave({
      store,
      presence: tabs.presence('B'),
      newSlot: () => 'fresh-slot',
      onUnreadable: (slot) => unreadable.push(slot),
    });
    expect(start.restored).toBeNull();
    expect(start.slot).toBe('fresh-slot');
    expect(unreadable).toEqual([manifest.slot]);
    expect(tabs.held.has(manifest.slot)).toBe(false);
    expect(store.data.get(manifest.records[1])).toEqual({ name: 42 });
  });
});

describe('two tabs', () => {
  it('picks the newest slot that no live tab holds', () => {
    const slots = [
      { slot: 'a', savedAt: 30, dirty: true },
      { slot: 'b', savedAt: 50, dirty: false },
      { slot: 'c', savedAt: 40, dirty: true },
    ];
    expect(restoreCandidates(slots, new Set()).map((s) => s.slot)).toEqual(['b', 'c', 'a']);
    expect(restoreCandidates(slots, new Set(['b'])).map((s) => s.slot)).toEqual(['c', 'a']);
    expect(restoreCandidates(slots, new Set(['a', 'b', 'c']))).toEqual([]);
  });

  it("a second tab neither restores nor overwrites the first tab's work", async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.renameNode('box', 'From A');
    await timers.advance(1000);

    const b = await openTab(store, tabs, timers, 'B');
    expect(b.start.restored).toBeNull();
    expect(b.start.otherTabs).toBe(1);
    expect(b.editor.node('box')?.name).toBe('Box');
    b.editor.renameNode('box', 'From B');
    editor.renameNode('wrist', 'Still A');
    await timers.advance(1000);

    const bySlot = new Map(store.manifests().map((m) => [m.slot, m]));
    expect(bySlot.size).toBe(2);
    const probe = async () =>
      (await startAutosave({ store, presence: tabs.presence('C'), newSlot: () => 'c' })).restored;
    // With both open, a third tab restores nothing.
    expect(await probe()).toBeNull();
    tabs.close('A');
    const restoredA = await probe();
    expect(
      restoredA?.scene.root.children.flatMap((n) => [n.name, ...n.children.map((c) => c.name)]),
    ).toContain('From A');
  });

  it('two tabs starting together never take the same slot', async () => {
    const { store, tabs, timers, editor } = await setup();
    editor.renameNode('box', 'Crate');
    await timers.advance(1000);
    tabs.close('A');
    const [b, c] = await Promise.all([
      openTab(store, tabs, timers, 'B'),
      openTab(store, tabs, timers, 'C'),
    ]);
    expect(b.start.slot).not.toBe(c.start.slot);
    expect([b.start.restored, c.start.restored].filter((r) => r !== null).length).toBe(1);
  });
});

describe('Editor({ unsaved })', () => {
  it('is dirty from the start, also after undoing back to it, until saved', () => {
    const editor = new Editor({ scene: sampleScene(), unsaved: true, clock: new ManualClock() });
    expect(editor.dirty).toBe(true);
    editor.renameNode('box', 'Crate');
    editor.undo();
    expect(editor.dirty).toBe(true);
    editor.save();
    expect(editor.dirty).toBe(false);
    editor.renameNode('box', 'Crate');
    editor.undo();
    expect(editor.dirty).toBe(false);
  });
});
