// Optional V8 CPU profiles of benchmark steps, for finding where a step's
// time goes: with BENCH_PROFILE=<folder> set, `profiled(page, name, act)`
// records the page's main thread while `act` runs (Chrome DevTools Protocol,
// Profiler domain, 100 µs sampling) and writes `<folder>/<name>.cpuprofile`
// (open it in Chrome DevTools ▸ Performance, or summarise it with
// `npx tsx bench/browser/profile.ts <file>`: self time per function). Without
// BENCH_PROFILE it just runs `act`: the timed figures never include the
// profiler's overhead unless asked for.

import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';

const folder = process.env.BENCH_PROFILE;

/** Sampling interval, µs: fine enough for 5–50 ms steps. */
const SAMPLING_US = 100;

export async function profiled<T>(page: Page, name: string, act: () => Promise<T>): Promise<T> {
  if (folder === undefined || folder === '') return act();
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: SAMPLING_US });
  await cdp.send('Profiler.start');
  const result = await act();
  const { profile } = await cdp.send('Profiler.stop');
  await cdp.detach();
  mkdirSync(folder, { recursive: true });
  writeFileSync(join(folder, `${name}.cpuprofile`), JSON.stringify(profile));
  return result;
}

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number };
  children?: number[];
}

/** Self time (ms) per function of a .cpuprofile, largest first. */
export function selfTimes(text: string): { name: string; selfMs: number; totalMs: number }[] {
  const profile = JSON.parse(text) as {
    nodes: ProfileNode[];
    samples: number[];
    timeDeltas: number[];
  };
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const label = (n: ProfileNode) => {
    const file = n.callFrame.url.split('/').at(-1) ?? '';
    return `${n.callFrame.functionName || '(anonymous)'} ${file}:${n.callFrame.lineNumber + 1}`;
  };
  const self = new Map<string, number>();
  const total = new Map<string, number>();
  for (let i = 0; i < profile.samples.length; i++) {
    const ms = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    const leaf = byId.get(profile.samples[i])!;
    self.set(label(leaf), (self.get(label(leaf)) ?? 0) + ms);
    // Total: every distinct function on the stack once.
    const seen = new Set<string>();
    for (let id: number | undefined = leaf.id; id !== undefined; id = parent.get(id)) {
      const l = label(byId.get(id)!);
      if (seen.has(l)) continue;
      seen.add(l);
      total.set(l, (total.get(l) ?? 0) + ms);
    }
  }
  return [...self.entries()]
    .map(([name, selfMs]) => ({ name, selfMs, totalMs: total.get(name) ?? 0 }))
    .concat(
      [...total.entries()]
        .filter(([name]) => !self.has(name))
        .map(([name, totalMs]) => ({ name, selfMs: 0, totalMs })),
    )
    .sort((a, b) => b.totalMs - a.totalMs);
}

// `npx tsx bench/browser/profile.ts <file.cpuprofile> [rows]`: the table.
if (process.argv[1]?.endsWith('profile.ts') && process.argv[2] !== undefined) {
  const rows = Number(process.argv[3] ?? 40);
  console.log('total ms | self ms | function');
  for (const r of selfTimes(readFileSync(process.argv[2], 'utf8')).slice(0, rows)) {
    console.log(
      `${r.totalMs.toFixed(1).padStart(8)} | ${r.selfMs.toFixed(1).padStart(7)} | ${r.name}`,
    );
  }
}
