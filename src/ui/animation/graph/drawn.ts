// What the graph editor paints for its visible curves: each sampled over the
// visible frames (GraphModel.sampleVisible, the scene's evaluation) and put
// into display units (Normalize), with its keys' selection from the editor's
// key selection and the Bezier handles of selected keys.

import type { Editor } from '../../../editor/index.ts';
import type { DrawnCurve, DrawnKey } from './draw.ts';
import type { HandleHit } from './gestures.ts';
import type { GraphModel, PlotCurve } from './model.ts';
import type { GraphWindow } from './view.ts';

export function drawnCurves(
  editor: Editor,
  model: GraphModel,
  curves: readonly PlotCurve[],
  w: GraphWindow,
  sampleCount: number,
  selectedHandle: HandleHit | null,
): DrawnCurve[] {
  const byNode = new Map<string, PlotCurve[]>();
  for (const c of curves) {
    const list = byNode.get(c.nodeId);
    if (list === undefined) byNode.set(c.nodeId, [c]);
    else list.push(c);
  }
  const drawn: DrawnCurve[] = [];
  for (const [nodeId, nodeCurves] of byNode) {
    const node = editor.node(nodeId);
    if (node === undefined) continue;
    const samples = model.sampleVisible(node, w.frame0, w.frame1, sampleCount);
    for (const c of nodeCurves) {
      const raw = samples.values[c.channel]?.[c.component];
      if (raw === undefined) continue;
      const values = new Float64Array(raw.length);
      for (let i = 0; i < raw.length; i++) values[i] = (raw[i] - c.offset) * c.scale;
      let active = false;
      const keys = c.keys.map((key): DrawnKey => {
        const selected = editor.isKeySelected(nodeId, c.channel, key.frame);
        if (selected) active = true;
        const handles: { frame: number; value: number; selected: boolean }[] = [];
        if (selected && key.handles !== undefined) {
          for (const side of ['in', 'out'] as const) {
            const offset = key.handles[side];
            if (offset === undefined) continue;
            handles.push({
              frame: key.frame + offset[0],
              value: (key.value + offset[1] - c.offset) * c.scale,
              selected:
                selectedHandle !== null &&
                selectedHandle.curve === c.id &&
                selectedHandle.frame === key.frame &&
                selectedHandle.side === side,
            });
          }
        }
        return { frame: key.frame, value: (key.value - c.offset) * c.scale, selected, handles };
      });
      drawn.push({ color: c.color, frames: samples.frames, values, active, keys });
    }
  }
  return drawn;
}
