import { afterAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

async function screenshot(page: Page): Promise<PNG> {
  return PNG.sync.read(await page.getByLabel('Path editor').screenshot());
}

/** Where point `index` is on the canvas, CSS px. */
async function onCanvas(page: Page, index: number): Promise<{ x: number; y: number }> {
  return page.evaluate((i) => {
    const h = window.__pathlab!;
    const p = h.store.doc.points[i]!;
    return { x: p.x * h.state.view.scale + h.state.view.offsetX, y: p.y * h.state.view.scale + h.state.view.offsetY };
  }, index);
}

/** The canvas box (CSS px) of points from … to, widened by `pad`: where the drag's live region is drawn. */
async function liveBox(page: Page, from: number, to: number, pad: number): Promise<number[]> {
  return page.evaluate(
    ({ from, to, pad }) => {
      const h = window.__pathlab!;
      const { scale, offsetX, offsetY } = h.state.view;
      const box = [Infinity, Infinity, -Infinity, -Infinity];
      for (const p of h.store.doc.points.slice(from, to + 1)) {
        const x = p.x * scale + offsetX;
        const y = p.y * scale + offsetY;
        box[0] = Math.min(box[0]!, x - pad);
        box[1] = Math.min(box[1]!, y - pad);
        box[2] = Math.max(box[2]!, x + pad);
        box[3] = Math.max(box[3]!, y + pad);
      }
      return box;
    },
    { from, to, pad },
  );
}

/** Pixels that differ at all between `a` and `b` outside `box` (x0, y0, x1, y1), and the largest channel difference. */
function difference(a: PNG, b: PNG, box: number[]): { pixels: number; largest: number } {
  let pixels = 0;
  let largest = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const x = (i / 4) % a.width;
    const y = Math.floor(i / 4 / a.width);
    if (x >= box[0]! && x <= box[2]! && y >= box[1]! && y <= box[3]!) continue;
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[i + c]! - b.data[i + c]!));
    if (d > 0) pixels++;
    largest = Math.max(largest, d);
  }
  return { pixels, largest };
}

/** 1 for each marker current now (inside the model's runs), 0 for the others; null when none is deferred. */
async function currentMarkers(page: Page): Promise<Uint8Array | null> {
  const runs = await page.evaluate(() => {
    const r = window.__pathlab!.model.markerRuns;
    return r === null ? null : [...r];
  });
  if (runs === null) return null;
  const current = new Uint8Array(await page.evaluate(() => window.__pathlab!.model.markers.length / 2));
  for (let r = 0; r < runs.length; r += 2) current.fill(1, runs[r], runs[r + 1]);
  return current;
}

/** How many of the markers `current` marks 0 lie on the canvas (their positions read now, all current). */
async function countOnCanvas(page: Page, current: Uint8Array): Promise<number> {
  return page.evaluate(
    (flags) => {
      const h = window.__pathlab!;
      const { scale, offsetX, offsetY } = h.state.view;
      const canvas = document.querySelector('canvas')!;
      const m = h.model.markers;
      let n = 0;
      for (let k = 0; k < flags.length; k++) {
        const x = m[2 * k]! * scale + offsetX;
        const y = m[2 * k + 1]! * scale + offsetY;
        if (flags[k] === 0 && x >= 0 && y >= 0 && x < canvas.clientWidth && y < canvas.clientHeight) n++;
      }
      return n;
    },
    [...current],
  );
}

describe('markers a drag leaves out under the points layer', () => {
  it('are never seen: the picture mid-drag equals the one once the drag has ended (outside the live region), before and after a zoom', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      // 3,000 points of a seeded random walk, then 3,000 in rows 2 px apart, closed, markers along the path
      // (24,000: deferred while a point moves): the points hide some of the walk's markers and not others, and
      // all of the rows'; the walk's left part is off the canvas. No polygon: while a point is dragged the layer
      // restarts its dashes past the dragged point's edges, so they differ from the finished picture's anyway.
      const view = { scale: 0.7, offsetX: -120, offsetY: 20 };
      await page.evaluate((v) => {
        const h = window.__pathlab!;
        let seed = 12345;
        const random = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
        const points = [];
        let x = 600,
          y = 400;
        for (let i = 0; i < 3_000; i++) {
          x = Math.max(0, Math.min(1400, x + (random() - 0.5) * 40));
          y = Math.max(0, Math.min(900, y + (random() - 0.5) * 40));
          points.push({ x, y });
        }
        for (let i = 0; i < 3_000; i++) {
          const row = Math.floor(i / 60);
          const k = i % 60;
          points.push({ x: 700 + (row % 2 === 0 ? k : 59 - k) * 2, y: 300 + row * 3 });
        }
        const settings = {
          ...h.store.doc.settings,
          grain: 8,
          arcLength: true,
          density: 4,
          closed: true,
          showPolygon: false,
        };
        h.store.commit({ points, settings });
        h.state.view = v;
      }, view);
      const pause = page.getByRole('button', { name: 'Pause', exact: true });
      if ((await pause.count()) > 0) await pause.click();
      await nextFrames(page);
      const canvasBox = (await page.getByLabel('Path editor').boundingBox())!;
      const results: { left: number; pixels: number; largest: number }[] = [];
      // Point 1,000 of the walk, dragged down and to the right; the second time, zoomed in 3× about it while it is
      // held, so that the points layer is redrawn and covers less of the path.
      for (const zoom of [false, true]) {
        const index = 1000;
        const at = await onCanvas(page, index);
        await page.mouse.move(canvasBox.x + at.x, canvasBox.y + at.y);
        await page.mouse.down();
        for (let k = 1; k <= 6; k++) await page.mouse.move(canvasBox.x + at.x + 4 * k, canvasBox.y + at.y + 5 * k);
        await nextFrames(page);
        if (zoom) {
          await page.evaluate(
            ({ i, factor }) => {
              const h = window.__pathlab!;
              const { scale, offsetX, offsetY } = h.state.view;
              const q = h.store.doc.points[i]!;
              const s = factor * scale;
              h.state.view = { scale: s, offsetX: offsetX + q.x * (scale - s), offsetY: offsetY + q.y * (scale - s) };
            },
            { i: index, factor: 3 },
          );
          // The point held, where it now is on the canvas, moved a little further.
          const now = await onCanvas(page, index);
          await page.mouse.move(canvasBox.x + now.x + 3, canvasBox.y + now.y + 4);
          await nextFrames(page);
        }
        const deferred = await screenshot(page);
        const current = await currentMarkers(page);
        await page.mouse.up();
        await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null);
        await nextFrames(page);
        const complete = await screenshot(page);
        const left = current === null ? -1 : await countOnCanvas(page, current);
        const box = await liveBox(page, index - 4, index + 4, 16);
        results.push({ left, ...difference(deferred, complete, box) });
        if (process.env.DEBUG_PNG) {
          const fs = await import('node:fs');
          fs.writeFileSync(`test-results/hidden-markers-${zoom}-drag.png`, PNG.sync.write(deferred));
          fs.writeFileSync(`test-results/hidden-markers-${zoom}-after.png`, PNG.sync.write(complete));
          console.log(results.at(-1));
        }
      }
      for (const r of results) {
        // Markers on the canvas were left out (under the points), and none of them shows.
        expect(r.left).toBeGreaterThan(200);
        expect({ pixels: r.pixels, largest: r.largest }).toEqual({ pixels: 0, largest: 0 });
      }
      expect(errors).toEqual([]);
    });
  }, 60_000);
});
