// The app's menus: File, Edit, Add, View. Built fresh each time a menu opens
// (see MenuBar), so Undo/Redo labels and enabled states are always current.

import type { NewNodeKind } from '../../editor/index.ts';
import type { AppCommands } from './app-commands.ts';
import type { MenuEntry, MenuSpec } from './menubar.ts';

const SEPARATOR: MenuEntry = { kind: 'separator' };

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

export function appMenus(app: AppCommands): MenuSpec[] {
  const { editor, files, view } = app;
  return [
    {
      label: 'File',
      items: () => [
        { kind: 'item', label: 'New', run: () => void files.newScene() },
        {
          kind: 'item',
          label: 'Open…',
          hint: 'Ctrl+O',
          keys: 'Control+O',
          run: () => files.chooseFile(),
        },
        {
          kind: 'submenu',
          label: 'Open sample',
          enabled: files.samples.length > 0,
          items: () =>
            files.samples.map((s) => ({
              kind: 'item' as const,
              label: s.name,
              run: () => void files.openSample(s.id),
            })),
        },
        SEPARATOR,
        { kind: 'item', label: 'Save', hint: 'Ctrl+S', keys: 'Control+S', run: () => files.save() },
        {
          kind: 'item',
          label: 'Save As…',
          hint: 'Ctrl+Shift+S',
          keys: 'Control+Shift+S',
          run: () => void files.saveAs(),
        },
        SEPARATOR,
        {
          kind: 'item',
          label: 'Export as CS 4621 scene (.txt)…',
          run: () => files.exportLegacy(),
        },
      ],
    },
    {
      label: 'Edit',
      items: () => {
        const undo = editor.undoLabel;
        const redo = editor.redoLabel;
        const some = app.hasEditableSelection;
        return [
          {
            kind: 'item',
            label: undo === null ? 'Undo' : `Undo ${undo}`,
            enabled: undo !== null,
            hint: 'Ctrl+Z',
            keys: 'Control+Z',
            run: () => app.undo(),
          },
          {
            kind: 'item',
            label: redo === null ? 'Redo' : `Redo ${redo}`,
            enabled: redo !== null,
            hint: 'Ctrl+Shift+Z',
            keys: 'Control+Shift+Z',
            run: () => app.redo(),
          },
          SEPARATOR,
          {
            kind: 'item',
            label: 'Rename',
            enabled: some,
            hint: 'F2',
            keys: 'F2',
            run: () => app.renameSelected(),
          },
          {
            kind: 'item',
            label: 'Duplicate',
            enabled: some,
            hint: 'Ctrl+D',
            keys: 'Control+D',
            run: () => app.duplicateSelected(),
          },
          {
            kind: 'item',
            label: 'Delete',
            enabled: some,
            hint: 'Del',
            keys: 'Delete',
            run: () => app.deleteSelected(),
          },
          SEPARATOR,
          {
            kind: 'item',
            label: 'Group selected',
            enabled: some,
            hint: 'Ctrl+G',
            keys: 'Control+G',
            run: () => app.groupSelected(),
          },
        ];
      },
    },
    {
      label: 'Add',
      items: () => [
        { kind: 'item', label: 'Group', run: () => app.add({ type: 'group' }) },
        SEPARATOR,
        ...ADD_OBJECTS.map((o) => ({
          kind: 'item' as const,
          label: o.label,
          run: () => app.add(o.kind),
        })),
        SEPARATOR,
        ...ADD_LIGHTS.map((o) => ({
          kind: 'item' as const,
          label: o.label,
          run: () => app.add(o.kind),
        })),
      ],
    },
    {
      label: 'View',
      items: () => {
        const entries: MenuEntry[] = [
          {
            kind: 'item',
            label: 'Frame all',
            hint: 'Home',
            keys: 'Home',
            run: () => view.frameAll(),
          },
          {
            kind: 'item',
            label: 'Frame selection',
            hint: 'F',
            keys: 'F',
            enabled: editor.selection.length > 0,
            run: () => view.frameSelection(),
          },
        ];
        const cameraViews = view.cameraViews;
        if (cameraViews && cameraViews.length > 0) {
          entries.push(SEPARATOR, {
            kind: 'submenu',
            label: 'Camera view',
            items: () =>
              cameraViews.map((v) => ({
                kind: 'item' as const,
                label: v.label,
                hint: v.hint,
                run: () => v.run(),
              })),
          });
        }
        const fourViews = view.fourViews;
        if (fourViews) {
          entries.push(SEPARATOR, {
            kind: 'check',
            label: 'Four views',
            checked: fourViews.on,
            hint: 'Ctrl+Alt+Q',
            run: () => app.toggleFourViews(),
          });
        }
        const grid = view.grid;
        if (grid) {
          entries.push(SEPARATOR, {
            kind: 'check',
            label: 'Show grid',
            checked: grid.visible,
            run: () => grid.setVisible(!grid.visible),
          });
        }
        return entries;
      },
    },
  ];
}
