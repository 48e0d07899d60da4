// The dope sheet's rows: Summary first, then one row per node in outliner
// order (only the selected nodes while "Only selected" is on), each
// expandable into its channel rows (Translation, Rotation, Scale, plus Color
// and Intensity for lights). A row is a view on the document: what its
// diamonds stand for is asked of the editor (editor.keyRefs), never worked
// out here.

import { CHANNEL_NAMES, type Editor, type KeyRef } from '../../../editor/index.ts';
import { type Channel, nodeChannels, type ReadonlySceneNode } from '../../../scene/index.ts';

export type DopeRowKind = 'summary' | 'node' | 'channel';

export interface DopeRow {
  /** Stable identity ('summary', the node id, or node id + channel). */
  readonly key: string;
  readonly kind: DopeRowKind;
  /** '' for the Summary row. */
  readonly nodeId: string;
  readonly channel: Channel | null;
  /** Indentation level: 0 for Summary, the tree depth (1 = under the root) for nodes, +1 for channels. */
  readonly level: number;
  /** The visible text. */
  readonly label: string;
  /** The accessible name: the node's name, or "<Node> Translation". */
  readonly name: string;
  /** null: not expandable (Summary, channel rows). */
  readonly expanded: boolean | null;
}

/** A node row as the outliner shows it: its id and tree depth (1 = a child of the root). */
export interface NodeLine {
  readonly id: string;
  readonly level: number;
}

/** Where the node rows come from: the outliner's visible rows (its expand / collapse), in its order. */
export interface NodeLines {
  lines(): readonly NodeLine[];
  /** Calls `listener` after the lines changed (expand / collapse, document change); returns the unsubscriber. */
  onChange(listener: () => void): () => void;
}

export const SUMMARY_KEY = 'summary';

/** allNodeLines' lists, per version of the tree. */
const linesByRoot = new WeakMap<ReadonlySceneNode, readonly NodeLine[]>();

/** Every node under the root, depth first, all expanded (when no outliner is wired in). */
export function allNodeLines(root: ReadonlySceneNode): readonly NodeLine[] {
  // The document is immutable: a root object stands for one version of the
  // tree, so its lines are listed once (a selection change reuses them).
  const known = linesByRoot.get(root);
  if (known !== undefined) return known;
  const lines: NodeLine[] = [];
  const visit = (node: ReadonlySceneNode, level: number) => {
    for (const child of node.children) {
      lines.push({ id: child.id, level });
      visit(child, level + 1);
    }
  };
  visit(root, 1);
  linesByRoot.set(root, lines);
  return lines;
}

/** The selected nodes (the root left out) in document order, at their tree depth. */
function selectedLines(editor: Editor): NodeLine[] {
  const selected = new Set(editor.selection);
  selected.delete(editor.scene.root.id);
  if (selected.size === 0) return [];
  return allNodeLines(editor.scene.root).filter((line) => selected.has(line.id));
}

export function channelRowKey(nodeId: string, channel: Channel): string {
  return `${nodeId}\u0000${channel}`;
}

/** The rows to show: Summary, then the node rows (`lines`, or the selection when `onlySelected`) with the expanded ones' channels. */
export function buildDopeRows(
  editor: Editor,
  lines: readonly NodeLine[],
  onlySelected: boolean,
  expanded: ReadonlySet<string>,
): DopeRow[] {
  const rows: DopeRow[] = [
    {
      key: SUMMARY_KEY,
      kind: 'summary',
      nodeId: '',
      channel: null,
      level: 0,
      label: 'Summary',
      name: 'Summary',
      expanded: null,
    },
  ];
  const shown = onlySelected ? selectedLines(editor) : lines;
  const level0 = onlySelected ? 1 : 0;
  for (const line of shown) {
    const node = editor.node(line.id);
    if (node === undefined) continue;
    const open = expanded.has(node.id);
    const level = onlySelected ? level0 : line.level;
    rows.push({
      key: node.id,
      kind: 'node',
      nodeId: node.id,
      channel: null,
      level,
      label: node.name,
      name: node.name,
      expanded: open,
    });
    if (!open) continue;
    for (const channel of nodeChannels(node)) {
      rows.push({
        key: channelRowKey(node.id, channel),
        kind: 'channel',
        nodeId: node.id,
        channel,
        level: level + 1,
        label: CHANNEL_NAMES[channel],
        name: `${node.name} ${CHANNEL_NAMES[channel]}`,
        expanded: null,
      });
    }
  }
  return rows;
}

/** The sorted frames at which row `row` has a diamond. */
export function rowFrames(editor: Editor, row: DopeRow): readonly number[] {
  if (row.kind === 'summary') return editor.keyframes();
  const node = editor.node(row.nodeId);
  if (node === undefined) return [];
  const channel = row.channel;
  if (channel === null) return node.keys.map((key) => key.frame);
  const frames: number[] = [];
  for (const key of node.keys) if (key[channel] !== undefined) frames.push(key.frame);
  return frames;
}

/** The keys a row's diamonds stand for within [fromFrame, toFrame] (inclusive). */
export function rowKeyRefs(
  editor: Editor,
  row: DopeRow,
  fromFrame: number,
  toFrame: number,
): KeyRef[] {
  if (row.kind === 'summary') return editor.keyRefs({ fromFrame, toFrame });
  return editor.keyRefs({
    nodeIds: [row.nodeId],
    channels: row.channel === null ? undefined : [row.channel],
    fromFrame,
    toFrame,
  });
}
