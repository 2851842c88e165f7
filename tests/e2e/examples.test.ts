// Starting from something: the "Example" select and the examples offered on the empty canvas (each titled with
// its description); loading one is one undoable step, paused, and framed by Fit with at least 5 % of the canvas
// clear on every side.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { EXAMPLES } from '../../src/document/examples';
import { closeBrowser, openApp, screenshot, withApp } from './harness';

afterAll(closeBrowser);

const docJSON = (page: Page) => page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));

/** The smallest gap between the drawn path (points and curve samples) and each canvas edge, as a fraction. */
async function margins(page: Page): Promise<{ left: number; right: number; top: number; bottom: number }> {
  return page.evaluate(() => {
    const h = window.__pathlab!;
    const { scale, offsetX, offsetY } = h.state.view;
    const box = document.querySelector('#editor')!.getBoundingClientRect();
    const xs: number[] = [];
    const ys: number[] = [];
    for (const p of h.store.doc.points) {
      xs.push(p.x);
      ys.push(p.y);
    }
    const s = h.model.samples;
    for (let i = 0; i + 1 < s.length; i += 2) {
      xs.push(s[i]!);
      ys.push(s[i + 1]!);
    }
    const sx = xs.map((x) => x * scale + offsetX);
    const sy = ys.map((y) => y * scale + offsetY);
    return {
      left: Math.min(...sx) / box.width,
      right: (box.width - Math.max(...sx)) / box.width,
      top: Math.min(...sy) / box.height,
      bottom: (box.height - Math.max(...sy)) / box.height,
    };
  });
}

describe('examples', () => {
  it('the "Example" select offers every example; choosing one is one undoable step, paused, with its description', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const select = page.getByRole('combobox', { name: 'Example', exact: true });
      const names = await select.locator('option').allTextContents();
      expect(names.slice(1)).toEqual(EXAMPLES.map((e) => e.name));
      expect(EXAMPLES.length).toBeGreaterThanOrEqual(6);
      const empty = await docJSON(page);

      const tension = EXAMPLES.find((e) => e.id === 'tension')!;
      await select.selectOption(tension.id);
      expect(JSON.parse(await docJSON(page))).toEqual(tension.doc);
      const described = await select.evaluate(
        (s) => document.getElementById(s.getAttribute('aria-describedby')!)!.textContent,
      );
      expect(described).toBe(tension.description);
      expect(described).toContain('Tension slider');
      await expect(page.getByRole('button', { name: 'Play', exact: true }).isEnabled()).resolves.toBe(true);
      await page.waitForTimeout(300);
      expect(await page.evaluate(() => window.__pathlab!.animation.clock.playing)).toBe(false);
      await screenshot(page, 'example-tension');

      // Every example loads and Fit frames it with at least 5 % clear on each side.
      for (const e of EXAMPLES) {
        await select.selectOption(e.id);
        expect(JSON.parse(await docJSON(page)), e.id).toEqual(e.doc);
        const m = await margins(page);
        for (const [side, value] of Object.entries(m)) expect(value, `${e.id} ${side}`).toBeGreaterThanOrEqual(0.05);
      }
      await page.getByRole('button', { name: 'Fit', exact: true }).click();
      for (const value of Object.values(await margins(page))) expect(value).toBeGreaterThanOrEqual(0.05);
      await screenshot(page, 'example-bezier-s');

      // One step each: undoing them all comes back to the empty document.
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      for (let k = 0; k < EXAMPLES.length + 1; k++) await undo.click();
      expect(await docJSON(page)).toBe(empty);
      expect(await undo.isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('the empty canvas offers the examples; the offer goes once there are points and comes back after Clear', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const offer = page.getByRole('group', { name: 'Start from an example' });
      expect(await offer.isVisible()).toBe(true);
      await screenshot(page, 'example-offer');
      const buttons = offer.getByRole('button');
      expect(await buttons.allTextContents()).toEqual(EXAMPLES.map((e) => e.name));
      // Each button's title is its example's description (which comes with the examples' documents).
      await expect
        .poll(() => buttons.evaluateAll((bs) => bs.map((b) => b.getAttribute('title'))))
        .toEqual(EXAMPLES.map((e) => e.description));
      await offer.getByRole('button', { name: 'Figure-eight', exact: true }).click();
      const eight = EXAMPLES.find((e) => e.id === 'figure-eight')!;
      expect(JSON.parse(await docJSON(page))).toEqual(eight.doc);
      expect(await offer.isVisible()).toBe(false);
      expect(await page.getByRole('combobox', { name: 'Example', exact: true }).inputValue()).toBe('figure-eight');

      await page.getByRole('button', { name: 'Clear', exact: true }).click();
      expect(await offer.isVisible()).toBe(true);
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await offer.isVisible()).toBe(false);
      expect(errors).toEqual([]);
    });
  });
});
