import type { Page } from 'playwright-core';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { serialize } from '../../src/document/schema';
import { DEFAULT_SETTINGS, type PathDocument } from '../../src/document/types';
import { closeBrowser, withApp } from './harness';
import { layerSettled, nextFrames, openEditor } from './editorHelpers';
import { importFile } from './persistenceHelpers';

afterAll(closeBrowser);

/** Waits until the store's document has `n` points: a load in steps has landed. */
const landedWith = (page: Page, n: number, timeout: number) =>
  page.waitForFunction((k) => window.__pathlab!.store.doc.points.length === k, n, { timeout });

/** Commits two points over the document in hand: an edit for an undo to go back from. */
const commitTwoPoints = (page: Page) =>
  page.evaluate(() => {
    const h = window.__pathlab!;
    h.store.commit({
      ...h.store.doc,
      points: [
        { x: 20, y: 20 },
        { x: 300, y: 120 },
      ],
    });
  });

/** A serpentine of `n` points 6 px apart, 200 to a row. */
const serpentine = (n: number): PathDocument => ({
  points: Array.from({ length: n }, (_, i) => {
    const row = Math.floor(i / 200);
    const k = i % 200;
    return { x: 10 + (row % 2 === 0 ? k : 199 - k) * 6, y: 10 + row * 8 + (k % 2) * 3 };
  }),
  settings: DEFAULT_SETTINGS,
});

describe('a large document loads in steps', () => {
  it('importing 40,000 points says Loading on a busy canvas, then shows the whole path framed', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      await importFile(page, 'big.json', serialize(serpentine(40_000)));
      // While its geometry is computed the previous document stays and the canvas is busy.
      // (Seen together in one look: the load may land right after it.)
      await page.waitForFunction(
        () =>
          document.querySelector('#editor')?.getAttribute('aria-busy') === 'true' &&
          window.__pathlab!.store.doc.points.length === 0,
      );
      await landedWith(page, 40_000, 60_000);
      expect(await canvas.getAttribute('aria-busy')).toBe('false');
      const state = await page.evaluate(() => {
        const h = window.__pathlab!;
        return {
          segments: h.model.spline.segmentCount,
          samples: h.model.samples.length / 2,
          scale: h.state.view.scale,
        };
      });
      expect(state.segments).toBe(39_999);
      expect(state.samples).toBe(39_999 * DEFAULT_SETTINGS.grain + 1);
      // Framed once it landed: 200 rows of 8 px do not fit the canvas at scale 1.
      expect(state.scale).toBeLessThan(1);
      expect(errors).toEqual([]);
    });
  }, 120_000);

  it('undo back to 40,000 points loads them in steps too: Loading meanwhile, then the path', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      await importFile(page, 'big.json', serialize(serpentine(40_000)));
      await landedWith(page, 40_000, 60_000);
      await commitTwoPoints(page);
      // The two points stay, and the canvas is busy, until the 40,000 points' geometry is complete: looked at in
      // the task of the press, before any step of the load can have run.
      const pressed = await page.evaluate(() => {
        [...document.querySelectorAll<HTMLButtonElement>('button')].find((b) => b.title.startsWith('Undo ('))!.click();
        return {
          points: window.__pathlab!.store.doc.points.length,
          busy: document.querySelector('#editor')?.getAttribute('aria-busy'),
        };
      });
      expect(pressed).toEqual({ points: 2, busy: 'true' });
      await landedWith(page, 40_000, 60_000);
      expect(await canvas.getAttribute('aria-busy')).toBe('false');
      expect(await page.evaluate(() => window.__pathlab!.model.spline.segmentCount)).toBe(39_999);
      // Redo goes forward to the two points at once.
      await page.getByRole('button', { name: 'Redo', exact: true }).click();
      expect(await page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(2);
      expect(errors).toEqual([]);
    });
  }, 120_000);

  it('Undo and Redo follow a pending load or undo: Undo cancels a load; both are as they count once it ends', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      /**
       * After the next frame: whether a choice is pending, whether Undo and Redo are enabled, and (with
       * `press`, only while pending) the button pressed then, in the same task.
       */
      const look = (press?: 'Undo' | 'Redo') =>
        page.evaluate(async (press) => {
          await new Promise(requestAnimationFrame);
          await new Promise(requestAnimationFrame);
          const h = window.__pathlab!;
          const button = (name: string): HTMLButtonElement =>
            [...document.querySelectorAll<HTMLButtonElement>('button')].find((b) => b.title.startsWith(`${name} (`))!;
          const pending = h.store.pending !== null;
          const seen = { pending, undo: !button('Undo').disabled, redo: !button('Redo').disabled };
          if (press && pending) button(press).click();
          return seen;
        }, press);
      const points = () => page.evaluate(() => window.__pathlab!.store.doc.points.length);
      const big = serialize(serpentine(100_000));
      expect(await look()).toEqual({ pending: false, undo: false, redo: false });
      // A load into an empty page: Undo would cancel it, and there is nothing to redo.
      await importFile(page, 'big.json', big);
      await page.waitForFunction(() => window.__pathlab!.store.pending != null);
      expect(await look('Undo')).toEqual({ pending: true, undo: true, redo: false });
      expect(await look()).toEqual({ pending: false, undo: false, redo: false });
      expect(await points()).toBe(0);
      // Loaded, then two points over it: an undo back to it waits for its steps, and a redo would cancel it.
      await importFile(page, 'big.json', big);
      await landedWith(page, 100_000, 90_000);
      await commitTwoPoints(page);
      expect(await look()).toEqual({ pending: false, undo: true, redo: false });
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await look('Redo')).toEqual({ pending: true, undo: true, redo: true });
      // The redo cancelled it: the two points stay, one undo back from the end.
      expect(await look()).toEqual({ pending: false, undo: true, redo: false });
      expect(await points()).toBe(2);
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      await landedWith(page, 100_000, 90_000);
      expect(await look()).toEqual({ pending: false, undo: true, redo: true });
      expect(errors).toEqual([]);
    });
  }, 240_000);

  it('a large document is drawn over four frames (the points in two halves, then curve, then markers) into the picture one frame draws; so is a slow redraw, showing the last picture panned meanwhile', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      /**
       * Commits `doc` (or only redraws: the view moved by `pan` CSS px and the same settings) and, for each
       * of the six frames after it is current, how many frames the app drew and how many times its static
       * layer was redrawn since then, and how many device pixels of the first of those frames differ from
       * the frame before it moved by `pan` (away from the edges and the car).
       */
      const framesAfter = (doc: PathDocument | null, pan = 0) =>
        page.evaluate(
          ([doc, pan]) =>
            new Promise<{ seen: [number, number][]; moved: number }>((resolve) => {
              const h = window.__pathlab!;
              const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
              const read = () => el.getContext('2d')!.getImageData(0, 0, el.width, el.height);
              const before = read();
              const watch = () => {
                const frames = h.frameTimes.length;
                const rebuilds = h.staticRebuilds();
                const seen: [number, number][] = [];
                let moved = -1;
                const tick = () => {
                  seen.push([h.frameTimes.length - frames, h.staticRebuilds() - rebuilds]);
                  if (moved < 0 && h.frameTimes.length > frames) {
                    // The first frame drawn: the earlier picture, shifted by the pan.
                    const now = read();
                    const d = Math.round(pan * (el.width / el.clientWidth));
                    const car = h.animation.pose;
                    moved = 0;
                    for (let y = d + 40; y < el.height - 40; y++) {
                      for (let x = d + 40; x < el.width - 40; x++) {
                        const cx = (car.x * h.state.view.scale + h.state.view.offsetX) * (el.width / el.clientWidth);
                        const cy = (car.y * h.state.view.scale + h.state.view.offsetY) * (el.width / el.clientWidth);
                        if (Math.abs(x - cx) < 60 && Math.abs(y - cy) < 60) continue;
                        const i = 4 * (y * el.width + x);
                        const j = 4 * ((y - d) * el.width + (x - d));
                        if (now.data[i] !== before.data[j] || now.data[i + 1] !== before.data[j + 1]) moved++;
                      }
                    }
                  }
                  if (seen.length < 6) requestAnimationFrame(tick);
                  else resolve({ seen, moved });
                };
                requestAnimationFrame(tick);
              };
              if (doc) {
                const stop = h.store.subscribe(() => {
                  stop();
                  watch();
                });
                h.store.commit(doc);
              } else {
                const v = h.state.view;
                h.state.view = { ...v, offsetX: v.offsetX + pan, offsetY: v.offsetY + pan };
                h.store.commit(
                  { ...h.store.doc, settings: { ...h.store.doc.settings } },
                  { change: { kind: 'settings' } },
                );
                h.requestRender();
                watch();
              }
            }),
          [doc, pan] as const,
        );
      const rebuildsAt = (seen: [number, number][], frame: number) =>
        seen.filter(([f]) => f === frame).map(([, r]) => r);
      const screenshot = async () => {
        await nextFrames(page);
        return PNG.sync.read(await canvas.screenshot());
      };
      // 60,000 points: more than the layer draws in one frame when it has not drawn them yet.
      const { seen: spread } = await framesAfter(serpentine(60_000));
      // Its first two frames stamp the points only, half of them each, the third draws the curve, the fourth
      // the markers; no more.
      expect(rebuildsAt(spread, 1).length).toBeGreaterThan(0);
      for (const frame of [1, 2, 3]) expect(new Set(rebuildsAt(spread, frame))).toEqual(new Set([0]));
      expect(new Set(rebuildsAt(spread, 4))).toEqual(new Set([1]));
      expect(Math.max(...spread.map(([f]) => f))).toBe(4);
      const inFour = await screenshot();
      // A full redraw of the same points, new view included, is one frame's work when the last was quick
      // enough, and draws the same pixels.
      await page.evaluate(() => (window.__pathlab!.frameOptions.spreadAfterMs = Infinity));
      const { seen: once } = await framesAfter(null);
      expect(new Set(rebuildsAt(once, 1))).toEqual(new Set([1]));
      const inOne = await screenshot();
      const { width, height } = inOne;
      let dark = 0;
      for (let i = 0; i < inOne.data.length; i += 4) if (inOne.data[i]! < 200) dark++;
      expect(dark).toBeGreaterThan(0.02 * width * height);
      expect(pixelmatch(inFour.data, inOne.data, null, width, height, { threshold: 0 })).toBe(0);
      // When the last redraw took longer than spreadAfterMs, a pan is drawn over four frames too; meanwhile
      // the frame shows the last picture moved with the view. Panned back, it is the same picture again.
      await page.evaluate(() => (window.__pathlab!.frameOptions.spreadAfterMs = 0));
      const panned = await framesAfter(null, 30);
      expect(new Set(rebuildsAt(panned.seen, 1))).toEqual(new Set([0]));
      expect(new Set(rebuildsAt(panned.seen, 4))).toEqual(new Set([1]));
      expect(panned.moved).toBe(0);
      const back = await framesAfter(null, -30);
      expect(Math.max(...back.seen.map(([f]) => f))).toBe(4);
      const inFourAgain = await screenshot();
      expect(pixelmatch(inFourAgain.data, inOne.data, null, width, height, { threshold: 0 })).toBe(0);
      // Panned during such a redraw, and back: once that redraw is done, the layer is drawn again for the view
      // asked for last.
      await page.evaluate(
        () =>
          new Promise<void>((resolve) => {
            const h = window.__pathlab!;
            const v = h.state.view;
            h.state.view = { ...v, offsetX: v.offsetX + 30, offsetY: v.offsetY + 30 };
            h.store.commit({ ...h.store.doc, settings: { ...h.store.doc.settings } }, { change: { kind: 'settings' } });
            h.requestRender();
            requestAnimationFrame(() => {
              h.state.view = { ...v };
              h.requestRender();
              resolve();
            });
          }),
      );
      await layerSettled(page);
      const afterTwo = await screenshot();
      expect(pixelmatch(afterTwo.data, inOne.data, null, width, height, { threshold: 0 })).toBe(0);
      expect(errors).toEqual([]);
    });
  }, 120_000);
});
