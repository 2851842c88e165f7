// Two tabs never lose each other's saves; the file chosen last wins; the "Autosave failed" alert goes
// when saving recovers; and the small slips: invalid UTF-8 sizes, padded links, the hash's other
// parameters, "got a undefined".
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { serialize } from '../../src/document/schema';
import { DEFAULT_SETTINGS, type PathDocument } from '../../src/document/types';
import { closeBrowser, screenshot } from './harness';
import { alertText, importFile } from './persistenceHelpers';
import {
  addPoints,
  openRecent,
  pointCount,
  recentEntries,
  waitForPoints,
  waitForSavedPoints,
  withSession,
} from './versionsHelpers';

afterAll(closeBrowser);

/** A generous ceiling for tests that open the page many times, not a speed claim: the machine is shared. */
const SLOW_TEST_TIMEOUT_MS = 120_000;

const docWith = (n: number): PathDocument => ({
  points: Array.from({ length: n }, (_, i) => ({ x: 100 + (i % 300) * 3, y: 100 + Math.floor(i / 300) })),
  settings: DEFAULT_SETTINGS,
});

const prompt = (page: Page) => page.getByRole('group', { name: 'Another tab saved' });

describe('two tabs', () => {
  it(
    'each tab offers the other’s save; Keep mine and Load newer both keep the other in Recent',
    async () => {
      await withSession(async (s) => {
        const a = await s.open();
        await addPoints(a, 4);
        await waitForSavedPoints(a, 4);
        const b = await s.open();
        expect(await pointCount(b)).toBe(4);
        await b.getByRole('button', { name: 'Clear', exact: true }).click();
        await addPoints(b, 1);
        await waitForSavedPoints(b, 1);

        // Tab A hears of B's save and keeps its own: B's goes to Recent, A's is saved again.
        await prompt(a).waitFor();
        expect(await prompt(a).textContent()).toMatch(/Another tab saved a different version .*\(1 point\)/);
        await screenshot(a, 'versions-other-tab');
        await prompt(a).getByRole('button', { name: 'Keep mine', exact: true }).click();
        await waitForSavedPoints(a, 4);
        expect(await prompt(a).isHidden()).toBe(true);

        // Tab B hears of that and loads it: its own goes to Recent, and Undo brings it back.
        await prompt(b).waitFor();
        await prompt(b).getByRole('button', { name: 'Load newer', exact: true }).click();
        await waitForPoints(b, 4);
        expect(await alertText(b)).toMatch(/Loaded the other tab's version: 4 points/);
        await b.getByRole('button', { name: 'Undo', exact: true }).click();
        expect(await pointCount(b)).toBe(1);
        await b.getByRole('button', { name: 'Redo', exact: true }).click();
        await a.close();
        await b.close();

        // Nothing was lost: the 4-point document is current, the 1-point one is in Recent.
        const c = await s.open();
        expect(await pointCount(c)).toBe(4);
        const entries = await recentEntries(await openRecent(c));
        expect(entries.some((e) => /1 point(?!s)/.test(e))).toBe(true);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});

describe('the last choice wins', () => {
  it(
    'choosing a 100,000-point file and then a 5-point one ends with the 5-point one',
    async () => {
      await withSession(async (s) => {
        const page = await s.open();
        const big = serialize(docWith(100_000));
        const small = serialize(docWith(5));
        // Both chosen in one task, as fast as a user could: the big one is still being read when the small one arrives.
        await page.evaluate(
          ({ big, small }) => {
            const input = document.querySelector<HTMLInputElement>('input[type="file"]')!;
            for (const [name, text] of [
              ['big.json', big],
              ['small.json', small],
            ] as const) {
              const dt = new DataTransfer();
              dt.items.add(new File([text], name, { type: 'application/json' }));
              input.files = dt.files;
              input.dispatchEvent(new Event('change', { bubbles: true }));
            }
          },
          { big, small },
        );
        await waitForPoints(page, 5);
        // Long enough for the big file to be read and parsed had it not been abandoned.
        await page.waitForTimeout(3000);
        expect(await pointCount(page)).toBe(5);
        expect(await alertText(page)).toMatch(/Opened “small.json”: 5 points/);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});

describe('stale messages and small slips', () => {
  it(
    'the "Autosave failed" alert goes when saving works again',
    async () => {
      await withSession(async (s) => {
        const page = await s.open('', () => {
          const w = window as unknown as { __full: boolean };
          w.__full = true;
          const set = Storage.prototype.setItem; // eslint-disable-line @typescript-eslint/unbound-method
          Storage.prototype.setItem = function (key: string, value: string) {
            if (w.__full) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
            set.call(this, key, value);
          };
        });
        await addPoints(page, 1);
        await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent.includes('full'));
        expect(await page.getByRole('status').filter({ hasText: 'Autosave failed' }).count()).toBe(1);
        await page.evaluate(() => {
          (window as unknown as { __full: boolean }).__full = false;
        });
        await addPoints(page, 1, 500);
        await waitForSavedPoints(page, 2);
        await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent === '');
        expect(await page.getByRole('status').filter({ hasText: 'Autosave on' }).count()).toBe(1);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'reports invalid UTF-8 by its size, opens padded links, keeps other hash parameters, names a missing value',
    async () => {
      await withSession(async (s) => {
        const page = await s.open();
        await importFile(page, 'bytes.json', Buffer.alloc(4 * 1024 * 1024, 0xff));
        await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent.includes('bytes.json'));
        const alert = await alertText(page);
        expect(alert).toMatch(
          /“bytes.json” was not opened: it is not UTF-8 text \(4,194,304 bytes\)\. Your path is unchanged\./,
        );
        expect(alert).not.toMatch(/12,582,912/);

        // A plain link with base64 padding, behind another hash parameter.
        const text = serialize(docWith(2));
        const data = Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_');
        expect(data).toMatch(/=$/);
        await page.evaluate((h) => {
          window.location.hash = h;
        }, `#a=1&doc=j${data}`);
        await waitForPoints(page, 2);
        expect(await page.evaluate(() => window.location.hash)).toBe('#a=1');

        await importFile(page, 'missing.json', '{"format":"pathlab","version":1,"points":[{"x":1}]}');
        await page.waitForFunction(() =>
          document.querySelector('[role="alert"]')?.textContent.includes('missing.json'),
        );
        expect(await alertText(page)).toMatch(/points\[0\]\.y is not a finite number \(got nothing\)/);
        expect(s.errors).toEqual([]);
      });
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});
