// Shared helpers for the browser tests: one headless Chromium per test file, a page on the built app
// that records console and page errors, closed by withApp whether the test passes or fails, and
// screenshots saved as PNG under test-results/screenshots/.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type BrowserContext, type BrowserContextOptions, type Page } from 'playwright-core';
import { inject } from 'vitest';
import { CHROMIUM_ARGS } from '../../scripts/find-chromium.mjs';

export const SCREENSHOT_DIR = join(process.cwd(), 'test-results', 'screenshots');

export interface AppPage {
  page: Page;
  context: BrowserContext;
  /** Console messages of type "error" and uncaught page errors seen so far. */
  errors: string[];
}

let browser: Browser | undefined;

/** Launches (once per test file) the system Chromium, headless. */
export async function launchBrowser(): Promise<Browser> {
  if (!browser) {
    browser = await chromium.launch({
      executablePath: inject('chromiumPath'),
      headless: true,
      args: CHROMIUM_ARGS,
    });
  }
  return browser;
}

export async function closeBrowser(): Promise<void> {
  await browser?.close();
  browser = undefined;
}

export interface OpenOptions {
  viewport?: { width: number; height: number };
  /** Path and query or hash appended to the app's URL, e.g. '#doc=...'. */
  path?: string;
  /** Runs in the page before any of the app's scripts (e.g. to stub storage). */
  initScript?: () => void;
  reducedMotion?: 'reduce' | 'no-preference';
  /**
   * Installs Playwright's fake clock at this time (ms since the epoch) before the page loads, so that the app
   * starts on it (one load, where installing it afterwards needs a reload).
   */
  clockTime?: number;
}

/** Opens the app in a fresh browser context (fresh storage) and waits for it to load. */
export async function openApp(options: OpenOptions = {}): Promise<AppPage> {
  return openAppIn(
    {
      viewport: options.viewport ?? { width: 1280, height: 800 },
      deviceScaleFactor: 1,
      reducedMotion: options.reducedMotion ?? 'no-preference',
    },
    options,
  );
}

/**
 * Opens the app in a fresh browser context made with `contextOptions` (touch, a device scale factor …),
 * recording console errors and page errors, and waits for it to load.
 */
export async function openAppIn(
  contextOptions: BrowserContextOptions,
  options: Pick<OpenOptions, 'path' | 'initScript' | 'clockTime'> = {},
): Promise<AppPage> {
  const b = await launchBrowser();
  const context = await b.newContext(contextOptions);
  const errors: string[] = [];
  try {
    const page = await context.newPage();
    page.on('console', (msg) => {
      if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
    });
    page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
    if (options.initScript) await page.addInitScript(options.initScript);
    if (options.clockTime !== undefined) await page.clock.install({ time: options.clockTime });
    await page.goto(new URL(options.path ?? '', inject('baseURL')).href, { waitUntil: 'load' });
    await appStarted(page);
    return { page, context, errors };
  } catch (error) {
    await context.close();
    throw error;
  }
}

/**
 * Waits until the app has started (its test hook is installed). The load event can come first: with
 * something autosaved, the start waits for the chunk that reads it.
 */
export async function appStarted(page: Page): Promise<void> {
  await page.waitForFunction(() => window.__pathlab !== undefined);
}

/** Reloads the page and waits until the app has started again (see appStarted). */
export async function reloadApp(page: Page): ReturnType<Page['reload']> {
  const response = await page.reload({ waitUntil: 'load' });
  await appStarted(page);
  return response;
}

/**
 * Runs `setup` on a newly opened app and returns the app; if `setup` throws, closes the app's context
 * before rethrowing, so that an app that failed to get ready is never left open.
 */
export async function prepare(app: AppPage, setup: (page: Page) => Promise<void>): Promise<AppPage> {
  try {
    await setup(app.page);
  } catch (error) {
    await app.context.close();
    throw error;
  }
  return app;
}

/**
 * Runs `test` on the app `open` resolves to and closes the app's browser context afterwards, whether the
 * test passed or threw; resolves to what `test` returns.
 */
export async function withApp<T>(open: Promise<AppPage>, test: (app: AppPage) => Promise<T>): Promise<T> {
  const app = await open;
  try {
    return await test(app);
  } finally {
    await app.context.close();
  }
}

/** Saves a PNG of what the user sees to test-results/screenshots/<name>.png and returns its path. */
export async function screenshot(page: Page, name: string): Promise<string> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  const path = join(SCREENSHOT_DIR, `${name}.png`);
  await page.screenshot({ path, fullPage: false });
  return path;
}
