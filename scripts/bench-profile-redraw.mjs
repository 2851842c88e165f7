// `node scripts/bench-profile-redraw.mjs <checkout> [points] [grain] [kind] [reps]`: a CPU profile (Chrome
// DevTools Protocol, Profiler.start / stop, 50 µs sampling) of `reps` redraws of one kind — `redraw` (a
// settings commit that changes nothing: the static layer alone), `tension` or `grain` (a full recompute and
// redraw) — on the bench's serpentine (1,000 points, grain 64 by default), frames flushed. Prints the
// functions with the most self time, and the total, in ms.
import { openPairPages } from './pair-pages.mjs';
const root = process.argv[2] ?? '.';
const N = Number(process.argv[3] ?? 1000),
  GRAIN = Number(process.argv[4] ?? 64),
  KIND = process.argv[5] ?? 'redraw',
  REPS = Number(process.argv[6] ?? 40);
const { pages, close } = await openPairPages([root], { minify: false });
const page = pages[0];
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
const redraw = (kind) =>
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
for (let i = 0; i < 10; i++) await redraw(KIND);
const cdp = await page.context().newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 50 });
await cdp.send('Profiler.start');
const times = [];
for (let i = 0; i < REPS; i++) times.push(await redraw(KIND));
const { profile } = await cdp.send('Profiler.stop');
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const self = new Map();
const dt = profile.timeDeltas;
for (let i = 0; i < profile.samples.length; i++) {
  const node = byId.get(profile.samples[i]);
  const f = node.callFrame;
  const key = `${f.functionName || '(anonymous)'} ${f.url.split('/').pop()}:${f.lineNumber + 1}`;
  self.set(key, (self.get(key) ?? 0) + (dt[i] ?? 0) / 1000);
}
const total = [...self.values()].reduce((a, b) => a + b, 0);
times.sort((a, b) => a - b);
console.log(`${KIND}: ${REPS} frames, median ${times[REPS >> 1].toFixed(1)} ms; profile ${total.toFixed(0)} ms`);
for (const [k, v] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 25))
  console.log(`${(v / REPS).toFixed(2).padStart(7)} ms/frame  ${k}`);
await close();
