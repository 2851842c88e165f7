// `npm run bench:browser`: the editor's frame budget on a 1,000-point path with grain 64, in headless
// Chromium. Builds the app to a temp dir and serves it with vite preview on a free loopback port
// (serveBuiltApp, scripts/serve-app.mjs), loads the
// path through the app's test hook (window.__pathlab, see src/testHook.ts; served from the test build), drags a point for 2 s,
// then plays for 2 s, and prints per phase:
//   frame work  — rAF callback start to end of drawing, measured in the page with performance.now()
//                 (main.ts records it in __pathlab.frameTimes);
//   input work  — each pointermove's handling: the edit, the store commit and the incremental recompute
//                 (affected segments only), which runs in the event handler before the frame;
// as median, p95, max and the count of frames over 20 ms; and, sprite paused, the frame of a full redraw
// of the cached static layer (a settings change; what an undo or a load also costs). Targets while dragging: median ≤ 8 ms, p95 ≤ 16 ms.
// Canvas drawing is deferred: the browser rasterises it when the frame is presented, after the callback.
// So both phases run twice, the second time with __pathlab.frameOptions.flush, which ends each frame with a
// 1-pixel read-back that forces the rasterisation into the measured time (an upper bound: it also waits).
// The 10,000- and 100,000-point documents are measured at scale 1, then framed whole ("Fit", as an import
// frames a path), where every point, sample and marker is on the canvas at once.
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';
import { serveBuiltApp } from './serve-app.mjs';
import { LARGE_SPACING, serpentine } from './serpentine.mjs';

const POINTS = 1000;
const GRAIN = 64;
const PHASE_MS = 2000;
const WARMUP_MOVES = 10;
/**
 * Full redraws measured per phase, after WARMUP_REBUILDS that are not: the first redraws after a load run code
 * the JIT has not optimised yet (their slowest is printed apart, as the drag's warm-up moves are).
 */
const REBUILDS = 30;
const WARMUP_REBUILDS = 3;
/** Larger documents measured after the 1,000-point ones (BENCH_LARGE=10000,100000 to choose). */
const LARGE = (process.env.BENCH_LARGE ?? '10000,100000').split(',').filter(Boolean).map(Number);

function stats(values) {
  const v = [...values].sort((a, b) => a - b);
  const q = (p) => (v.length === 0 ? NaN : v[Math.min(v.length - 1, Math.floor(p * v.length))]);
  return {
    n: v.length,
    median: q(0.5),
    p95: q(0.95),
    max: v.length ? v[v.length - 1] : NaN,
    over20: v.filter((x) => x > 20).length,
  };
}

const fmt = (x) => (Number.isFinite(x) ? x.toFixed(2) : '—');
function line(name, s) {
  return `${name.padEnd(28)} n=${String(s.n).padStart(4)}  median ${fmt(s.median).padStart(6)} ms  p95 ${fmt(s.p95).padStart(6)} ms  max ${fmt(s.max).padStart(6)} ms  >20 ms: ${s.over20}`;
}

const executablePath = findChromium();
if (!executablePath) {
  console.error(HOW_TO_GET_CHROMIUM);
  process.exit(1);
}

let app;
let browser;
try {
  app = await serveBuiltApp();
  browser = await chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(app.url);
  await page.getByLabel('Path editor').waitFor();
  // The test hook is installed once the whole app has started (after its first frame).
  await page.waitForFunction(() => window.__pathlab !== undefined);

  // A serpentine of 1,000 points, 22 px apart, that fills the canvas at scale 1.
  const target = await page.evaluate(
    ({ points, grain }) => {
      const h = window.__pathlab;
      const n = points.length;
      h.store.commit({ points, settings: { ...h.store.doc.settings, grain } });
      const p = points[n / 2];
      const v = h.state.view;
      return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY, samples: h.model.samples.length / 2 };
    },
    { points: serpentine(POINTS), grain: GRAIN },
  );
  const box = await page.getByLabel('Path editor').boundingBox();
  /** Where point 500 is now, page px. */
  const pointAt = () =>
    page.evaluate(() => {
      const h = window.__pathlab;
      const p = h.store.doc.points[h.store.doc.points.length / 2];
      const v = h.state.view;
      return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
    });

  // Input timing: window capture (before the canvas's handler) to window bubble (after it).
  await page.evaluate(() => {
    const input = [];
    let t0 = 0;
    window.addEventListener(
      'pointermove',
      () => {
        t0 = performance.now();
      },
      { capture: true },
    );
    window.addEventListener('pointermove', () => {
      input.push(performance.now() - t0);
    });
    window.__benchInput = input;
  });
  const reset = () =>
    page.evaluate(() => {
      window.__pathlab.frameTimes.length = 0;
      window.__benchInput.length = 0;
    });
  const collect = () =>
    page.evaluate(() => ({
      frames: [...window.__pathlab.frameTimes],
      input: [...window.__benchInput],
      partial: window.__pathlab.model.lastUpdate,
      rebuilds: window.__pathlab.staticRebuilds(),
    }));

  const setFlush = (flush) =>
    page.evaluate((f) => {
      window.__pathlab.frameOptions.flush = f;
    }, flush);

  // Drag point 500 round a small circle for 2 s.
  async function dragPhase() {
    const p = await pointAt();
    const x0 = box.x + p.x;
    const y0 = box.y + p.y;
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    // Warm-up, not measured: the first moves rebuild the static layer without the live region (once per
    // drag of a new point) and let the JIT settle. Its slowest frame is reported apart.
    await reset();
    for (let k = 0; k < WARMUP_MOVES; k++) await page.mouse.move(x0 - k * 0.5, y0);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const warm = await collect();
    await reset();
    const before = await page.evaluate(() => window.__pathlab.staticRebuilds());
    const start = Date.now();
    let moves = 0;
    while (Date.now() - start < PHASE_MS) {
      const a = moves * 0.15;
      // A circle of radius 40 px through the start point.
      await page.mouse.move(x0 + 40 * Math.cos(a) - 40, y0 + 40 * Math.sin(a));
      moves++;
    }
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const result = await collect();
    await page.mouse.up();
    const rebuiltDuringDrag = result.rebuilds - before;
    return { ...result, moves, rebuiltDuringDrag, warmMax: Math.max(0, ...warm.frames) };
  }

  // Play for 2 s.
  const play = page.getByRole('button', { name: 'Play', exact: true });
  const pause = page.getByRole('button', { name: 'Pause', exact: true });
  const wasPlaying = (await pause.count()) > 0;
  const hasPlay = wasPlaying || (await play.count()) > 0;
  async function playPhase() {
    if ((await play.count()) > 0) await play.click();
    await reset();
    await page.waitForTimeout(PHASE_MS);
    return collect();
  }

  // Full redraws of the static layer (what an undo, a load, a pan or a zoom costs): commit the same
  // document as a settings change with a copy of the view, which rebuilds the layer (all of it: base and
  // points are cached for the view) without recomputing the geometry, and take the longest frame's work
  // until it is redrawn. Sprite paused, so the frames are the rebuild alone.
  async function rebuildPhase(flush) {
    await setFlush(flush);
    const times = [];
    const warm = [];
    for (let k = 0; k < WARMUP_REBUILDS + REBUILDS; k++) {
      await reset();
      const before = await page.evaluate(() => window.__pathlab.staticRebuilds());
      await page.evaluate(() => {
        const h = window.__pathlab;
        const doc = h.store.doc;
        // A copy of the view (same values): the layer keeps nothing it cached for the view either.
        h.state.view = { ...h.state.view };
        h.store.commit({ ...doc, settings: { ...doc.settings } }, { change: { kind: 'settings' } });
      });
      // Until the layer is redrawn (one frame, or three when a large document's redraw is spread over
      // frames: staticLayer.ts), and one frame more; at most 60 frames.
      await page.evaluate(
        (before) =>
          new Promise((r) => {
            let frames = 0;
            const wait = () =>
              requestAnimationFrame(() =>
                window.__pathlab.staticRebuilds() > before || ++frames > 60 ? requestAnimationFrame(r) : wait(),
              );
            wait();
          }),
        before,
      );
      const after = await collect();
      if (after.rebuilds > before) (k < WARMUP_REBUILDS ? warm : times).push(Math.max(...after.frames));
    }
    await setFlush(false);
    times.warmMax = Math.max(0, ...warm);
    return times;
  }
  // A slider moved continuously (sprite paused, frames flushed): each animation frame a callback sets the
  // range input labelled `${label} slider` to the next value of a triangle wave (one slider step a frame,
  // between `low` and `high`) and dispatches an input event, whose handling commits it (a full recompute);
  // the app's frame then redraws the static layer. "input" is the dispatch (the commit and its recompute),
  // "frame" the app's rAF callback, and "input + frame" the main-thread work of one frame: the app's frame
  // draws the value set one frame before, then the callback dispatches the next value.
  async function sliderPhase(label, low, high, step) {
    await setFlush(true);
    await reset();
    const result = await page.evaluate(
      ({ label, low, high, step, ms }) =>
        new Promise((resolve) => {
          const h = window.__pathlab;
          const slider = document.querySelector(`input[type="range"][aria-label="${label} slider"]`);
          if (!(slider instanceof HTMLInputElement)) throw new Error(`no ${label} slider`);
          const start = Number(slider.value);
          const input = [];
          const frames0 = h.frameTimes.length;
          let value = start;
          let dir = 1;
          const t0 = performance.now();
          const tick = () => {
            if (performance.now() - t0 >= ms) {
              const frames = h.frameTimes.slice(frames0);
              slider.value = String(start);
              slider.dispatchEvent(new Event('input', { bubbles: true }));
              slider.dispatchEvent(new Event('change', { bubbles: true }));
              resolve({ input, frames, samples: h.model.samples.length / 2 });
              return;
            }
            if (value + dir * step > high + 1e-9 || value + dir * step < low - 1e-9) dir = -dir;
            value = Math.round((value + dir * step) / step) * step;
            slider.value = String(value);
            const a = performance.now();
            slider.dispatchEvent(new Event('input', { bubbles: true }));
            input.push(performance.now() - a);
            // Requested after the app's frame (which the input requested), so that every frame runs the
            // app's frame, drawing the last value, and then this callback, setting the next.
            requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        }),
      { label, low, high, step, ms: PHASE_MS },
    );
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await setFlush(false);
    const { input, frames } = result;
    const both = [];
    for (let j = 0; j < frames.length && j + 1 < input.length; j++) both.push(frames[j] + input[j + 1]);
    return { input, frames, both };
  }

  const pausedAtStart = (await pause.count()) > 0;
  if (pausedAtStart) await pause.click();
  const rebuild = await rebuildPhase(false);
  const rebuildFlushed = await rebuildPhase(true);
  const tensionSlider = await sliderPhase('Tension', 0.1, 1.5, 0.05);
  const grainSlider = await sliderPhase('Grain', 48, 80, 1);
  if (pausedAtStart) await play.click();

  const drag = await dragPhase();
  const playing = await playPhase();
  await setFlush(true);
  const dragFlushed = await dragPhase();
  const playingFlushed = await playPhase();
  // The same play phases with the math view open (loaded on first use, so its load is not in the figures).
  await setFlush(false);
  await page.getByRole('checkbox', { name: 'Show math', exact: true }).check();
  await page.getByRole('region', { name: 'Math', exact: true }).waitFor();
  const playingMath = await playPhase();
  await setFlush(true);
  const playingMathFlushed = await playPhase();
  await setFlush(false);
  if (hasPlay) await pause.click().catch(() => undefined);

  // Larger documents, grain 16: the same serpentine with more rows, loaded through the store (what an import
  // or a share link commits), then dragged and played, frames flushed. The load's time is from the commit to
  // the end of the next frame; "longest task" is the longest main-thread task the page reported meanwhile
  // (PerformanceObserver 'longtask', tasks over 50 ms; 0 when there was none).
  async function largePhase(n) {
    const loaded = await page.evaluate(
      (points) =>
        new Promise((resolve) => {
          const h = window.__pathlab;
          const tasks = [];
          const observer = new PerformanceObserver((list) => {
            for (const e of list.getEntries()) tasks.push(e.duration);
          });
          observer.observe({ type: 'longtask' });
          const count = points.length;
          h.frameOptions.flush = true;
          const t0 = performance.now();
          const doc = { points, settings: { ...h.store.doc.settings, grain: 16 } };
          h.store.commit(doc);
          // Scale 1, the middle point (the one dragged) in the middle of the canvas.
          const mid = points[count / 2];
          h.state.view = { scale: 1, offsetX: 400 - mid.x, offsetY: 300 - mid.y };
          const firstFrame = () =>
            requestAnimationFrame(() => {
              requestAnimationFrame(() => {
                const ms = performance.now() - t0;
                setTimeout(() => {
                  observer.disconnect();
                  resolve({ firstFrame: ms, longest: Math.max(0, ...tasks), samples: h.model.samples.length / 2 });
                }, 100);
              });
            });
          // A large document is computed in steps and becomes current when done (src/path/pathStore.ts).
          if (h.store.doc === doc) firstFrame();
          else {
            const stop = h.store.subscribe(() => {
              stop();
              firstFrame();
            });
          }
        }),
      serpentine(n, LARGE_SPACING),
    );
    // JS heap with the document loaded, after a full garbage collection (CDP).
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('HeapProfiler.collectGarbage');
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    await cdp.detach();
    // The typed arrays behind the geometry live outside the JS heap: their bytes, apart.
    const buffersMB = await page.evaluate(() => {
      const m = window.__pathlab.model;
      const arrays = [m.samples, m.markers, m.spline.coefficients, m.arc.lengths, m.arc.cumulative, m.arc.segmentData];
      return arrays.reduce((sum, a) => sum + (a ? a.buffer.byteLength : 0), 0) / 2 ** 20;
    });
    const drag = await dragPhase();
    const playing = await playPhase();
    if ((await pause.count()) > 0) await pause.click();
    const redraws = await rebuildPhase(true);
    // Undo back to it: a two-point document committed over it, then undone (as the Undo button does), timed from
    // the undo to the end of the frame after the document is current again, with the longest task meanwhile.
    const undone = await page.evaluate(
      () =>
        new Promise((resolve) => {
          const h = window.__pathlab;
          const big = h.store.doc;
          h.store.commit({
            ...big,
            points: [
              { x: 20, y: 20 },
              { x: 300, y: 120 },
            ],
          });
          const tasks = [];
          const observer = new PerformanceObserver((list) => {
            for (const e of list.getEntries()) tasks.push(e.duration);
          });
          observer.observe({ type: 'longtask' });
          // In a task of its own: a long task is reported only when it starts after the observer does.
          setTimeout(() => {
            const t0 = performance.now();
            h.store.undo();
            const landed = () =>
              requestAnimationFrame(() =>
                requestAnimationFrame(() => {
                  const ms = performance.now() - t0;
                  setTimeout(() => {
                    observer.disconnect();
                    resolve({ ms, longest: Math.max(0, ...tasks) });
                  }, 100);
                }),
              );
            if (h.store.doc === big) landed();
            else {
              const stop = h.store.subscribe(() => {
                stop();
                landed();
              });
            }
          }, 0);
        }),
    );
    // Framed whole, as an import frames it ("Fit"): every point, sample and marker on the canvas at once.
    await page.getByRole('button', { name: 'Fit', exact: true }).click();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const fitScale = await page.evaluate(() => window.__pathlab.state.view.scale);
    const fitDrag = await dragPhase();
    const fitPlaying = await playPhase();
    if ((await pause.count()) > 0) await pause.click();
    const fitRedraws = await rebuildPhase(true);
    const fitted = { scale: fitScale, drag: fitDrag, playing: fitPlaying, redraws: fitRedraws };
    return { n, loaded, heapMB: usedSize / 2 ** 20, buffersMB, drag, playing, redraws, undone, fitted };
  }
  const large = [];
  for (const n of LARGE) large.push(await largePhase(n));

  console.log(
    `Pathlab browser benchmark: ${POINTS} points, grain ${GRAIN} (${target.samples} samples), Chromium headless, software rendering`,
  );
  console.log(
    `drag: ${drag.moves} pointer moves in ${PHASE_MS} ms (flushed: ${dragFlushed.moves}); last recompute: ${drag.partial}; ` +
      `static layer rebuilt ${drag.rebuiltDuringDrag} and ${dragFlushed.rebuiltDuringDrag} times during the drags`,
  );
  console.log(
    `drag start (${WARMUP_MOVES} warm-up moves, not in the figures): slowest frame ${fmt(drag.warmMax)} ms (flushed: ${fmt(dragFlushed.warmMax)} ms)`,
  );
  console.log(line('drag  frame work (rAF)', stats(drag.frames)));
  console.log(line('drag  input work (move)', stats(drag.input)));
  console.log(line('play  frame work (rAF)', stats(playing.frames)));
  console.log('with each frame rasterised before its time is taken (1-pixel read-back, an upper bound):');
  console.log(line('drag  frame work, flushed', stats(dragFlushed.frames)));
  console.log(line('play  frame work, flushed', stats(playingFlushed.frames)));
  console.log('with the math view open ("Show math"):');
  console.log(line('play  frame work, math', stats(playingMath.frames)));
  console.log(line('play  frame work, math, flushed', stats(playingMathFlushed.frames)));
  console.log(
    `static layer full redraw (settings change, undo, load; sprite paused, ${REBUILDS} times after ${WARMUP_REBUILDS} ` +
      `warm-up redraws, whose slowest took ${fmt(rebuild.warmMax)} ms, flushed ${fmt(rebuildFlushed.warmMax)} ms):`,
  );
  console.log(line('redraw frame work', stats(rebuild)));
  console.log(line('redraw frame work, flushed', stats(rebuildFlushed)));
  for (const [name, r] of [
    ['tension', tensionSlider],
    ['grain', grainSlider],
  ]) {
    console.log(`${name} slider moved every frame for ${PHASE_MS} ms (sprite paused, frames flushed):`);
    console.log(line(`${name}  input + frame`, stats(r.both)));
    console.log(line(`${name}  input (recompute)`, stats(r.input)));
    console.log(line(`${name}  frame work`, stats(r.frames)));
  }
  for (const r of large) {
    console.log(
      `${r.n} points, grain 16 (${r.loaded.samples} samples), frames flushed: load to first frame ${fmt(r.loaded.firstFrame)} ms, ` +
        `longest task ${fmt(r.loaded.longest)} ms, JS heap ${fmt(r.heapMB)} MB + geometry buffers ${fmt(r.buffersMB)} MB; drag: ${r.drag.moves} moves`,
    );
    console.log(line(`${r.n}: drag frame work`, stats(r.drag.frames)));
    console.log(line(`${r.n}: drag input work`, stats(r.drag.input)));
    console.log(line(`${r.n}: play frame work`, stats(r.playing.frames)));
    console.log(line(`${r.n}: redraw frame work`, stats(r.redraws)));
    console.log(
      `${r.n}: undo back to it (from a two-point document): ${fmt(r.undone.ms)} ms to its frame, longest task ${fmt(r.undone.longest)} ms`,
    );
    console.log(
      `${r.n} framed whole ("Fit", scale ${r.fitted.scale.toFixed(3)}): drag: ${r.fitted.drag.moves} moves, static ` +
        `layer rebuilt ${r.fitted.drag.rebuiltDuringDrag} times during it, slowest warm-up frame ${fmt(r.fitted.drag.warmMax)} ms`,
    );
    console.log(line(`${r.n} whole: drag frame work`, stats(r.fitted.drag.frames)));
    console.log(line(`${r.n} whole: play frame work`, stats(r.fitted.playing.frames)));
    console.log(line(`${r.n} whole: redraw frame work`, stats(r.fitted.redraws)));
  }
  if (!hasPlay) console.log('play: no Play button found');
  if (wasPlaying) console.log('the app starts playing: the sprite also ran during the drag phases');
  console.log('targets while dragging: median ≤ 8 ms, p95 ≤ 16 ms (frame work)');
  if (errors.length) console.log(`page errors: ${errors.join('; ')}`);
} finally {
  await browser?.close();
  await app?.close();
}
