import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './tests/e2e/browser.mjs';

// The browser is never downloaded: see tests/e2e/browser.mjs for the search order.
const chromium = findChromium();
const port = Number(process.env.E2E_PORT ?? 4173);
const outDir = `node_modules/.cache/e2e-dist-${port}`;

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.ts',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 10_000, toHaveScreenshot: { maxDiffPixelRatio: 0.002 } },
  forbidOnly: !!process.env.CI,
  reporter: process.env.CI ? [['list']] : [['list'], ['html', { open: 'never' }]],
  // One baseline per test and name, independent of the platform suffix.
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    trace: 'retain-on-failure',
    launchOptions: {
      executablePath: chromium?.path,
      // This machine has no network: keep Chromium from trying to reach one.
      args: CHROMIUM_ARGS,
    },
  },
  projects: [{ name: 'chromium', use: { browserName: 'chromium' } }],
  webServer: {
    // A production build served by `vite preview`: no dependency re-optimising
    // reloads mid-test, and the tests see what users get.
    // Each port builds into its own folder (under node_modules/.cache, never
    // committed) so that parallel runs on different ports don't clobber each
    // other's build; --bypass-lock lets such runs coexist with a dev server.
    command: `npx vite build --logLevel error --bypass-lock --outDir ${outDir} --emptyOutDir && npx vite preview --bypass-lock --outDir ${outDir} --port ${port} --strictPort --host 127.0.0.1`,
    url: `http://127.0.0.1:${port}`,
    reuseExistingServer: false,
    timeout: 180_000,
  },
});
