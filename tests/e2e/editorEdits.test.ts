import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, prepare, screenshot, withApp, type AppPage } from './harness';
import {
  FIVE,
  canvasOrigin,
  clickCanvas,
  curvePoint,
  docJSON,
  docPoints,
  dragThirdOfFive,
  nextFrames,
  openEditor,
  openEditorWith,
  type XY,
} from './editorHelpers';

afterAll(closeBrowser);

/** Opens the editor and clicks the five points of FIVE. */
async function openWithFive(): Promise<AppPage> {
  return prepare(await openEditor(), async (page) => {
    for (const p of FIVE) await clickCanvas(page, p);
  });
}

describe('editing points on the canvas', () => {
  it('dragging a point moves it, and the whole drag is one undo step', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      const before = await docJSON(page);
      await dragThirdOfFive(page);
      await nextFrames(page);
      const pts = await docPoints(page);
      expect(pts[2]).toEqual({ x: 500, y: 260 });
      expect(pts.filter((_, i) => i !== 2)).toEqual(FIVE.filter((_, i) => i !== 2));
      await screenshot(page, 'editor-dragged');
      await page.getByRole('button', { name: 'Undo' }).click();
      expect(await docJSON(page)).toBe(before);
      expect(errors).toEqual([]);
    });
  });

  it('double-click and Alt-click on the curve insert a point there; a single click on it adds nothing', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      const mid = await curvePoint(page, 1, 0.5);
      await clickCanvas(page, mid);
      expect((await docPoints(page)).length).toBe(5);
      await page.waitForTimeout(500); // not a double click with the next one
      await clickCanvas(page, mid, { double: true });
      let pts = await docPoints(page);
      expect(pts.length).toBe(6);
      expect(Math.hypot(pts[2]!.x - mid.x, pts[2]!.y - mid.y)).toBeLessThan(3);
      expect(pts.filter((_, i) => i !== 2)).toEqual(FIVE);
      // Alt-click on the control polygon, halfway along its last edge.
      const onEdge: XY = { x: (FIVE[3]!.x + FIVE[4]!.x) / 2, y: (FIVE[3]!.y + FIVE[4]!.y) / 2 };
      await page.waitForTimeout(500);
      await clickCanvas(page, onEdge, { alt: true });
      pts = await docPoints(page);
      expect(pts.length).toBe(7);
      expect(Math.hypot(pts[5]!.x - onEdge.x, pts[5]!.y - onEdge.y)).toBeLessThan(2);
      await nextFrames(page);
      await screenshot(page, 'editor-inserted');
      expect(errors).toEqual([]);
    });
  });

  it('Delete and Backspace remove the selected point, but not while typing in a panel field', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      await clickCanvas(page, FIVE[1]!); // selects it
      await page.keyboard.press('Delete');
      expect(await docPoints(page)).toEqual(FIVE.filter((_, i) => i !== 1));
      await clickCanvas(page, FIVE[3]!);
      await page.keyboard.press('Backspace');
      expect(await docPoints(page)).toEqual([FIVE[0], FIVE[2], FIVE[4]]);
      // Select a point, then type in Grain: Backspace edits the field, the path keeps its points.
      await clickCanvas(page, FIVE[4]!);
      const grain = page.getByLabel('Grain', { exact: true });
      await grain.focus();
      await page.keyboard.press('Backspace');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('Control+z');
      expect(await docPoints(page)).toEqual([FIVE[0], FIVE[2], FIVE[4]]);
      expect(errors).toEqual([]);
    });
  });

  it('arrow keys nudge the selected point by 1 px, with Shift by 10 px', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      await clickCanvas(page, FIVE[0]!);
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('Shift+ArrowUp');
      expect((await docPoints(page))[0]).toEqual({ x: FIVE[0]!.x + 2, y: FIVE[0]!.y - 10 });
      expect(errors).toEqual([]);
    });
  });

  it('undo and redo (keys and buttons) restore exact states, Clear and settings included', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const states: string[] = [await docJSON(page)];
      for (const p of FIVE.slice(0, 3)) {
        await clickCanvas(page, p);
        states.push(await docJSON(page));
      }
      const o = await canvasOrigin(page);
      await page.mouse.move(o.x + FIVE[1]!.x, o.y + FIVE[1]!.y);
      await page.mouse.down();
      await page.mouse.move(o.x + 300.5, o.y + 150.25, { steps: 5 });
      await page.mouse.up();
      states.push(await docJSON(page));
      await page.getByLabel('Tension', { exact: true }).fill('1.2');
      await page.getByLabel('Tension', { exact: true }).blur();
      states.push(await docJSON(page));
      await page.getByLabel('Curve', { exact: true }).selectOption('bezier');
      states.push(await docJSON(page));
      await page.getByRole('button', { name: 'Clear' }).click();
      states.push(await docJSON(page));
      expect(new Set(states).size).toBe(states.length);

      await page.getByLabel('Path editor').focus();
      for (let k = states.length - 2; k >= 0; k--) {
        if (k % 2 === 0) await page.keyboard.press('Control+z');
        else await page.getByRole('button', { name: 'Undo' }).click();
        expect(await docJSON(page), `undo to state ${k}`).toBe(states[k]);
      }
      await page.getByLabel('Path editor').focus();
      for (let k = 1; k < states.length; k++) {
        if (k % 3 === 0) await page.keyboard.press('Control+Shift+z');
        else if (k % 3 === 1) await page.keyboard.press('Control+y');
        else await page.getByRole('button', { name: 'Redo' }).click();
        expect(await docJSON(page), `redo to state ${k}`).toBe(states[k]);
      }
      expect(errors).toEqual([]);
    });
  });

  it('the wheel zooms about the pointer, a drag on empty canvas or with the middle button pans, Fit frames the path; points stay put in the document', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      const o = await canvasOrigin(page);
      const view = () => page.evaluate(() => ({ ...window.__pathlab!.state.view }));
      await page.mouse.move(o.x + 260, o.y + 200);
      await page.mouse.wheel(0, -400);
      await nextFrames(page);
      const zoomed = await view();
      expect(zoomed.scale).toBeGreaterThan(1.2);
      // The world point under the pointer (point 1) stays under it.
      expect(Math.abs(260 * zoomed.scale + zoomed.offsetX - 260)).toBeLessThan(0.5);
      await page.getByLabel('Path editor').focus();
      await page.mouse.move(o.x + 500, o.y + 500);
      await page.mouse.down();
      await page.mouse.move(o.x + 450, o.y + 470, { steps: 3 });
      await page.mouse.up();
      const panned = await view();
      expect(panned.offsetX - zoomed.offsetX).toBeCloseTo(-50, 5);
      expect(panned.offsetY - zoomed.offsetY).toBeCloseTo(-30, 5);
      await page.mouse.move(o.x + 600, o.y + 600);
      await page.mouse.down({ button: 'middle' });
      await page.mouse.move(o.x + 620, o.y + 610, { steps: 2 });
      await page.mouse.up({ button: 'middle' });
      expect((await view()).offsetX - panned.offsetX).toBeCloseTo(20, 5);
      expect(await docPoints(page)).toEqual(FIVE);
      await page.getByRole('button', { name: 'Fit' }).click();
      await nextFrames(page);
      const fitted = await view();
      const box = await page.getByLabel('Path editor').boundingBox();
      for (const p of FIVE) {
        const sx = p.x * fitted.scale + fitted.offsetX;
        const sy = p.y * fitted.scale + fitted.offsetY;
        expect(sx).toBeGreaterThan(0);
        expect(sy).toBeGreaterThan(0);
        expect(sx).toBeLessThan(box!.width);
        expect(sy).toBeLessThan(box!.height);
      }
      await screenshot(page, 'editor-fit');
      expect(await docPoints(page)).toEqual(FIVE);
      expect(errors).toEqual([]);
    });
  });

  it('a document the math rejects is not committed: the alert says why and the path stays as it was', async () => {
    await withApp(openWithFive(), async ({ page, errors }) => {
      const before = await docJSON(page);
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const doc = h.store.doc;
        h.store.commit({ ...doc, points: [...doc.points, { x: Number.NaN, y: 10 }] }, { change: { kind: 'points' } });
      });
      await expect(page.getByRole('alert').textContent()).resolves.toMatch(/Point 5 has a non-finite coordinate/);
      expect(await docJSON(page)).toBe(before);
      await page.getByRole('button', { name: 'Undo' }).click();
      expect(await docPoints(page)).toEqual(FIVE.slice(0, 4));
      expect(errors).toEqual([]);
    });
  });

  it('touch: a tap adds a point and a touch drag moves it', async () => {
    await withApp(
      openEditorWith({
        viewport: { width: 1000, height: 700 },
        hasTouch: true,
        isMobile: false,
      }),
      async ({ page, context, errors }) => {
        const o = await canvasOrigin(page);
        await page.touchscreen.tap(o.x + 200, o.y + 200);
        await page.waitForTimeout(500);
        await page.touchscreen.tap(o.x + 400, o.y + 300);
        expect(await docPoints(page)).toEqual([
          { x: 200, y: 200 },
          { x: 400, y: 300 },
        ]);
        const cdp = await context.newCDPSession(page);
        const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
          cdp.send('Input.dispatchTouchEvent', {
            type,
            touchPoints: type === 'touchEnd' ? [] : [{ x: o.x + x, y: o.y + y }],
          });
        await touch('touchStart', 402, 303); // within the larger touch target
        for (let k = 1; k <= 5; k++) await touch('touchMove', 402 + 10 * k, 303 + 4 * k);
        await touch('touchEnd', 452, 323);
        expect(await docPoints(page)).toEqual([
          { x: 200, y: 200 },
          { x: 450, y: 320 },
        ]);
        expect(errors).toEqual([]);
      },
    );
  });

  it.each([
    ['on', true],
    ['off', false],
  ])(
    'dragging a point of a long path (arc length %s) rebuilds the cached layer once and draws the same picture as a full redraw',
    async (name, arcLength) => {
      await withApp(openEditor(), async ({ page, errors }) => {
        await page.evaluate((arcLength) => {
          const h = window.__pathlab!;
          const points = [];
          for (let i = 0; i < 200; i++) {
            const row = Math.floor(i / 20);
            const k = i % 20;
            points.push({ x: 40 + (row % 2 === 0 ? k : 19 - k) * 40, y: 40 + row * 60 + (k % 2) * 20 });
          }
          h.store.commit({ points, settings: { ...h.store.doc.settings, arcLength } });
          h.state.selected = null;
        }, arcLength);
        await page.getByRole('button', { name: 'Restart' }).click();
        await nextFrames(page);
        const o = await canvasOrigin(page);
        const p = (await docPoints(page))[105]!;
        const rebuilds = () => page.evaluate(() => window.__pathlab!.staticRebuilds());
        await page.mouse.move(o.x + p.x, o.y + p.y);
        await page.mouse.down();
        const before = await rebuilds();
        for (let k = 1; k <= 12; k++) await page.mouse.move(o.x + p.x + 3 * k, o.y + p.y + 2 * k);
        await page.mouse.up();
        await page.keyboard.press('Escape');
        await nextFrames(page);
        expect(await rebuilds()).toBeLessThanOrEqual(before + 1);
        expect((await docPoints(page))[105]).toEqual({ x: p.x + 36, y: p.y + 24 });
        const snapshot = () =>
          page.evaluate(() => {
            const c = document.querySelector<HTMLCanvasElement>('#editor')!;
            (window as unknown as { __snap: Uint8ClampedArray }).__snap = c
              .getContext('2d')!
              .getImageData(0, 0, c.width, c.height).data;
          });
        await snapshot();
        await screenshot(page, `editor-long-path-dragged-arc-${name}`);
        // A full redraw of the same document (a no-op view change forces one) gives the same pixels.
        await page.evaluate(() => {
          const h = window.__pathlab!;
          h.state.view = { ...h.state.view };
          const doc = h.store.doc;
          h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
        });
        await nextFrames(page);
        // Only anti-aliasing where stroked runs of the curve begin and end may differ, a little: no ghost of
        // the old curve, no gap.
        const diff = await page.evaluate(() => {
          const c = document.querySelector<HTMLCanvasElement>('#editor')!;
          const now = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
          const then = (window as unknown as { __snap: Uint8ClampedArray }).__snap;
          let count = 0;
          let max = 0;
          for (let i = 0; i < now.length; i += 4) {
            const d = Math.max(
              Math.abs(now[i]! - then[i]!),
              Math.abs(now[i + 1]! - then[i + 1]!),
              Math.abs(now[i + 2]! - then[i + 2]!),
            );
            if (d > 0) count++;
            if (d > max) max = d;
          }
          return { count, max };
        });
        // (Measured: about 2,900 of 752,000 pixels, by at most 49 of 255, where stroked runs start.)
        expect(diff.max).toBeLessThanOrEqual(64);
        expect(diff.count).toBeLessThan(0.01 * 940 * 800);
        expect(errors).toEqual([]);
      });
    },
  );
});
