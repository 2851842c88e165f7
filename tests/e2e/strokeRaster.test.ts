import { afterAll, describe, expect, it } from 'vitest';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

/**
 * Redraws the static layer (a settings change): the reference strokes every sample with the context and
 * draws every point and marker one by one (exactCurve, exactDrawing); the other is the app's drawing (the
 * curve stroked in software, points and markers at screen resolution).
 */
async function redraw(page: Page, reference: boolean): Promise<PNG> {
  await page.evaluate((exact) => {
    const h = window.__pathlab!;
    h.frameOptions.exactCurve = exact;
    h.frameOptions.exactDrawing = exact;
    const doc = h.store.doc;
    h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
  }, reference);
  await nextFrames(page);
  return PNG.sync.read(await page.getByLabel('Path editor').screenshot());
}

/** Pixels that differ between the reference and the app's drawing, the pixels drawn, and the total. */
async function compare(page: Page, name: string): Promise<{ differing: number; drawn: number; total: number }> {
  const exact = await redraw(page, true);
  const drawn = await redraw(page, false);
  const { width, height } = exact;
  const diff = new PNG({ width, height });
  const differing = pixelmatch(exact.data, drawn.data, diff.data, width, height, { threshold: 0.1 });
  if (process.env.DEBUG_PNG) {
    const fs = await import('node:fs');
    fs.writeFileSync(`test-results/stroke-${name}-exact.png`, PNG.sync.write(exact));
    fs.writeFileSync(`test-results/stroke-${name}-drawn.png`, PNG.sync.write(drawn));
    fs.writeFileSync(`test-results/stroke-${name}-diff.png`, PNG.sync.write(diff));
    console.log(`${name}: ${differing} of ${width * height} pixels differ`);
  }
  // Not the empty canvas: the curve (teal) and the points' outlines (dark) have little red.
  let dark = 0;
  for (let i = 0; i < exact.data.length; i += 4) if (exact.data[i]! < 200) dark++;
  return { differing, drawn: dark, total: width * height };
}

describe('the curve stroked in software draws the picture the canvas stroke draws', () => {
  it('a 1,000-point serpentine at grain 64 (with and without markers and polygon), and a wild seeded path zoomed in, differ by a few anti-aliasing pixels', async () => {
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
      const serpentine = await compare(page, 'serpentine');
      // The curve alone, which the markers and the polygon otherwise mostly cover.
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const doc = h.store.doc;
        h.store.commit({ ...doc, settings: { ...doc.settings, showMarkers: false, showPolygon: false } });
      });
      const curve = await compare(page, 'curve');

      await page.evaluate(() => {
        const h = window.__pathlab!;
        // A seeded LCG: 60 points scattered over 400 × 300 px, full of loops and near-cusps, zoomed 3×.
        let seed = 12345;
        const random = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
        const points = Array.from({ length: 60 }, () => ({ x: random() * 400, y: random() * 300 }));
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 128 } });
        h.state.view = { scale: 3, offsetX: -200, offsetY: -100 };
      });
      const wild = await compare(page, 'wild');
      for (const p of [serpentine, curve, wild]) {
        expect(p.drawn).toBeGreaterThan(0.02 * p.total);
        expect(p.differing).toBeLessThanOrEqual(0.0005 * p.total);
      }
      expect(errors).toEqual([]);
    });
  });
});
