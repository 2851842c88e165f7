// `node scripts/bench-drag-pair.mjs <checkout A> <checkout B> [points] [rounds] [moves]`: a drag of the middle
// point of the large serpentine (`npm run bench:browser`'s, grain 16; 10,000 points by default) in two
// builds of the app, in one headless Chromium, alternating between the two pages round by round so that both
// see the same machine load. Each round presses the point, moves it `moves` times round a small circle
// (frames flushed by a 1-pixel read-back) and lifts it; prints, per build, the pointer-move handling
// (window capture to window bubble of each pointermove) and the frame work during the moves (rAF start to
// end of drawing, __pathlab.frameTimes): median, p95 and min.
import { openPairPages } from './pair-pages.mjs';
import { LARGE_SPACING, serpentine } from './serpentine.mjs';
const [rootA, rootB] = process.argv.slice(2, 4);
const N = Number(process.argv[4] ?? 10000),
  ROUNDS = Number(process.argv[5] ?? 8),
  MOVES = Number(process.argv[6] ?? 10);
const { pages, close } = await openPairPages([rootA, rootB]);
for (const page of pages) {
  await page.evaluate(
    (points) =>
      new Promise((resolve) => {
        const h = window.__pathlab;
        const n = points.length;
        const doc = { points, settings: { ...h.store.doc.settings, grain: 16 } };
        h.store.commit(doc);
        const mid = points[n / 2];
        h.state.view = { scale: 1, offsetX: 400 - mid.x, offsetY: 300 - mid.y };
        h.frameOptions.flush = true;
        const input = [];
        let t0 = 0;
        window.addEventListener('pointermove', () => (t0 = performance.now()), { capture: true });
        window.addEventListener('pointermove', () => input.push(performance.now() - t0));
        window.__benchInput = input;
        const done = () => setTimeout(resolve, 500);
        if (h.store.doc === doc) done();
        else {
          const stop = h.store.subscribe(() => {
            stop();
            done();
          });
        }
      }),
    serpentine(N, LARGE_SPACING),
  );
  const pause = page.getByRole('button', { name: 'Pause', exact: true });
  if ((await pause.count()) > 0) await pause.click();
}
const settle = (page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 300)))));
async function round(page) {
  const box = await page.getByLabel('Path editor').boundingBox();
  const p = await page.evaluate(() => {
    const h = window.__pathlab;
    const q = h.store.doc.points[h.store.doc.points.length / 2];
    const v = h.state.view;
    return { x: q.x * v.scale + v.offsetX, y: q.y * v.scale + v.offsetY };
  });
  const x0 = box.x + p.x,
    y0 = box.y + p.y;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  // Two moves to start the drag (the static layer is rebuilt without the live region), not measured.
  await page.mouse.move(x0 - 0.5, y0);
  await page.mouse.move(x0 - 1, y0);
  await settle(page);
  await page.evaluate(() => {
    window.__pathlab.frameTimes.length = 0;
    window.__benchInput.length = 0;
  });
  for (let m = 0; m < MOVES; m++) {
    const a = m * 0.3;
    await page.mouse.move(x0 + 20 * Math.cos(a) - 20, y0 + 20 * Math.sin(a));
  }
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const r = await page.evaluate(() => ({ frames: [...window.__pathlab.frameTimes], input: [...window.__benchInput] }));
  await page.mouse.up();
  await settle(page);
  return r;
}
const t = [
  { frames: [], input: [] },
  { frames: [], input: [] },
];
for (let r = 0; r < ROUNDS; r++) {
  for (let i = 0; i < 2; i++) {
    const got = await round(pages[i]);
    t[i].frames.push(...got.frames);
    t[i].input.push(...got.input);
  }
}
const q = (v, p) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(p * s.length))].toFixed(1) : '—';
};
for (const [name, key] of [
  ['pointer move', 'input'],
  ['drag frame work, flushed', 'frames'],
]) {
  const [a, b] = [t[0][key], t[1][key]];
  console.log(
    `${name} (${N} pts, grain 16): A n=${a.length} median ${q(a, 0.5)} p95 ${q(a, 0.95)} min ${q(a, 0)} | ` +
      `B n=${b.length} median ${q(b, 0.5)} p95 ${q(b, 0.95)} min ${q(b, 0)} ms`,
  );
}
await close();
