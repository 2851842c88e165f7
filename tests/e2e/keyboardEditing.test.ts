// Editing without a pointer: the keyboard cursor on the focused canvas, the live region's announcements, and
// the "Points" table whose cells type coordinates exactly.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { closeBrowser, screenshot, withApp } from './harness';
import { FIVE, clickCanvas, docJSON, docPoints, nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

const status = (page: Page) => page.locator('#editor-status');

/** Focuses the canvas the way a keyboard user does: Tab from the element before it. */
async function tabToCanvas(page: Page): Promise<void> {
  await page.evaluate(() => {
    const skip = document.createElement('button');
    skip.id = 'before-canvas';
    skip.textContent = 'before';
    document.querySelector('#editor')!.before(skip);
    skip.focus();
  });
  await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.id)).toBe('editor');
}

describe('editing from the keyboard', () => {
  it('Enter adds points at a visible cursor that the arrows move; [ and ] cycle; Delete removes; all announced', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await tabToCanvas(page);
      // The keyboard shortcuts are a chunk of their own: the cursor shows once it has loaded.
      await expect.poll(() => page.evaluate(() => window.__pathlab!.state.cursor)).not.toBeNull();
      const cursor = await page.evaluate(() => window.__pathlab!.state.cursor);
      expect(cursor).not.toBeNull();
      await expect.poll(() => status(page).textContent()).toMatch(/^Cursor at \(\d+, \d+\)\. Enter adds a point/);

      await page.keyboard.press('Enter');
      let pts = await docPoints(page);
      expect(pts).toEqual([{ x: cursor!.x, y: cursor!.y }]);
      expect(await status(page).textContent()).toBe(
        `Added Point 1 of 1 at (${Math.round(cursor!.x)}, ${Math.round(cursor!.y)})`,
      );
      // With a point selected the arrows move it (1 px, Shift 10 px); Escape lets them move the cursor again.
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('Shift+ArrowDown');
      pts = await docPoints(page);
      expect(pts[0]).toEqual({ x: cursor!.x + 1, y: cursor!.y + 10 });
      await page.keyboard.press('Escape');
      expect(await status(page).textContent()).toBe('No point selected; 1 point.');
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('Shift+ArrowRight');
      await page.keyboard.press('ArrowUp');
      await expect
        .poll(() => status(page).textContent())
        .toBe(`Cursor at (${Math.round(cursor!.x + 61)}, ${Math.round(cursor!.y)})`);
      await page.keyboard.press('Enter');
      await page.keyboard.press('Escape');
      await page.keyboard.press('Shift+ArrowDown');
      await page.keyboard.press('Enter');
      pts = await docPoints(page);
      expect(pts).toHaveLength(3);
      expect(pts[1]).toEqual({ x: cursor!.x + 61, y: cursor!.y });
      expect(pts[2]).toEqual({ x: cursor!.x + 61, y: cursor!.y + 50 });

      // The cursor is drawn: the canvas differs from the same view without it.
      await nextFrames(page);
      await screenshot(page, 'keyboard-cursor');

      // [ and ] cycle the selection, wrapping; the announcement names the point and where it is.
      await page.keyboard.press(']');
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(0);
      await page.keyboard.press('[');
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(2);
      expect(await status(page).textContent()).toBe(
        `Point 3 of 3 at (${Math.round(pts[2]!.x)}, ${Math.round(pts[2]!.y)})`,
      );
      await page.keyboard.press('[');
      await page.keyboard.press('Delete');
      expect(await docPoints(page)).toEqual([pts[0], pts[2]]);
      expect(await status(page).textContent()).toBe('Deleted point 2; 2 points left.');

      // Tab moves on out of the canvas: no keyboard trap, and the cursor goes away with the focus.
      await page.keyboard.press('Tab');
      expect(await page.evaluate(() => document.activeElement?.id)).not.toBe('editor');
      expect(await page.evaluate(() => window.__pathlab!.state.cursor)).toBeNull();
      expect(errors).toEqual([]);
    });
  });

  it('a mouse click on the canvas shows no keyboard cursor', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await clickCanvas(page, FIVE[0]!);
      expect(await page.evaluate(() => document.activeElement?.id)).toBe('editor');
      expect(await page.evaluate(() => window.__pathlab!.state.cursor)).toBeNull();
      expect(errors).toEqual([]);
    });
  });
});

describe('the "Points" table', () => {
  it('lists every point; typing a coordinate and Enter is one undoable edit; a bad value changes nothing', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      for (const p of FIVE) await clickCanvas(page, p);
      const table = page.getByRole('table', { name: 'Points' });
      expect(await table.isVisible()).toBe(false);
      await page.getByText('Points (5)', { exact: true }).click();
      await expect.poll(() => table.isVisible()).toBe(true);
      expect(await table.locator('tbody tr').count()).toBe(5);
      const x3 = page.getByLabel('Point 3 x', { exact: true });
      expect(Number(await x3.inputValue())).toBe(FIVE[2]!.x);

      const before = await docJSON(page);
      await x3.fill('412.25');
      // Nothing is applied while typing.
      expect(await docJSON(page)).toBe(before);
      await x3.press('Enter');
      expect((await docPoints(page))[2]).toEqual({ x: 412.25, y: FIVE[2]!.y });
      // Focusing a row's field selects its point on the canvas.
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(2);
      await page.getByRole('button', { name: 'Undo' }).click();
      expect(await docJSON(page)).toBe(before);
      await expect.poll(() => x3.inputValue()).toBe(String(FIVE[2]!.x));

      // Out of range: a message, nothing changes, the field shows the document's value again.
      const y1 = page.getByLabel('Point 1 y', { exact: true });
      await y1.fill('2e9');
      await y1.press('Enter');
      await expect.poll(() => page.getByRole('alert').textContent()).toMatch(/Point 1 y must be a number from/);
      expect(await docJSON(page)).toBe(before);
      expect(await y1.inputValue()).toBe(String(FIVE[0]!.y));
      // Escape puts back the document's value while typing.
      await y1.fill('7');
      await y1.press('Escape');
      expect(await y1.inputValue()).toBe(String(FIVE[0]!.y));
      expect(await docJSON(page)).toBe(before);
      await screenshot(page, 'points-table');
      expect(errors).toEqual([]);
    });
  });

  it('pages a long path fifty rows at a time and turns to the selected point', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const points = Array.from({ length: 120 }, (_, i) => ({ x: 20 + 5 * i, y: 200 + (i % 2) * 30 }));
        h.store.commit({ ...h.store.doc, points }, { change: { kind: 'all' } });
      });
      await page.getByText('Points (120)', { exact: true }).click();
      const rows = page.getByRole('table', { name: 'Points' }).locator('tbody tr');
      await expect.poll(() => rows.count()).toBe(50);
      await page.getByRole('button', { name: 'Next points' }).click();
      await page.getByRole('button', { name: 'Next points' }).click();
      expect(await rows.count()).toBe(20);
      expect(await page.getByText('Points 101–120 of 120').count()).toBe(1);
      await page.evaluate(() => {
        window.__pathlab!.state.selected = 60;
      });
      await page.getByLabel('Path editor').focus();
      await page.keyboard.press(']');
      await expect.poll(() => page.getByText('Points 51–100 of 120').count()).toBe(1);
      expect(await page.locator('tr[aria-current="true"] th').textContent()).toBe('62');
      expect(errors).toEqual([]);
    });
  });
});
