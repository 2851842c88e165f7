// `node scripts/bench-import.mjs [points [grain [density]]]`: a large document imported the way a user does
// it, through the "Import" control, in the test build (scripts/pair-pages.mjs) in headless Chromium: the
// serpentine of `points` points (100,000 by default, LARGE_SPACING, grain 16, density 4) as a file; 100000 256
// 64 is the heaviest document the schema accepts. The app frames an imported path
// whole, so its first frame after the load draws every point, sample and marker at the fitted zoom. Prints
// the time to the document's landing, the longest frame work after it (the app's own frame timing) and the
// frame work of full redraws at that view (flushed, as bench:browser measures them). The long tasks the page
// reports are not printed: Playwright builds the file inside the page in a task of its own.
import { openPairPages, redrawOnce } from './pair-pages.mjs';
import { LARGE_SPACING, serpentine } from './serpentine.mjs';

const N = Number(process.argv[2] ?? 100000);
const GRAIN = Number(process.argv[3] ?? 16);
const DENSITY = Number(process.argv[4] ?? 4);
const { pages, close } = await openPairPages(['.']);
const page = pages[0];
const doc = {
  format: 'pathlab',
  version: 2,
  points: serpentine(N, LARGE_SPACING).map((p) => [p.x, p.y]),
  settings: { grain: GRAIN, density: DENSITY },
};
await page.evaluate(() => {
  window.__pathlab.frameTimes.length = 0;
});
const t0 = Date.now();
await page.getByLabel('Import', { exact: true }).setInputFiles({
  name: 'large.json',
  mimeType: 'application/json',
  buffer: Buffer.from(JSON.stringify(doc)),
});
await page.waitForFunction((n) => window.__pathlab.store.doc.points.length === n, N, { timeout: 300_000 });
const landed = Date.now() - t0;
await page.waitForTimeout(1500);
const after = await page.evaluate(() => ({
  longest: Math.max(0, ...window.__pathlab.frameTimes),
  scale: window.__pathlab.state.view.scale,
}));
await page.evaluate(() => {
  window.__pathlab.frameOptions.flush = true;
});
const redraws = [];
for (let i = 0; i < 8; i++) redraws.push(await redrawOnce(page, 'redraw'));
redraws.sort((a, b) => a - b);
console.log(
  `${N} points imported (grain ${GRAIN}, density ${DENSITY}): landed ${landed} ms after the file was given; framed at scale ` +
    `${after.scale.toFixed(3)}; longest frame work after it ${after.longest.toFixed(1)} ms; full redraw at that ` +
    `view, flushed, median ${redraws[4].toFixed(1)} ms, max ${redraws[7].toFixed(1)} ms (8 redraws)`,
);
await close();
