// Offline use: after one visit the service worker serves the app with the network off, with the autosaved
// document; a new deployment's worker waits behind "A new version is available" until the user reloads.
// The test build registers the worker only when the URL carries ?sw (src/pwaStart.ts).
import { appendFileSync, cpSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { serveFolder } from '../../scripts/serve-app.mjs';
import { clickCanvas, docJSON, nextFrames } from './editorHelpers';
import { appStarted, closeBrowser, openApp, prepare, reloadApp, screenshot, withApp, type AppPage } from './harness';
import { cspViolations, recordCspViolations, waitForSave } from './persistenceHelpers';

afterAll(closeBrowser);

const CLICKS = [
  { x: 200, y: 400 },
  { x: 380, y: 220 },
  { x: 560, y: 430 },
  { x: 740, y: 250 },
];

/** Resolves to the script URL of the worker that controls the page, once one is active and in control. */
function controllingWorker(page: Page): Promise<string> {
  return page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((resolve) => {
        navigator.serviceWorker.addEventListener('controllerchange', resolve);
      });
    }
    return navigator.serviceWorker.controller!.scriptURL;
  });
}

/**
 * Opens the app at `url` (by default the shared test server's) with its service worker, draws a path,
 * and waits until it is saved and the worker is active.
 */
async function openWithWorker(url = inject('baseURL')): Promise<AppPage> {
  return prepare(await openApp({ path: `${url}?sw`, initScript: recordCspViolations }), async (page) => {
    await page.getByLabel('Path editor').waitFor();
    for (const p of CLICKS) await clickCanvas(page, p);
    await nextFrames(page);
    await waitForSave(page);
    // The first visit is not controlled until the worker has installed (precached everything) and
    // activated; a reload then puts the page under it.
    await page.evaluate(() => navigator.serviceWorker.ready.then(() => undefined));
  });
}

describe('offline', () => {
  it('after one visit the app and its autosaved path load with the network off', async () => {
    await withApp(openWithWorker(), async ({ page, context, errors }) => {
      const before = await docJSON(page);
      expect((JSON.parse(before) as { points: unknown[] }).points).toHaveLength(CLICKS.length);
      await context.setOffline(true);
      const response = await reloadApp(page);
      expect(response?.fromServiceWorker()).toBe(true);
      expect(await controllingWorker(page)).toMatch(/\/sw\.js$/);
      await nextFrames(page);
      expect(await docJSON(page)).toBe(before);
      await expect.poll(() => page.getByRole('button', { name: /^(Play|Pause)$/ }).count()).toBe(1);
      // The canvas drew the path, not only a blank background.
      const painted = await page.evaluate(() => {
        const c = document.querySelector<HTMLCanvasElement>('#editor')!;
        const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i]! < 200) n++;
        return n;
      });
      expect(painted).toBeGreaterThan(500);
      await screenshot(page, 'offline-reloaded');
      expect(await cspViolations(page)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('a new deployment shows "A new version is available" and switches only on "Reload"', async () => {
    // A deployment of its own (a copy of the test build on another port), so that it can change.
    const dir = mkdtempSync(join(tmpdir(), 'pathlab-deploy-'));
    cpSync(inject('appDir'), dir, { recursive: true });
    const server = await serveFolder(dir);
    try {
      await withApp(openWithWorker(server.url), async ({ page, errors }) => {
        await reloadApp(page);
        const first = await controllingWorker(page);
        const before = await docJSON(page);
        const prompt = page.getByRole('status').filter({ hasText: 'A new version is available' });
        expect(await prompt.count()).toBe(0);
        // The next deployment: a changed worker script, found by the browser's update check.
        appendFileSync(join(dir, 'sw.js'), '\n// the next deployment\n');
        await page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r?.update()));
        await prompt.waitFor();
        await screenshot(page, 'offline-update-prompt');
        // Not switched under the user: the old worker controls the page until they choose to reload.
        const waiting = () => page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => !!r?.waiting));
        expect(await waiting()).toBe(true);
        expect(await page.evaluate(() => navigator.serviceWorker.controller?.scriptURL)).toBe(first);
        const reloaded = page.waitForEvent('load');
        await page.getByRole('button', { name: 'Reload', exact: true }).click();
        await reloaded;
        await appStarted(page);
        await nextFrames(page);
        expect(await waiting()).toBe(false);
        expect(await prompt.count()).toBe(0);
        expect(await docJSON(page)).toBe(before);
        expect(errors).toEqual([]);
      });
    } finally {
      await server.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
