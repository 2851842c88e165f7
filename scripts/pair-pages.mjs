// Shared by the paired benchmarks (bench-drag-pair, bench-redraw-pair): two checkouts of the app built in
// test mode (the test hook, window.__pathlab) and served side by side, each opened in its own page of one
// headless Chromium, so that runs alternating between the two see the same machine load.
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM_ARGS, findChromium } from './find-chromium.mjs';

/**
 * Builds and serves each of `roots`, and opens a 1280 × 800 page on each once its editor is there. Returns
 * the pages (in the order of `roots`) and `close()`, which closes the browser and the servers. `minify: false`
 * keeps the functions' names (for CPU profiles).
 */
export async function openPairPages(roots, { minify = true } = {}) {
  const browser = await chromium.launch({ executablePath: findChromium(), headless: true, args: CHROMIUM_ARGS });
  const pages = [];
  const servers = [];
  for (const root of roots) {
    const outDir = mkdtempSync(join(tmpdir(), 'prof-'));
    await build({ root, mode: 'test', logLevel: 'warn', build: { outDir, emptyOutDir: true, minify } });
    const server = await preview({
      root,
      logLevel: 'warn',
      build: { outDir },
      preview: { host: '127.0.0.1', port: 0, open: false },
    });
    servers.push(server);
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(server.resolvedUrls.local[0]);
    await page.getByLabel('Path editor').waitFor();
    pages.push(page);
  }
  return {
    pages,
    close: async () => {
      await browser.close();
      for (const s of servers) s.httpServer.close();
    },
  };
}
