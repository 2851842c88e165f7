// Help where the hands are: the "Help" button and `?` open a sheet of every gesture and shortcut per input
// kind; buttons' titles name their shortcut; Space plays and pauses while the canvas has the focus.
import { afterAll, describe, expect, it } from 'vitest';
import type {} from '../../src/testHook';
import { GESTURES, INPUT_KINDS } from '../../src/ui/help';
import { closeBrowser, openApp, screenshot, withApp } from './harness';

afterAll(closeBrowser);

describe('help', () => {
  it('the Help button opens a sheet listing every gesture per input kind; Escape closes it and focus returns', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const help = page.getByRole('button', { name: 'Help', exact: true });
      expect(await help.getAttribute('title')).toContain('(?)');
      await help.click();
      const sheet = page.getByRole('dialog', { name: 'Help' });
      await sheet.waitFor();
      for (const kind of INPUT_KINDS) {
        await expect(sheet.getByRole('heading', { name: kind, exact: true }).count()).resolves.toBe(1);
        const table = sheet.getByRole('table').nth(INPUT_KINDS.indexOf(kind));
        const rows = await table.getByRole('rowheader').allTextContents();
        expect(rows).toEqual(GESTURES[kind].map((g) => g.input));
      }
      // The sheet says which key plays and how to pan now that Space plays.
      await expect(sheet.getByRole('rowheader', { name: 'Space (canvas focused)' }).count()).resolves.toBe(1);
      await expect(sheet.getByText('Drag on empty canvas, or drag with the middle button').count()).resolves.toBe(1);
      await screenshot(page, 'help-sheet');
      await page.keyboard.press('Escape');
      expect(await sheet.isVisible()).toBe(false);
      expect(await help.evaluate((b) => b === document.activeElement)).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('? opens the sheet from the canvas; the Close button closes it; keys in the sheet never edit the path', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('tension');
      const canvas = page.getByLabel('Path editor');
      await canvas.focus();
      await page.evaluate(() => {
        window.__pathlab!.state.selected = 1;
      });
      const before = await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));
      await page.keyboard.press('?');
      const sheet = page.getByRole('dialog', { name: 'Help' });
      await sheet.waitFor();
      for (const key of ['ArrowLeft', 'Delete', 'Backspace']) await page.keyboard.press(key);
      expect(await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc))).toBe(before);
      await sheet.getByRole('button', { name: 'Close', exact: true }).click();
      expect(await sheet.isVisible()).toBe(false);
      expect(errors).toEqual([]);
    });
  });

  it("buttons' titles name their shortcut", async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const title = (name: string) => page.getByRole('button', { name, exact: true }).getAttribute('title');
      expect(await title('Play')).toContain('Space');
      expect(await title('Undo')).toContain('Ctrl+Z');
      expect(await title('Redo')).toContain('Ctrl+Shift+Z');
      expect(await title('Redo')).toContain('Ctrl+Y');
      for (const name of ['Restart', 'Clear', 'Fit']) expect(await title(name)).toBeTruthy();
      expect(errors).toEqual([]);
    });
  });

  it('Space on the focused canvas plays and pauses; on an empty path it does nothing', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      const playing = () => page.evaluate(() => window.__pathlab!.animation.clock.playing);
      await canvas.focus();
      await page.keyboard.press('Space');
      expect(await playing()).toBe(false);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isDisabled()).toBe(true);

      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('race-track');
      const view = await page.evaluate(() => JSON.stringify(window.__pathlab!.state.view));
      await canvas.focus();
      await page.keyboard.press('Space');
      await page.getByRole('button', { name: 'Pause', exact: true }).waitFor();
      expect(await playing()).toBe(true);
      await page.keyboard.press('Space');
      await page.getByRole('button', { name: 'Play', exact: true }).waitFor();
      expect(await playing()).toBe(false);
      // Space does not pan any more: a drag on empty canvas does, and the view is where it was.
      expect(await page.evaluate(() => JSON.stringify(window.__pathlab!.state.view))).toBe(view);
      // Space on a button is the button's own: it presses Fit, not Play.
      await page.getByRole('button', { name: 'Fit', exact: true }).focus();
      await page.keyboard.press('Space');
      expect(await playing()).toBe(false);
      expect(errors).toEqual([]);
    });
  });
});
