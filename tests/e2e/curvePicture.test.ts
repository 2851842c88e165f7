import { afterAll, describe, expect, it } from 'vitest';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

/** The canvas as the frame shows it, decoded. */
async function canvasPixels(page: Page): Promise<PNG> {
  return PNG.sync.read(await page.getByLabel('Path editor').screenshot());
}

/** Redraws the static layer (a settings change) with every sample stroked or the simplified curve. */
async function redraw(page: Page, exactCurve: boolean): Promise<PNG> {
  await page.evaluate((exact) => {
    const h = window.__pathlab!;
    h.frameOptions.exactCurve = exact;
    const doc = h.store.doc;
    h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
  }, exactCurve);
  await nextFrames(page);
  return canvasPixels(page);
}

/** Pixels that differ between the simplified curve and every sample stroked, and the canvas's pixel count. */
async function difference(page: Page): Promise<{ differing: number; total: number }> {
  const exact = await redraw(page, true);
  const simplified = await redraw(page, false);
  const { width, height } = exact;
  const differing = pixelmatch(exact.data, simplified.data, null, width, height, { threshold: 0.1 });
  return { differing, total: width * height };
}

describe('the simplified curve draws the picture of every sample', () => {
  it('a 1,000-point serpentine at grain 64, and a wild seeded path zoomed in, differ by a few anti-aliasing pixels', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const points = [];
        for (let i = 0; i < 1000; i++) {
          const row = Math.floor(i / 40);
          const k = i % 40;
          const col = row % 2 === 0 ? k : 39 - k;
          points.push({ x: 30 + col * 22, y: 25 + row * 30 + (k % 2) * 8 });
        }
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 64 } });
        h.state.view = { scale: 1, offsetX: 0, offsetY: 0 };
      });
      const serpentine = await difference(page);
      expect(serpentine.differing).toBeLessThanOrEqual(0.0005 * serpentine.total);

      await page.evaluate(() => {
        const h = window.__pathlab!;
        // A seeded LCG: 60 points scattered over 400 × 300 px, full of loops and near-cusps, zoomed 3×.
        let seed = 12345;
        const random = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
        const points = Array.from({ length: 60 }, () => ({ x: random() * 400, y: random() * 300 }));
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 128 } });
        h.state.view = { scale: 3, offsetX: -200, offsetY: -100 };
      });
      const wild = await difference(page);
      expect(wild.differing).toBeLessThanOrEqual(0.0005 * wild.total);
      expect(errors).toEqual([]);
    });
  });
});
