// Shared helpers for the browser tests: one headless Chromium per test file, a page on the built app
// that records console and page errors, and screenshots saved as PNG under test-results/screenshots/.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type BrowserContext, type Page } from 'playwright-core';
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
}

/** Opens the app in a fresh browser context (fresh storage) and waits for it to load. */
export async function openApp(options: OpenOptions = {}): Promise<AppPage> {
  const b = await launchBrowser();
  const context = await b.newContext({
    viewport: options.viewport ?? { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    reducedMotion: options.reducedMotion ?? 'no-preference',
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  if (options.initScript) await page.addInitScript(options.initScript);
  await page.goto(new URL(options.path ?? '', inject('baseURL')).href, { waitUntil: 'load' });
  return { page, context, errors };
}

/** Saves a PNG of what the user sees to test-results/screenshots/<name>.png and returns its path. */
export async function screenshot(page: Page, name: string): Promise<string> {
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  const path = join(SCREENSHOT_DIR, `${name}.png`);
  await page.screenshot({ path, fullPage: false });
  return path;
}
