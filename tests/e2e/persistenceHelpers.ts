// Helpers for the persistence browser tests: the saved value, the alert, files to import, CSP violations.
import { readFileSync } from 'node:fs';
import type { Download, Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { AUTOSAVE_KEY } from '../../src/document/autosave';

export { AUTOSAVE_KEY };

/** The autosaved text in localStorage, or null. */
export function savedText(page: Page): Promise<string | null> {
  return page.evaluate((key) => window.localStorage.getItem(key), AUTOSAVE_KEY);
}

/** Waits until the autosave has written the current document (the debounce is 200 ms). */
export async function waitForSave(page: Page): Promise<string> {
  const handle = await page.waitForFunction(
    (key) => {
      const h = window.__pathlab!;
      const text = window.localStorage.getItem(key);
      if (text === null) return null;
      const saved = JSON.parse(text) as { points: [number, number][]; settings: Record<string, unknown> };
      const { points, settings } = h.store.doc;
      const samePoints =
        saved.points.length === points.length &&
        saved.points.every((p, i) => p[0] === points[i]!.x && p[1] === points[i]!.y);
      const sameSettings = Object.entries(settings).every(
        ([k, v]) => JSON.stringify(saved.settings[k]) === JSON.stringify(v),
      );
      return samePoints && sameSettings ? text : null;
    },
    AUTOSAVE_KEY,
    { timeout: 5000 },
  );
  return (await handle.jsonValue()) as string;
}

/** The text of the role="alert" element. */
export async function alertText(page: Page): Promise<string> {
  return ((await page.getByRole('alert').textContent()) ?? '').trim();
}

/** The text of a finished download. */
export async function downloadText(download: Download): Promise<string> {
  const path = await download.path();
  return readFileSync(path, 'utf8');
}

/** Clicks a button and returns the download it starts. */
export async function downloadFrom(page: Page, buttonName: string): Promise<Download> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: buttonName, exact: true }).click(),
  ]);
  return download;
}

/** Chooses a file in the "Import" input. */
export async function importFile(page: Page, name: string, text: string | Buffer): Promise<void> {
  await page.getByLabel('Import', { exact: true }).setInputFiles({
    name,
    mimeType: 'application/json',
    buffer: typeof text === 'string' ? Buffer.from(text, 'utf8') : text,
  });
}

/** Drops a file on the canvas, as a user dragging it from the desktop would. */
export async function dropFile(page: Page, name: string, text: string): Promise<void> {
  await page.evaluate(
    ({ name, text }) => {
      const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
      const dt = new DataTransfer();
      dt.items.add(new File([text], name, { type: 'application/json' }));
      const r = canvas.getBoundingClientRect();
      const at = { clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true, cancelable: true };
      canvas.dispatchEvent(new DragEvent('dragenter', { ...at, dataTransfer: dt }));
      canvas.dispatchEvent(new DragEvent('dragover', { ...at, dataTransfer: dt }));
      canvas.dispatchEvent(new DragEvent('drop', { ...at, dataTransfer: dt }));
    },
    { name, text },
  );
}

/** An init script that records Content-Security-Policy violations in window.__csp. */
export function recordCspViolations(): void {
  const w = window as unknown as { __csp: string[] };
  w.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => {
    w.__csp.push(`${e.violatedDirective}: ${e.blockedURI}`);
  });
}

export function cspViolations(page: Page): Promise<string[]> {
  return page.evaluate(() => (window as unknown as { __csp?: string[] }).__csp ?? ['(recorder missing)']);
}
