// serializeScene: the scene as pretty JSON in the current format version.
//
// A dedicated writer rather than JSON.stringify(…, null, 2) because:
// - number arrays stay on one line (`"rotation": [0, 90, 0]`): a key reads as
//   five lines instead of fourteen, and files diff well;
// - -0 is written as -0 (JSON.stringify writes 0), so parseScene(serializeScene(s))
//   deep-equals s even under Object.is;
// - fields come out in a fixed order and only the format's fields are
//   written, whatever else an in-memory node carries;
// - a non-finite number or a cyclic tree is an error naming the path, not a
//   silent `null` or a stack overflow;
// - format v2's additions cost nothing where unused: a key without curves is
//   written exactly as in version 1, a curve holds only the fields it has,
//   one line per channel, and only the assets some model mesh uses are
//   written, last, so the scene stays readable at the top of the file.
// It is written for speed (plain string appends, no per-value path tracking):
// the path of a bad number is found by a second walk only when one is met.

import { usedAssetKeys } from '../model/assets.ts';
import type { ReadonlyKey, ReadonlyScene, ReadonlySceneNode } from '../model/readonly.ts';
import { formatPath, type PathSegment, SceneFormatError } from './format-errors.ts';
import { keyCurves } from './format-write-curves.ts';
import { BadNumber, CHANNEL_FIELDS, num, text, vector } from './format-write-json.ts';
import { SCENE_FORMAT, SCENE_FORMAT_VERSION, SCENE_LIMITS } from './schema.ts';

const WRITE_SUMMARY = 'Cannot save the scene';

/** Any JSON-shaped value (primitive, material, light params), objects multi-line. */
function value(v: unknown, indent: string, fields?: readonly string[]): string {
  if (typeof v === 'number') return num(v);
  if (typeof v === 'string') return JSON.stringify(v);
  if (typeof v === 'boolean') return String(v);
  if (v === null || typeof v !== 'object') return 'null';
  const inner = `${indent}  `;
  if (Array.isArray(v)) {
    if (v.length === 0) return '[]';
    if (v.length <= 4 && v.every((x) => typeof x === 'number')) return `[${v.map(num).join(', ')}]`;
    return `[\n${v.map((x) => inner + value(x, inner)).join(',\n')}\n${indent}]`;
  }
  const obj = v as Record<string, unknown>;
  const names = (fields ?? Object.keys(obj)).filter(
    (name) => obj[name] !== undefined && typeof obj[name] !== 'function',
  );
  if (names.length === 0) return '{}';
  const body = names.map((name) => `${inner}${JSON.stringify(name)}: ${value(obj[name], inner)}`);
  return `{\n${body.join(',\n')}\n${indent}}`;
}

function key(k: ReadonlyKey, indent: string): string {
  const inner = `${indent}  `;
  let out = `{\n${inner}"frame": ${num(k.frame)}`;
  for (const channel of CHANNEL_FIELDS) {
    const v = k[channel];
    if (v === undefined) continue;
    out += `,\n${inner}"${channel}": ${typeof v === 'number' ? num(v) : vector(v)}`;
  }
  out += keyCurves(k, inner);
  return `${out}\n${indent}}`;
}

const MATERIAL_FIELDS = ['color', 'ambient', 'specular', 'shininess', 'opacity'];
const LIGHT_FIELDS = ['kind', 'distance', 'angleDeg', 'penumbra', 'ambient'];

function node(n: ReadonlySceneNode, indent: string, depth: number): string {
  if (depth > SCENE_LIMITS.maxDepth) throw new TooDeep();
  const inner = `${indent}  `;
  const item = `${inner}  `;
  let out = `{\n${inner}"id": ${text(n.id)},\n${inner}"name": ${text(n.name)},\n${inner}"type": ${text(n.type)}`;
  if (n.type === 'mesh') {
    const { kind, ...sizes } = n.primitive as unknown as Record<string, unknown>;
    out += `,\n${inner}"primitive": ${value({ kind, ...sizes }, inner)}`;
    out += `,\n${inner}"material": ${value(n.material, inner, MATERIAL_FIELDS)}`;
  } else if (n.type === 'light') {
    out += `,\n${inner}"light": ${value(n.light, inner, LIGHT_FIELDS)}`;
  }
  if (n.rotationMode !== undefined) out += `,\n${inner}"rotationMode": ${text(n.rotationMode)}`;
  out += `,\n${inner}"keys": `;
  if (n.keys.length === 0) out += '[]';
  else {
    out += '[\n';
    for (let i = 0; i < n.keys.length; i++) {
      if (i > 0) out += ',\n';
      out += item + key(n.keys[i], item);
    }
    out += `\n${inner}]`;
  }
  out += `,\n${inner}"children": `;
  if (n.children.length === 0) out += '[]';
  else {
    out += '[\n';
    for (let i = 0; i < n.children.length; i++) {
      if (i > 0) out += ',\n';
      out += item + node(n.children[i], item, depth + 1);
    }
    out += `\n${inner}]`;
  }
  return `${out}\n${indent}}`;
}

class TooDeep extends Error {}

/** The `assets` member (with its leading comma), or '' when no node uses one the scene has. */
function assets(scene: ReadonlyScene): string {
  const all = scene.assets;
  if (all === undefined) return '';
  const used = usedAssetKeys(scene);
  let body = '';
  for (const hash of Object.keys(all)) {
    if (!used.has(hash)) continue;
    const a = all[hash];
    body +=
      `${body === '' ? '' : ','}\n    ${text(hash)}: {\n      "name": ${text(a.name)},` +
      `\n      "mediaType": ${text(a.mediaType)},\n      "data": ${text(a.data)}\n    }`;
  }
  return body === '' ? '' : `,\n  "assets": {${body}\n  }`;
}

/** Path of the first non-finite number in `v` (only called after the writer met one). */
function findBadNumber(v: unknown, path: PathSegment[], depth = 0): string | undefined {
  if (typeof v === 'number') return Number.isFinite(v) ? undefined : formatPath(path);
  if (typeof v !== 'object' || v === null || depth > 4 * SCENE_LIMITS.maxDepth) return undefined;
  for (const [k, x] of Object.entries(v)) {
    const found = findBadNumber(x, [...path, Array.isArray(v) ? Number(k) : k], depth + 1);
    if (found !== undefined) return found;
  }
  return undefined;
}

/**
 * The scene as pretty JSON text (2-space indent, number arrays on one line,
 * trailing newline) in the current format version. parseScene(serializeScene(s))
 * deep-equals s for any valid s. Throws SceneFormatError for a non-finite
 * number or a tree deeper than the format allows (e.g. a node inside itself).
 */
export function serializeScene(scene: ReadonlyScene): string {
  try {
    return (
      `{\n  "format": ${text(SCENE_FORMAT)},\n  "version": ${SCENE_FORMAT_VERSION},` +
      `\n  "name": ${text(scene.name)},\n  "fps": ${num(scene.fps)},` +
      `\n  "endFrame": ${num(scene.endFrame)},\n  "interpolation": ${text(scene.interpolation)},` +
      (scene.lighting === undefined ? '' : `\n  "lighting": ${text(scene.lighting)},`) +
      `\n  "root": ${node(scene.root, '  ', 1)}${assets(scene)}\n}\n`
    );
  } catch (error) {
    if (error instanceof BadNumber) {
      const path = findBadNumber(scene, []) ?? '';
      throw new SceneFormatError([{ path, message: 'not a finite number' }], {
        summary: WRITE_SUMMARY,
      });
    }
    if (error instanceof TooDeep) {
      throw new SceneFormatError(
        [
          {
            path: 'root',
            message: `nodes nested more than ${SCENE_LIMITS.maxDepth} levels deep (is a node its own descendant?)`,
          },
        ],
        { summary: WRITE_SUMMARY },
      );
    }
    throw new SceneFormatError(
      [{ path: '', message: error instanceof Error ? error.message : String(error) }],
      { summary: WRITE_SUMMARY, cause: error },
    );
  }
}
