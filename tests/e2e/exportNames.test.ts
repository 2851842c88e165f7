// Every file Pathlab offers for download is named `pathlab-<what>-<date>.<ext>`, the date the user's own
// (local time, YYYY-MM-DD): the app runs in UTC+14 here, so a date taken in UTC would be a day behind
// for most of the day.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { AUTOSAVE_KEY } from '../../src/document/autosave';
import { loadPath } from './carHelpers';
import { closeBrowser, openAppIn, withApp } from './harness';
import { alertText, importFile } from './persistenceHelpers';
import { openRecent } from './versionsHelpers';

afterAll(closeBrowser);

const ZONE = 'Pacific/Kiritimati';
const CONTEXT = {
  viewport: { width: 1280, height: 800 },
  deviceScaleFactor: 1,
  timezoneId: ZONE,
  reducedMotion: 'reduce',
} as const;
const exact = { exact: true } as const;
const UNREADABLE = '{"format":"pathlab","version":1,"points":[[0,0],[1';

const PATH = [
  { x: 120, y: 320 },
  { x: 260, y: 180 },
  { x: 420, y: 330 },
  { x: 560, y: 200 },
];

/** Today in ZONE as YYYY-MM-DD, computed in Node (en-CA writes dates that way). */
function dayIn(zone: string): string {
  return new Intl.DateTimeFormat('en-CA', { timeZone: zone, year: 'numeric', month: '2-digit', day: '2-digit' }).format(
    new Date(),
  );
}

/** Clicks `click`'s target and returns the suggested name of the download it starts, with the days around it. */
async function savedName(page: Page, click: () => Promise<void>): Promise<{ name: string; days: string[] }> {
  const before = dayIn(ZONE);
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 50_000 }), click()]);
  return { name: download.suggestedFilename(), days: [before, dayIn(ZONE)] };
}

/** Expects the download to be named `pathlab-<what>-<today>.<ext>`. */
async function expectNamed(page: Page, click: () => Promise<void>, what: string, ext: string): Promise<void> {
  const { name, days } = await savedName(page, click);
  expect(
    days.map((d) => `pathlab-${what}-${d}.${ext}`),
    name,
  ).toContain(name);
}

const button = (page: Page, name: string) => () => page.getByRole('button', { name, ...exact }).click();

describe('export file names', () => {
  it('every export and every Recent download is named pathlab-<what>-<local date>.<ext>', async () => {
    // An unreadable autosave on the first load: it is filed in Recent, to download as it was.
    const seed = () => {
      if (!sessionStorage.getItem('seeded')) {
        sessionStorage.setItem('seeded', '1');
        localStorage.setItem('pathlab.document', '{"format":"pathlab","version":1,"points":[[0,0],[1');
      }
    };
    await withApp(openAppIn(CONTEXT, { initScript: seed }), async ({ page, errors }) => {
      await page.getByLabel('Path editor').waitFor();
      await expect.poll(() => alertText(page)).toMatch(/kept in Recent/);
      await loadPath(page, PATH, { speed: 900, loop: 'once' });
      await expectNamed(page, button(page, 'Export JSON'), 'document', 'json');
      await expectNamed(page, button(page, 'Export SVG'), 'path', 'svg');
      await expectNamed(page, button(page, 'Export PNG'), 'picture', 'png');
      await expectNamed(page, button(page, 'Export keyframes'), 'keyframes', 'csv');
      await expectNamed(page, button(page, 'Keyframes JSON'), 'keyframes', 'json');
      await expectNamed(page, button(page, 'Export CSS animation'), 'animation', 'html');
      await expectNamed(page, button(page, 'Export SVG animation'), 'animation', 'svg');
      await page.getByRole('combobox', { name: 'Frame rate', ...exact }).selectOption('24');
      await page.getByRole('combobox', { name: 'Video size', ...exact }).selectOption('1280x720');
      const video = await savedName(page, button(page, 'Record video'));
      expect(video.days.flatMap((d) => [`pathlab-video-${d}.mp4`, `pathlab-video-${d}.webm`])).toContain(video.name);

      // An import files the current path in Recent; Recent downloads it, and the unreadable autosave.
      await importFile(page, 'two.json', '{"format":"pathlab","version":1,"points":[[10,10],[90,40]]}');
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 2);
      const dialog = await openRecent(page);
      const readable = dialog.getByRole('button', { name: /^Download the version of .* \(4 points\)$/ }).first();
      await expectNamed(page, () => readable.click(), 'version', 'json');
      const unreadable = dialog.getByRole('button', { name: /^Download the version of .* \(unreadable\)$/ }).first();
      await expectNamed(page, () => unreadable.click(), 'unreadable-version', 'txt');
      expect(errors).toEqual([]);
    });
  }, 90_000);

  it('an unreadable autosave that could not be kept aside downloads as pathlab-unreadable-autosave-<date>.txt', async () => {
    // The autosave cannot be read, and Recent cannot file it (its keys are over the quota).
    const seedAndFill = () => {
      localStorage.setItem('pathlab.document', '{"format":"pathlab","version":1,"points":[[0,0],[1');
      const setItem = Storage.prototype.setItem; // eslint-disable-line @typescript-eslint/unbound-method
      Storage.prototype.setItem = function (key: string, value: string) {
        if (key.startsWith('pathlab.version'))
          throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        setItem.call(this, key, value);
      };
    };
    await withApp(openAppIn(CONTEXT, { initScript: seedAndFill }), async ({ page, errors }) => {
      await page.getByLabel('Path editor').waitFor();
      await expect.poll(() => alertText(page)).toMatch(/could not be kept aside/);
      const dialog = await openRecent(page);
      const download = dialog.getByRole('button', { name: 'Download the unreadable autosave', ...exact });
      const { name, days } = await savedName(page, () => download.click());
      expect(days.map((d) => `pathlab-unreadable-autosave-${d}.txt`)).toContain(name);
      // Nothing was written over it.
      expect(await page.evaluate((key) => localStorage.getItem(key), AUTOSAVE_KEY)).toBe(UNREADABLE);
      expect(errors).toEqual([]);
    });
  });
});
