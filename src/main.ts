// Wiring: builds the pieces and owns the one animation loop. The only file that queries the DOM.
import './style.css';
import { createStore, EMPTY_DOCUMENT, type Change, type PathDocument } from './document';
import { createEditorState, setupEditor } from './editor';
import {
  createAnimationState,
  isAnimating,
  restartAnimation,
  setHidden,
  setPlaying,
  stepAnimation,
  type StepInput,
} from './motion';
import { createPathModel, createPathStore } from './path';
import {
  createStaticLayer,
  drawPath,
  drawPlotsMarker,
  drawPlotsStatic,
  drawSelection,
  drawSprite,
  pathPicture,
  plotRanges,
  setWorldTransform,
  type LiveRegion,
  type PathLayers,
  type PathPicture,
  type StaticScene,
} from './render';
import { parameterize, reparameterize } from './spline';
import { TEST_BUILD, endFrame, installTestHook } from './testHook';
import { createAnimationView } from './ui/animationView';
import { setupPanel } from './ui/panel';
import { setupPersistence } from './ui/persistence';
import { setupPlots } from './ui/plots';
import { allVisible, fitView } from './view';

// ---------------------------------------------------------------------------------------------------------
// DOM
const canvas = document.querySelector<HTMLCanvasElement>('#editor');
if (!canvas) throw new Error('Pathlab: the #editor canvas is missing from index.html');
const ctx = canvas.getContext('2d');
if (!ctx) throw new Error('Pathlab: this browser gives no 2D canvas context');
const panelRoot = document.querySelector<HTMLElement>('#panel');
if (!panelRoot) throw new Error('Pathlab: the #panel element is missing from index.html');

// ---------------------------------------------------------------------------------------------------------
// Document and the derived path: every commit, undo and redo recomputes the path in the path store, first.
const model = createPathModel({ parameterize, reparameterize });
const state = createEditorState();
const baseStore = createStore(EMPTY_DOCUMENT);
const store = createPathStore(baseStore, model, showError);

/** Where errors are shown: the console until the panel exists, then the panel's alert. */
let showMessage = (text: string): void => {
  console.warn(`Pathlab: ${text}`);
};
function showError(error: unknown): void {
  showMessage(error instanceof Error ? error.message : String(error));
}

/** What the static layer shows; rebuilt when the document changes, read by every frame. */
let picture: PathPicture = pathPicture(store.doc, model);
/** The region the frame draws over the static layer (see onDocument), and the static layer's version. */
let live: LiveRegion | null = null;
/** The part of the picture the frame draws over the static layer: the live region (see onDocument). */
let livePart: { readonly kind: 'only'; readonly live: LiveRegion } | null = null;
let backgroundVersion = 0;

function onDocument(doc: PathDocument, change: Change): void {
  if (state.selected !== null && state.selected >= doc.points.length) state.selected = null;
  picture = pathPicture(doc, model);
  // One point moving (a drag, a nudge): the static layer keeps everything else and the frame redraws the
  // few segments around it. Any other change rebuilds the static layer.
  if (change.kind === 'point') {
    if (live?.index !== change.index) {
      const range = model.affected(change.index);
      live = { index: change.index, first: range.first, last: range.last };
      livePart = { kind: 'only', live };
      backgroundVersion++;
    }
  } else {
    live = null;
    livePart = null;
    backgroundVersion++;
  }
  panel.setReadouts({
    pathLength: model.arc.length,
    samples: model.samples.length / 2,
    interpolationMs: model.timings.interpolationMs,
    parameterisationMs: model.timings.parameterisationMs,
  });
  requestRender();
}

// ---------------------------------------------------------------------------------------------------------
// The animation: one state, stepped once per frame; the commands below change it between frames.
const animation = createAnimationState();
// A page can load hidden (a background tab): the clock stands still until it is shown.
setHidden(animation, document.hidden);
const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
const stepInput: { -readonly [K in keyof StepInput]: StepInput[K] } = {
  now: 0,
  settings: store.doc.settings,
  path: model,
  reducedMotion,
};
document.addEventListener('visibilitychange', () => {
  setHidden(animation, document.hidden);
  if (!document.hidden) requestRender();
});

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
const panel = setupPanel(panelRoot, store, {
  togglePlay: () => {
    setPlaying(animation, !animation.clock.playing);
    panel.setPlaying(animation.clock.playing);
    requestRender();
  },
  restart: () => {
    restartAnimation(animation);
    requestRender();
  },
  fit: () => {
    editor.fit();
  },
});
showMessage = (text) => {
  panel.showMessage(text, 'error');
};
baseStore.subscribe(onDocument);
// The ui pieces get their drawings from here: ui and render are peers.
const plots = setupPlots(panelRoot, { drawPlotsStatic, drawPlotsMarker, plotRanges });
const animationView = createAnimationView(panel, plots);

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
// The one requestAnimationFrame loop: step the animation, then draw. The static layer (grid, polygon,
// curve, markers, points) is cached and redrawn only when the path, a setting, the view or the size
// changed; each frame blits it and draws the dynamic things on top: the live region, the selection and the
// sprite.
const staticLayer = createStaticLayer();
const LIVE_UNDER: PathLayers = { lines: true, markers: true, points: false };
const LIVE_POINTS: PathLayers = { lines: false, markers: false, points: true };
/** The static layer's scene, one record rewritten each frame. */
const scene: { -readonly [K in keyof StaticScene]: StaticScene[K] } = {
  version: 0,
  picture,
  view: state.view,
  width: 1,
  height: 1,
  dpr: 1,
  hint: 'Click to add points',
  live: null,
};

let frameRequested = false;

function requestRender(): void {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(frame);
}

function frame(now: number): void {
  frameRequested = false;
  const start = TEST_BUILD ? performance.now() : 0;
  if ((window.devicePixelRatio || 1) !== dpr) resize();
  const doc = store.doc;
  const s = doc.settings;

  // Update: one pure step of the animation state.
  stepInput.now = now;
  stepInput.settings = s;
  stepAnimation(animation, stepInput);

  // Draw: everything below only reads.
  scene.version = backgroundVersion;
  scene.picture = picture;
  scene.view = state.view;
  scene.width = size.width;
  scene.height = size.height;
  scene.dpr = dpr;
  scene.live = live;
  staticLayer.update(scene);
  staticLayer.blit(ctx!);
  setWorldTransform(ctx!, state.view, dpr);
  if (livePart) {
    // Split layer (markers along the whole path, which all move): live lines, all markers, then the points
    // layer and the live points over them.
    drawPath(ctx!, picture, state.view.scale, dpr, livePart, staticLayer.split ? LIVE_UNDER : undefined);
    if (staticLayer.split) {
      staticLayer.blitPoints(ctx!);
      setWorldTransform(ctx!, state.view, dpr);
      drawPath(ctx!, picture, state.view.scale, dpr, livePart, LIVE_POINTS);
    }
  }
  const selected = state.selected === null ? undefined : doc.points[state.selected];
  if (selected) drawSelection(ctx!, selected, state.view.scale);
  if (animation.visible) drawSprite(ctx!, s.sprite, animation.pose, state.view.scale);
  animationView.show(animation, model, s);
  if (TEST_BUILD) endFrame(ctx!, start);
  if (isAnimating(animation)) requestRender();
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

// Persistence: restores the autosaved document (or opens a share link), then autosaves.
setupPersistence({
  root: panelRoot,
  store,
  canvas,
  panel,
  // Loaded on first use: the initial bundle stays small.
  exportSvg: async (doc) => (await import('./render/exportSvg')).exportSvg(doc),
  onLoad: () => {
    editor.fit();
  },
});
onDocument(store.doc, { kind: 'all' });

if (TEST_BUILD) {
  installTestHook({
    store,
    model,
    state,
    animation,
    staticRebuilds: () => staticLayer.rebuilds,
  });
}
