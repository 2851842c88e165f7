// Exports that fail say so in the alert region and change nothing: a browser without WebCodecs, a file
// the browser cannot make (out of memory or disk: the object URL or the Blob refused), a denied clipboard.
// A cancelled recording is in exportMotion.test.ts.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { loadPath } from './carHelpers';
import { closeBrowser, openApp, screenshot, withApp } from './harness';
import { alertText, importFile } from './persistenceHelpers';
import { openRecent } from './versionsHelpers';

afterAll(closeBrowser);

const exact = { exact: true } as const;
const PATH = [
  { x: 120, y: 320 },
  { x: 260, y: 180 },
  { x: 420, y: 330 },
  { x: 560, y: 200 },
];

/** The document and whether Undo is possible: what an export must leave as it was. */
async function documentState(page: Page): Promise<string> {
  const doc = await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));
  const undo = await page.getByRole('button', { name: 'Undo', ...exact }).isEnabled();
  return `${doc} undo:${String(undo)}`;
}

/** Counts the downloads the page starts from now on. */
function countDownloads(page: Page): { readonly count: number } {
  const counter = { count: 0 };
  page.on('download', () => counter.count++);
  return counter;
}

/** Clicks `name` with the alert cleared, and waits for the alert to match `message`. */
async function clickAndExpectAlert(page: Page, click: () => Promise<void>, message: RegExp): Promise<string> {
  await page.evaluate(() => {
    document.querySelector('[role="alert"]')!.textContent = '';
  });
  await click();
  await expect.poll(() => alertText(page), { timeout: 30_000 }).toMatch(message);
  return alertText(page);
}

describe('export errors', () => {
  it('without WebCodecs from the start, Record video says so and changes nothing', async () => {
    const noWebCodecs = () => {
      delete (window as { VideoEncoder?: unknown }).VideoEncoder;
    };
    await withApp(openApp({ initScript: noWebCodecs }), async ({ page, errors }) => {
      await loadPath(page, PATH);
      const before = await documentState(page);
      const downloads = countDownloads(page);
      const text = await clickAndExpectAlert(
        page,
        () => page.getByRole('button', { name: 'Record video', ...exact }).click(),
        /WebCodecs/,
      );
      expect(text).toMatch(/^The video was not recorded: This browser cannot encode video/);
      expect(await page.getByRole('progressbar', { name: 'Recording' }).count()).toBe(0);
      expect(await page.getByRole('button', { name: 'Record video', ...exact }).isEnabled()).toBe(true);
      expect(downloads.count).toBe(0);
      expect(await documentState(page)).toBe(before);
      expect(errors).toEqual([]);
    });
  });

  it('a file the browser cannot make is reported for every export, and nothing changes', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await loadPath(page, PATH, { speed: 900, loop: 'once' });
      // A version in Recent to download: an import replaces the path and files it.
      await importFile(page, 'three.json', '{"format":"pathlab","version":1,"points":[[120,320],[260,180],[420,330]]}');
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 3);
      await page.getByRole('combobox', { name: 'Frame rate', ...exact }).selectOption('24');
      await page.getByRole('combobox', { name: 'Video size', ...exact }).selectOption('1280x720');
      const before = await documentState(page);
      const downloads = countDownloads(page);
      // Disk or memory full: the browser refuses every object URL.
      await page.evaluate(() => {
        URL.createObjectURL = () => {
          throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        };
      });
      const exports: [string, RegExp][] = [
        ['Export JSON', /^“pathlab-document-[\d-]+\.json” was not saved/],
        ['Export SVG', /^“pathlab-path-[\d-]+\.svg” was not saved/],
        ['Export PNG', /^“pathlab-picture-[\d-]+\.png” was not saved/],
        ['Export keyframes', /^“pathlab-keyframes-[\d-]+\.csv” was not saved/],
        ['Keyframes JSON', /^“pathlab-keyframes-[\d-]+\.json” was not saved/],
        ['Export CSS animation', /^“pathlab-animation-[\d-]+\.html” was not saved/],
        ['Export SVG animation', /^“pathlab-animation-[\d-]+\.svg” was not saved/],
        ['Record video', /^“pathlab-video-[\d-]+\.(mp4|webm)” was not saved/],
      ];
      for (const [name, message] of exports) {
        const text = await clickAndExpectAlert(
          page,
          () => page.getByRole('button', { name, ...exact }).click(),
          message,
        );
        expect(text, name).toMatch(/QuotaExceededError|quota has been exceeded/);
        expect(text, name).toMatch(/out of memory or disk space\. Your path is unchanged\.$/);
        expect(await documentState(page), name).toBe(before);
        if (name === 'Export JSON') await screenshot(page, 'export-error-not-saved');
      }
      expect(await page.getByRole('button', { name: 'Record video', ...exact }).isEnabled()).toBe(true);

      // The Blob itself refused (too large for memory), for Recent's Download.
      await page.evaluate(() => {
        window.Blob = function refusedBlob(): never {
          throw new RangeError('Array buffer allocation failed');
        } as unknown as typeof Blob;
      });
      const dialog = await openRecent(page);
      const text = await clickAndExpectAlert(
        page,
        () =>
          dialog
            .getByRole('button', { name: /^Download the version of / })
            .first()
            .click(),
        /^“pathlab-version-[\d-]+\.json” was not saved/,
      );
      expect(text).toMatch(/Array buffer allocation failed/);
      await dialog.getByRole('button', { name: 'Close', ...exact }).click();
      expect(downloads.count).toBe(0);
      expect(await documentState(page)).toBe(before);
      expect(errors).toEqual([]);
    });
  }, 90_000);

  it('a denied clipboard: Copy CSS says so and changes nothing', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await loadPath(page, PATH);
      const before = await documentState(page);
      await page.evaluate(() => {
        navigator.clipboard.writeText = () =>
          Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError'));
      });
      const text = await clickAndExpectAlert(
        page,
        () => page.getByRole('button', { name: 'Copy CSS', ...exact }).click(),
        /not copied/,
      );
      expect(text).toMatch(/^The CSS was not copied: .*Use Export CSS animation\.$/);
      expect(await documentState(page)).toBe(before);
      expect(errors).toEqual([]);
    });
  });
});
