// Wiring: builds the pieces and owns the one animation loop. The only file that queries the DOM.
import './style.css';
import { createStore, EMPTY_DOCUMENT, type Change, type PathDocument } from './document';
import { AUTOSAVE_KEY } from './document/savedText';
import { createEditorState, setupEditor } from './editor';
import type { Later } from './afterFirstFrame';
import type { StepInput } from './motion';
import { createPathModel, createPathStore, type PathMath } from './path';
import { inFirstStage } from './path/firstStage';
import type { ModelParts } from './path/modelParts';
import {
  createStaticLayer,
  LIVE_POINTS,
  LIVE_UNDER,
  DOT_BUDGET,
  RASTER_SAMPLES,
  drawPath,
  drawKeyboardCursor,
  drawSelection,
  loadSprite,
  pathLayers,
  pathPicture,
  setWorldTransform,
  spriteReady,
  type LiveRegion,
  type PathPicture,
  type StaticScene,
  useSnappedDots,
} from './render';
import { drawLoading } from './render/drawLoading';
import { markerViewport } from './render/markerViewport';
import { markerNear } from './render/drawMarkers';
import { TEST_BUILD, endFrame, installTestHook } from './testHook';
import { LECTURE_PLOT_SCALE, LECTURE_SCALE, setupLectureMode } from './ui/lectureMode';
import { setupExamples } from './ui/examples';
import { loadFailure } from './ui/onFirstUse';
import { setupPanel } from './ui/panel';
import type { Restored } from './document/restoreSaved';
import { localStorageOf, openDocument, restoreAutosave } from './ui/restoreAutosave';
import { startPwa } from './pwaStart';
import { whenIdleAfterLoad } from './whenIdleAfterLoad';
import { allVisible, fitView, type View } from './view';

/** The first stage's math, fetched while a save is read (it most likely holds a path with a curve). */
let mathEarly: Promise<PathMath | null> | null = null;
// The autosaved document is read before anything is built, so that the first frame shows it; its reader
// (the validator) is a chunk fetched only when something is saved. (An async start, not a top-level await:
// Rolldown turns its chunk optimisations off for a module graph with top-level await.)
// A restored path with a curve gets the path model's first-stage math first (src/path/pathMath.ts, fetched
// alongside the reader; an empty page starts without it, and gets every kind's math with the model's parts
// after the first frame), so that its first frame shows the curve. One of more than DOT_BUDGET points gets
// its control points' stamping and the model's parts too (otherwise in the chunk loaded after the first
// frame), so that it is opened in steps and its first frame costs what later ones do; so does one of a curve
// kind or arc-length method the first stage leaves out (src/path/firstStage.ts). One whose curve may have more
// than RASTER_SAMPLES samples gets the stamping's chunk, which holds the curve's software stroke, before its
// first frame too.
void restoreAutosave(localStorageOf, () => {
  mathEarly = import('./path/pathMath').then(
    (m) => m.FIRST_STAGE_MATH,
    () => null,
  );
}).then(async (restored) => {
  let pathMath: PathMath | null = null;
  let modelParts: ModelParts | null = null;
  const doc = restored.kind === 'restored' ? restored.doc : null;
  const large = doc !== null && doc.points.length > DOT_BUDGET;
  const stroked = doc !== null && doc.points.length * doc.settings.grain > RASTER_SAMPLES;
  const firstStage = doc !== null && inFirstStage(doc.settings);
  // Failing, a path is opened with its points only (of any kind or method), and its curve follows with the
  // model's parts (startLater, or loadModelParts when that chunk fails); a large path is then opened in one
  // task and its first frames stamp every point one by one: the same picture, slower.
  await Promise.all([
    firstStage &&
      doc.points.length > 1 &&
      mathEarly?.then((m) => {
        pathMath = m;
      }),
    (large || stroked) &&
      import('./render/snappedDots').then(
        (m) => {
          useSnappedDots(m.drawSnappedDots, m.prepareSnappedDots, m.NEAR_RECT);
        },
        () => undefined,
      ),
    (large || (doc !== null && !firstStage)) &&
      import('./path/modelParts').then(
        (m) => {
          modelParts = m.MODEL_PARTS;
        },
        () => undefined,
      ),
  ]);
  start(restored, pathMath, modelParts);
});

/**
 * Builds the app around the autosaved document `restored` and starts the animation loop; `pathMath` and
 * `modelParts`: the path model's first-stage math and its parts when they are loaded already.
 */
function start(restored: Restored, pathMath: PathMath | null, modelParts: ModelParts | null): void {
  // ---------------------------------------------------------------------------------------------------------
  // DOM
  const canvas = document.querySelector<HTMLCanvasElement>('#editor');
  if (!canvas) throw new Error('Pathlab: the #editor canvas is missing from index.html');
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Pathlab: this browser gives no 2D canvas context');
  const panelRoot = document.querySelector<HTMLElement>('#panel');
  if (!panelRoot) throw new Error('Pathlab: the #panel element is missing from index.html');
  const editorStatus = document.querySelector<HTMLElement>('#editor-status');

  // ---------------------------------------------------------------------------------------------------------
  // Document and the derived path: every commit, undo and redo recomputes the path in the path store, first.
  const model = createPathModel(pathMath, modelParts);
  const state = createEditorState();
  const baseStore = createStore(EMPTY_DOCUMENT);
  /** What the canvas says while a large document's geometry is computed in steps (see createPathStore). */
  let loading: string | null = null;
  let prepareLarge = false;
  const store = createPathStore(baseStore, model, showError, {
    onPending: (doc) => {
      loading = doc ? `Loading ${doc.points.length.toLocaleString('en-US')} points…` : null;
      // The next frame makes the buffers the large document's first frame draws with (StaticLayer.prepare).
      if (doc) prepareLarge = true;
      canvas.setAttribute('aria-busy', String(doc !== null));
      if (editorStatus) editorStatus.textContent = loading ?? '';
      requestRender();
    },
    onMarkersCurrent: () => {
      // The path store has brought the markers a drag or a lone move deferred up to date. A static layer that
      // drew them itself (no live region: an undo, compare curves) drew only those current then: once more.
      if (live === null && picture.markerRuns) backgroundVersion++;
      picture = pathPicture(store.doc, model);
      requestRender();
      endLiveRegion();
    },
  });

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

  /**
   * Markers along the path beyond this many make a live region costly (the frame redraws all of them): once
   * the drag is over they go back into the static layer, redrawn once.
   */
  const LIVE_MARKER_BUDGET = 5000;
  /**
   * Markers along the path beyond this many make the first move of a drag heavy: its task would compute the
   * markers on the canvas, rebuild the static layer without the moving region and draw every marker (framed
   * whole, 181 ms on 100,000 points at grain 16, 400,000 markers; 245 ms on the heaviest document, 6.4 million;
   * `node scripts/bench-heaviest.mjs 100000 16 4`). A press on a point of such a path draws the
   * point's region live from the press on, the static layer rebuilt without it in the press's own task.
   */
  const GRAB_MARKERS = 100_000;
  /** The region point `index` moves, drawn live over a static layer that leaves it out (see onDocument). */
  function startLiveRegion(index: number): void {
    const range = model.affected(index);
    live = { index, first: range.first, last: range.last };
    livePart = { kind: 'only', live };
  }
  function endLiveRegion(): void {
    if (live === null || !picture.markersAlongPath || picture.markers.length / 2 <= LIVE_MARKER_BUDGET) return;
    // The layer's version stays: the region's end is all that changed, which the layer draws back in alone.
    live = null;
    livePart = null;
    requestRender();
  }

  function onDocument(doc: PathDocument, change: Change): void {
    if (state.selected !== null && state.selected >= doc.points.length) state.selected = null;
    picture = pathPicture(doc, model);
    // One point moving (a drag, a nudge): the static layer keeps everything else and the frame redraws the
    // few segments around it. Any other change rebuilds the static layer, and so does every change while
    // compare curves (which one point changes along their whole length) are drawn in it, and a point moved
    // before the model has its parts for it (a full recompute, no affected segments known).
    if (change.kind === 'point' && model.lastUpdate === 'partial' && !later?.compare.underlay) {
      if (live?.index !== change.index) startLiveRegion(change.index);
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
    panel.setPlayable(drivable());
    // Points without their curve (the model has no math yet): the math is fetched now rather than when the
    // page is idle, and again on each change after it could not be (but not on each move of a drag).
    if (!model.derived && doc.points.length > 1) {
      if (!laterFailed) startLaterNow?.();
      else if (change.kind !== 'point') void loadModelParts();
    }
    if (drivable() && !spriteReady(doc.settings.sprite)) {
      // Each sprite's drawing is a chunk of its own, loaded when a path first needs it (an empty page draws
      // no sprite): drawn from the frame after it has loaded. A sprite not shown yet (before the first Play)
      // needs no frame: an idle page stays still.
      const kind = doc.settings.sprite;
      const drawn = (): void => {
        if (later && (later.animation.visible || later.compare.animation.visible)) requestRender();
      };
      loadSprite(kind).then(drawn, (error: unknown) => {
        showMessage(loadFailure(`The ${kind} sprite`, error));
      });
    }
    requestRender();
  }

  // ---------------------------------------------------------------------------------------------------------
  // The animation: one state (made once the first frame is drawn, in startLater), stepped once per frame;
  // the commands below change it between frames.
  /** The parts built after the first frame; null until then (and for good when their chunk fails to load). */
  let later: Later | null = null;
  /** Resolves once `later` is built, or to null when its chunk could not be loaded; null before the first frame. */
  let laterReady: Promise<Later | null> | null = null;
  let laterFailed = false;
  /** Starts loading `later` before the page is idle (set with laterReady, null once the load has started). */
  let startLaterNow: (() => void) | null = null;
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
  const stepInput: { -readonly [K in keyof StepInput]: StepInput[K] } = {
    now: 0,
    settings: store.doc.settings,
    path: model,
    reducedMotion,
  };
  document.addEventListener('visibilitychange', () => {
    if (later) later.parts.setHidden(later.animation, document.hidden);
    if (!document.hidden) requestRender();
  });

  // ---------------------------------------------------------------------------------------------------------
  // Panel and editor
  const editor = setupEditor(canvas, {
    store,
    model,
    state,
    keyTarget: window,
    size: () => {
      measureOnce();
      return size;
    },
    pixelScale: () => pixelScale,
    requestRender,
    onError: showError,
    announce: (text) => {
      if (editorStatus && editorStatus.textContent !== text) editorStatus.textContent = text;
    },
    togglePlay: () => {
      togglePlay();
    },
    showHelp: () => {
      panel.openHelp();
    },
    onGrab: (index) => {
      const { markersAlongPath, markers } = picture;
      if (live !== null || !markersAlongPath || markers.length / 2 <= GRAB_MARKERS) return;
      startLiveRegion(index);
      // Now, in the press's task: the first move's frame may come before any other.
      updateStaticLayer();
      // From the press on, the frame draws only the markers a move of the point keeps current: not those the
      // points layer hides, which the layer just drawn says (its hidden test, given to the model above).
      if (model.deferFor(index)) picture = pathPicture(store.doc, model);
      requestRender();
    },
  });
  /**
   * The view the path was last framed in (Fit, a document opened, lecture mode) and the document it framed:
   * a path framed before its curve was there (points only, see useModelParts) is framed again once it is,
   * unless the view or the document changed since.
   */
  let framed: { readonly view: View; readonly doc: PathDocument } | null = null;
  function fit(): void {
    editor.fit();
    framed = { view: state.view, doc: store.doc };
  }
  /**
   * Play or pause; Play does nothing without a path to drive on (the panel's button is disabled then). A press
   * before the playback has loaded (the first moments after the first frame) takes effect once it has.
   */
  function togglePlay(): void {
    if (!later) {
      void laterReady?.then((ready) => {
        if (ready) togglePlay();
      });
      return;
    }
    const { animation, parts } = later;
    const playing = animation.clock.playing;
    if (!playing && !drivable()) return;
    parts.setPlaying(animation, !playing);
    panel.setPlaying(animation.clock.playing);
    requestRender();
  }
  function drivable(): boolean {
    return model.spline.segmentCount > 0 && model.arc.length > 0;
  }
  const panel = setupPanel(panelRoot, store, {
    togglePlay,
    restart: () => {
      // Before the playback has loaded, the sprite is at the start already.
      if (!later) return;
      later.parts.restartAnimation(later.animation);
      requestRender();
    },
    fit: () => {
      fit();
    },
    selectedPoint: () => state.selected,
    selectPoint: (index) => {
      if (state.selected === index) return;
      state.selected = index;
      requestRender();
    },
    // A curve kind or arc-length method chosen before its code has loaded (the first moments after the first
    // frame, or for good when the chunk after it could not be fetched) is committed once it has.
    settingsReady: (patch) => {
      if (model.hasParts || inFirstStage(patch)) return null;
      return (laterReady ?? Promise.resolve(null)).then((ready) => ready !== null || loadModelParts());
    },
  });
  let partsAlone: Promise<boolean> | null = null;
  /**
   * The model's parts on their own, when the chunk after the first frame could not be loaded: resolves to
   * whether they are installed (failing, the alert says so and the next call tries again).
   */
  function loadModelParts(): Promise<boolean> {
    partsAlone ??= import('./path/modelParts').then(
      (m) => {
        useModelParts(m.MODEL_PARTS);
        return true;
      },
      (error: unknown) => {
        partsAlone = null;
        panel.showMessage(loadFailure('The curve kinds and arc-length methods', error), 'error');
        return false;
      },
    );
    return partsAlone;
  }
  /**
   * Installs the model's parts; a path the model held the points of only (opened or drawn before any of its
   * math had loaded) is then derived and drawn with its curve.
   */
  function useModelParts(parts: ModelParts): void {
    try {
      if (!model.useParts(parts)) return;
      // Framed by its points alone, a curve that bulges out of them would leave the canvas.
      if (framed?.view === state.view && framed.doc === store.doc) fit();
      onDocument(store.doc, { kind: 'all' });
    } catch (error) {
      showError(error);
    }
  }
  showMessage = (text) => {
    panel.showMessage(text, 'error');
  };
  baseStore.subscribe(onDocument);

  // ---------------------------------------------------------------------------------------------------------
  // Canvas size: HiDPI and resizes. The view is kept, so points stay where they are on screen; only when a
  // resize would push points that were visible out of the canvas is the path framed again.
  // `size` is in drawing px: CSS px divided by pixelScale (2 in lecture mode, where everything draws twice as
  // large); `dpr` is device px per drawing px.
  let size = { width: 1, height: 1 };
  let dpr = 1;
  let pixelScale = 1;
  /** Whether the canvas has been measured yet (see the start, below). */
  let measured = false;
  function measureOnce(): void {
    if (!measured) resize();
  }
  function resize(): void {
    const first = !measured;
    measured = true;
    const rect = canvas!.getBoundingClientRect();
    const next = { width: Math.max(1, rect.width / pixelScale), height: Math.max(1, rect.height / pixelScale) };
    const nextDpr = (window.devicePixelRatio || 1) * pixelScale;
    const points = store.doc.points;
    const wasVisible = allVisible(state.view, points, size.width, size.height);
    const visibleNow = allVisible(state.view, points, next.width, next.height);
    const same = next.width === size.width && next.height === size.height && nextDpr === dpr;
    size = next;
    dpr = nextDpr;
    // Setting a canvas's size clears it even to the same value, so a report of an unchanged size (the
    // observer's first one, right after the first frame) leaves the canvas and its drawing alone.
    if (same && !first) return;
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
  const staticLayer = createStaticLayer({ spread: true });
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
    underlay: null,
    settledRuns: null,
  };

  let frameRequested = false;

  /** Brings the static layer up to date with the picture, the view, the size and the live region. */
  function updateStaticLayer(): void {
    scene.version = backgroundVersion;
    scene.picture = picture;
    scene.view = state.view;
    scene.width = size.width;
    scene.height = size.height;
    scene.dpr = dpr;
    scene.live = live;
    scene.underlay = later?.compare.underlay ?? null;
    scene.settledRuns = model.settledRuns;
    if (prepareLarge) {
      prepareLarge = false;
      staticLayer.prepare(size.width, size.height, dpr);
    }
    staticLayer.update(scene);
    // A large document's redraw spread over frames: the rest of it in the next.
    if (staticLayer.pending) requestRender();
    // Markers deferred by a drag need not be current where the points layer hides them. A layer that drew them
    // itself (not split) chose them with what the points hid before: it draws them again next frame.
    if (model.setHidden(staticLayer.hiddenMarkers, staticLayer.hiddenChanged)) {
      picture = pathPicture(store.doc, model);
      if (!staticLayer.split) {
        backgroundVersion++;
        requestRender();
      }
    }
  }

  function requestRender(): void {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(frame);
  }

  function frame(now: number): void {
    frameRequested = false;
    const start = TEST_BUILD ? performance.now() : 0;
    if ((window.devicePixelRatio || 1) * pixelScale !== dpr) resize();
    const doc = store.doc;
    const s = doc.settings;

    // Update: one pure step of the animation state.
    if (later) {
      stepInput.now = now;
      stepInput.settings = s;
      later.compare.step(later.animation, stepInput);
      later.parts.stepAnimation(later.animation, stepInput);
    }

    // Markers deferred by a drag are kept current where the canvas shows them.
    const viewport = markerViewport(state.view, size.width, size.height);
    if (model.setViewport(viewport, markerNear(state.view.scale * dpr))) picture = pathPicture(doc, model);

    // Draw: everything below only reads.
    updateStaticLayer();
    staticLayer.blit(ctx!);
    setWorldTransform(ctx!, state.view, dpr);
    if (livePart && staticLayer.leftOut === live) {
      // Over a layer that leaves it out only: while a press's layer is drawn over frames, the shown one holds it.
      // Split layer (markers along the whole path, which all move): live lines, all markers, then the points
      // layer and the live points over them; what the points layer covers opaque is left out under it.
      const under = staticLayer.split ? pathLayers({ ...LIVE_UNDER, hiddenBy: staticLayer.pointsOpaque }) : undefined;
      drawPath(ctx!, picture, state.view.scale, dpr, livePart, under);
      if (staticLayer.split) {
        staticLayer.blitPoints(ctx!);
        setWorldTransform(ctx!, state.view, dpr);
        drawPath(ctx!, picture, state.view.scale, dpr, livePart, LIVE_POINTS);
      }
    }
    const selected = state.selected === null ? undefined : doc.points[state.selected];
    if (selected) drawSelection(ctx!, selected, state.view.scale);
    if (state.cursor) drawKeyboardCursor(ctx!, state.cursor, state.view.scale);
    panel.showSelection(state.selected);
    if (later) {
      const { animation, parts } = later;
      later.compare.drawCar(ctx!, s.sprite, state.view.scale, s.spriteAnchor);
      if (animation.visible) parts.drawSprite(ctx!, s.sprite, animation.pose, state.view.scale, s.spriteAnchor);
      setWorldTransform(ctx!, state.view, dpr);
      later.math.frame(ctx!, state.view.scale);
    }
    if (loading) drawLoading(ctx!, loading, size.width, dpr);
    if (later) later.animationView.show(later.animation, model, s);
    panel.syncSelection();
    panel.syncHistory();
    if (TEST_BUILD) endFrame(ctx!, start);
    // The rest of the page loads once this first frame is drawn and the page has loaded, when the main thread
    // is idle: fetched during the first frame, it would count towards the first paint's network work.
    laterReady ??= new Promise((resolve) => {
      const begin = (): void => {
        if (startLaterNow === null) return;
        startLaterNow = null;
        resolve(loadLater());
      };
      startLaterNow = begin;
      whenIdleAfterLoad(begin);
    });
    later?.parts.prepareDeferral();
    if (later?.parts.isAnimating(later.animation)) requestRender();
  }

  // ---------------------------------------------------------------------------------------------------------
  // Start: size the canvas, then show the document.
  // The observer sees every change of the canvas's CSS size, window resizes included.
  new ResizeObserver(resize).observe(canvas);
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

  // Lecture mode draws the canvas twice as large and re-frames the path in the new layout.
  const lecture = setupLectureMode({
    root: document.documentElement,
    button: panel.lectureButton,
    onChange: (on) => {
      pixelScale = on ? LECTURE_SCALE : 1;
      later?.plots.setScale(on ? LECTURE_PLOT_SCALE : 1);
      // The layout changes with the class: measure once it has.
      requestAnimationFrame(() => {
        resize();
        fit();
      });
    },
    signal: new AbortController().signal,
  });

  // The autosaved document: opened before the first frame, so that the frame shows it.
  const onLoad = (): void => {
    fit();
  };
  const restoredOpened = restored.kind === 'restored' && openDocument(store, restored.doc, false, onLoad);
  const examples = setupExamples(panelRoot, canvas.parentElement ?? document.body, {
    store,
    // The work in hand goes to Recent before an example replaces it. The example is the newest arrival: an
    // import or a link still being read (the URL's, opened once the File section is built) is dropped.
    beforeLoad: () => {
      later?.persistence.claim();
      const why = later?.persistence.fileCurrentWork();
      if (why) panel.showMessage(why, 'warning');
    },
    // Until Recent has loaded (just after the first frame) a choice waits for it, so that it can be kept.
    ready: () => (later || laterFailed || !laterReady ? null : laterReady),
    onLoad: () => {
      fit();
    },
    say: (text) => {
      panel.showMessage(text, 'error');
    },
  });
  // A file dropped before the File section is built must not make the browser open it in place of the page
  // (and of work not saved yet): one dropped on the canvas is kept, and opened once that section is built.
  /** Aborted once startLater has built what these stand-ins wait for. */
  const beforeLater = new AbortController();
  let droppedEarly: File | null = null;
  const holdDrop = (e: DragEvent): void => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    if (e.type === 'drop' && e.target === canvas) droppedEarly = e.dataTransfer.files[0] ?? null;
  };
  window.addEventListener('dragover', holdDrop, { signal: beforeLater.signal });
  window.addEventListener('drop', holdDrop, { signal: beforeLater.signal });
  // Measured once the first frame's part of the page is built (one layout instead of one per part added),
  // unless a restored or linked document already needed the size to be framed.
  measureOnce();
  onDocument(store.doc, { kind: 'all' });
  // Offline use: the service worker and its update prompt (not in the dev server).
  startPwa();
  // The pointer gestures and keyboard shortcuts are wanted before the first press: their chunks load once the
  // page is idle.
  whenIdleAfterLoad(() => void editor.loadInput());

  // ---------------------------------------------------------------------------------------------------------
  // After the first frame: the playback, the lower panel (readouts' live values, plots, "Show math", Compare,
  // File) and autosave, from one chunk (src/afterFirstFrame.ts).
  /** The document once the autosaved one was opened: a change before autosave starts is saved at its start. */
  const openedDoc = store.doc;
  // Leaving the page before autosave has started: a change made so far is written as autosave would write
  // it, but only over the save this page read (or none), never over another tab's or an unreadable one. The
  // writer (a chunk, also in the after-first-frame one) is fetched on the first change.
  let serializeEarly: typeof import('./document/serialize').serialize | null = null;
  /** What the page wrote on leaving before autosave started, if anything. */
  let writtenEarly: string | null = null;
  const stopEarly = baseStore.subscribe(() => {
    stopEarly();
    import('./document/serialize').then(
      (m) => {
        serializeEarly = m.serialize;
      },
      () => undefined,
    );
  });
  window.addEventListener(
    'pagehide',
    () => {
      if (later || store.doc === openedDoc || !serializeEarly) return;
      if (restored.kind !== 'restored' && restored.kind !== 'none') return;
      // A restored path computed in steps is current only after openedDoc was taken: unchanged still.
      if (restored.kind === 'restored' && store.doc === restored.doc && writtenEarly === null) return;
      try {
        const storage = window.localStorage;
        const mine = writtenEarly ?? (restored.kind === 'restored' ? restored.text : null);
        if (storage.getItem(AUTOSAVE_KEY) !== mine) return;
        const text = serializeEarly(store.doc);
        storage.setItem(AUTOSAVE_KEY, text);
        // A page left for the back/forward cache comes back: autosave then starts from this text, its own.
        writtenEarly = text;
      } catch {
        // Storage refused: the page is going away, with nobody left to tell.
      }
    },
    { signal: beforeLater.signal },
  );
  async function loadLater(): Promise<Later | null> {
    try {
      const { startLater } = await import('./afterFirstFrame');
      // The parts, in the panel's order (src/afterFirstFrame.ts).
      const built = startLater({
        panelRoot: panelRoot!,
        panel,
        store,
        model,
        state,
        canvas: canvas!,
        restored,
        restoredOpened,
        writtenBefore: writtenEarly,
        lectureOn: lecture.on,
        onLoad,
        useModelParts,
        useExamples: examples.useExamples,
        pixelScale: () => pixelScale,
        canvasView: () => ({ view: state.view, width: size.width, height: size.height, dpr }),
        invalidate: () => {
          live = null;
          livePart = null;
          backgroundVersion++;
          requestRender();
        },
        requestRender,
        onError: showError,
      });
      later = built;
      const { persistence } = built;
      if (store.doc !== openedDoc) persistence.autosave.changed();
      beforeLater.abort();
      if (droppedEarly) persistence.importFile(droppedEarly);
      if (TEST_BUILD) {
        installTestHook({
          store,
          model,
          state,
          animation: built.animation,
          compareAnimation: built.compare.animation,
          staticRebuilds: () => staticLayer.rebuilds,
          staticPending: () => staticLayer.pending,
          staticHidden: () => staticLayer.hiddenMarkers,
          requestRender,
        });
      }
    } catch (error) {
      laterFailed = true;
      panel.showMessage(loadFailure('The playback, autosave and the lower panel', error), 'error');
      // The curves come with the model's parts: fetched on their own, so that the path is drawn in full.
      if (!model.derived) void loadModelParts();
      return null;
    }
    requestRender();
    return later;
  }
}
