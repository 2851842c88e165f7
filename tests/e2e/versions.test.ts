// Versions kept across closing the tab: an unreadable autosave is kept aside, never overwritten, and
// offered for download; storage that cannot be read is never written; a share link or an import files
// the work it replaces in Recent, which restores it in one undoable step.
import { afterAll, describe, expect, it } from 'vitest';
import { serialize } from '../../src/document/schema';
import { encodeShareHash } from '../../src/document/share';
import { DEFAULT_SETTINGS, type PathDocument } from '../../src/document/types';
import { AUTOSAVE_KEY } from '../../src/document/autosave';
import { closeBrowser, reloadApp, screenshot } from './harness';
import { alertText, importFile, waitForSave } from './persistenceHelpers';
import {
  addPoints,
  breakGetItem,
  downloadFromRecent,
  openRecent,
  pointCount,
  recentEntries,
  seedAutosave,
  storedText,
  waitForPoints,
  waitForSavedPoints,
  withSession,
} from './versionsHelpers';

afterAll(closeBrowser);

/** A generous ceiling for tests that open the page many times, not a speed claim: the machine is shared. */
const SLOW_TEST_TIMEOUT_MS = 120_000;

const docWith = (n: number): PathDocument => ({
  points: Array.from({ length: n }, (_, i) => ({ x: 100 + i * 50, y: 100 + (i % 2) * 80 })),
  settings: DEFAULT_SETTINGS,
});

describe('versions', () => {
  it(
    'an unreadable autosave is kept aside, never overwritten by the next edit, and offered for download',
    async () => {
      const unreadable: [string, string][] = [
        ['truncated JSON', '{"format":"pathlab","version":1,"points":[[0,0],[1'],
        ['a newer version', '{"format":"pathlab","version":3,"points":[[1,2]]}'],
        ['a value out of range', '{"format":"pathlab","version":1,"points":[],"settings":{"grain":999}}'],
        ['the text undefined', 'undefined'],
        ['an empty string', ''],
      ];
      await withSession(async (s) => {
        let page = await s.open();
        for (const [what, text] of unreadable) {
          // The page's own save of the last edit may still land (and, rightly, file the seed in Recent
          // first): seed again until the seed stays, so the reload restores the seed itself.
          for (;;) {
            await seedAutosave(page, text);
            await page.waitForTimeout(500);
            if ((await page.evaluate((key) => localStorage.getItem(key), AUTOSAVE_KEY)) === text) break;
          }
          await reloadApp(page);
          await page.getByLabel('Path editor').waitFor();
          await expect
            .poll(() => alertText(page), { message: what })
            .toMatch(/could not be restored.*kept in Recent, where you can download it/);
          // The first edit saves over it: it must have been kept first.
          await addPoints(page, 1);
          await waitForSavedPoints(page, 1);
        }
        await page.close();

        page = await s.open();
        expect(await pointCount(page)).toBe(1);
        const dialog = await openRecent(page);
        const entries = await recentEntries(dialog);
        await screenshot(page, 'versions-recent-unreadable');
        // Newest first: each unreadable text, and the 1-point document each edit made (kept once: they are equal).
        expect(entries.filter((e) => /cannot be read/.test(e))).toHaveLength(unreadable.length);
        const downloads = dialog.getByRole('button', { name: /^Download the version of .* \(unreadable\)$/ });
        const texts: string[] = [];
        for (let i = 0; i < unreadable.length; i++) texts.push(await downloadFromRecent(page, downloads.nth(i)));
        expect(texts).toEqual(unreadable.map(([, text]) => text).reverse());
        await dialog.getByRole('button', { name: 'Close', exact: true }).click();
        await expect.poll(() => dialog.count()).toBe(0);
        // Focus goes back to the Recent button.
        expect(await page.evaluate(() => document.activeElement?.textContent)).toBe('Recent');
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'when storage cannot be read, autosave is off and writes nothing',
    async () => {
      await withSession(async (s) => {
        let page = await s.open();
        await addPoints(page, 3);
        const earlier = await waitForSave(page);
        await page.close();

        page = await s.open('', breakGetItem);
        expect(await page.getByRole('status').filter({ hasText: 'Autosave is off' }).count()).toBe(1);
        expect(await alertText(page)).toMatch(/Autosave is off/);
        await addPoints(page, 2);
        expect(await pointCount(page)).toBe(2);
        await page.waitForTimeout(600); // three times the autosave delay
        expect(await storedText(page)).toBe(earlier);
        await page.close();

        page = await s.open();
        expect(await pointCount(page)).toBe(3);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'a share link or an import files the current work in Recent; Restore brings it back in one undoable step',
    async () => {
      const link = await encodeShareHash(docWith(2));
      await withSession(async (s) => {
        let page = await s.open();
        await addPoints(page, 4);
        const mine = await waitForSave(page);
        await page.close();

        // A link opened over the saved work, then the tab closed.
        page = await s.open(link);
        await waitForPoints(page, 2);
        await waitForSave(page);
        await page.close();

        page = await s.open();
        expect(await pointCount(page)).toBe(2);
        let dialog = await openRecent(page);
        expect((await recentEntries(dialog))[0]).toMatch(/4 points/);
        await screenshot(page, 'versions-recent');
        await dialog.getByRole('button', { name: /^Restore the version of .* \(4 points\)$/ }).click();
        await waitForPoints(page, 4);
        expect(serialize(await page.evaluate(() => window.__pathlab!.store.doc))).toBe(mine);
        expect(await alertText(page)).toMatch(
          /Restored the version of .*: 4 points\. Undo brings back the previous path\./,
        );
        await page.getByRole('button', { name: 'Undo', exact: true }).click();
        expect(await pointCount(page)).toBe(2);
        await page.getByRole('button', { name: 'Redo', exact: true }).click();
        expect(await pointCount(page)).toBe(4);

        // An import over it files it too.
        await importFile(page, 'one.json', serialize(docWith(1)));
        await waitForPoints(page, 1);
        await waitForSave(page);
        await page.close();
        page = await s.open();
        expect(await pointCount(page)).toBe(1);
        dialog = await openRecent(page);
        const entries = await recentEntries(dialog);
        expect(entries[0]).toMatch(/4 points/);
        expect(entries[1]).toMatch(/2 points/);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});
