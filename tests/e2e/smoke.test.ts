import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, screenshot, withApp } from './harness';

afterAll(closeBrowser);

describe('the app loads', () => {
  it('shows the path editor canvas with no console or page error', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      await canvas.waitFor();
      const box = await canvas.boundingBox();
      expect(box).not.toBeNull();
      expect(box!.width).toBeGreaterThan(100);
      expect(box!.height).toBeGreaterThan(100);
      await screenshot(page, 'smoke-load');
      expect(errors).toEqual([]);
    });
  });
});
