// `node scripts/bench-heaviest.mjs [points [grain [density]]]` (`npm run bench:heaviest`): the heaviest document
// the schema accepts (100,000 points of the benchmarks' serpentine, LARGE_SPACING, at grain 256 and density 64:
// 25.6 million samples, 6.4 million markers along the path) used as a user would, in the test build
// (scripts/pair-pages.mjs) in headless Chromium: imported through "Import", zoomed in and out with the wheel,
// framed with "Fit", zoomed while the car plays (the gaps between frames: what the playback clock's 100 ms
// clamp drops), framed again, its last point dragged and released while the car plays and undone, the same drag
// with the car paused and undone, the import undone and redone, "Tension" stepped, imported again over a
// short path while the car plays on it (the gaps while it lands), the page reloaded (the autosave restores it), and a "Share link" of it opened in a fresh
// page. For each step it prints the main thread's long tasks (the Long Tasks API: tasks over 50 ms) as
// duration@start ms, start from the step's beginning. The task in which Playwright builds the imported file
// inside the page, before the input's change event, is left out.
import { openPairPages } from './pair-pages.mjs';
import { LARGE_SPACING, serpentine } from './serpentine.mjs';

const N = Number(process.argv[2] ?? 100000);
const GRAIN = Number(process.argv[3] ?? 256);
const DENSITY = Number(process.argv[4] ?? 64);
const { pages, close } = await openPairPages(['.']);
const page = pages[0];

/** Installs the long-task log (`window.__tasks`: [start, duration]) in a page, from its start. */
const watchTasks = () => {
  window.__tasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__tasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
};
await page.addInitScript(watchTasks);
await page.evaluate(watchTasks);

const longest = [];
/** Runs `step`, waits `settle` ms, and prints the tasks that started since `from()` (the step's start by default). */
async function phase(name, step, settle = 2000, from = () => page.evaluate(() => performance.now())) {
  const start = await from();
  await step();
  await page.waitForTimeout(settle);
  const t0 = typeof start === 'number' ? start : await start();
  const tasks = await page.evaluate((t0) => window.__tasks.filter(([s]) => s >= t0), t0);
  const max = Math.max(0, ...tasks.map(([, d]) => d));
  longest.push([name, max]);
  const list = tasks.map(([s, d]) => `${Math.round(d)}@${Math.round(s - t0)}`).join(' ');
  console.log(
    `${name.padEnd(22)} longest ${Math.round(max).toString().padStart(4)} ms   ${list || '(no task over 50 ms)'}`,
  );
}
const landed = (p = page) =>
  p.waitForFunction((n) => window.__pathlab?.store.doc.points.length === n && !window.__pathlab.store.pending, N, {
    timeout: 300_000,
  });

const doc = {
  format: 'pathlab',
  version: 2,
  points: serpentine(N, LARGE_SPACING).map((p) => [p.x, p.y]),
  settings: { grain: GRAIN, density: DENSITY },
};
console.log(`${N} points, grain ${GRAIN}, density ${DENSITY}: long tasks per step (duration@start, ms)`);
await page.evaluate(() => {
  document.addEventListener('change', () => (window.__change = performance.now()), { capture: true, once: true });
});
await phase(
  'import',
  async () => {
    await page.getByLabel('Import', { exact: true }).setInputFiles({
      name: 'heaviest.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(doc)),
    });
    await landed();
  },
  2500,
  async () => () => page.evaluate(() => window.__change),
);
const canvas = page.getByLabel('Path editor');
const box = await canvas.boundingBox();
await phase('zoom in (wheel ×5)', async () => {
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 5; i++) {
    await page.mouse.wheel(0, -200);
    await page.waitForTimeout(50);
  }
});
await phase('zoom out (wheel ×5)', async () => {
  for (let i = 0; i < 5; i++) {
    await page.mouse.wheel(0, 200);
    await page.waitForTimeout(50);
  }
});
await phase('Fit', () => page.getByRole('button', { name: 'Fit', exact: true }).click());
/**
 * Runs phase `name` while the car plays and prints the gaps between animation frames, and how much of them
 * the playback clock's 100 ms clamp drops (the car's lost time). The clock steps by the frames' timestamps;
 * the wall-clock gaps between the callbacks are printed beside them.
 */
async function whilePlaying(name, step, settle) {
  const play = page.getByRole('button', { name: 'Play', exact: true });
  if ((await play.count()) > 0) await play.click();
  await page.evaluate(() => {
    window.__gaps = [];
    window.__gapsDone = false;
    let prev, prevWall;
    const tick = (now) => {
      const wall = performance.now();
      if (prev !== undefined) window.__gaps.push([now - prev, wall - prevWall]);
      prev = now;
      prevWall = wall;
      if (!window.__gapsDone) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await phase(name, step, settle);
  const gaps = await page.evaluate(() => {
    window.__gapsDone = true;
    return window.__gaps;
  });
  const stamps = gaps.map(([g]) => g);
  console.log(
    `${''.padEnd(22)} frame gaps: longest ${Math.max(...stamps).toFixed(1)} ms of ${gaps.length} (callbacks ` +
      `${Math.max(...gaps.map(([, w]) => w)).toFixed(1)} ms apart at most); lost to the 100 ms clamp ` +
      `${stamps.reduce((a, g) => a + Math.max(0, g - 100), 0).toFixed(1)} ms`,
  );
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
}
// Zoomed out and back (every point, sample and marker on the canvas).
await whilePlaying('zoom while playing', async () => {
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (const dy of [200, 200, -200, -200, 200, -200]) {
    await page.mouse.wheel(0, dy);
    await page.waitForTimeout(150);
  }
});
await phase('Fit again', () => page.getByRole('button', { name: 'Fit', exact: true }).click());
const end = await page.evaluate(() => {
  const h = window.__pathlab;
  const p = h.store.doc.points[h.store.doc.points.length - 1];
  const v = h.state.view;
  return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
});
const last = { x: box.x + end.x, y: box.y + end.y };
/** Drags the last point 100, 60 px in 20 moves 16 ms apart, and releases it. */
async function dragLast() {
  await page.mouse.move(last.x, last.y);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) {
    await page.mouse.move(last.x - i * 5, last.y - i * 3);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
}
// The first drag of the page (its gestures' code loaded on first use) while the car plays, then the same drag
// with the car paused.
await whilePlaying('drag while playing', dragLast, 4000);
await phase('undo it', () => page.getByRole('button', { name: 'Undo', exact: true }).click(), 4000);
await phase('drag the last point', () => dragLast(), 4000);
await phase('undo the drag', () => page.getByRole('button', { name: 'Undo', exact: true }).click(), 4000);
await phase('undo the import', () => page.getByRole('button', { name: 'Undo', exact: true }).click());
await phase(
  'redo the import',
  async () => {
    await page.getByRole('button', { name: 'Redo', exact: true }).click();
    await landed();
  },
  3000,
);
await phase(
  'Tension up one step',
  async () => {
    await page.getByLabel('Tension', { exact: true }).focus();
    await page.keyboard.press('ArrowUp');
    await page.waitForFunction(() => window.__pathlab.store.doc.settings.tension !== 0.5, undefined, {
      timeout: 60_000,
    });
  },
  3000,
);
// A short path playing when the heaviest document is imported: the gaps while it lands. The file is built in
// the page beforehand, so that the task that builds it is not among the gaps.
await page.evaluate(() => {
  const h = window.__pathlab;
  const points = Array.from({ length: 20 }, (_, i) => ({ x: 100 + 30 * i, y: 200 + (i % 2) * 60 }));
  h.store.commit({ points, settings: h.store.doc.settings });
});
await page.waitForFunction(() => window.__pathlab.store.doc.points.length === 20 && !window.__pathlab.store.pending);
const input = await page.getByLabel('Import', { exact: true }).elementHandle();
await page.evaluate((json) => {
  window.__file = new File([json], 'heaviest.json', { type: 'application/json' });
}, JSON.stringify(doc));
await whilePlaying(
  'import while playing',
  async () => {
    await input.evaluate((el) => {
      const files = new DataTransfer();
      files.items.add(window.__file);
      el.files = files.files;
      el.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await landed();
  },
  3000,
);
await phase(
  'reload (autosave)',
  async () => {
    await page.reload();
    await page.waitForFunction(() => window.__pathlab !== undefined);
    await landed();
  },
  4000,
  async () => () => 0,
);
await page.getByRole('button', { name: 'Share link', exact: true }).click();
const out = page.getByRole('textbox', { name: 'Share URL', exact: true });
await out.waitFor();
const url = await out.inputValue();
const other = await page
  .context()
  .browser()
  .newContext({ viewport: { width: 1280, height: 800 } });
const fresh = await other.newPage();
await fresh.addInitScript(watchTasks);
const t0 = Date.now();
await fresh.goto(url);
await landed(fresh);
const opened = Date.now() - t0;
await fresh.waitForTimeout(3000);
const shared = await fresh.evaluate(() => window.__tasks);
const sharedMax = Math.max(0, ...shared.map(([, d]) => d));
longest.push(['share link opened', sharedMax]);
console.log(
  `${'share link opened'.padEnd(22)} longest ${Math.round(sharedMax).toString().padStart(4)} ms   ` +
    `${shared.map(([s, d]) => `${Math.round(d)}@${Math.round(s)}`).join(' ')} (a ${url.length}-character link, ` +
    `its path current ${opened} ms after the navigation began)`,
);
const worst = longest.reduce((a, b) => (b[1] > a[1] ? b : a));
console.log(`longest task of all: ${Math.round(worst[1])} ms (${worst[0]})`);
await close();
