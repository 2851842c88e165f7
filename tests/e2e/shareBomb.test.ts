// A 1 GB deflate bomb in a share link is refused cheaply: under 50 MB of extra memory (V8's heap plus
// ArrayBuffer backing stores, sampled over the DevTools protocol while the link is read); the time to the
// refusal and the longest main-thread task (the Long Tasks API) are measured and logged.
import { deflateRawSync, constants } from 'node:zlib';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, withApp } from './harness';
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

interface Figures {
  ms: number;
  setMs: number;
  longest: number;
  tasks: number[];
}

describe('a decompression bomb in a share link', () => {
  it(
    'a 1 GB bomb is refused with under 50 MB extra memory; its time and longest task are measured',
    { timeout: 120_000 },
    async () => {
      const hash = `#doc=z${toBase64Url(zeroBomb(1024))}`;
      expect(hash.length).toBeLessThan(2 * MB); // a URL Chromium accepts
      const listenFirst = (): void => {
        window.addEventListener('hashchange', () => {
          (window as unknown as { __hashAt: number }).__hashAt = performance.now();
        });
      };
      await withApp(openApp({ initScript: listenFirst }), async ({ page, errors }) => {
        await page.getByLabel('Path editor').waitFor();
        const cdp = await page.context().newCDPSession(page);
        await cdp.send('HeapProfiler.collectGarbage');
        const heap = async (): Promise<number> => {
          const h = await cdp.send('Runtime.getHeapUsage');
          return h.usedSize + h.backingStorageSize;
        };
        const base = await heap();
        // Long tasks from here on, and the time from setting the hash to the refusal in the alert.
        await page.evaluate(() => {
          const w = window as unknown as { __tasks: { start: number; duration: number }[] };
          w.__tasks = [];
          new PerformanceObserver((list) => {
            for (const e of list.getEntries()) w.__tasks.push({ start: e.startTime, duration: e.duration });
          }).observe({ type: 'longtask' });
        });
        let peak = base;
        const run = { sampling: true };
        const sampler = (async () => {
          while (run.sampling) {
            peak = Math.max(peak, await heap());
            await new Promise((r) => setTimeout(r, 5));
          }
        })();
        const figures = await page.evaluate(async (h) => {
          const alert = document.querySelector('[role="alert"]')!;
          // From the moment the app hears of the link (the init script's listener, added before the app's,
          // runs first) to the refusal in the alert.
          const heard = window as unknown as { __hashAt: number };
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
          window.location.hash = h;
          const setMs = performance.now() - set;
          const end = await refused;
          // Long-task entries arrive after their task: give them a moment.
          await new Promise((r) => setTimeout(r, 300));
          const tasks = (window as unknown as { __tasks: { start: number; duration: number }[] }).__tasks
            .filter((t) => t.start + t.duration > heard.__hashAt)
            .map((t) => t.duration);
          return { ms: end - heard.__hashAt, setMs, longest: Math.max(0, ...tasks), tasks } satisfies Figures;
        }, hash);
        run.sampling = false;
        await sampler;
        const extraMB = (peak - base) / MB;
        console.log(
          `1 GB bomb: the browser took ${figures.setMs.toFixed(0)} ms to take the ${(hash.length / MB).toFixed(2)} MB URL; ` +
            `then refused in ${figures.ms.toFixed(0)} ms, longest task ${figures.longest.toFixed(0)} ms ` +
            `(${figures.tasks.length} over 50 ms), extra memory at peak ${extraMB.toFixed(1)} MB`,
        );
        expect(await alertText(page)).toMatch(/This share link cannot be opened: its document is larger than 10\.0 MB/);
        // Memory does not depend on how busy the machine is: it shows the bomb was not inflated. The times
        // do (tests never assert on wall-clock time, STYLE.md): they are logged, and the README reports them.
        expect(extraMB).toBeLessThan(50);
        expect(await page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(0);
        expect(errors).toEqual([]);
      });
    },
  );
});
