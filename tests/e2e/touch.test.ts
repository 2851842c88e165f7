// Touch and the phone: two-finger pinch zooms about the fingers and pans, a long press on the curve inserts a
// point, and at 390 × 844 the sheet switches between the settings and the motion figures.
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, screenshot, withApp } from './harness';
import { FIVE, canvasOrigin, curvePoint, docPoints, nextFrames, openEditorWith, type XY } from './editorHelpers';

afterAll(closeBrowser);

type Touch = { x: number; y: number; id: number };

async function touches(cdp: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Touch[]) {
  await cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: points.map((p) => ({ x: p.x, y: p.y, id: p.id })),
  });
}

async function view(page: Page): Promise<{ scale: number; offsetX: number; offsetY: number }> {
  return page.evaluate(() => ({ ...window.__pathlab!.state.view }));
}

async function loadFive(page: Page): Promise<void> {
  await page.evaluate((points) => {
    const h = window.__pathlab!;
    h.store.commit({ ...h.store.doc, points }, { change: { kind: 'all' } });
  }, FIVE as XY[]);
  await nextFrames(page);
}

const touchContext = { viewport: { width: 1000, height: 700 }, hasTouch: true, isMobile: false } as const;

describe('touch', () => {
  it('two fingers pinch to zoom about their midpoint and pan as it moves; no point is added', async () => {
    await withApp(openEditorWith(touchContext), async ({ page, context, errors }) => {
      await loadFive(page);
      const o = await canvasOrigin(page);
      const cdp = await context.newCDPSession(page);
      const before = await view(page);
      // The world point under the fingers' midpoint stays under it while they spread apart.
      const mid = { x: 500, y: 350 };
      const worldAt = (v: typeof before, p: XY) => ({ x: (p.x - v.offsetX) / v.scale, y: (p.y - v.offsetY) / v.scale });
      const anchor = worldAt(before, mid);
      await touches(cdp, 'touchStart', [{ x: o.x + 450, y: o.y + 350, id: 1 }]);
      await touches(cdp, 'touchStart', [
        { x: o.x + 450, y: o.y + 350, id: 1 },
        { x: o.x + 550, y: o.y + 350, id: 2 },
      ]);
      for (let k = 1; k <= 5; k++) {
        await touches(cdp, 'touchMove', [
          { x: o.x + 450 - 10 * k, y: o.y + 350, id: 1 },
          { x: o.x + 550 + 10 * k, y: o.y + 350, id: 2 },
        ]);
      }
      await nextFrames(page);
      const zoomed = await view(page);
      expect(zoomed.scale / before.scale).toBeCloseTo(2, 6);
      const after = worldAt(zoomed, mid);
      expect(after.x).toBeCloseTo(anchor.x, 6);
      expect(after.y).toBeCloseTo(anchor.y, 6);
      // Moving both fingers together pans by as much.
      for (let k = 1; k <= 4; k++) {
        await touches(cdp, 'touchMove', [
          { x: o.x + 400 + 10 * k, y: o.y + 350 + 5 * k, id: 1 },
          { x: o.x + 600 + 10 * k, y: o.y + 350 + 5 * k, id: 2 },
        ]);
      }
      await nextFrames(page);
      const panned = await view(page);
      expect(panned.scale).toBeCloseTo(zoomed.scale, 9);
      expect(panned.offsetX - zoomed.offsetX).toBeCloseTo(40, 6);
      expect(panned.offsetY - zoomed.offsetY).toBeCloseTo(20, 6);
      await touches(cdp, 'touchEnd', []);
      expect(await docPoints(page)).toEqual(FIVE);
      expect(errors).toEqual([]);
    });
  });

  it('a long press on the curve inserts a point there; a short one does not', async () => {
    await withApp(openEditorWith(touchContext), async ({ page, context, errors }) => {
      await loadFive(page);
      const o = await canvasOrigin(page);
      const cdp = await context.newCDPSession(page);
      const at = await curvePoint(page, 1, 0.5);
      await touches(cdp, 'touchStart', [{ x: o.x + at.x, y: o.y + at.y, id: 1 }]);
      await page.waitForTimeout(150);
      await touches(cdp, 'touchEnd', []);
      expect((await docPoints(page)).length).toBe(5);
      await page.waitForTimeout(600); // not a double tap with the next one
      await touches(cdp, 'touchStart', [{ x: o.x + at.x, y: o.y + at.y, id: 1 }]);
      await page.waitForTimeout(900);
      const pts = await docPoints(page);
      expect(pts.length).toBe(6);
      expect(Math.hypot(pts[2]!.x - at.x, pts[2]!.y - at.y)).toBeLessThan(3);
      // Lifting the finger afterwards adds nothing more.
      await touches(cdp, 'touchEnd', []);
      expect((await docPoints(page)).length).toBe(6);
      expect(errors).toEqual([]);
    });
  });
});

describe('the phone layout', () => {
  it('at 390 × 844 the sheet switches between Edit and Motion, which gives the readouts and plots the sheet', async () => {
    await withApp(
      openEditorWith({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 }),
      async ({ page, errors }) => {
        await loadFive(page);
        const motion = page.getByRole('button', { name: 'Motion', exact: true });
        const edit = page.getByRole('button', { name: 'Edit', exact: true });
        expect(await edit.getAttribute('aria-pressed')).toBe('true');
        expect(await page.getByRole('group', { name: 'Readouts' }).isVisible()).toBe(false);
        await screenshot(page, 'phone-edit');
        await motion.click();
        expect(await motion.getAttribute('aria-pressed')).toBe('true');
        await screenshot(page, 'phone-motion');
        const readouts = (await page.getByRole('group', { name: 'Readouts' }).boundingBox())!;
        const plots = (await page.getByRole('img', { name: 'Distance–time and speed–time plots' }).boundingBox())!;
        expect(await page.getByRole('group', { name: 'Path' }).isVisible()).toBe(false);
        // Both in view together, without scrolling, and the plots wider than 300 px.
        expect(readouts.y).toBeGreaterThan(0);
        expect(plots.y + plots.height).toBeLessThanOrEqual(844);
        expect(plots.width).toBeGreaterThan(300);
        expect(plots.height).toBeGreaterThan(120);
        // Touch targets of the sheet's buttons are finger-sized.
        for (const name of ['Play', 'Motion', 'Edit']) {
          const box = (await page.getByRole('button', { name, exact: true }).boundingBox())!;
          expect(Math.min(box.width, box.height), name).toBeGreaterThanOrEqual(24);
        }
        expect(errors).toEqual([]);
      },
    );
  });
});
