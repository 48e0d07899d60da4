// The inspector's section for an imported model's mesh ('model' primitive):
// what it is — the file, the glTF node and its triangle count — read-only,
// because its geometry and materials are the file's, not primitive
// parameters (a new import replaces them). The values come from the asset's
// glTF JSON (modelNodeSummary reads only the file's JSON chunk, once).

import type { Editor } from '../../editor/index.ts';
import { modelNodeSummary } from '../../scene/index.ts';
import { h } from '../kit/index.ts';
import type { InspectorPart } from './channels.ts';
import { row, section } from './property-rows.ts';

/** A read-only value with its row label as accessible name. */
function value(label: string): HTMLOutputElement {
  return h('output', 'ins-value', { 'aria-label': label });
}

/** `shown` names the node the inspector shows now (the section is reused across model meshes). */
export function modelMeshSection(editor: Editor, shown: () => string): InspectorPart {
  const file = value('Model file');
  const node = value('glTF node');
  const triangles = value('Triangles');
  const el = h('div', 'ins-part', {}, [
    section('Model mesh', [
      row('File', [file]),
      row('glTF node', [node]),
      row('Triangles', [triangles]),
      h('p', 'ins-note', {}, [
        'Drawn from the imported glTF file with its own materials; its shape is not editable here.',
      ]),
    ]),
  ]);
  const set = (output: HTMLOutputElement, text: string): void => {
    if (output.textContent !== text) output.textContent = text;
  };
  return {
    el,
    refresh() {
      const mesh = editor.node(shown());
      if (mesh?.type !== 'mesh' || mesh.primitive.kind !== 'model') return;
      const { asset: key, node: index } = mesh.primitive;
      const asset = editor.scene.assets?.[key];
      const summary = asset === undefined ? undefined : modelNodeSummary(asset, index);
      set(file, asset?.name ?? 'missing (drawn as a box)');
      set(node, summary?.name ? `${index} · ${summary.name}` : String(index));
      set(triangles, summary === undefined ? '—' : summary.triangles.toLocaleString('en-US'));
    },
    dispose() {},
  };
}
