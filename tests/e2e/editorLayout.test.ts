import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, screenshot, withApp } from './harness';
import {
  POINT_STROKE_RGB,
  clickCanvas,
  colourNear,
  docPoints,
  nextFrames,
  openEditor,
  openEditorWith,
} from './editorHelpers';

afterAll(closeBrowser);

const POINTS = [
  { x: 80, y: 120 },
  { x: 220, y: 300 },
  { x: 380, y: 160 },
  { x: 520, y: 340 },
];

const overlap = (a: { x: number; y: number; width: number; height: number }, b: typeof a): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

describe('page layout and resizing', () => {
  it('a resize keeps the points where they were, in the document and on screen', async () => {
    await withApp(openEditor({ viewport: { width: 1000, height: 700 } }), async ({ page, errors }) => {
      for (const p of POINTS) await clickCanvas(page, p);
      await page.keyboard.press('Escape');
      await nextFrames(page);
      const panel = page.locator('#panel');
      for (const size of [
        { width: 1400, height: 900 },
        { width: 900, height: 600 },
        { width: 1000, height: 700 },
      ]) {
        await page.setViewportSize(size);
        await nextFrames(page);
        await nextFrames(page);
        expect(await docPoints(page)).toEqual(POINTS);
        // Drawn where they were (the first may be under the paused sprite, which starts there).
        expect(await colourNear(page, POINTS.slice(1), POINT_STROKE_RGB, 6)).toEqual([true, true, true]);
        const canvasBox = (await page.getByLabel('Path editor').boundingBox())!;
        const panelBox = (await panel.boundingBox())!;
        expect(overlap(canvasBox, panelBox)).toBe(false);
        // The canvas's backing store follows its size (crisp, not stretched).
        const backing = await page.evaluate(() => {
          const c = document.querySelector<HTMLCanvasElement>('#editor')!;
          return { w: c.width, h: c.height };
        });
        expect(backing).toEqual({ w: Math.round(canvasBox.width), h: Math.round(canvasBox.height) });
      }
      await screenshot(page, 'editor-after-resize');
      expect(errors).toEqual([]);
    });
  });

  it('shrinking the canvas below the path frames it again instead of hiding points', async () => {
    await withApp(openEditor({ viewport: { width: 1280, height: 800 } }), async ({ page, errors }) => {
      const far = [...POINTS, { x: 880, y: 700 }];
      for (const p of far) await clickCanvas(page, p);
      await page.setViewportSize({ width: 800, height: 500 });
      await nextFrames(page);
      await nextFrames(page);
      expect(await docPoints(page)).toEqual(far);
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      const v = await page.evaluate(() => window.__pathlab!.state.view);
      for (const p of far) {
        const sx = p.x * v.scale + v.offsetX;
        const sy = p.y * v.scale + v.offsetY;
        expect(sx >= 0 && sx <= box.width && sy >= 0 && sy <= box.height, `point (${p.x}, ${p.y}) visible`).toBe(true);
      }
      expect(errors).toEqual([]);
    });
  });

  it('HiDPI: the canvas backing store has devicePixelRatio × its CSS size, and clicks land in CSS px', async () => {
    await withApp(
      openEditorWith({
        viewport: { width: 1280, height: 800 },
        deviceScaleFactor: 2,
      }),
      async ({ page, errors }) => {
        await nextFrames(page);
        const r = await page.evaluate(() => {
          const c = document.querySelector<HTMLCanvasElement>('#editor')!;
          const b = c.getBoundingClientRect();
          return { w: c.width, h: c.height, cw: b.width, ch: b.height, dpr: window.devicePixelRatio };
        });
        expect(r.dpr).toBe(2);
        expect(r.w).toBe(Math.round(r.cw * 2));
        expect(r.h).toBe(Math.round(r.ch * 2));
        await clickCanvas(page, { x: 100, y: 100 });
        await clickCanvas(page, { x: 300, y: 200 });
        await nextFrames(page);
        expect(await docPoints(page)).toEqual([
          { x: 100, y: 100 },
          { x: 300, y: 200 },
        ]);
        expect(await colourNear(page, [{ x: 100, y: 100 }], POINT_STROKE_RGB, 6)).toEqual([true]);
        await screenshot(page, 'editor-hidpi');
        expect(errors).toEqual([]);
      },
    );
  });

  it('on a 390×844 phone the canvas and the panel sheet are both shown without overlap', async () => {
    await withApp(openEditor({ viewport: { width: 390, height: 844 } }), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      await clickCanvas(page, { x: 60, y: 80 });
      await clickCanvas(page, { x: 200, y: 250 });
      await clickCanvas(page, { x: 330, y: 120 });
      await nextFrames(page);
      const c = (await canvas.boundingBox())!;
      const p = (await page.locator('#panel').boundingBox())!;
      expect(overlap(c, p)).toBe(false);
      expect(c.width).toBe(390);
      expect(c.height).toBeGreaterThan(300);
      expect(c.y + c.height).toBeLessThanOrEqual(p.y + 0.5);
      // Both fit the screen: the panel scrolls inside its sheet, the page does not scroll.
      expect(p.y + p.height).toBeLessThanOrEqual(844 + 0.5);
      expect(p.height).toBeGreaterThan(150);
      await expect(page.getByLabel('Tension', { exact: true }).isVisible()).resolves.toBe(true);
      await screenshot(page, 'editor-phone');
      // Collapsing the sheet gives the canvas more room; the points stay where they were.
      await page.getByRole('button', { name: 'Settings' }).click();
      await nextFrames(page);
      await nextFrames(page);
      const c2 = (await canvas.boundingBox())!;
      const p2 = (await page.locator('#panel').boundingBox())!;
      expect(c2.height).toBeGreaterThan(c.height + 100);
      expect(overlap(c2, p2)).toBe(false);
      expect(await docPoints(page)).toEqual([
        { x: 60, y: 80 },
        { x: 200, y: 250 },
        { x: 330, y: 120 },
      ]);
      expect(await colourNear(page, [{ x: 200, y: 250 }], POINT_STROKE_RGB, 6)).toEqual([true]);
      await screenshot(page, 'editor-phone-collapsed');
      expect(errors).toEqual([]);
    });
  });
});
