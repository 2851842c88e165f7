// `node scripts/bench-profile-redraw.mjs <checkout> [points] [grain] [kind] [reps]`: a CPU profile (Chrome
// DevTools Protocol, Profiler.start / stop, 50 µs sampling) of `reps` redraws of one kind — `redraw` (a
// settings commit that changes nothing: the static layer alone), `tension` or `grain` (a full recompute and
// redraw) — on the bench's serpentine (1,000 points, grain 64 by default), frames flushed. Prints the
// functions with the most self time, and the total, in ms.
import { loadSerpentine, openPairPages, redrawOnce } from './pair-pages.mjs';
const root = process.argv[2] ?? '.';
const N = Number(process.argv[3] ?? 1000),
  GRAIN = Number(process.argv[4] ?? 64),
  KIND = process.argv[5] ?? 'redraw',
  REPS = Number(process.argv[6] ?? 40);
const { pages, close } = await openPairPages([root], { minify: false });
const page = pages[0];
await loadSerpentine(page, N, GRAIN);
const redraw = (kind) => redrawOnce(page, kind);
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
