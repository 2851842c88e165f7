import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { closeBrowser, openApp, SCREENSHOT_DIR, withApp } from './harness';

afterAll(closeBrowser);

const exact = { exact: true } as const;
const POINTS = [
  [120, 300],
  [260, 180],
  [300, 190],
  [540, 200],
  [680, 320],
] as const;

async function drawPath(page: Page): Promise<{ x: number; y: number }> {
  const c = (await page.getByLabel('Path editor').boundingBox())!;
  for (const [x, y] of POINTS) await page.mouse.click(c.x + x, c.y + y);
  // The clicks reach the editor once its pointer code has loaded.
  await page.waitForFunction((n) => window.__pathlab!.store.doc.points.length === n, POINTS.length);
  return c;
}

const pathLength = (page: Page): Promise<number> => page.evaluate(() => window.__pathlab!.model.arc.length);
const curve = (page: Page) => page.getByRole('combobox', { name: 'Curve', exact: true });
const field = (page: Page, name: string) => page.getByRole('spinbutton', { name, exact: true });

describe('the newer curve kinds in the panel', () => {
  it('Curve offers them by name; Alpha, the TCB fields and the Ends note show for their kinds, drawn live', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const labels = await curve(page)
        .locator('option')
        .evaluateAll((os) => os.map((o) => o.textContent));
      expect(labels.slice(4)).toEqual(['Catmull-Rom (α)', 'Kochanek–Bartels', 'Natural cubic']);
      await drawPath(page);
      const cardinal = await pathLength(page);

      await curve(page).selectOption({ label: 'Catmull-Rom (α)' });
      await expect(field(page, 'Alpha').isVisible()).resolves.toBe(true);
      await expect(field(page, 'TCB tension').isVisible()).resolves.toBe(false);
      const hint = await field(page, 'Alpha').evaluate((e) =>
        (e.getAttribute('aria-describedby') ?? '')
          .split(' ')
          .map((id) => document.getElementById(id)?.textContent ?? '')
          .join(' '),
      );
      expect(hint).toMatch(/0 uniform, 0\.5 centripetal.*1 chordal/);
      const centripetal = await pathLength(page);
      expect(centripetal).not.toBeCloseTo(cardinal, 3);
      await field(page, 'Alpha').fill('1');
      await field(page, 'Alpha').press('Enter');
      await expect.poll(() => page.evaluate(() => window.__pathlab!.store.doc.settings.alpha)).toBe(1);
      expect(await pathLength(page)).not.toBeCloseTo(centripetal, 3);

      await curve(page).selectOption({ label: 'Kochanek–Bartels' });
      for (const name of ['TCB tension', 'Continuity', 'Bias']) {
        await expect(field(page, name).isVisible()).resolves.toBe(true);
      }
      await expect(field(page, 'Alpha').isVisible()).resolves.toBe(false);
      const before = await pathLength(page);
      await field(page, 'TCB tension').fill('0.8');
      await field(page, 'TCB tension').press('Tab');
      await expect.poll(() => pathLength(page)).toBeLessThan(before);
      // One undo step takes the whole typing run back.
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      await expect.poll(() => page.evaluate(() => window.__pathlab!.store.doc.settings.kbTension)).toBe(0);
      expect(await pathLength(page)).toBeCloseTo(before, 9);

      await curve(page).selectOption({ label: 'Natural cubic' });
      const ends = page.getByRole('combobox', { name: 'Ends', exact: true });
      await expect(ends.isDisabled()).resolves.toBe(true);
      const endsHint = await ends.evaluate(
        (e) => document.getElementById(e.getAttribute('aria-describedby')!)?.textContent,
      );
      expect(endsHint).toMatch(/Ends do not apply/);
      expect(errors).toEqual([]);
    });
  });

  it('a selected point takes its own TCB overrides, each clearable and undoable', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const c = await drawPath(page);
      await curve(page).selectOption({ label: 'Kochanek–Bartels' });
      const group = page.getByRole('group', { name: 'Selected point', exact: true });
      // Nothing selected: no group. The group follows the selection on the next animation frame, so poll.
      await page.keyboard.press('Escape');
      await expect.poll(() => group.isVisible()).toBe(false);
      // Pressing on point 2 selects it.
      await page.mouse.click(c.x + POINTS[2][0], c.y + POINTS[2][1]);
      await expect.poll(() => group.isVisible()).toBe(true);
      const before = await pathLength(page);
      await field(page, 'Point continuity').fill('-1');
      await field(page, 'Point continuity').press('Tab');
      await field(page, 'Point bias').fill('0.5');
      await field(page, 'Point bias').press('Tab');
      const tcb = () => page.evaluate(() => window.__pathlab!.store.doc.points[2]!.tcb ?? null);
      await expect.poll(tcb).toEqual({ continuity: -1, bias: 0.5 });
      expect(await pathLength(page)).not.toBeCloseTo(before, 3);
      await page.screenshot({ path: join(SCREENSHOT_DIR, 'curves-selected-point.png') });

      await page.getByRole('button', { name: 'Clear Point continuity', exact: true }).click();
      await expect.poll(tcb).toEqual({ bias: 0.5 });
      await expect(field(page, 'Point continuity').inputValue()).resolves.toBe('');
      await page.getByRole('button', { name: 'Undo', ...exact }).click();
      await expect.poll(tcb).toEqual({ continuity: -1, bias: 0.5 });
      await page.getByRole('button', { name: 'Undo', ...exact }).click();
      await expect.poll(tcb).toEqual({ continuity: -1 });
      await page.getByRole('button', { name: 'Undo', ...exact }).click();
      await expect.poll(tcb).toBeNull();
      await expect.poll(() => pathLength(page)).toBeCloseTo(before, 9);
      expect(errors).toEqual([]);
    });
  });

  it('a point override commits on Enter or blur, never half-typed; a refused value changes nothing', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const c = await drawPath(page);
      await curve(page).selectOption({ label: 'Kochanek–Bartels' });
      await page.mouse.click(c.x + POINTS[2][0], c.y + POINTS[2][1]);
      const bias = field(page, 'Point bias');
      await bias.waitFor();
      const tcb = () => page.evaluate(() => window.__pathlab!.store.doc.points[2]!.tcb ?? null);
      // Half-typed text is not applied: "-" and "-0." are not values yet.
      await bias.click();
      await page.keyboard.type('-0.', { delay: 20 });
      await page.waitForTimeout(100);
      expect(await tcb()).toBeNull();
      await page.keyboard.type('4');
      await page.keyboard.press('Enter');
      await expect.poll(tcb).toEqual({ bias: -0.4 });
      // Out of range: a message next to the field and in the alert, nothing changes; Escape puts -0.4 back.
      await bias.fill('3');
      await bias.press('Enter');
      await expect.poll(() => page.getByRole('alert').first().textContent()).toMatch(/Point bias/);
      expect(await tcb()).toEqual({ bias: -0.4 });
      await bias.press('Escape');
      await expect.poll(() => bias.inputValue()).toBe('-0.4');
      // Left with a refused value: the field goes back to the document's value.
      await bias.fill('3');
      await bias.press('Tab');
      await expect.poll(() => bias.inputValue()).toBe('-0.4');
      expect(await tcb()).toEqual({ bias: -0.4 });
      // An arrow step applies at once.
      await bias.focus();
      await bias.press('ArrowUp');
      await expect.poll(async () => (await tcb())?.bias).toBeGreaterThan(-0.4);
      expect(errors).toEqual([]);
    });
  });
});
