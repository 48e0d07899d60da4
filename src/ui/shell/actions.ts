// The app's one action table: every menu item and every keyboard shortcut of
// the shell is an entry here. The menus (menus.ts) and the shortcuts
// (keymap.ts) are both generated from it, so a label, a key and what it does
// are written once.
//
// Adding a command, e.g. File ▸ "Export glTF (.glb)…" on Ctrl+E:
//
//   {
//     id: 'file.export-glb',
//     menu: 'File',
//     group: 'export',                 // a separator between groups of a menu
//     label: 'Export glTF (.glb)…',
//     keys: ['Mod+E'],                 // optional; the first key is shown in the menu
//     run: (app) => void app.files.exportGlb(),
//     enabled: (app) => …,             // optional: greys the menu item
//   },
//
// Entries appear in table order within their menu; a menu exists once it has
// an entry (MENU_ORDER fixes the order of the menus, Help included). An entry
// without `menu` is a shortcut only (Space = play); one with `menu` and no
// `keys` is a menu item only. `submenu` makes a submenu, `checked` a check
// item, `visible` hides an entry (and its separator) when it does not apply.
// What `run` needs beyond the editor and the files (a dialog, the viewport's
// views) goes on AppCommands (app-commands.ts), which main.ts builds.
//
// Keys: 'Mod+S' (Ctrl, or ⌘ on a Mac), 'Mod+Shift+Z', 'F2', 'Delete',
// 'Space', 'ArrowLeft', a letter 'W' (case-insensitive). A key without Shift
// also fires with Shift held unless Shift+that key is bound too. A shortcut
// calls `run` whether or not `enabled` says so (the commands check for
// themselves); `scope` says where it works (see KeyScope). Help ▸ "Keyboard
// shortcuts" can list `actions.filter((a) => 'keys' in a)` with
// keyLabel(a.keys[0]) and the label.

import type { NewNodeKind } from '../../editor/index.ts';
import { changeFrameRateDialog, scaleTimeDialog } from '../animation/index.ts';
import type { AppCommands } from './app-commands.ts';
import type { MenuEntry } from './menubar.ts';

/** View ▸ Motion path range: Blender's "Scene frame range" or "Around frame" (± frames). */
const MOTION_PATH_RANGES: readonly { label: string; range: 'scene' | number }[] = [
  { label: 'Whole timeline', range: 'scene' },
  { label: '±10 frames', range: 10 },
  { label: '±25 frames', range: 25 },
];

export type MenuName = 'File' | 'Edit' | 'Add' | 'View' | 'Animation' | 'Help';

/** The menus in menu-bar order; a menu without entries is left out. */
export const MENU_ORDER: readonly MenuName[] = ['File', 'Edit', 'Add', 'View', 'Animation', 'Help'];

/**
 * Where a shortcut works. Never while a dialog is open or a text field has
 * focus (except 'text-too'); never when the focused widget handled the key.
 *  - 'app': anywhere else (the default);
 *  - 'text-too': also in a text field, which first loses focus and so commits (Save, Open);
 *  - 'not-in-arrow-widget': not in a control that uses arrows / Home itself (tree, slider, list…);
 *  - 'not-in-space-widget': not in a control that Space activates (checkbox, menu…);
 *  - 'delete': only in the outliner's tree, the viewport, or with nothing focused;
 *  - 'graph': only in the graph editor, where it wins over an app key bound to the same chord.
 */
export type KeyScope =
  | 'app'
  | 'text-too'
  | 'not-in-arrow-widget'
  | 'not-in-space-widget'
  | 'delete'
  | 'graph';

interface ActionBase {
  /** Stable and unique, 'menu.name' style. */
  readonly id: string;
  readonly label: string | ((app: AppCommands) => string);
  /** The menu it appears in; none = a shortcut only. */
  readonly menu?: MenuName;
  /** Entries of a menu with different groups are separated by a line. */
  readonly group?: string;
  /** Whether it is shown at all (default: always). */
  readonly visible?: (app: AppCommands) => boolean;
  /** Whether its menu item can be chosen (default: always). */
  readonly enabled?: (app: AppCommands) => boolean;
}

export interface CommandAction extends ActionBase {
  readonly run: (app: AppCommands) => void;
  /** Its shortcuts; the first is the one a menu shows. */
  readonly keys?: readonly string[];
  readonly scope?: KeyScope;
  /** Runs again while the key auto-repeats (default: once per press). */
  readonly repeat?: boolean;
  /** A check item: whether it shows a tick. */
  readonly checked?: (app: AppCommands) => boolean;
}

export interface SubmenuAction extends ActionBase {
  readonly submenu: (app: AppCommands) => MenuEntry[];
}

export type AppAction = CommandAction | SubmenuAction;

const ADD_OBJECTS: readonly { label: string; kind: NewNodeKind }[] = [
  { label: 'Box', kind: { type: 'mesh', primitive: 'box' } },
  { label: 'Sphere', kind: { type: 'mesh', primitive: 'sphere' } },
  { label: 'Cylinder', kind: { type: 'mesh', primitive: 'cylinder' } },
  { label: 'Cone', kind: { type: 'mesh', primitive: 'cone' } },
  { label: 'Torus', kind: { type: 'mesh', primitive: 'torus' } },
  { label: 'Plane', kind: { type: 'mesh', primitive: 'plane' } },
  { label: 'Teapot', kind: { type: 'mesh', primitive: 'teapot' } },
];

const ADD_LIGHTS: readonly { label: string; kind: NewNodeKind }[] = [
  { label: 'Point light', kind: { type: 'light', light: 'point' } },
  { label: 'Directional light', kind: { type: 'light', light: 'directional' } },
  { label: 'Spot light', kind: { type: 'light', light: 'spot' } },
  { label: 'Ambient light', kind: { type: 'light', light: 'ambient' } },
];

const addAction = (group: string, o: { label: string; kind: NewNodeKind }): AppAction => ({
  id: `add.${o.label.toLowerCase().replace(/ /g, '-')}`,
  menu: 'Add',
  group,
  label: o.label,
  run: (app) => app.add(o.kind),
});

const editable = (app: AppCommands): boolean => app.hasEditableSelection;

export const APP_ACTIONS: readonly AppAction[] = [
  // ---- File
  { id: 'file.new', menu: 'File', label: 'New', run: (app) => void app.files.newScene() },
  {
    id: 'file.open',
    menu: 'File',
    label: 'Open…',
    keys: ['Mod+O'],
    scope: 'text-too',
    run: (app) => app.files.chooseFile(),
  },
  {
    id: 'file.open-sample',
    menu: 'File',
    label: 'Open sample',
    enabled: (app) => app.files.samples.length > 0,
    submenu: (app) =>
      app.files.samples.map((s) => ({
        kind: 'item' as const,
        label: s.name,
        run: () => void app.files.openSample(s.id),
      })),
  },
  {
    id: 'file.save',
    menu: 'File',
    group: 'save',
    label: 'Save',
    keys: ['Mod+S'],
    scope: 'text-too',
    run: (app) => app.files.save(),
  },
  {
    id: 'file.save-as',
    menu: 'File',
    group: 'save',
    label: 'Save As…',
    keys: ['Mod+Shift+S'],
    scope: 'text-too',
    run: (app) => void app.files.saveAs(),
  },
  ...(
    [
      ['video', 'Export video…'],
      ['png-sequence', 'Export PNG sequence…'],
      ['still', 'Export frame as PNG'],
    ] as const
  ).map(
    ([kind, label]): AppAction => ({
      id: `file.export-${kind}`,
      menu: 'File',
      group: 'export',
      label,
      // Only when main.ts gave the app an exporter (src/view renders the frames).
      visible: (app) => app.exportFile !== undefined,
      run: (app) => app.exportFile?.(kind),
    }),
  ),
  {
    id: 'file.import-gltf',
    menu: 'File',
    group: 'import',
    label: 'Import glTF…',
    visible: (app) => app.gltf !== undefined,
    run: (app) => app.gltf?.chooseModel(),
  },
  {
    id: 'file.export-glb',
    menu: 'File',
    group: 'export',
    label: 'Export glTF (.glb)…',
    visible: (app) => app.gltf !== undefined,
    run: (app) => void app.gltf?.exportGlb(),
  },
  {
    id: 'file.export-cs4621',
    menu: 'File',
    group: 'export',
    label: 'Export as CS 4621 scene (.txt)…',
    run: (app) => app.files.exportLegacy(),
  },

  // ---- Edit
  {
    id: 'edit.undo',
    menu: 'Edit',
    label: (app) => (app.editor.undoLabel === null ? 'Undo' : `Undo ${app.editor.undoLabel}`),
    enabled: (app) => app.editor.undoLabel !== null,
    keys: ['Mod+Z'],
    repeat: true,
    run: (app) => app.undo(),
  },
  {
    id: 'edit.redo',
    menu: 'Edit',
    label: (app) => (app.editor.redoLabel === null ? 'Redo' : `Redo ${app.editor.redoLabel}`),
    enabled: (app) => app.editor.redoLabel !== null,
    keys: ['Mod+Shift+Z', 'Mod+Y'],
    repeat: true,
    run: (app) => app.redo(),
  },
  {
    id: 'edit.rename',
    menu: 'Edit',
    group: 'nodes',
    label: 'Rename',
    enabled: editable,
    keys: ['F2'],
    repeat: true,
    run: (app) => app.renameSelected(),
  },
  {
    id: 'edit.duplicate',
    menu: 'Edit',
    group: 'nodes',
    label: 'Duplicate',
    enabled: editable,
    keys: ['Mod+D'],
    run: (app) => app.duplicateSelected(),
  },
  {
    id: 'edit.delete',
    menu: 'Edit',
    group: 'nodes',
    label: 'Delete',
    enabled: editable,
    keys: ['Delete', 'Backspace'],
    scope: 'delete',
    repeat: true,
    run: (app) => app.deleteSelected(),
  },
  {
    id: 'edit.group',
    menu: 'Edit',
    group: 'group',
    label: 'Group selected',
    enabled: editable,
    keys: ['Mod+G'],
    run: (app) => app.groupSelected(),
  },

  // ---- Add
  { id: 'add.group', menu: 'Add', label: 'Group', run: (app) => app.add({ type: 'group' }) },
  ...ADD_OBJECTS.map((o) => addAction('objects', o)),
  ...ADD_LIGHTS.map((o) => addAction('lights', o)),

  // ---- View
  {
    id: 'view.frame-all',
    menu: 'View',
    label: 'Frame all',
    keys: ['Home'],
    scope: 'not-in-arrow-widget',
    repeat: true,
    run: (app) => app.view.frameAll(),
  },
  {
    id: 'view.frame-selection',
    menu: 'View',
    label: 'Frame selection',
    enabled: (app) => app.editor.selection.length > 0,
    keys: ['F'],
    repeat: true,
    run: (app) => app.view.frameSelection(),
  },
  {
    id: 'view.camera',
    menu: 'View',
    group: 'camera',
    label: 'Camera view',
    visible: (app) => (app.view.cameraViews?.length ?? 0) > 0,
    submenu: (app) =>
      (app.view.cameraViews ?? []).map((v) => ({
        kind: 'item' as const,
        label: v.label,
        hint: v.hint,
        run: () => v.run(),
      })),
  },
  {
    id: 'view.four-views',
    menu: 'View',
    group: 'layout',
    label: 'Four views',
    visible: (app) => app.view.fourViews !== undefined,
    checked: (app) => app.view.fourViews?.on ?? false,
    // Blender's quad view toggle.
    keys: ['Mod+Alt+Q'],
    run: (app) => app.toggleFourViews(),
  },
  {
    id: 'view.motion-path',
    menu: 'View',
    group: 'animation',
    label: 'Motion path',
    visible: (app) => app.view.motionPath !== undefined,
    checked: (app) => app.view.motionPath?.on ?? false,
    run: (app) => app.view.motionPath?.set(!app.view.motionPath.on),
  },
  {
    id: 'view.motion-path-range',
    menu: 'View',
    group: 'animation',
    label: 'Motion path range',
    visible: (app) => app.view.motionPath !== undefined,
    submenu: (app) =>
      MOTION_PATH_RANGES.map(({ label, range }) => ({
        kind: 'check' as const,
        label,
        checked: app.view.motionPath?.range === range,
        run: () => app.view.motionPath?.setRange(range),
      })),
  },
  {
    id: 'view.onion-skin',
    menu: 'View',
    group: 'animation',
    label: 'Onion skin',
    visible: (app) => app.view.onionSkin !== undefined,
    checked: (app) => app.view.onionSkin?.on ?? false,
    run: (app) => app.view.onionSkin?.set(!app.view.onionSkin.on),
  },
  {
    id: 'view.messages',
    menu: 'View',
    group: 'messages',
    label: 'Messages',
    visible: (app) => app.messages !== undefined,
    run: (app) => app.messages?.showLog(),
  },
  {
    id: 'view.grid',
    menu: 'View',
    group: 'grid',
    label: 'Show grid',
    visible: (app) => app.view.grid !== undefined,
    checked: (app) => app.view.grid?.visible ?? false,
    run: (app) => app.view.grid?.setVisible(!app.view.grid.visible),
  },

  // ---- Animation (keying, retiming; the dope sheet's own keys are in ui/animation/dope-sheet)
  {
    id: 'key.keyframe-it',
    menu: 'Animation',
    group: 'key',
    label: 'Keyframe it',
    keys: ['I'],
    run: (app) => app.editor.keyframeIt(),
  },
  {
    id: 'key.key-selected',
    menu: 'Animation',
    group: 'key',
    label: 'Key selected',
    enabled: editable,
    keys: ['K'],
    run: (app) => app.keySelected(),
  },
  {
    id: 'animation.change-frame-rate',
    menu: 'Animation',
    group: 'retime',
    label: 'Change frame rate…',
    run: (app) => changeFrameRateDialog(app.editor),
  },
  {
    id: 'animation.scale-time',
    menu: 'Animation',
    group: 'retime',
    label: 'Scale time…',
    run: (app) => scaleTimeDialog(app.editor),
  },
  {
    id: 'animation.reverse-keys',
    menu: 'Animation',
    group: 'retime',
    label: 'Reverse selected keys',
    enabled: (app) => app.editor.keySelection.length > 0,
    run: (app) => app.editor.reverseKeys(app.editor.keySelection),
  },

  // ---- the timeline area: dope sheet or graph editor (ui/animation/graph)
  {
    id: 'animation.graph-editor',
    menu: 'Animation',
    group: 'views',
    label: 'Graph editor',
    visible: (app) => app.animation !== undefined,
    checked: (app) => app.animation?.timelineMode === 'graph',
    // Blender's Dope Sheet <-> Graph Editor toggle.
    keys: ['Mod+Tab'],
    run: (app) => app.toggleGraphEditor(),
  },
  {
    id: 'graph.interpolation',
    menu: 'Animation',
    group: 'curves',
    label: 'Interpolation…',
    visible: (app) => app.animation !== undefined,
    enabled: (app) => app.editor.keySelection.length > 0,
    keys: ['T'],
    scope: 'graph',
    run: (app) => app.graph()?.interpolationMenu(),
  },
  {
    id: 'graph.easing',
    menu: 'Animation',
    group: 'curves',
    label: 'Easing…',
    visible: (app) => app.animation !== undefined,
    enabled: (app) => app.editor.keySelection.length > 0,
    keys: ['E'],
    scope: 'graph',
    run: (app) => app.graph()?.easingMenu(),
  },
  {
    id: 'graph.handle-type',
    menu: 'Animation',
    group: 'curves',
    label: 'Handle type…',
    visible: (app) => app.animation !== undefined,
    enabled: (app) => app.editor.keySelection.length > 0,
    keys: ['V'],
    scope: 'graph',
    run: (app) => app.graph()?.handleTypeMenu(),
  },
  {
    id: 'graph.frame-all',
    label: 'Frame all curves',
    keys: ['Home'],
    scope: 'graph',
    repeat: true,
    run: (app) => app.graph()?.frameAll(),
  },
  {
    id: 'graph.delete-keys',
    label: 'Delete selected keys',
    keys: ['Delete', 'Backspace', 'X'],
    scope: 'graph',
    run: (app) => app.graph()?.deleteSelectedKeys(),
  },

  // ---- shortcuts without a menu item
  {
    id: 'playback.toggle',
    label: 'Play / pause',
    keys: ['Space'],
    scope: 'not-in-space-widget',
    run: (app) => app.editor.togglePlay(),
  },
  {
    id: 'gizmo.translate',
    label: 'Move tool',
    keys: ['W'],
    repeat: true,
    run: (app) => app.editor.setPrefs({ gizmoMode: 'translate' }),
  },
  {
    id: 'gizmo.rotate',
    label: 'Rotate tool',
    keys: ['E'],
    repeat: true,
    run: (app) => app.editor.setPrefs({ gizmoMode: 'rotate' }),
  },
  {
    id: 'gizmo.scale',
    label: 'Scale tool',
    keys: ['R'],
    repeat: true,
    run: (app) => app.editor.setPrefs({ gizmoMode: 'scale' }),
  },
  {
    id: 'frame.previous',
    label: 'Previous frame',
    keys: ['ArrowLeft'],
    scope: 'not-in-arrow-widget',
    repeat: true,
    run: (app) => app.stepFrame(-1),
  },
  {
    id: 'frame.next',
    label: 'Next frame',
    keys: ['ArrowRight'],
    scope: 'not-in-arrow-widget',
    repeat: true,
    run: (app) => app.stepFrame(1),
  },
  // Blender's keys: Up = next keyframe, Down = previous (the transport's tooltips say so too).
  {
    id: 'frame.next-keyframe',
    label: 'Next keyframe',
    keys: ['ArrowUp'],
    scope: 'not-in-arrow-widget',
    repeat: true,
    run: (app) => app.jumpToKeyframe(1),
  },
  {
    id: 'frame.previous-keyframe',
    label: 'Previous keyframe',
    keys: ['ArrowDown'],
    scope: 'not-in-arrow-widget',
    repeat: true,
    run: (app) => app.jumpToKeyframe(-1),
  },
  {
    id: 'frame.start',
    label: 'Go to start',
    keys: ['Shift+ArrowLeft'],
    scope: 'not-in-arrow-widget',
    run: (app) => app.goToEnd('start'),
  },
  {
    id: 'frame.end',
    label: 'Go to end',
    keys: ['Shift+ArrowRight'],
    scope: 'not-in-arrow-widget',
    run: (app) => app.goToEnd('end'),
  },
  {
    id: 'select.none',
    label: 'Clear the selection',
    keys: ['Escape'],
    // Where Delete works: the tree, the viewport, or nothing focused. Drags,
    // menus, dialogs and a field being edited take Escape first.
    scope: 'delete',
    run: (app) => app.editor.select(null),
  },

  // ---- Help
  {
    id: 'help.shortcuts',
    menu: 'Help',
    label: 'Keyboard shortcuts',
    keys: ['?'],
    run: (app) => app.showShortcuts(),
  },
];

/** The label of `action` now (labels like "Undo Move Box" follow the editor). */
export function actionLabel(action: AppAction, app: AppCommands): string {
  return typeof action.label === 'string' ? action.label : action.label(app);
}
