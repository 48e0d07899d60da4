// The rules of the scene's embedded files (format v2 `assets`) that the schema
// cannot express, for parseScene (format-rules.ts, format.ts):
// - a 'model' mesh whose asset the file lacks becomes a placeholder (a wire
//   box) with a warning; the node, its keys and its children are kept;
// - an asset no node references is dropped with a warning (the writer would
//   not save it anyway);
// - all assets together are at most SCENE_LIMITS.maxTotalAssetBytes, and the
//   rest of the text at most SCENE_LIMITS.maxTextLength (an asset-bearing file
//   may be larger than a plain one only by its assets; scenes/README.md).
// The asset keys are SHA-256 hex digests by contract; the loader does not
// recompute them (the Web Crypto digest is asynchronous, parseScene is not).

import type { Asset, SceneNode, WarningHandler } from '../model/types.ts';
import { fail } from './format-errors.ts';
import { base64ByteLength, SCENE_LIMITS } from './schema.ts';

const MB = 1_000_000;
const MIB = 1024 * 1024;

function megabytes(bytes: number): string {
  return `${(bytes / MB).toFixed(1)} MB`;
}

/** Collects the assets the nodes reference; repairs nodes whose asset is missing. */
export class AssetRules {
  private readonly referenced = new Set<string>();
  private missing = 0;
  private readonly examples: string[] = [];

  constructor(private readonly assets: Readonly<Record<string, Asset>>) {}

  visit(node: SceneNode, path: string): void {
    if (node.type !== 'mesh' || node.primitive.kind !== 'model') return;
    const hash = node.primitive.asset;
    if (Object.hasOwn(this.assets, hash)) {
      this.referenced.add(hash);
      return;
    }
    this.missing += 1;
    if (this.examples.length < 3) this.examples.push(`${path} (asset ${hash.slice(0, 12)}…)`);
    node.primitive = { kind: 'placeholder', sourceType: 'model' };
  }

  /** The referenced assets (undefined when none), after reporting what was repaired. */
  finish(warn: WarningHandler): Record<string, Asset> | undefined {
    if (this.missing > 0) {
      const more = this.missing > this.examples.length ? ', …' : '';
      warn(
        `${this.missing} model mesh(es) refer to an embedded model the file does not contain ` +
          `(${this.examples.join(', ')}${more}); they are drawn as placeholder boxes`,
      );
    }
    const kept: Record<string, Asset> = {};
    const dropped: string[] = [];
    let total = 0;
    for (const hash of Object.keys(this.assets)) {
      const asset = this.assets[hash];
      if (!this.referenced.has(hash)) {
        dropped.push(`"${asset.name}"`);
        continue;
      }
      total += base64ByteLength(asset.data);
      kept[hash] = asset;
    }
    if (total > SCENE_LIMITS.maxTotalAssetBytes) {
      fail(
        'assets',
        `the embedded models are ${(total / MIB).toFixed(1)} MiB in all; the limit is ${SCENE_LIMITS.maxTotalAssetBytes / MIB} MiB`,
      );
    }
    if (dropped.length > 0) {
      const shown = dropped.slice(0, 3).join(', ') + (dropped.length > 3 ? ', …' : '');
      warn(
        `assets: dropped ${dropped.length} embedded model(s) no node uses (${shown}); they are not kept when saving`,
      );
    }
    return this.referenced.size === 0 ? undefined : kept;
  }
}

/** Characters of the text that are not embedded model data (the part maxTextLength bounds). */
export function checkSceneTextSize(textLength: number, assets: Readonly<Record<string, Asset>>) {
  let assetChars = 0;
  for (const hash of Object.keys(assets)) assetChars += assets[hash].data.length;
  const sceneChars = textLength - assetChars;
  if (sceneChars > SCENE_LIMITS.maxTextLength) {
    fail(
      '',
      `the file is ${megabytes(sceneChars)} without its embedded models; the limit is ${megabytes(SCENE_LIMITS.maxTextLength)}`,
    );
  }
}
