// `node scripts/bench-redraw-pair.mjs <checkout A> <checkout B> [points] [grain] [reps]`: the full redraw of the
// static layer in two builds of the app, measured in one headless Chromium, alternating between the two pages
// so that both see the same machine load. Builds each checkout's test build into a temp dir, loads the
// bench's serpentine (1,000 points, grain 64 by default) through the test hook, pauses the sprite, flushes
// each frame (1-pixel read-back), then times `reps` redraws of four kinds: a full redraw of the static layer
// (`redraw`: a settings commit that changes nothing, with a copy of the view so that every cached part is
// redrawn), the same commit without the copy (`settings`: what the layer keeps for the points and the view
// stays), a tension change and a grain change (full recompute and redraw of what they change).
import { openPairPages } from './pair-pages.mjs';
const [rootA, rootB] = process.argv.slice(2, 4);
const N = Number(process.argv[4] ?? 1000),
  GRAIN = Number(process.argv[5] ?? 64),
  REPS = Number(process.argv[6] ?? 30);
const { pages, close } = await openPairPages([rootA, rootB]);
for (const page of pages) {
  await page.evaluate(
    ({ n, grain }) => {
      const h = window.__pathlab;
      const points = [];
      const perRow = 40;
      for (let i = 0; i < n; i++) {
        const row = Math.floor(i / perRow);
        const k = i % perRow;
        const col = row % 2 === 0 ? k : perRow - 1 - k;
        points.push({ x: 30 + col * 22, y: 25 + row * 30 + (k % 2) * 8 });
      }
      h.store.commit({ points, settings: { ...h.store.doc.settings, grain } });
      h.frameOptions.flush = true;
      const pause = [...document.querySelectorAll('button')].find((b) => b.textContent?.trim() === 'Pause');
      pause?.click();
    },
    { n: N, grain: GRAIN },
  );
}
const redraw = (page, kind) =>
  page.evaluate(
    (kind) =>
      new Promise((resolve) => {
        const h = window.__pathlab;
        const doc = h.store.doc;
        h.frameTimes.length = 0;
        if (kind === 'tension')
          h.store.commit({ ...doc, settings: { ...doc.settings, tension: doc.settings.tension === 0.5 ? 0.55 : 0.5 } });
        else if (kind === 'grain')
          h.store.commit({ ...doc, settings: { ...doc.settings, grain: doc.settings.grain === 64 ? 63 : 64 } });
        else {
          // A full redraw: a copy of the view (same values), so that no part of the layer cached for the
          // view (base, points) is kept either, as after a load, an undo of an edit, a pan or a zoom.
          if (kind === 'redraw') h.state.view = { ...h.state.view };
          h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
        }
        requestAnimationFrame(() => requestAnimationFrame(() => resolve(Math.max(...h.frameTimes))));
      }),
    kind,
  );
for (const kind of ['redraw', 'settings', 'tension', 'grain']) {
  const t = [[], []];
  for (let r = 0; r < REPS; r++) for (let i = 0; i < 2; i++) t[i].push(await redraw(pages[i], kind));
  const q = (v, p) => {
    const s = [...v].sort((a, b) => a - b);
    return s[Math.min(s.length - 1, Math.floor(p * s.length))].toFixed(1);
  };
  console.log(
    `${kind} (flushed, ${N} pts, grain ${GRAIN}): A median ${q(t[0], 0.5)} p95 ${q(t[0], 0.95)} | B median ${q(t[1], 0.5)} p95 ${q(t[1], 0.95)}`,
  );
}
await close();
