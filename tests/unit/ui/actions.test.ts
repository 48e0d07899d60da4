// The shell's action table, headless: the menus generated from it, the keys
// bound from it, and adding an entry (a new menu item with a shortcut).

import { describe, expect, it } from 'vitest';
import { Editor, ManualClock } from '../../../src/editor/index.ts';
import { addNode, createMesh, createScene, ROOT_ID } from '../../../src/scene/index.ts';
import type { TreeRow } from '../../../src/ui/outliner/drop.ts';
import type { Outliner } from '../../../src/ui/outliner/index.ts';
import { treeKeyAction } from '../../../src/ui/outliner/keyboard.ts';
import {
  APP_ACTIONS,
  type AppAction,
  AppCommands,
  appMenus,
  keyAria,
  keyLabel,
  type MenuEntry,
  type SceneFiles,
} from '../../../src/ui/shell/index.ts';
import { bindings } from '../../../src/ui/shell/keymap.ts';

function makeApp(
  options: { cameraViews?: boolean; grid?: boolean; exportFile?: (kind: string) => void } = {},
): AppCommands {
  const scene = createScene({ name: 'T' });
  const box = createMesh(scene, 'box', 'Box');
  addNode(scene, ROOT_ID, box);
  const editor = new Editor({ scene, clock: new ManualClock() });
  // Only what the menus read: the samples list (the File menu's submenu).
  const files = { samples: [{ id: 's', name: 'Sample' }] } as unknown as SceneFiles;
  const outliner = {} as Outliner;
  let gridVisible = true;
  return new AppCommands(
    editor,
    files,
    outliner,
    {
      frameAll: () => {},
      frameSelection: () => {},
      cameraViews: options.cameraViews
        ? [{ label: 'Front', hint: 'Numpad 1', run: () => {} }]
        : undefined,
      grid: options.grid
        ? {
            get visible() {
              return gridVisible;
            },
            setVisible: (v) => {
              gridVisible = v;
            },
          }
        : undefined,
    },
    options.exportFile,
  );
}

/** A menu as text: labels, '—' for separators, hints and states in brackets. */
function describeMenu(entries: MenuEntry[]): string[] {
  return entries.map((e) => {
    switch (e.kind) {
      case 'separator':
        return '—';
      case 'submenu':
        return `${e.label} ▸${e.enabled === false ? ' (disabled)' : ''}`;
      case 'check':
        return `${e.checked ? '✓ ' : ''}${e.label}`;
      default: // 'item'
        return `${e.label}${e.hint ? ` [${e.hint} | ${e.keys}]` : ''}${e.enabled === false ? ' (disabled)' : ''}`;
    }
  });
}

describe('the action table', () => {
  it('gives the menus File, Edit, Add, View, Animation and Help with their items, separators and keys', () => {
    const app = makeApp({ cameraViews: true, grid: true });
    const menus = appMenus(app);
    expect(menus.map((m) => m.label)).toEqual(['File', 'Edit', 'Add', 'View', 'Animation', 'Help']);
    const [file, edit, add, view, animation, helpMenu] = menus.map((m) => describeMenu(m.items()));
    expect(helpMenu).toEqual(['Keyboard shortcuts [? | ?]']);
    expect(file).toEqual([
      'New',
      'Open… [Ctrl+O | Control+O]',
      'Open sample ▸',
      '—',
      'Save [Ctrl+S | Control+S]',
      'Save As… [Ctrl+Shift+S | Control+Shift+S]',
      '—',
      'Export as CS 4621 scene (.txt)…',
    ]);
    expect(edit).toEqual([
      'Undo [Ctrl+Z | Control+Z] (disabled)',
      'Redo [Ctrl+Shift+Z | Control+Shift+Z] (disabled)',
      '—',
      'Rename [F2 | F2] (disabled)',
      'Duplicate [Ctrl+D | Control+D] (disabled)',
      'Delete [Del | Delete] (disabled)',
      '—',
      'Group selected [Ctrl+G | Control+G] (disabled)',
    ]);
    expect(add).toEqual([
      'Group',
      '—',
      'Box',
      'Sphere',
      'Cylinder',
      'Cone',
      'Torus',
      'Plane',
      'Teapot',
      '—',
      'Point light',
      'Directional light',
      'Spot light',
      'Ambient light',
    ]);
    expect(view).toEqual([
      'Frame all [Home | Home]',
      'Frame selection [F | F] (disabled)',
      '—',
      'Camera view ▸',
      '—',
      '✓ Show grid',
    ]);
    expect(animation).toEqual([
      'Keyframe it [I | I]',
      'Key selected [K | K] (disabled)',
      '—',
      'Change frame rate…',
      'Scale time…',
      'Reverse selected keys (disabled)',
    ]);
  });

  it('follows the editor: labels and enabled states are read when a menu opens', () => {
    const app = makeApp();
    const box = app.editor.scene.root.children[0].id;
    app.editor.select(box);
    app.editor.renameNode(box, 'Crate');
    const edit = describeMenu(appMenus(app)[1].items());
    expect(edit[0]).toBe('Undo Rename Box [Ctrl+Z | Control+Z]');
    expect(edit[3]).toBe('Rename [F2 | F2]');
  });

  it('shows File ▸ Export… only when the app can export, behind a separator', () => {
    const asked: string[] = [];
    const file = appMenus(makeApp({ exportFile: (kind) => asked.push(kind) }))[0].items();
    expect(describeMenu(file).slice(-5)).toEqual([
      '—',
      'Export video…',
      'Export PNG sequence…',
      'Export frame as PNG',
      'Export as CS 4621 scene (.txt)…',
    ]);
    const video = file.at(-4);
    if (video?.kind === 'item') video.run();
    expect(asked).toEqual(['video']);
  });

  it('leaves out View entries the viewport does not offer, with their separators', () => {
    const view = describeMenu(appMenus(makeApp())[3].items());
    expect(view).toEqual(['Frame all [Home | Home]', 'Frame selection [F | F] (disabled)']);
  });

  it('binds every key once, and refuses a key bound twice', () => {
    const bound = bindings(APP_ACTIONS);
    // The graph editor's own keys (scope 'graph') are a second map that wins while it has focus.
    const graph = bindings(APP_ACTIONS, true);
    expect(graph.get('+e')?.id).toBe('graph.easing');
    expect(bound.get('+e')?.id).toBe('gizmo.rotate');
    expect(bound.size + graph.size).toBe(
      APP_ACTIONS.reduce((n, a) => n + ('keys' in a ? (a.keys?.length ?? 0) : 0), 0),
    );
    expect(new Set(APP_ACTIONS.map((a) => a.id)).size).toBe(APP_ACTIONS.length);
    const clash: AppAction = { id: 'x.clash', label: 'Clash', keys: ['Mod+S'], run: () => {} };
    expect(() => bindings([...APP_ACTIONS, clash])).toThrow(/Mod\+S is bound to both file.save/);
  });

  it('takes a new menu item with a shortcut as one entry (a Help menu appears last)', () => {
    const app = makeApp();
    let ran = 0;
    const help: AppAction = {
      id: 'help.about',
      menu: 'Help',
      label: 'About',
      keys: ['Mod+Shift+K'],
      run: () => ran++,
    };
    const menus = appMenus(app, [...APP_ACTIONS, help]);
    expect(menus.map((m) => m.label)).toEqual(['File', 'Edit', 'Add', 'View', 'Animation', 'Help']);
    // After the Help menu's own entries.
    const item = menus[5].items().at(-1)!;
    expect(describeMenu([item])).toEqual(['About [Ctrl+Shift+K | Control+Shift+K]']);
    if (item.kind === 'item') item.run();
    expect(ran).toBe(1);
    expect(bindings([...APP_ACTIONS, help]).get('MS+k')?.id).toBe('help.about');
  });

  it('writes keys for menus and for aria-keyshortcuts', () => {
    expect(keyLabel('Mod+Shift+S')).toBe('Ctrl+Shift+S');
    expect(keyLabel('Delete')).toBe('Del');
    expect(keyAria('Mod+Shift+S')).toBe('Control+Shift+S');
    expect(keyAria('F2')).toBe('F2');
  });
});

describe('the outliner keys', () => {
  // a ▸ [a1], b (leaf); a expanded.
  const rows: TreeRow[] = [
    {
      id: 'a',
      parentId: 'root',
      level: 1,
      hasChildren: true,
      expanded: true,
      posInSet: 1,
      setSize: 2,
    },
    {
      id: 'a1',
      parentId: 'a',
      level: 2,
      hasChildren: false,
      expanded: false,
      posInSet: 1,
      setSize: 1,
    },
    {
      id: 'b',
      parentId: 'root',
      level: 1,
      hasChildren: false,
      expanded: false,
      posInSet: 2,
      setSize: 2,
    },
  ];
  const indexOf = (id: string) => {
    const i = rows.findIndex((r) => r.id === id);
    return i < 0 ? undefined : i;
  };
  const at = (index: number, key: string, command = false) =>
    treeKeyAction(key, { rows, index, indexOf, pageRows: 5, command });

  it('moves along the rows, to the ends and by pages', () => {
    expect(at(0, 'ArrowDown')).toEqual({ kind: 'go', index: 1 });
    expect(at(1, 'ArrowUp')).toEqual({ kind: 'go', index: 0 });
    expect(at(1, 'End')).toEqual({ kind: 'go', index: 2 });
    expect(at(2, 'Home')).toEqual({ kind: 'go', index: 0 });
    expect(at(0, 'PageDown')).toEqual({ kind: 'go', index: 5 });
  });

  it('opens, closes and walks the hierarchy with Left / Right', () => {
    expect(at(0, 'ArrowRight')).toEqual({ kind: 'go', index: 1 });
    expect(at(0, 'ArrowLeft')).toEqual({ kind: 'collapse' });
    expect(at(1, 'ArrowLeft')).toEqual({ kind: 'go', index: 0 });
    expect(at(2, 'ArrowRight')).toEqual({ kind: 'none' });
    expect(at(2, 'ArrowLeft')).toEqual({ kind: 'none' });
    const closed = [{ ...rows[0], expanded: false }];
    expect(
      treeKeyAction('ArrowRight', { rows: closed, index: 0, indexOf, pageRows: 5, command: false }),
    ).toEqual({ kind: 'expand' });
  });

  it('renames with F2 / Enter, toggles with Ctrl+Space and leaves plain Space to the app', () => {
    expect(at(0, 'F2')).toEqual({ kind: 'rename' });
    expect(at(0, 'Enter')).toEqual({ kind: 'rename' });
    expect(at(0, ' ', true)).toEqual({ kind: 'toggle-selected' });
    expect(at(0, ' ')).toBeNull();
    expect(at(0, 'x')).toBeNull();
  });
});
