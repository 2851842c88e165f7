// Wiring: builds the pieces and owns the one animation loop. The only file that queries the DOM.
import './style.css';
import { createStore, EMPTY_DOCUMENT, type Change, type PathDocument } from './document';
import { createEditorState, createPathModel, guardStore, setupEditor } from './editor';
import { allVisible, fitView, type View } from './view';
import {
  createStaticLayer,
  drawCar,
  drawPath,
  drawPlotsMarker,
  drawPlotsStatic,
  drawSelection,
  drawWalker,
  exportSvg,
  plotRanges,
  setWorldTransform,
  type LiveRegion,
  type PathLayers,
  type PathPicture,
} from './render';
import { parameterize, reparameterize } from './spline';
import { setupPanel } from './ui/panel';
import { setupPlayback } from './ui/playback';
import { setupPlots } from './ui/plots';
import { setupPersistence } from './ui/persistence';
import type { Panel } from './ui/panelTypes';
import type {} from './editor/testHook';

// ---------------------------------------------------------------------------------------------------------
// DOM
const canvas = document.querySelector<HTMLCanvasElement>('#editor');
if (!canvas) throw new Error('Pathlab: the #editor canvas is missing from index.html');
const ctx = canvas.getContext('2d');
if (!ctx) throw new Error('Pathlab: this browser gives no 2D canvas context');
const panelRoot = document.querySelector<HTMLElement>('#panel');
if (!panelRoot) throw new Error('Pathlab: the #panel element is missing from index.html');

// ---------------------------------------------------------------------------------------------------------
// Document, derived geometry, editor state
const model = createPathModel({ parameterize, reparameterize });
const state = createEditorState();
const baseStore = createStore(EMPTY_DOCUMENT);
let panel: Panel | undefined;
/** The region the frame draws over the static layer (see onDocument), and the static layer's version. */
let live: LiveRegion | null = null;
let backgroundVersion = 0;

function showError(error: unknown): void {
  const text = error instanceof Error ? error.message : String(error);
  if (panel) panel.showMessage(text, 'error');
  else console.warn(`Pathlab: ${text}`);
}

/** Every commit (editor, panel, persistence) goes through this guard: a document the math rejects is not committed. */
const store = guardStore(
  baseStore,
  (next, change) => {
    model.update(next, change);
  },
  showError,
);

function pushReadouts(): void {
  panel?.setReadouts({
    pathLength: model.arc.length,
    samples: model.samples.length / 2,
    interpolationMs: model.timings.interpolationMs,
    parameterisationMs: model.timings.parameterisationMs,
  });
}

function onDocument(doc: PathDocument, change: Change): void {
  try {
    model.update(doc, change); // a no-op when the guard already computed this document
  } catch (error) {
    showError(error);
  }
  if (state.selected !== null && state.selected >= doc.points.length) state.selected = null;
  // One point moving (a drag, a nudge): the static layer keeps everything else and the frame redraws the
  // few segments around it. Any other change rebuilds the static layer.
  if (change.kind === 'point') {
    if (live === null || live.index !== change.index) {
      const range = model.affected(change.index);
      live = { index: change.index, first: range.first, last: range.last };
      backgroundVersion++;
    }
  } else {
    live = null;
    backgroundVersion++;
  }
  pushReadouts();
  requestRender();
}
baseStore.subscribe(onDocument);

// ---------------------------------------------------------------------------------------------------------
// Panel and editor
const editor = setupEditor(canvas, {
  store,
  model,
  state,
  keyTarget: window,
  size: () => size,
  requestRender,
  onError: showError,
});
panel = setupPanel(panelRoot, store, {
  togglePlay: () => {
    playback.togglePlay();
  },
  restart: () => {
    playback.restart();
  },
  fit: () => {
    editor.fit();
  },
});

// Playback (issue 5, src/ui/playback.ts): the clock, the sprite, its telemetry and the motion plots.
// The ui pieces get their drawings from here: ui and render are peers.
const plots = setupPlots(panelRoot, { drawPlotsStatic, drawPlotsMarker, plotRanges });
const playback = setupPlayback({
  store,
  model,
  panel: () => panel,
  plots,
  sprites: { drawCar, drawWalker },
  requestRender,
  win: window,
});
panel.setPlaying(playback.playing);

// ---------------------------------------------------------------------------------------------------------
// Canvas size: HiDPI and resizes. The view is kept, so points stay where they are on screen; only when a
// resize would push points that were visible out of the canvas is the path framed again.
let size = { width: 1, height: 1 };
let dpr = 1;
function resize(): void {
  const rect = canvas!.getBoundingClientRect();
  const next = { width: Math.max(1, rect.width), height: Math.max(1, rect.height) };
  const nextDpr = window.devicePixelRatio || 1;
  const points = store.doc.points;
  const wasVisible = allVisible(state.view, points, size.width, size.height);
  const visibleNow = allVisible(state.view, points, next.width, next.height);
  size = next;
  dpr = nextDpr;
  canvas!.width = Math.max(1, Math.round(size.width * dpr));
  canvas!.height = Math.max(1, Math.round(size.height * dpr));
  if (wasVisible && !visibleNow) state.view = fitView(points, size.width, size.height);
  requestRender();
}

// ---------------------------------------------------------------------------------------------------------
// The one requestAnimationFrame loop. The static layer (grid, polygon, curve, markers, points) is cached and
// redrawn only when the path, a setting, the view or the size changed; each frame blits it and draws the
// dynamic things on top: the selection and the sprite.
const staticLayer = createStaticLayer();
const LIVE_UNDER: PathLayers = { lines: true, markers: true, points: false };
const LIVE_POINTS: PathLayers = { lines: false, markers: false, points: true };

/** Draws the moving sprite each frame (issue 5 sets it); the context carries the world transform. */
const drawSprite: ((ctx: CanvasRenderingContext2D, view: View, now: number) => void) | null = playback.draw;
/** Whether the loop must keep running without new input (true while the sprite plays). */
const animating = (): boolean => playback.animating && drawSprite !== null;

/**
 * Work per frame, ms (rAF callback start to end of drawing), oldest first: at least the last FRAME_LOG
 * frames (all of them before that), at most 2 × FRAME_LOG. Trimmed by half at a time, so the trim's copy
 * happens once per FRAME_LOG frames rather than every frame.
 */
const frameTimes: number[] = [];
/**
 * flush: end each frame with a 1-pixel read-back, which makes the browser rasterise the frame's drawing
 * before the time is taken (canvas drawing is otherwise deferred to the compositor). Benchmarks only.
 */
const frameOptions = { flush: false };
const FRAME_LOG = 5000;
let frameRequested = false;

function requestRender(): void {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(frame);
}

function frame(now: number): void {
  frameRequested = false;
  const start = performance.now();
  if ((window.devicePixelRatio || 1) !== dpr) resize();
  const doc = store.doc;
  const s = doc.settings;
  const picture: PathPicture = {
    points: doc.points,
    closed: s.closed && doc.points.length >= 3,
    samples: model.samples,
    grain: s.grain,
    markers: model.markers,
    density: s.density,
    markersAlongPath: model.markersAlongPath,
    showPolygon: s.showPolygon,
    showCurve: s.showCurve,
    showMarkers: s.showMarkers,
  };
  staticLayer.update({
    version: backgroundVersion,
    picture,
    view: state.view,
    width: size.width,
    height: size.height,
    dpr,
    hint: 'Click to add points',
    live,
  });
  staticLayer.blit(ctx!);
  setWorldTransform(ctx!, state.view, dpr);
  if (live) {
    // Split layer (markers along the whole path, which all move): live lines, all markers, then the points
    // layer and the live points over them.
    drawPath(ctx!, picture, state.view.scale, dpr, { kind: 'only', live }, staticLayer.split ? LIVE_UNDER : undefined);
    if (staticLayer.split) {
      staticLayer.blitPoints(ctx!);
      setWorldTransform(ctx!, state.view, dpr);
      drawPath(ctx!, picture, state.view.scale, dpr, { kind: 'only', live }, LIVE_POINTS);
    }
  }
  const selected = state.selected === null ? undefined : doc.points[state.selected];
  if (selected) drawSelection(ctx!, selected, state.view.scale);
  if (drawSprite) drawSprite(ctx!, state.view, now);
  if (frameOptions.flush) ctx!.getImageData(0, 0, 1, 1);
  frameTimes.push(performance.now() - start);
  if (frameTimes.length >= 2 * FRAME_LOG) frameTimes.splice(0, frameTimes.length - FRAME_LOG);
  if (animating()) requestRender();
}

// ---------------------------------------------------------------------------------------------------------
// Start: size the canvas, then show the document.
new ResizeObserver(resize).observe(canvas);
window.addEventListener('resize', resize);
/** A devicePixelRatio change (browser zoom, another screen) leaves the CSS size alone: watch it apart. */
function watchPixelRatio(): void {
  const query = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
  query.addEventListener(
    'change',
    () => {
      resize();
      watchPixelRatio();
    },
    { once: true },
  );
}
watchPixelRatio();
resize();

// Persistence (issue 6): restores the autosaved document (or opens a share link), then autosaves.
setupPersistence({
  root: panelRoot,
  store,
  canvas,
  panel,
  exportSvg: (doc) => exportSvg(doc),
  onLoad: () => {
    editor.fit();
  },
});
onDocument(store.doc, { kind: 'all' });

// ---------------------------------------------------------------------------------------------------------
// Test and benchmark hook (tests/e2e, scripts/bench-browser.mjs): read the document and the view, load a
// document, and read the per-frame work times. Not an API for users.
window.__pathlab = {
  store,
  model,
  state,
  frameTimes,
  frameOptions,
  staticRebuilds: () => staticLayer.rebuilds,
  playback,
};
