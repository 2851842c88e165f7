// Parts loaded on first use (dynamic import()): the help sheet and the "Points" table load when first asked
// for, and one whose chunk cannot be fetched (offline before the service worker stored the app) says so in
// the alert instead of failing silently.
import { afterAll, describe, expect, it } from 'vitest';
import { serialize } from '../../src/document/schema';
import { EMPTY_DOCUMENT } from '../../src/document/types';
import { CURVE_NOTES } from '../../src/ui/help';
import { closeBrowser, openApp, reloadApp, withApp } from './harness';
import { AUTOSAVE_KEY, alertText, savedText } from './persistenceHelpers';

afterAll(closeBrowser);

describe('chunks loaded on first use', () => {
  it('"About the curves" is there folded from the start and shows every curve note when unfolded', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const about = page.locator('details.pl-help');
      expect(await about.locator('summary').textContent()).toBe('About the curves');
      await about.locator('summary').click();
      const notes = about.locator('p > strong');
      await expect.poll(() => notes.allTextContents()).toEqual(CURVE_NOTES.map((n) => n.name));
      // Folding and unfolding again keeps one copy of the notes.
      await about.locator('summary').click();
      await about.locator('summary').click();
      expect(await notes.count()).toBe(CURVE_NOTES.length);
      expect(errors).toEqual([]);
    });
  });

  it('a help sheet or Points table that cannot be fetched is named in the alert, and nothing opens', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const requested: string[] = [];
      await page.route(/\/assets\/(help|pointsTable)-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      const alert = page.getByRole('alert');

      await page.getByRole('button', { name: 'Help', exact: true }).click();
      await expect
        .poll(() => alert.textContent())
        .toMatch(/^The help sheet could not be loaded \(.+\)\. .*check the network connection.*try again\.$/);
      expect(await page.getByRole('dialog', { name: 'Help' }).count()).toBe(0);

      await page.getByText('Points', { exact: true }).click();
      await expect.poll(() => alert.textContent()).toMatch(/^The Points table could not be loaded \(.+\)\./);
      expect(await page.getByRole('table', { name: 'Points' }).count()).toBe(0);

      expect(requested.some((p) => p.includes('/help-'))).toBe(true);
      expect(requested.some((p) => p.includes('/pointsTable-'))).toBe(true);
      // The only console errors are the refused fetches themselves.
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('the walker loads only when a document asks for it, and one that cannot be fetched is named in the alert', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const requested: string[] = [];
      await page.route(/\/assets\/walker-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      await page.getByRole('button', { name: 'Figure-eight', exact: false }).waitFor();
      expect(requested).toEqual([]);
      // The figure-eight example drives the walker.
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('figure-eight');
      await expect
        .poll(() => page.getByRole('alert').textContent())
        .toMatch(/^The walker sprite could not be loaded \(.+\)\. .*check the network connection.*try again\.$/);
      expect(requested.length).toBeGreaterThan(0);
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('a saved path whose reader cannot be fetched turns autosave off, and the save is never overwritten', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const saved = serialize({
        ...EMPTY_DOCUMENT,
        points: [
          { x: 100, y: 100 },
          { x: 300, y: 200 },
        ],
      });
      await page.evaluate(
        ([key, text]) => {
          window.localStorage.setItem(key!, text!);
        },
        [AUTOSAVE_KEY, saved],
      );
      const requested: string[] = [];
      await page.route(/\/assets\/(restoreSaved|schema|validate)-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      await reloadApp(page);
      await expect
        .poll(() => alertText(page))
        .toMatch(/^Autosave is off: the reader of your autosaved path could not be loaded \(.+\)\. .*not overwritten/);
      expect(requested.length).toBeGreaterThan(0);
      // The page works (a click adds a point), and the save stays as it was well past the autosave delay.
      await page.locator('#editor').click({ position: { x: 200, y: 200 } });
      await expect.poll(() => page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(1);
      await page.waitForTimeout(1000);
      expect(await savedText(page)).toBe(saved);
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });
});
