// `npm run audit`: Lighthouse on the built app (the product build, served by `vite preview`), with
// Lighthouse's default mobile settings (a Moto G Power–sized screen, simulated slow 4G and a 4× slower CPU),
// driving the system Chromium found as for the browser tests. Prints the scores and the load metrics of each
// run and fails when the median run misses a target: performance ≥ 95, total blocking time ≤ 200 ms,
// accessibility 100. Not part of `npm test`. `AUDIT_RUNS` sets the number of runs (default 3). Each run's
// report is kept as test-results/lighthouse-<run>.json, for the audits behind the scores (bootup-time,
// mainthread-work-breakdown, long-tasks).
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';
import { freePort } from './serve-app.mjs';

const TARGETS = { performance: 95, accessibility: 100, tbtMs: 200 };
const RUNS = Math.max(1, Number(process.env.AUDIT_RUNS ?? 3) || 3);

const chromePath = findChromium();
if (!chromePath) {
  console.error(HOW_TO_GET_CHROMIUM);
  process.exit(1);
}

const outDir = mkdtempSync(join(tmpdir(), 'pathlab-audit-'));
await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
const port = await freePort();
const server = await preview({
  logLevel: 'warn',
  build: { outDir },
  preview: { host: '127.0.0.1', port, strictPort: true, open: false },
});
const url = `http://127.0.0.1:${port}/`;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const runs = [];
let chrome;
try {
  chrome = await chromeLauncher.launch({ chromePath, chromeFlags: ['--headless=new', ...CHROMIUM_ARGS] });
  for (let k = 0; k < RUNS; k++) {
    const result = await lighthouse(url, {
      port: chrome.port,
      output: 'json',
      logLevel: 'error',
      onlyCategories: ['performance', 'accessibility'],
    });
    if (!result) throw new Error('Lighthouse returned no result');
    const { categories, audits } = result.lhr;
    mkdirSync('test-results', { recursive: true });
    writeFileSync(join('test-results', `lighthouse-${k + 1}.json`), JSON.stringify(result.lhr));
    const run = {
      performance: Math.round((categories.performance.score ?? 0) * 100),
      accessibility: Math.round((categories.accessibility.score ?? 0) * 100),
      tbtMs: Math.round(audits['total-blocking-time'].numericValue ?? NaN),
      fcpMs: Math.round(audits['first-contentful-paint'].numericValue ?? NaN),
      lcpMs: Math.round(audits['largest-contentful-paint'].numericValue ?? NaN),
      speedIndexMs: Math.round(audits['speed-index'].numericValue ?? NaN),
      cls: Number((audits['cumulative-layout-shift'].numericValue ?? NaN).toFixed(3)),
    };
    const failing = Object.values(categories.accessibility.auditRefs)
      .map((ref) => audits[ref.id])
      .filter((a) => a && a.score !== null && a.score < 1)
      .map((a) => a.id);
    runs.push(run);
    console.log(`run ${k + 1}/${RUNS}:`, JSON.stringify(run), failing.length ? `accessibility fails: ${failing}` : '');
  }
} finally {
  await chrome?.kill();
  await new Promise((resolve) => server.httpServer.close(() => resolve(undefined)));
  rmSync(outDir, { recursive: true, force: true });
}

const summary = Object.fromEntries(Object.keys(runs[0]).map((key) => [key, median(runs.map((r) => r[key]))]));
console.log('median:', JSON.stringify(summary));
const misses = [];
if (summary.performance < TARGETS.performance)
  misses.push(`performance ${summary.performance} < ${TARGETS.performance}`);
if (summary.accessibility < TARGETS.accessibility) {
  misses.push(`accessibility ${summary.accessibility} < ${TARGETS.accessibility}`);
}
if (summary.tbtMs > TARGETS.tbtMs) misses.push(`total blocking time ${summary.tbtMs} ms > ${TARGETS.tbtMs} ms`);
if (misses.length) {
  console.error(`audit: missed ${misses.join('; ')}`);
  process.exitCode = 1;
} else {
  console.log('audit: every target met');
}
