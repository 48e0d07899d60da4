// The rules of the scene file that the zod schema does not express, for
// parseScene (format.ts): the node tree's shape, checked BEFORE zod so that its
// recursive descent never meets a 10 000-deep or cyclic tree, and, after zod,
// unique ids, key order and duplicate frames, the frame-0 key and light-only
// channels (repaired with a warning), and unknown fields (ignored, one warning).
// The rules of format v2's curves and assets are in format-curves.ts and
// format-assets.ts; this walk applies them.

import { defaultState, nodeChannels } from '../model/model.ts';
import type { Asset, Channel, Key, SceneNode, WarningHandler } from '../model/types.ts';
import { AssetRules } from './format-assets.ts';
import { CurveRules } from './format-curves.ts';
import { childPath, fail, isRecord, type SceneFormatProblem } from './format-errors.ts';
import { SCENE_LIMITS } from './schema.ts';

// ---------------------------------------------------------------- 3. tree shape

/** Position of a node in the tree, kept as a parent chain so paths are only built on demand. */
interface NodeAt {
  parent: NodeAt | null;
  index: number;
}

function nodePathOf(at: NodeAt): string {
  const indices: number[] = [];
  for (let p: NodeAt | null = at; p?.parent; p = p.parent) indices.push(p.index);
  let out = 'root';
  for (let i = indices.length - 1; i >= 0; i--) out += `.children[${indices[i]}]`;
  return out;
}

/** Path of a very deep node, shortened to its first and last levels. */
function abbreviatedPath(at: NodeAt, depth: number): string {
  const full = nodePathOf(at);
  if (depth <= 8) return full;
  const parts = full.split('.');
  return `${parts.slice(0, 4).join('.')}.….${parts.slice(-2).join('.')}`;
}

/**
 * Bounds the node tree before any recursive code sees it: depth, node count,
 * and no object reachable twice (only possible for object input; a cycle would
 * otherwise recurse forever and a shared subtree could blow up exponentially).
 */
export function checkTreeShape(root: unknown): void {
  if (!isRecord(root)) return; // the schema reports it
  const seen = new Set<object>([root]);
  const stack: { node: Record<string, unknown>; at: NodeAt; depth: number }[] = [
    { node: root, at: { parent: null, index: 0 }, depth: 1 },
  ];
  let count = 1;
  while (stack.length > 0) {
    const { node, at, depth } = stack.pop()!;
    const children = node.children;
    if (!Array.isArray(children)) continue;
    if (children.length > 0 && depth >= SCENE_LIMITS.maxDepth) {
      fail(
        abbreviatedPath(at, depth),
        `nodes are nested more than ${SCENE_LIMITS.maxDepth} levels deep (the limit)`,
      );
    }
    count += children.length;
    if (count > SCENE_LIMITS.maxNodes) {
      fail('root', `more than ${SCENE_LIMITS.maxNodes.toLocaleString('en-US')} nodes (the limit)`);
    }
    for (let i = children.length - 1; i >= 0; i--) {
      const child = children[i];
      if (!isRecord(child)) continue;
      const childAt = { parent: at, index: i };
      if (seen.has(child)) {
        fail(nodePathOf(childAt), 'the same node object appears twice (a cycle or shared subtree)');
      }
      seen.add(child);
      stack.push({ node: child, at: childAt, depth: depth + 1 });
    }
  }
}

// ---------------------------------------------------------------- 5. semantics

const LIGHT_ONLY: readonly Channel[] = ['color', 'intensity'];
const ALL_CHANNELS: readonly Channel[] = ['translation', 'rotation', 'scale', 'color', 'intensity'];

const KNOWN_TOP = new Set([
  '$schema',
  'format',
  'version',
  'name',
  'fps',
  'endFrame',
  'interpolation',
  'lighting',
  'root',
  'assets',
]);
const NODE_BASE = ['type', 'id', 'name', 'rotationMode', 'keys', 'children'];
const KNOWN_NODE: Record<SceneNode['type'], Set<string>> = {
  group: new Set(NODE_BASE),
  mesh: new Set([...NODE_BASE, 'primitive', 'material']),
  light: new Set([...NODE_BASE, 'light']),
};
const KNOWN_KEY = new Set(['frame', ...ALL_CHANNELS, 'curves']);
const KNOWN_CURVES = new Set(ALL_CHANNELS);
const KNOWN_CURVE = new Set(['interpolation', 'easing', 'handleType', 'handles']);
const KNOWN_HANDLES = new Set(['in', 'out']);
const KNOWN_ASSET = new Set(['name', 'mediaType', 'data']);
const KNOWN_MATERIAL = new Set(['color', 'ambient', 'specular', 'shininess', 'opacity']);
const KNOWN_LIGHT = new Set(['kind', 'distance', 'angleDeg', 'penumbra', 'ambient']);

/** Collects fields the schema stripped, to report them in one warning. */
class UnknownFields {
  count = 0;
  readonly examples: string[] = [];

  check(raw: Record<string, unknown>, known: ReadonlySet<string>, path: () => string): void {
    for (const field in raw) {
      if (known.has(field) || !Object.hasOwn(raw, field)) continue;
      this.count += 1;
      if (this.examples.length < 5) this.examples.push(childPath(path(), field));
    }
  }
}

/** Unknown fields of a key's curves (raw: the key as the file has it, already schema-checked). */
function checkCurveFields(
  rawKey: Record<string, unknown>,
  unknown: UnknownFields,
  path: () => string,
) {
  const curves = rawKey.curves;
  if (!isRecord(curves)) return;
  const at = () => `${path()}.curves`;
  unknown.check(curves, KNOWN_CURVES, at);
  for (const channel of ALL_CHANNELS) {
    const curve = curves[channel];
    if (!isRecord(curve)) continue;
    unknown.check(curve, KNOWN_CURVE, () => `${at()}.${channel}`);
    const handles = curve.handles;
    if (!Array.isArray(handles)) continue;
    for (let j = 0; j < handles.length; j++) {
      if (isRecord(handles[j])) {
        unknown.check(handles[j], KNOWN_HANDLES, () => `${at()}.${channel}.handles[${j}]`);
      }
    }
  }
}

function fmtVec(value: unknown): string {
  return Array.isArray(value) ? `[${value.join(', ')}]` : String(value);
}

/**
 * Key order, duplicate frames, light-only channels and the frame-0 key of one
 * node (validated by the schema already). Repairs in place; returns problems.
 */
function checkKeys(
  node: SceneNode,
  path: string,
  warn: WarningHandler,
  problems: SceneFormatProblem[],
): void {
  const keys = node.keys;
  const isLight = node.type === 'light';
  const curves = new CurveRules(node.rotationMode ?? 'quaternion');
  let ordered = true;
  let strippedLightChannels = 0;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i];
    if (i > 0 && key.frame <= keys[i - 1].frame) ordered = false;
    if (!isLight && (key.color !== undefined || key.intensity !== undefined)) {
      for (const ch of LIGHT_ONLY) delete key[ch];
      strippedLightChannels += 1;
    }
    // An object input may hold `rotation: undefined`, which zod passes through;
    // the document has no undefined-valued fields (they would not round-trip).
    for (const ch of ALL_CHANNELS) if (ch in key && key[ch] === undefined) delete key[ch];
    curves.visit(key, i);
  }
  curves.report(warn, path);
  if (strippedLightChannels > 0) {
    warn(
      `${path}.keys: removed color/intensity from ${strippedLightChannels} key(s) of a ${node.type} (only lights animate them)`,
    );
  }
  if (!ordered) {
    const order = keys.map((_, i) => i).sort((a, b) => keys[a].frame - keys[b].frame || a - b);
    let duplicates = false;
    for (let j = 1; j < order.length; j++) {
      const [a, b] = [order[j - 1], order[j]];
      if (keys[a].frame === keys[b].frame) {
        duplicates = true;
        problems.push({
          path: `${path}.keys[${b}].frame`,
          message: `two keys at frame ${keys[b].frame} (keys[${a}] is the other); keep one`,
        });
      }
    }
    if (duplicates) return;
    const sorted = order.map((i) => keys[i]);
    // Not splice(0, n, ...sorted): a spread of 150 000 keys overflows the stack.
    for (let i = 0; i < sorted.length; i++) keys[i] = sorted[i];
    warn(`${path}.keys: keys were not in frame order; sorted them`);
  }

  const channels = nodeChannels(node);
  let first = keys[0];
  const createdFirst = first === undefined || first.frame !== 0;
  if (createdFirst) {
    first = { frame: 0 };
    keys.unshift(first);
  }
  const filled: string[] = [];
  let defaults: Key | undefined;
  for (const channel of channels) {
    if (first[channel] !== undefined) continue;
    let source: Key | undefined;
    for (const key of keys) {
      if (key[channel] !== undefined) {
        source = key;
        break;
      }
    }
    let from: string;
    if (source === undefined) {
      defaults ??= { frame: 0, ...defaultState(node) };
      source = defaults;
      from = 'default';
    } else {
      from = `frame ${source.frame}`;
    }
    const value = source[channel];
    if (channel === 'intensity') first.intensity = value as number;
    else first[channel] = [...(value as number[])] as [number, number, number];
    filled.push(`${channel} ${fmtVec(first[channel])} (${from})`);
  }
  if (createdFirst) {
    warn(`${path}: no key at frame 0; added one with ${filled.join(', ')}`);
  } else if (filled.length > 0) {
    warn(`${path}.keys[0]: the frame-0 key lacked some channels; filled ${filled.join(', ')}`);
  }
}

/** What checkSemantics found: the problems to throw, and the assets the nodes use. */
export interface SemanticsResult {
  problems: SceneFormatProblem[];
  /** The referenced assets; undefined when the nodes use none. */
  assets: Record<string, Asset> | undefined;
}

export function checkSemantics(
  raw: Record<string, unknown>,
  root: SceneNode,
  fileAssets: Readonly<Record<string, Asset>>,
  warn: WarningHandler,
): SemanticsResult {
  const problems: SceneFormatProblem[] = [];
  const unknown = new UnknownFields();
  unknown.check(raw, KNOWN_TOP, () => '');
  const rawAssets = raw.assets;
  if (isRecord(rawAssets)) {
    for (const hash of Object.keys(rawAssets)) {
      const asset = rawAssets[hash];
      if (isRecord(asset)) unknown.check(asset, KNOWN_ASSET, () => childPath('assets', hash));
    }
  }
  const assetRules = new AssetRules(fileAssets);
  const ids = new Map<string, string>();
  const stack: { node: SceneNode; raw: Record<string, unknown>; at: NodeAt }[] = [
    { node: root, raw: raw.root as Record<string, unknown>, at: { parent: null, index: 0 } },
  ];
  while (stack.length > 0) {
    const { node, raw: rawNode, at } = stack.pop()!;
    const path = nodePathOf(at);
    const other = ids.get(node.id);
    if (other !== undefined) {
      problems.push({
        path: `${path}.id`,
        message: `duplicate id ${JSON.stringify(node.id)} (also used by ${other})`,
      });
    } else {
      ids.set(node.id, path);
    }

    unknown.check(rawNode, KNOWN_NODE[node.type], () => path);
    if ('rotationMode' in node && node.rotationMode === undefined) delete node.rotationMode;
    if (node.type === 'mesh') {
      const prim = rawNode.primitive as Record<string, unknown>;
      unknown.check(
        prim,
        new Set(['kind', ...Object.keys(node.primitive)]),
        () => `${path}.primitive`,
      );
      unknown.check(
        rawNode.material as Record<string, unknown>,
        KNOWN_MATERIAL,
        () => `${path}.material`,
      );
    } else if (node.type === 'light') {
      unknown.check(rawNode.light as Record<string, unknown>, KNOWN_LIGHT, () => `${path}.light`);
      const params = node.light as unknown as Record<string, unknown>;
      for (const field of KNOWN_LIGHT)
        if (field in params && params[field] === undefined) delete params[field];
    }
    assetRules.visit(node, path); // after the primitive's field check: it may replace it
    const rawKeys = rawNode.keys;
    if (Array.isArray(rawKeys)) {
      for (let i = 0; i < rawKeys.length; i++) {
        const rawKey = rawKeys[i] as Record<string, unknown>;
        unknown.check(rawKey, KNOWN_KEY, () => `${path}.keys[${i}]`);
        checkCurveFields(rawKey, unknown, () => `${path}.keys[${i}]`);
      }
    }

    checkKeys(node, path, warn, problems);

    const rawChildren = Array.isArray(rawNode.children) ? rawNode.children : [];
    for (let i = node.children.length - 1; i >= 0; i--) {
      stack.push({
        node: node.children[i],
        raw: rawChildren[i] as Record<string, unknown>,
        at: { parent: at, index: i },
      });
    }
  }
  if (unknown.count > 0) {
    const more = unknown.count > unknown.examples.length ? ', …' : '';
    warn(
      `ignored ${unknown.count} unknown field(s) (${unknown.examples.join(', ')}${more}); they are not kept when saving`,
    );
  }
  return { problems, assets: assetRules.finish(warn) };
}
