// `npm run bench:browser` (= playwright test -c bench/browser/playwright.config.ts):
// the editor's in-browser benchmark. Not part of `npm test`: it is a report,
// it takes a few minutes, and its numbers only mean something on a quiet
// machine. See bench/browser/README.md.
//
// Same Chromium and flags as the e2e tests (never downloaded; see
// tests/e2e/browser.mjs), a production build in its own folder served by
// `vite preview` on its own port, so it can run beside the e2e suite.

import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../../tests/e2e/browser.mjs';

const chromium = findChromium();
// BENCH_PORT lets two checkouts run the benchmark side by side (each builds into its own folder).
const port = Number(process.env.BENCH_PORT ?? 4185);
const outDir =
  port === 4185 ? 'node_modules/.cache/bench-dist' : `node_modules/.cache/bench-dist-${port}`;
// A CPU-profiling run (bench/browser/profile.ts) builds unminified, so the profiles name functions.
const minify = process.env.BENCH_PROFILE ? ' --minify false' : '';
/** The repository root: vite runs there (index.html, vite.config.ts). */
const root = new URL('../..', import.meta.url).pathname;

export default defineConfig({
  testDir: '.',
  testMatch: '*.bench.ts',
  fullyParallel: false,
  workers: 1,
  retries: 0,
  // One test opens a 25 MB scene, plays, scrubs 300 frames and pokes the
  // outliner: about a minute on a quiet 2-core machine, several on a busy one.
  timeout: 15 * 60_000,
  expect: { timeout: 60_000 },
  reporter: [['list']],
  outputDir: `${root}node_modules/.cache/bench-results`,
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    trace: 'off',
    launchOptions: {
      executablePath: chromium?.path,
      args: [
        ...CHROMIUM_ARGS,
        // Keep rAF and timers at full rate even if the window counts as hidden.
        '--disable-background-timer-throttling',
        '--disable-renderer-backgrounding',
        '--disable-backgrounding-occluded-windows',
      ],
    },
  },
  projects: [{ name: 'chromium', use: { browserName: 'chromium' } }],
  webServer: {
    command: `npx vite build --logLevel error --bypass-lock --outDir ${outDir} --emptyOutDir${minify} && npx vite preview --bypass-lock --outDir ${outDir} --port ${port} --strictPort --host 127.0.0.1`,
    cwd: root,
    url: `http://127.0.0.1:${port}`,
    reuseExistingServer: false,
    timeout: 180_000,
  },
});
