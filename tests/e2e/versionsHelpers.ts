// Helpers for the versions browser tests: one browser context whose storage outlives its pages, so a
// test can close the page and open it again (as a user closing and reopening the tab), and the Recent
// dialog.
import type { BrowserContext, Locator, Page } from 'playwright-core';
import { inject } from 'vitest';
import type {} from '../../src/testHook';
import { clickCanvas } from './editorHelpers';
import { appStarted, launchBrowser } from './harness';
import { AUTOSAVE_KEY, downloadText } from './persistenceHelpers';

export interface Session {
  context: BrowserContext;
  /** Page errors and console errors of every page opened so far. */
  errors: string[];
  /** Opens the app in a new page (tab) of this context; `init` runs before the app's scripts. */
  open(path?: string, init?: () => void): Promise<Page>;
  close(): Promise<void>;
}

/** A fresh browser context (fresh storage) that keeps its storage across the pages it opens. */
export async function startSession(): Promise<Session> {
  const browser = await launchBrowser();
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const errors: string[] = [];
  return {
    context,
    errors,
    async open(path = '', init) {
      const page = await context.newPage();
      page.on('console', (msg) => {
        if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
      });
      page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
      if (init) await page.addInitScript(init);
      await page.goto(new URL(path, inject('baseURL')).href, { waitUntil: 'load' });
      await appStarted(page);
      return page;
    },
    close: () => context.close(),
  };
}

/** Runs `test` in a new session and closes it afterwards, whether the test passed or threw. */
export async function withSession<T>(test: (s: Session) => Promise<T>): Promise<T> {
  const session = await startSession();
  try {
    return await test(session);
  } finally {
    await session.close();
  }
}

/** Sets the autosaved text (from a page of the session), as an earlier visit or another version left it. */
export async function seedAutosave(page: Page, text: string): Promise<void> {
  await page.evaluate(
    ({ key, text }) => {
      localStorage.setItem(key, text);
    },
    { key: AUTOSAVE_KEY, text },
  );
}

/**
 * An init script that makes localStorage.getItem throw while setItem still works (a storage fault), keeping
 * the real getItem as window.__realGetItem for the test to read with.
 */
export function breakGetItem(): void {
  const w = window as unknown as { __realGetItem: Storage['getItem'] };
  w.__realGetItem = Storage.prototype.getItem; // eslint-disable-line @typescript-eslint/unbound-method
  Storage.prototype.getItem = function () {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
}

/** The autosaved text, read past the stub of breakGetItem when there is one. */
export async function storedText(page: Page): Promise<string | null> {
  return page.evaluate((key) => {
    const w = window as unknown as { __realGetItem?: Storage['getItem'] };
    return (w.__realGetItem ?? Storage.prototype.getItem).call(localStorage, key);
  }, AUTOSAVE_KEY);
}

/** Adds `n` points by clicking across the canvas. */
export async function addPoints(page: Page, n: number, y = 300): Promise<void> {
  for (let i = 0; i < n; i++) await clickCanvas(page, { x: 150 + i * 110, y: y + (i % 2) * 120 });
}

/** The number of control points in the document. */
export function pointCount(page: Page): Promise<number> {
  return page.evaluate(() => window.__pathlab!.store.doc.points.length);
}

/** Waits until the document has `n` points. */
export async function waitForPoints(page: Page, n: number): Promise<void> {
  await page.waitForFunction((k) => window.__pathlab!.store.doc.points.length === k, n);
}

/** Opens the Recent dialog and returns it. */
export async function openRecent(page: Page): Promise<Locator> {
  await page.getByRole('button', { name: 'Recent', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Recent versions' });
  await dialog.waitFor();
  return dialog;
}

/** The text of each entry in the Recent dialog, newest first. */
export async function recentEntries(dialog: Locator): Promise<string[]> {
  return (await dialog.getByRole('listitem').allTextContents()).map((t) => t.trim());
}

/** Clicks `button` (a Download button in the Recent dialog) and returns the downloaded text. */
export async function downloadFromRecent(page: Page, button: Locator): Promise<string> {
  const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
  return downloadText(download);
}

/** Waits until the autosave holds a document of `n` points (whatever the storage held before, even unreadable text). */
export async function waitForSavedPoints(page: Page, n: number): Promise<string> {
  const handle = await page.waitForFunction(
    ({ key, n }) => {
      const text = localStorage.getItem(key);
      try {
        const doc = JSON.parse(text ?? '') as { points?: unknown[] };
        return doc.points?.length === n ? text : null;
      } catch {
        return null;
      }
    },
    { key: AUTOSAVE_KEY, n },
    { timeout: 5000 },
  );
  return (await handle.jsonValue()) as string;
}
