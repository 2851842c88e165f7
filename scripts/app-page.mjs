// One page of the served test build in the system Chromium, for the scripts that drive the real app
// (`npm run screenshot`, `screenshot:math`, `screenshot:compare`, `measure:exports`).
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';
import { serveBuiltApp } from './serve-app.mjs';

/**
 * Builds and serves the app, opens it at `viewport` (1 device px per CSS px), waits for the path editor and
 * runs `work(page)`; then closes the browser and the server. With `clock`, the page runs on Playwright's
 * fake clock from t = 1,000,000 ms, so a script's pictures are the same every time. With `failOnErrors`
 * (the default), a page error or console error makes the script fail once `work` is done.
 * @param {{ viewport: { width: number, height: number }, clock?: boolean, failOnErrors?: boolean }} options
 * @param {(page: import('playwright-core').Page) => Promise<void>} work
 */
export async function withAppPage({ viewport, clock = false, failOnErrors = true }, work) {
  const executablePath = findChromium();
  if (!executablePath) {
    console.error(HOW_TO_GET_CHROMIUM);
    process.exit(1);
  }
  const app = await serveBuiltApp();
  const browser = await chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS });
  try {
    const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    if (clock) await page.clock.install({ time: 1_000_000 });
    await page.goto(app.url, { waitUntil: 'load' });
    await page.getByLabel('Path editor').waitFor();
    // The test hook is installed once the whole app has started (after its first frame).
    await page.waitForFunction(() => window.__pathlab !== undefined);
    await work(page);
    if (failOnErrors && errors.length) throw new Error(`the page reported errors:\n${errors.join('\n')}`);
  } finally {
    await browser.close();
    await app.close();
  }
}
