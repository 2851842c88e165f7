import { afterAll, describe, expect, it } from 'vitest';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { longSerpentine, nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

const canvasPixels = async (page: Page): Promise<PNG> =>
  PNG.sync.read(await page.getByLabel('Path editor').screenshot());

describe('dragging a point of a long path', () => {
  it('defers the markers off screen while it moves, and ends with the markers and picture of a full recompute', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      // 8,000 points (31,996 markers along the path), the dragged one in the middle of the canvas.
      const start = await page.evaluate((points) => {
        const h = window.__pathlab!;
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 8, arcLength: true, density: 4 } });
        const mid = points[4000]!;
        h.state.view = { scale: 1, offsetX: 400 - mid.x, offsetY: 300 - mid.y };
        return { x: 400, y: 300 };
      }, longSerpentine(8_000));
      const pause = page.getByRole('button', { name: 'Pause', exact: true });
      if ((await pause.count()) > 0) await pause.click();
      await nextFrames(page);
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      await page.mouse.move(box.x + start.x, box.y + start.y);
      await page.mouse.down();
      const during: (number | null)[] = [];
      for (let k = 1; k <= 6; k++) {
        await page.mouse.move(box.x + start.x + 4 * k, box.y + start.y + 3 * k);
        during.push(await page.evaluate(() => window.__pathlab!.model.markerRuns?.length ?? null));
      }
      await page.mouse.up();
      await nextFrames(page);
      // While moving only some markers were current; now all of them are.
      for (const runs of during) expect(runs).not.toBeNull();
      const dragged = await page.evaluate(() => {
        const m = window.__pathlab!.model;
        return { runs: m.markerRuns, markers: Array.from(m.markers), moved: window.__pathlab!.store.doc.points[4000] };
      });
      expect(dragged.runs).toBeNull();
      // Point 4000 (row 20, column 0 at x = 10, y = 170) followed the pointer.
      expect(dragged.moved!.x - 10).toBeCloseTo(24, 0);
      expect(dragged.moved!.y - 170).toBeCloseTo(18, 0);
      const afterDrag = await canvasPixels(page);

      // The same document recomputed from scratch.
      const fresh = await page.evaluate(() => {
        const h = window.__pathlab!;
        const doc = h.store.doc;
        h.store.commit({ ...doc, points: doc.points.slice() });
        return { markers: Array.from(h.model.markers), length: h.model.arc.length, update: h.model.lastUpdate };
      });
      expect(fresh.update).toBe('full');
      expect(dragged.markers.length).toBe(fresh.markers.length);
      let worst = 0;
      for (let i = 0; i < fresh.markers.length; i++) {
        worst = Math.max(worst, Math.abs(dragged.markers[i]! - fresh.markers[i]!));
      }
      expect(worst).toBeLessThanOrEqual(1e-9 * fresh.length);
      await nextFrames(page);
      const recomputed = await canvasPixels(page);
      const { width, height } = recomputed;
      expect(pixelmatch(afterDrag.data, recomputed.data, null, width, height, { threshold: 0 })).toBe(0);
      expect(errors).toEqual([]);
    });
  }, 120_000);

  it('on a path of over 100,000 markers, a press rebuilds the layer before the first move, and shows the same picture', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      // 8,000 points at density 16: 127,985 markers along the path. Point 4000 (row 20, column 0) in the middle.
      await page.evaluate(
        (points) =>
          new Promise<void>((resolve) => {
            const h = window.__pathlab!;
            const stop = h.store.subscribe(() => {
              stop();
              resolve();
            });
            h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 8, arcLength: true, density: 16 } });
          }),
        longSerpentine(8_000),
      );
      const count = await page.evaluate(() => {
        const h = window.__pathlab!;
        const p = h.store.doc.points[4000]!;
        h.state.view = { scale: 1, offsetX: 400 - p.x, offsetY: 300 - p.y };
        h.requestRender();
        return h.model.markers.length / 2;
      });
      expect(count).toBe(127_985);
      await nextFrames(page);
      const rebuilds = () => page.evaluate(() => window.__pathlab!.staticRebuilds());
      const before = await canvasPixels(page);
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      await page.mouse.move(box.x + 400, box.y + 300);
      const r0 = await rebuilds();
      await page.mouse.down();
      await nextFrames(page);
      // Pressed: the layer was rebuilt without the point's region, which the frame draws over it.
      expect(await rebuilds()).toBe(r0 + 1);
      const held = await canvasPixels(page);
      const { width, height } = before;
      // Apart from the pressed point's neighbourhood (selected, and its neighbours drawn over the points after
      // them, as during any drag), the same pixels.
      const apart = (png: PNG): Uint8Array => {
        const data = Uint8Array.from(png.data);
        for (let y = 270; y < 330; y++) data.fill(255, 4 * (y * width + 370), 4 * (y * width + 430));
        return data;
      };
      expect(pixelmatch(apart(before), apart(held), null, width, height, { threshold: 0.1 })).toBeLessThanOrEqual(10);
      // The first move draws over that layer: no rebuild.
      await page.mouse.move(box.x + 404, box.y + 303);
      await nextFrames(page);
      expect(await rebuilds()).toBe(r0 + 1);
      // Back where it was and released: the markers are completed and the layer holds the whole path again.
      await page.mouse.move(box.x + 400, box.y + 300);
      await page.mouse.up();
      await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null, undefined, { timeout: 30_000 });
      await nextFrames(page);
      expect(await rebuilds()).toBeGreaterThan(r0 + 1);
      // A press and a release without a move leaves the picture as it was too.
      const r1 = await rebuilds();
      await page.mouse.down();
      await page.mouse.up();
      await nextFrames(page);
      await nextFrames(page);
      expect(await rebuilds()).toBe(r1 + 2);
      const released = await canvasPixels(page);
      expect(pixelmatch(apart(before), apart(released), null, width, height, { threshold: 0.1 })).toBeLessThanOrEqual(
        10,
      );
      expect(errors).toEqual([]);
    });
  }, 120_000);
});
