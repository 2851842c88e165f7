// Lecture mode: the canvas fills the screen drawn at twice the size, with Play, the readouts and the plots in
// a strip that stays visible, in large type; F or the button toggles it and Escape leaves it.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, SCREENSHOT_DIR, withApp } from './harness';
import { CURVE_RGB, nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

/** The thickest run of curve-coloured device pixels down the canvas's middle column. */
async function curveThickness(page: Page): Promise<number> {
  return page.evaluate((rgb) => {
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const ctx = canvas.getContext('2d')!;
    const x = Math.round(canvas.width / 2);
    const data = ctx.getImageData(x, 0, 1, canvas.height).data;
    let best = 0;
    let run = 0;
    for (let y = 0; y < canvas.height; y++) {
      const o = 4 * y;
      const near =
        Math.abs(data[o]! - rgb[0]) < 60 &&
        Math.abs(data[o + 1]! - rgb[1]) < 60 &&
        Math.abs(data[o + 2]! - rgb[2]) < 60;
      run = near ? run + 1 : 0;
      best = Math.max(best, run);
    }
    return best / (canvas.width / canvas.getBoundingClientRect().width);
  }, CURVE_RGB);
}

async function visibleBox(page: Page, name: string, role: 'img' | 'group' | 'button') {
  const box = await page.getByRole(role, { name, exact: true }).boundingBox();
  expect(box, name).not.toBeNull();
  return box!;
}

describe('lecture mode', () => {
  it('fills the screen with a twice-as-large drawing and a strip of Play, readouts and plots; Escape leaves', async () => {
    await withApp(openEditor({ viewport: { width: 1920, height: 1080 } }), async ({ page, errors }) => {
      // A straight, level line across the middle of the canvas: its stroke thickness is easy to read.
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const points = [
          { x: 100, y: 300 },
          { x: 500, y: 300 },
          { x: 900, y: 300 },
        ];
        h.store.commit({ ...h.store.doc, points }, { change: { kind: 'all' } });
      });
      await page.getByRole('button', { name: 'Fit' }).click();
      await nextFrames(page);
      const normal = await curveThickness(page);

      await page.getByLabel('Path editor').focus();
      await page.keyboard.press('f');
      await expect
        .poll(() => page.evaluate(() => document.documentElement.classList.contains('is-lecture')))
        .toBe(true);
      expect(await page.getByRole('button', { name: 'Lecture mode' }).getAttribute('aria-pressed')).toBe('true');
      await page.waitForTimeout(300);
      await nextFrames(page);
      const lecture = await curveThickness(page);
      expect(lecture).toBeGreaterThanOrEqual(2 * normal - 0.5);

      // The canvas spans the width; the strip below it holds Play, the readouts and the plots, all on screen.
      const canvas = (await page.getByLabel('Path editor').boundingBox())!;
      expect(canvas.width).toBeGreaterThan(1900);
      expect(canvas.height).toBeGreaterThan(600);
      const play = await visibleBox(page, 'Play', 'button');
      const readouts = await visibleBox(page, 'Readouts', 'group');
      const plots = await visibleBox(page, 'Distance–time and speed–time plots', 'img');
      for (const box of [play, readouts, plots]) {
        expect(box.y).toBeGreaterThanOrEqual(canvas.y + canvas.height - 1);
        expect(box.y + Math.min(box.height, 60)).toBeLessThanOrEqual(1080);
        expect(box.x + box.width).toBeLessThanOrEqual(1920);
      }
      const fontPx = await page
        .getByRole('group', { name: 'Readouts' })
        .locator('output')
        .first()
        .evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
      expect(fontPx).toBeGreaterThanOrEqual(22);

      // Clicks land where they are drawn: a click at a point's drawn position selects it.
      const p = await page.evaluate(() => {
        const h = window.__pathlab!;
        const v = h.state.view;
        const q = h.store.doc.points[1]!;
        return { x: q.x * v.scale + v.offsetX, y: q.y * v.scale + v.offsetY };
      });
      await page.mouse.click(canvas.x + 2 * p.x, canvas.y + 2 * p.y);
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(1);

      await page.getByRole('button', { name: 'Play' }).click();
      await page.waitForTimeout(600);
      mkdirSync(SCREENSHOT_DIR, { recursive: true });
      await page.screenshot({ path: join(SCREENSHOT_DIR, 'lecture-mode-1920.png') });

      // Escape in an open dialog closes the dialog only.
      const lecturing = () => page.evaluate(() => document.documentElement.classList.contains('is-lecture'));
      await page.keyboard.press('?');
      const help = page.getByRole('dialog', { name: 'Help' });
      await help.waitFor();
      await page.keyboard.press('Escape');
      await help.waitFor({ state: 'hidden' });
      expect(await lecturing()).toBe(true);

      await page.keyboard.press('Escape');
      await expect.poll(lecturing).toBe(false);
      await page.waitForTimeout(300);
      expect((await page.getByLabel('Path editor').boundingBox())!.width).toBeLessThan(1700);
      expect(errors).toEqual([]);
    });
  });
});
