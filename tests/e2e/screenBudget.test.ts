import { afterAll, describe, expect, it } from 'vitest';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { longSerpentine, nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

/** Redraws the static layer (a settings change), drawing everything one by one or within the screen budget. */
async function redraw(page: Page, exactDrawing: boolean): Promise<PNG> {
  await page.evaluate((exact) => {
    const h = window.__pathlab!;
    h.frameOptions.exactDrawing = exact;
    const doc = h.store.doc;
    h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
  }, exactDrawing);
  await nextFrames(page);
  return PNG.sync.read(await page.getByLabel('Path editor').screenshot());
}

describe('drawing bounded by what is on the canvas keeps the picture', () => {
  it('a dense 6,000-point path half off the canvas, and the same path zoomed out and far out, differ by a few anti-aliasing pixels', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await page.evaluate(() => {
        const h = window.__pathlab!;
        // 60 rows of 100 points 8 px apart: more points and markers on the canvas than the budgets.
        const points = [];
        for (let i = 0; i < 6000; i++) {
          const row = Math.floor(i / 100);
          const k = i % 100;
          points.push({ x: 10 + (row % 2 === 0 ? k : 99 - k) * 8, y: 10 + row * 10 + (k % 2) * 4 });
        }
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 8 } });
        h.state.view = { scale: 1.5, offsetX: -300, offsetY: -250 };
      });
      const pictures: { differing: number; total: number; drawn: number; least: number }[] = [];
      // least: the part of the canvas the path covers at least.
      for (const { least, ...view } of [
        { scale: 1.5, offsetX: -300, offsetY: -250, least: 0.05 },
        { scale: 0.6, offsetX: 20, offsetY: 20, least: 0.05 },
        // Zoomed out as a long path framed whole: dots a pixel apart, dozens stacked on each pixel.
        { scale: 0.15, offsetX: 100, offsetY: 60, least: 0.01 },
      ]) {
        await page.evaluate((v) => {
          window.__pathlab!.state.view = v;
        }, view);
        const exact = await redraw(page, true);
        const budgeted = await redraw(page, false);
        const { width, height } = exact;
        const diff = new PNG({ width, height });
        const differing = pixelmatch(exact.data, budgeted.data, diff.data, width, height, { threshold: 0.1 });
        if (process.env.DEBUG_PNG) {
          const fs = await import('node:fs');
          fs.writeFileSync(`test-results/budget-${view.scale}-exact.png`, PNG.sync.write(exact));
          fs.writeFileSync(`test-results/budget-${view.scale}-budget.png`, PNG.sync.write(budgeted));
          fs.writeFileSync(`test-results/budget-${view.scale}-diff.png`, PNG.sync.write(diff));
          console.log(`zoom ${view.scale}: ${differing} of ${width * height} pixels differ`);
        }
        // Something was drawn: the picture is not the empty canvas.
        let drawn = 0;
        for (let i = 0; i < exact.data.length; i += 4) if (exact.data[i]! < 200) drawn++;
        pictures.push({ differing, total: width * height, drawn, least });
      }
      for (const p of pictures) {
        expect(p.drawn).toBeGreaterThan(p.least * p.total);
        expect(p.differing).toBeLessThanOrEqual(0.0005 * p.total);
      }
      expect(errors).toEqual([]);
    });
  });

  it('a long path zoomed far out, mid-drag with its markers along the path, differs by a few anti-aliasing pixels', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      // 8,000 points, markers along the path (31,996): while a point moves they all move, and the frame
      // draws them between the layer and its points, leaving out what the points cover.
      await page.evaluate((points) => {
        const h = window.__pathlab!;
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 8, arcLength: true, density: 4 } });
        h.state.view = { scale: 0.3, offsetX: 60, offsetY: 60 };
      }, longSerpentine(8_000));
      const pause = page.getByRole('button', { name: 'Pause', exact: true });
      if ((await pause.count()) > 0) await pause.click();
      await nextFrames(page);
      // Point 4,100 (row 20, column 100), dragged 30 px to the right and down.
      const at = { x: 60 + 0.3 * (10 + 100 * 6), y: 60 + 0.3 * (10 + 20 * 8) };
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      await page.mouse.move(box.x + at.x, box.y + at.y);
      await page.mouse.down();
      const moveTo = (k: number) => page.mouse.move(box.x + at.x + 5 * k, box.y + at.y + 5 * k);
      for (let k = 1; k <= 6; k++) await moveTo(k);
      await nextFrames(page);
      const shot = async (exact: boolean): Promise<PNG> => {
        await page.evaluate((e) => {
          const h = window.__pathlab!;
          h.frameOptions.exactDrawing = e;
          // A copy of the view: the layer redraws all it holds at the next frame, the drag going on.
          h.state.view = { ...h.state.view };
        }, exact);
        // The point goes back and comes to the same place again: a frame, and the same document.
        await moveTo(5);
        await moveTo(6);
        await nextFrames(page);
        return PNG.sync.read(await page.getByLabel('Path editor').screenshot());
      };
      /** How many markers are current (the drag defers the others). */
      const current = (): Promise<number> =>
        page.evaluate(() => {
          const runs = window.__pathlab!.model.markerRuns;
          let n = 0;
          for (let p = 0; runs && p < runs.length; p += 2) n += runs[p + 1]! - runs[p]!;
          return n;
        });
      const budgeted = await shot(false);
      const state = await page.evaluate(() => ({
        split: window.__pathlab!.model.markerRuns !== null,
        moved: window.__pathlab!.store.doc.points.some((p, i) => i >= 4000 && i < 4200 && p.y > 200),
      }));
      const currentBudgeted = await current();
      const exact = await shot(true);
      // Drawn one by one, the points leave nothing known opaque: every marker on the canvas is current.
      const currentExact = await current();
      expect(currentBudgeted).toBeLessThan(currentExact / 2);
      await page.evaluate(() => {
        window.__pathlab!.frameOptions.exactDrawing = false;
      });
      await page.mouse.up();
      expect(state).toEqual({ split: true, moved: true });
      const { width, height } = exact;
      const differing = pixelmatch(exact.data, budgeted.data, null, width, height, { threshold: 0.1 });
      let drawn = 0;
      for (let i = 0; i < exact.data.length; i += 4) if (exact.data[i]! < 200) drawn++;
      if (process.env.DEBUG_PNG) {
        const fs = await import('node:fs');
        fs.writeFileSync('test-results/budget-drag-exact.png', PNG.sync.write(exact));
        fs.writeFileSync('test-results/budget-drag-budget.png', PNG.sync.write(budgeted));
        console.log(`mid-drag: ${differing} of ${width * height} pixels differ, ${drawn} drawn`);
      }
      expect(drawn).toBeGreaterThan(0.02 * width * height);
      expect(differing).toBeLessThanOrEqual(0.0005 * width * height);
      expect(errors).toEqual([]);
    });
  }, 60_000);
});
