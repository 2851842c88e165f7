// `node scripts/bench-first-drag.mjs [points [grain [density [runs]]]]` (`npm run bench:first-drag`): a page's
// first import of a large document while the car plays on a short path (the gaps between frames from the import
// to 2 s after it landed), then its very first drag while the car plays, before any other input on
// the canvas (default: the heaviest document the schema accepts, 100,000 points of the benchmarks' serpentine at
// grain 256 and density 64), in the test build (scripts/pair-pages.mjs) in headless Chromium. The last point is
// pressed, moved 100, 60 px in 20 moves and released; from just before the press to 4 s after the release it prints the gaps between
// frame timestamps over 60 ms (gap@time since the press, ms) and what the playback clock's 100 ms clamp dropped
// (the sum of each gap's part over 100 ms), how long the press's handling took (its pointerdown listeners) and the
// tasks over 50 ms. Each run opens a fresh browser, so that every drag is a first one.
// `npm run bench:heaviest`'s "drag while playing" step drags after zooms and "Fit", in a page already warm.
import { openPairPages } from './pair-pages.mjs';
import { LARGE_SPACING, serpentine } from './serpentine.mjs';

const [N = 100_000, GRAIN = 256, DENSITY = 64, RUNS = 1] = process.argv.slice(2).map(Number);
const doc = {
  format: 'pathlab',
  version: 2,
  points: serpentine(N, LARGE_SPACING).map((p) => [p.x, p.y]),
  settings: { grain: GRAIN, density: DENSITY },
};
const file = { name: 'large.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(doc)) };
console.log(
  `${N} points, grain ${GRAIN}, density ${DENSITY}: a page's first import and first drag while the car plays`,
);

for (let run = 1; run <= RUNS; run++) {
  const { pages, close } = await openPairPages(['.']);
  try {
    const page = pages[0];
    // The import lands while the car plays on a short path. The file is built in the page beforehand, so that the
    // task that builds it is not among the gaps.
    await page.evaluate(() => {
      const h = window.__pathlab;
      const points = Array.from({ length: 20 }, (_, i) => ({ x: 100 + 30 * i, y: 200 + (i % 2) * 60 }));
      h.store.commit({ points, settings: h.store.doc.settings });
    });
    await page.getByRole('button', { name: 'Play', exact: true }).click();
    await page.evaluate((json) => {
      window.__file = new File([json], 'large.json', { type: 'application/json' });
    }, file.buffer.toString());
    await page.waitForTimeout(500);
    await page.evaluate(() => {
      window.__landing = [];
      let prev;
      const tick = (now) => {
        if (prev !== undefined) window.__landing.push(now - prev);
        prev = now;
        if (!window.__landed) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    await (
      await page.getByLabel('Import', { exact: true }).elementHandle()
    ).evaluate((el) => {
      const files = new DataTransfer();
      files.items.add(window.__file);
      el.files = files.files;
      el.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.waitForFunction(
      (n) => window.__pathlab.store.doc.points.length === n && !window.__pathlab.store.pending,
      N,
      { timeout: 300_000 },
    );
    await page.waitForTimeout(2000);
    const landing = await page.evaluate(() => {
      window.__landed = true;
      return window.__landing;
    });
    console.log(
      `run ${run}, the import landing while the car plays: longest gap ${Math.max(...landing).toFixed(1)} ms, ` +
        `lost to the 100 ms clamp ${landing.reduce((a, g) => a + Math.max(0, g - 100), 0).toFixed(1)} ms; ` +
        `gaps over 60 ms: ${
          landing
            .filter((g) => g > 60)
            .map((g) => g.toFixed(0))
            .join(' ') || 'none'
        }`,
    );
    const box = await page.getByLabel('Path editor').boundingBox();
    const play = page.getByRole('button', { name: 'Play', exact: true });
    if ((await play.count()) > 0) await play.click();
    const end = await page.evaluate(() => {
      const h = window.__pathlab;
      const p = h.store.doc.points[h.store.doc.points.length - 1];
      const v = h.state.view;
      return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
    });
    await page.evaluate(() => {
      window.__gaps = [];
      window.__tasks = [];
      // The press's handling: from the first listener (window, capture) to the last (window, bubbling).
      window.__press = [];
      addEventListener('pointerdown', () => window.__press.push(performance.now()), { capture: true, once: true });
      addEventListener('pointerdown', () => window.__press.push(performance.now()), { once: true });
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) window.__tasks.push([e.duration, e.startTime]);
      }).observe({ type: 'longtask' });
      let prev;
      const tick = (now) => {
        if (prev !== undefined) window.__gaps.push([now - prev, now]);
        prev = now;
        if (!window.__done) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    const last = { x: box.x + end.x, y: box.y + end.y };
    await page.mouse.move(last.x, last.y);
    const down = await page.evaluate(() => performance.now());
    await page.mouse.down();
    for (let i = 1; i <= 20; i++) {
      await page.mouse.move(last.x - i * 5, last.y - i * 3);
      await page.waitForTimeout(16);
    }
    await page.mouse.up();
    await page.waitForTimeout(4000);
    const { gaps, tasks, press } = await page.evaluate(() => {
      window.__done = true;
      return { gaps: window.__gaps, tasks: window.__tasks, press: window.__press };
    });
    const long = gaps.filter(([g]) => g > 60).map(([g, t]) => `${g.toFixed(0)}@${(t - down).toFixed(0)}`);
    const longest = Math.max(...gaps.map(([g]) => g));
    const lost = gaps.reduce((a, [g]) => a + Math.max(0, g - 100), 0);
    console.log(
      `run ${run}: longest gap ${longest.toFixed(1)} ms, lost to the 100 ms clamp ${lost.toFixed(1)} ms; ` +
        `press handled in ${(press[1] - press[0]).toFixed(1)} ms; ` +
        `gaps over 60 ms: ${long.join(' ') || 'none'}; tasks over 50 ms: ` +
        tasks.map(([d, t]) => `${d.toFixed(0)}@${(t - down).toFixed(0)}`).join(' '),
    );
  } finally {
    await close();
  }
}
