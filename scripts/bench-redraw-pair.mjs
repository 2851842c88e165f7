// `node scripts/bench-redraw-pair.mjs <checkout A> <checkout B> [points] [grain] [reps]`: the full redraw of the
// static layer in two builds of the app, measured in one headless Chromium, alternating between the two pages
// so that both see the same machine load. Builds each checkout's test build into a temp dir, loads the
// bench's serpentine (1,000 points, grain 64 by default) through the test hook, pauses the sprite, flushes
// each frame (1-pixel read-back), then times `reps` redraws of four kinds: a full redraw of the static layer
// (`redraw`: a settings commit that changes nothing, with a copy of the view so that every cached part is
// redrawn), the same commit without the copy (`settings`: what the layer keeps for the points and the view
// stays), a tension change and a grain change (full recompute and redraw of what they change).
import { loadSerpentine, openPairPages, redrawOnce } from './pair-pages.mjs';
const [rootA, rootB] = process.argv.slice(2, 4);
const N = Number(process.argv[4] ?? 1000),
  GRAIN = Number(process.argv[5] ?? 64),
  REPS = Number(process.argv[6] ?? 30);
const { pages, close } = await openPairPages([rootA, rootB]);
for (const page of pages) await loadSerpentine(page, N, GRAIN);
for (const kind of ['redraw', 'settings', 'tension', 'grain']) {
  const t = [[], []];
  for (let r = 0; r < REPS; r++) for (let i = 0; i < 2; i++) t[i].push(await redrawOnce(pages[i], kind));
  const q = (v, p) => {
    const s = [...v].sort((a, b) => a - b);
    return s[Math.min(s.length - 1, Math.floor(p * s.length))].toFixed(1);
  };
  console.log(
    `${kind} (flushed, ${N} pts, grain ${GRAIN}): A median ${q(t[0], 0.5)} p95 ${q(t[0], 0.95)} | B median ${q(t[1], 0.5)} p95 ${q(t[1], 0.95)}`,
  );
}
await close();
