import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { serialize } from '../../src/document/schema';
import { DEFAULT_SETTINGS, type PathDocument } from '../../src/document/types';
import { closeBrowser, withApp } from './harness';
import { openEditor } from './editorHelpers';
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
      await page.waitForFunction(() => document.querySelector('#editor')?.getAttribute('aria-busy') === 'true');
      expect(await page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(0);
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
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      // The two points stay, and the canvas is busy, until the 40,000 points' geometry is complete.
      expect(await page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(2);
      expect(await canvas.getAttribute('aria-busy')).toBe('true');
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
});
