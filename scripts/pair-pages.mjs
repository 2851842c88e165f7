// Shared by the paired benchmarks (bench-drag-pair, bench-redraw-pair): two checkouts of the app built in
// test mode (the test hook, window.__pathlab) and served side by side, each opened in its own page of one
// headless Chromium, so that runs alternating between the two see the same machine load.
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM_ARGS, findChromium } from './find-chromium.mjs';
import { serpentine } from './serpentine.mjs';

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
    // The test hook is installed once the whole app has started (after its first frame).
    await page.waitForFunction(() => window.__pathlab !== undefined);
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

/**
 * Loads the 1,000-point serpentine (`n` points) at `grain` into a page, pauses the sprite and flushes every
 * frame (a 1-pixel read-back after drawing), as the redraw benchmarks measure.
 */
export async function loadSerpentine(page, n, grain) {
  await page.evaluate(
    ({ points, grain }) => {
      const h = window.__pathlab;
      h.store.commit({ points, settings: { ...h.store.doc.settings, grain } });
      h.frameOptions.flush = true;
      const pause = [...document.querySelectorAll('button')].find((b) => b.textContent?.trim() === 'Pause');
      pause?.click();
    },
    { points: serpentine(n), grain },
  );
}

/**
 * One redraw of `kind` in a page, resolved with the longest frame work after it, ms: `redraw` (a settings
 * commit that changes nothing, with a copy of the view: the static layer alone, all of it), `settings` (the
 * same, the view kept), `tension` or `grain` (a full recompute and redraw).
 */
export function redrawOnce(page, kind) {
  return page.evaluate(
    (kind) =>
      new Promise((resolve) => {
        const h = window.__pathlab;
        const doc = h.store.doc;
        h.frameTimes.length = 0;
        if (kind === 'tension')
          h.store.commit({ ...doc, settings: { ...doc.settings, tension: doc.settings.tension === 0.5 ? 0.55 : 0.5 } });
        else if (kind === 'grain')
          h.store.commit({ ...doc, settings: { ...doc.settings, grain: doc.settings.grain === 64 ? 63 : 64 } });
        else {
          // A full redraw: a copy of the view (same values), so that no part of the layer cached for the
          // view (base, points) is kept either, as after a load, an undo of an edit, a pan or a zoom.
          if (kind === 'redraw') h.state.view = { ...h.state.view };
          h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
        }
        // Until the static layer's redraw is done (one frame, or a few when a large document's is spread over
        // frames: staticLayer.ts), then one frame more: the longest frame's work among them.
        // (At most 60 frames.)
        const rebuilds = h.staticRebuilds();
        let frames = 0;
        const wait = () =>
          requestAnimationFrame(() =>
            h.staticRebuilds() > rebuilds || ++frames > 60
              ? requestAnimationFrame(() => resolve(Math.max(...h.frameTimes)))
              : wait(),
          );
        wait();
      }),
    kind,
  );
}
