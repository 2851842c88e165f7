// A 1 GB deflate bomb in a share link is refused cheaply: under 50 MB of extra memory (the page's renderer
// process's peak resident memory, the kernel's high-water mark, over what it held before the link was
// set, less the same for a hash of the same length that carries no document: the browser's own work on a
// 1.4 MB URL); the time from the app hearing of the link to the refusal and the longest main-thread task
// (the Long Tasks API) are measured and logged.
import { readFileSync, writeFileSync } from 'node:fs';
import { deflateRawSync, constants } from 'node:zlib';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, launchBrowser, openApp, withApp } from './harness';
import { alertText } from './persistenceHelpers';

afterAll(closeBrowser);

const MB = 1024 * 1024;

/**
 * `megabytes` MB of zeros as raw deflate, made without holding them: one 1 MB piece compressed with a sync
 * flush (it ends on a byte boundary in a non-final block and refers to nothing before it), repeated, then
 * an empty final fixed-Huffman block (bits 1, 01, 0000000 → bytes 0x03 0x00; RFC 1951 §3.2.3, §3.2.6).
 */
function zeroBomb(megabytes: number): Buffer {
  const piece = deflateRawSync(Buffer.alloc(MB), { finishFlush: constants.Z_SYNC_FLUSH, level: 9 });
  return Buffer.concat([...Array<Buffer>(megabytes).fill(piece), Buffer.from([0x03, 0x00])]);
}

const toBase64Url = (b: Buffer): string => b.toString('base64url');

/** A field of /proc/<pid>/status in bytes (the kernel gives kB). */
function statusBytes(pid: number, field: 'VmRSS' | 'VmHWM'): number {
  const line = readFileSync(`/proc/${pid}/status`, 'utf8')
    .split('\n')
    .find((l) => l.startsWith(`${field}:`));
  if (!line) throw new Error(`/proc/${pid}/status has no ${field}`);
  return Number(/(\d+)\s*kB/.exec(line)![1]) * 1024;
}

/**
 * The peak memory of the browser's renderer processes from now on: the kernel's resident high-water mark
 * (VmHWM), reset by writing 5 to clear_refs (Linux, proc(5)), so no peak between two samples is missed.
 * Resolves to a function giving the extra bytes at the peak since the reset, summed over the renderers.
 */
async function peakFromNow(): Promise<() => number> {
  const cdp = await (await launchBrowser()).newBrowserCDPSession();
  const { processInfo } = (await cdp.send('SystemInfo.getProcessInfo')) as {
    processInfo: { type: string; id: number }[];
  };
  await cdp.detach();
  const renderers = processInfo.filter((p) => p.type === 'renderer').map((p) => p.id);
  expect(renderers.length).toBeGreaterThan(0);
  const base = renderers.map((pid) => {
    writeFileSync(`/proc/${pid}/clear_refs`, '5');
    return statusBytes(pid, 'VmRSS');
  });
  return () => renderers.reduce((sum, pid, i) => sum + statusBytes(pid, 'VmHWM') - base[i]!, 0);
}

interface Figures {
  /** From the app hearing of the link (hashchange) to the refusal in the alert, ms. */
  ms: number;
  /** The browser's `location.hash` setter, before the app hears of anything, ms. */
  setMs: number;
  /** Long tasks (> 50 ms) ending after the hashchange, ms each. */
  tasks: number[];
  /** Extra bytes at the renderer's peak. */
  extra: number;
}

/**
 * Opens the app, sets `hash` and measures until the refusal appears in the alert, or, with `forMs`, for
 * that long after the hashchange (a hash the app ignores).
 */
async function measure(
  hash: string,
  forMs?: number,
): Promise<Figures & { alert: string; points: number; errors: string[] }> {
  const listenFirst = (): void => {
    window.addEventListener('hashchange', () => {
      (window as unknown as { __hashAt: number }).__hashAt = performance.now();
    });
  };
  return withApp(openApp({ initScript: listenFirst }), async ({ page, errors }) => {
    await page.getByLabel('Path editor').waitFor();
    // The app fetches the link decoder ahead, once idle after loading, without being asked.
    await page.waitForFunction(() =>
      performance.getEntriesByType('resource').some((r) => /\/assets\/share-[\w-]+\.js$/.test(r.name)),
    );
    // Its response is in the timeline before the chunk has run: let the page go idle once more, as it is
    // when a user opens a link some time after the page loaded.
    await page.evaluate(
      () =>
        new Promise((resolve) => {
          requestIdleCallback(resolve, { timeout: 2000 });
        }),
    );
    await page.evaluate((h) => {
      const w = window as unknown as { __link: string; __tasks: { start: number; duration: number }[] };
      w.__link = h;
      // Long tasks from here on.
      w.__tasks = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) w.__tasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask' });
    }, hash);
    const extraBytes = await peakFromNow();
    const figures = await page.evaluate(async (waitMs) => {
      const w = window as unknown as {
        __link: string;
        __hashAt: number;
        __tasks: { start: number; duration: number }[];
      };
      const alert = document.querySelector('[role="alert"]')!;
      // From the moment the app hears of the link (the init script's listener, added before the app's,
      // runs first) to the refusal in the alert.
      const refused = new Promise<number>((resolve) => {
        const seen = new MutationObserver(() => {
          if (alert.textContent.includes('share link')) {
            seen.disconnect();
            resolve(performance.now());
          }
        });
        seen.observe(alert, { childList: true, characterData: true, subtree: true });
      });
      // The browser's own work on a 1.4 MB URL happens here, in the setter, before the app sees anything.
      const set = performance.now();
      window.location.hash = w.__link;
      const setMs = performance.now() - set;
      w.__link = '';
      const end =
        waitMs === null
          ? await refused
          : await new Promise<number>((resolve) => {
              setTimeout(() => {
                resolve(performance.now());
              }, waitMs);
            });
      // Long-task entries arrive after their task: give them a moment.
      await new Promise((r) => setTimeout(r, 300));
      const tasks = w.__tasks.filter((t) => t.start + t.duration > w.__hashAt).map((t) => t.duration);
      return { ms: end - w.__hashAt, setMs, tasks };
    }, forMs ?? null);
    return {
      ...figures,
      extra: extraBytes(),
      alert: await alertText(page),
      points: await page.evaluate(() => window.__pathlab!.store.doc.points.length),
      errors,
    };
  });
}

const logged = (what: string, f: Figures): string =>
  `${what}: the browser took ${f.setMs.toFixed(0)} ms to take the URL; ${f.ms.toFixed(0)} ms from the hashchange to ` +
  `the end, longest task ${Math.max(0, ...f.tasks).toFixed(0)} ms (${f.tasks.length} over 50 ms), ` +
  `renderer's peak ${(f.extra / MB).toFixed(1)} MB over its start`;

describe('a decompression bomb in a share link', () => {
  it(
    'a 1 GB bomb is refused with under 50 MB extra memory; its time and longest task are measured',
    { timeout: 240_000 },
    async () => {
      const data = `z${toBase64Url(zeroBomb(1024))}`;
      expect(data.length).toBeLessThan(2 * MB); // a URL Chromium accepts
      const bomb = await measure(`#doc=${data}`);
      // The same length of hash without a document, watched as long: what the browser itself spends.
      const plain = await measure(`#not=${data}`, bomb.ms);
      const extraMB = (bomb.extra - plain.extra) / MB;
      console.log(
        `${logged(`1 GB bomb (${(data.length / MB).toFixed(2)} MB of URL)`, bomb)}\n${logged('the same URL without a document', plain)}\n` +
          `extra memory at peak for refusing the bomb: ${extraMB.toFixed(1)} MB`,
      );
      expect(bomb.alert).toMatch(/This share link cannot be opened: its document is larger than 10\.0 MB/);
      expect(plain.alert).not.toMatch(/share link/);
      // Memory does not depend on how busy the machine is: it shows the bomb was not inflated. The times
      // do (tests never assert on wall-clock time, STYLE.md): they are logged, and the README reports them.
      expect(extraMB).toBeLessThan(50);
      expect(bomb.points).toBe(0);
      expect([...bomb.errors, ...plain.errors]).toEqual([]);
    },
  );
});
