// glTF interchange in Node: exportGlb of the 1000-node × 100-key bench scene
// (goal ≤ 1 s), next to serializeScene of the same document as the peer (our
// own save: the same data written as JSON); readGltfModel of that scene's
// ~10 MB cubic export (goal ≤ 1 s), next to three.js's GLTFLoader.parse of the
// same bytes as the peer (what an app pays to load it). CPU time (process.cpuUsage), as
// the other long iterations; the two sides alternate, so a burst of load
// from another process hits both. exportGlb is async (gltf-transform's
// writer), hence this small loop instead of harness.ts's synchronous
// tinybench rounds.

import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { exportGlb, readGltfModel } from '../src/gltf/index.ts';
import { type Scene, serializeScene } from '../src/scene/index.ts';
import { fmt, formatTable } from './harness.ts';

function cpuMs(): number {
  const usage = process.cpuUsage();
  return (usage.user + usage.system) / 1000;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

export interface GltfBenchRow {
  label: string;
  oursMs: number;
  peerMs: number;
  /** Bytes of the .glb written. */
  bytes: number;
}

/** Median CPU ms of `exportGlb(scene)` and `serializeScene(scene)` over `rounds` alternating rounds. */
export async function measureExport(scene: Scene, rounds: number): Promise<GltfBenchRow[]> {
  const rows: GltfBenchRow[] = [];
  for (const interpolation of ['linear', 'catmull-rom'] as const) {
    const ours: number[] = [];
    const peer: number[] = [];
    let bytes = 0;
    await exportGlb(scene, { interpolation }); // warm-up
    for (let round = 0; round < rounds; round++) {
      const exportOnce = async () => {
        const t0 = cpuMs();
        bytes = (await exportGlb(scene, { interpolation })).bytes.length;
        ours.push(cpuMs() - t0);
      };
      const serializeOnce = () => {
        const t0 = cpuMs();
        if (serializeScene(scene).length === 0) throw new Error('empty document');
        peer.push(cpuMs() - t0);
      };
      if (round % 2 === 0) {
        await exportOnce();
        serializeOnce();
      } else {
        serializeOnce();
        await exportOnce();
      }
    }
    rows.push({
      label: `export ${interpolation}`,
      oursMs: median(ours),
      peerMs: median(peer),
      bytes,
    });
  }
  return rows;
}

/**
 * Median CPU ms of importing the scene's cubic .glb into a linear scene (every
 * CUBICSPLINE channel resampled per frame) and of GLTFLoader.parse on it.
 */
export async function measureImport(scene: Scene, rounds: number): Promise<GltfBenchRow[]> {
  const { bytes } = await exportGlb(scene, { interpolation: 'catmull-rom' });
  const ours: number[] = [];
  const peer: number[] = [];
  const importOnce = async () => {
    const t0 = cpuMs();
    await readGltfModel(bytes, 'bench.glb', { fps: scene.fps, interpolation: 'linear' });
    ours.push(cpuMs() - t0);
  };
  const threeOnce = async () => {
    const t0 = cpuMs();
    const buffer = bytes.slice().buffer;
    await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
    peer.push(cpuMs() - t0);
  };
  for (let round = 0; round < rounds; round++) {
    if (round % 2 === 0) {
      await importOnce();
      await threeOnce();
    } else {
      await threeOnce();
      await importOnce();
    }
  }
  return [
    { label: 'import cubic .glb', oursMs: median(ours), peerMs: median(peer), bytes: bytes.length },
  ];
}

/**
 * A table of rows measured against their peer (goal: ours ≤ 1 s); `columns`
 * names ours and the peer; `target` records a goal and returns its two cells
 * (as in run.ts).
 */
export function gltfTable(
  columns: [ours: string, peer: string],
  rows: GltfBenchRow[],
  target: (label: string, measured: number, limit: number) => string[],
): string {
  return formatTable(
    ['case', `${columns[0]} ms`, `${columns[1]} ms`, 'ratio', '.glb MB', 'target', 'met?'],
    rows.map((row) => [
      row.label,
      fmt(row.oursMs),
      fmt(row.peerMs),
      fmt(row.oursMs / row.peerMs),
      fmt(row.bytes / 1e6),
      ...target(`glTF ${row.label}: ms`, row.oursMs, 1000),
    ]),
  );
}
