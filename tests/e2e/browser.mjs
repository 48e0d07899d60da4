// Finds the Chromium that Playwright should drive, without ever downloading one:
// $CHROMIUM_PATH, else /usr/bin/chromium, else a browser Playwright itself
// installed (`npx playwright install chromium`). Shared by playwright.config.ts
// and check-browser.mjs so both agree.
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

/** @returns {{ path: string | undefined, source: string } | null} */
export function findChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) return existsSync(fromEnv) ? { path: fromEnv, source: 'CHROMIUM_PATH' } : null;
  if (existsSync('/usr/bin/chromium')) return { path: '/usr/bin/chromium', source: 'system' };
  try {
    const own = chromium.executablePath();
    if (own && existsSync(own)) return { path: undefined, source: 'playwright' };
  } catch {
    // Playwright throws when it has no browser of its own: fall through.
  }
  return null;
}

/** Chromium flags for this network-less machine, shared by the test and bench configs. */
export const CHROMIUM_ARGS = [
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
  '--enable-unsafe-swiftshader',
];
