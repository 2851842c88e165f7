import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, screenshot, withApp } from './harness';

afterAll(closeBrowser);

describe('the control panel layout', () => {
  it('sits beside the canvas on a wide screen, every control inside the panel', async () => {
    await withApp(openApp({ viewport: { width: 1280, height: 800 } }), async ({ page, errors }) => {
      const panel = (await page.locator('#panel').boundingBox())!;
      const canvas = (await page.getByLabel('Path editor').boundingBox())!;
      expect(panel.x).toBeGreaterThanOrEqual(canvas.x + canvas.width - 1);
      // The sheet toggle is for phones only.
      expect(await page.getByRole('button', { name: 'Settings' }).isVisible()).toBe(false);
      // No control is wider than the panel (nothing cut off at the right edge).
      const overflow = await page.locator('#panel').evaluate((p) => {
        const right = p.getBoundingClientRect().right;
        return [...p.querySelectorAll('input, select, button, output')]
          .filter((e) => e.getBoundingClientRect().right > right + 0.5)
          .map((e) => e.id || e.textContent);
      });
      expect(overflow).toEqual([]);
      await screenshot(page, 'panel-wide');
      await page.locator('#panel').screenshot({ path: 'test-results/screenshots/panel-wide-full.png' });
      await page.emulateMedia({ colorScheme: 'dark' });
      await screenshot(page, 'panel-wide-dark');
      expect(errors).toEqual([]);
    });
  });

  it('is a sheet below the canvas on a phone, and its settings fold away with the toggle', async () => {
    await withApp(openApp({ viewport: { width: 390, height: 844 } }), async ({ page, errors }) => {
      const canvas = (await page.getByLabel('Path editor').boundingBox())!;
      const panel = (await page.locator('#panel').boundingBox())!;
      expect(panel.y).toBeGreaterThanOrEqual(canvas.y + canvas.height - 1);
      const toggle = page.getByRole('button', { name: 'Settings' });
      expect(await toggle.getAttribute('aria-expanded')).toBe('true');
      const tension = page.getByRole('spinbutton', { name: 'Tension', exact: true });
      expect(await tension.isVisible()).toBe(true);
      await page.locator('#panel').screenshot({ path: 'test-results/screenshots/panel-phone-open.png' });

      await toggle.click();
      expect(await toggle.getAttribute('aria-expanded')).toBe('false');
      expect(await tension.isVisible()).toBe(false);
      // Playback and history stay at hand while the settings are folded.
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isVisible()).toBe(true);
      expect(await page.getByRole('button', { name: 'Undo', exact: true }).isVisible()).toBe(true);
      await screenshot(page, 'panel-phone-collapsed');

      await toggle.press('Enter');
      expect(await toggle.getAttribute('aria-expanded')).toBe('true');
      expect(await tension.isVisible()).toBe(true);
      await screenshot(page, 'panel-phone');
      expect(errors).toEqual([]);
    });
  });
});
