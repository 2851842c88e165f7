// Parts loaded on first use (dynamic import()): the help sheet and the "Points" table load when first asked
// for, and one whose chunk cannot be fetched (offline before the service worker stored the app) says so in
// the alert instead of failing silently.
import { afterAll, describe, expect, it } from 'vitest';
import { CURVE_NOTES } from '../../src/ui/help';
import { closeBrowser, openApp, withApp } from './harness';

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
});
