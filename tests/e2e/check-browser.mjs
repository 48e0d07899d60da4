// Fails `npm run test:e2e` with one clear line when no Chromium can be found.
import { findChromium } from './browser.mjs';

if (!findChromium()) {
  const env = process.env.CHROMIUM_PATH;
  console.error(
    env
      ? `No Chromium at CHROMIUM_PATH=${env}: fix the path, or unset it to use /usr/bin/chromium.`
      : 'No Chromium found for the browser tests: install one with `apt-get install chromium` (or `npx playwright install chromium`), or set CHROMIUM_PATH.',
  );
  process.exit(1);
}
