import type { View } from '../view';
import { setScreenTransform, setWorldTransform, type Ctx2D } from './context';
import { drawGrid } from './drawGrid';
import type { HiddenBox, WorldRect } from '../path';
import { createOccluder, type Occluder } from './occluder';
import {
  DOT_BUDGET,
  drawHint,
  drawPath,
  installedNearRect,
  pathLayers,
  prepareLargeDrawing,
  RASTER_SAMPLES,
  type LiveRegion,
  type PathLayers,
  type PathPart,
  type PathPicture,
} from './drawPath';
import { screenBudget } from './screenBudget';
import { THEME } from './theme';

/** Everything the static layer shows. */
export interface StaticScene {
  /** Grows whenever what the layer shows changes: the path outside the live region, or a setting. */
  readonly version: number;
  readonly picture: PathPicture;
  readonly view: View;
  /** Canvas size, CSS px, and device px per CSS px. */
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
  /** Shown centred when there is no point yet. */
  readonly hint: string;
  /** Left out of the layer, for the frame to draw on top (a point being dragged); null: everything. */
  readonly live: LiveRegion | null;
  /**
   * Drawn after the grid and before the path, with the world transform set (`scale`: the view's zoom): other
   * curves on the same points. A change to what it draws must come with a new `version`.
   */
  readonly underlay?: ((ctx: Ctx2D, scale: number) => void) | null;
  /**
   * Of the markers along the path, the runs outside which none can show (PathModel.settledRuns; null: none
   * known), for the end of a drag to draw only those.
   */
  readonly settledRuns?: Int32Array | null;
}

export interface StaticLayer {
  /** Redraws the offscreen layer only if the version, the view or the size differ from last time. */
  update(scene: StaticScene): boolean;
  /** Copies the layer onto `ctx` (device px, identity transform). */
  blit(ctx: Ctx2D): void;
  /**
   * Whether the layer is split in two (while a live region is left out and the markers are spread along
   * the whole path, so that they all move): `blit` then holds grid, polygon and curve, and `blitPoints`
   * the control points, so that the frame can draw all the markers between the two.
   */
  readonly split: boolean;
  /**
   * The live region the layer shown leaves out, for the frame to draw over it (null: none). While a redraw is
   * under way it may differ from the scene's: a press's layer still shows the point's region, and a redraw
   * ended for a scene since changed (a view) leaves out the region it was drawn for.
   */
  readonly leftOut: LiveRegion | null;
  /** Copies the points layer onto `ctx` when split (a no-op otherwise). */
  blitPoints(ctx: Ctx2D): void;
  /**
   * Where the points layer is opaque, when split (null otherwise): what is drawn before `blitPoints` may
   * leave it out (drawPath's hiddenBy).
   */
  readonly pointsOpaque: Occluder | null;
  /**
   * For the markers, in world px, whenever the points have a canvas of their own and the helpers for large
   * documents are installed (useSnappedDots; null otherwise): whether a marker anywhere in a box would be
   * hidden under the points layer (PathModel.setHidden), not counting what the moving point and the points
   * drawn live with it (LIVE_POINT_REACH) cover there. A new function whenever the points are redrawn.
   */
  readonly hiddenMarkers: HiddenBox | null;
  /**
   * When `hiddenMarkers` is a press's (patch), the world rectangle outside which it says what the test before
   * it said (PathModel.setHidden's `changed`); null otherwise.
   */
  readonly hiddenChanged: WorldRect | null;
  /** How many times the layer was redrawn (for tests and benchmarks). */
  readonly rebuilds: number;
  /**
   * Whether a redraw spread over updates is under way (see createStaticLayer's `spread`): the caller then asks
   * for another frame, and `blit` meanwhile copies what the layer showed before (moved and scaled to the view,
   * size and devicePixelRatio asked for, when it shows the same points).
   */
  readonly pending: boolean;
  /**
   * Makes the canvases and software rasters a large document is drawn with for a canvas of width × height CSS
   * px at `dpr`, ahead of its first frame (while it loads), so that frame does not pay for them.
   */
  prepare(width: number, height: number, dpr: number): void;
}

/** The base: background, grid, hint, underlay and polygon. */
const BASE = pathLayers({ lines: true, curve: false, markers: false, points: false });
const CURVE = pathLayers({ lines: true, polygon: false, markers: false, points: false });
const MARKERS = pathLayers({ lines: false, markers: true, points: false });
/** The control points, onto the points canvas (cleared where they were before: see drawPoints). */
const POINTS_ALONE = pathLayers({ lines: false, markers: false, points: true, pointsOntoClear: true });
const POINTS = pathLayers({ lines: false, markers: false, points: true });
/**
 * What the frame draws of a live region over a split layer: its lines and every marker under the points
 * layer (hiddenBy its `pointsOpaque`), then its points over it.
 */
export const LIVE_UNDER = pathLayers({ lines: true, markers: true, points: false });
export const LIVE_POINTS = pathLayers({ lines: false, markers: false, points: true });

/**
 * A layer made with `spread` draws a document of more than this many points that it has not drawn yet (a
 * load, an undo back to it) over several updates: its points first (in two), the rest after. The points' stamping
 * and the curve and markers under them each cost about as much on such a document: in one frame, the
 * heaviest document the schema accepts (100,000 points at grain 256 and density 64) took 187 ms, 78 ms of it
 * stamping the points (`node scripts/bench-import.mjs 100000 256 64`). Smaller documents, whose whole redraw
 * is short, are drawn in one.
 */
export const SPREAD_POINTS = 50_000;

/**
 * A redraw of a document of more than SPREAD_POINTS points, by a layer made with `spread`, is also spread over
 * updates when the last one took longer than `ms` in all: at the fitted view, the heaviest document's full
 * redraw takes 80–150 ms, more than the playback clock's 100 ms clamp (`npm run bench:import` with
 * `100000 256 64`). `patch`: whether a press or a drag's end is drawn by `patch` when it can be. `curveSamples`:
 * a spread redraw of a curve of more samples than this strokes it and draws its markers in slices of
 * `slice.segments` segments and `slice.markers` markers, in each update until it has taken `slice.ms` (at
 * least one slice; drawPath's range: the same pixels): at the heaviest document's first import in a page, its 25.6
 * million samples took 85–100 ms in one update and its 6.4 million markers 88–95 ms, where in slices each update
 * took 36–56 ms. (Mutable for the browser tests, through the test build's hook.)
 */
export const staging = {
  ms: 50,
  patch: true,
  curveSamples: 4_000_000,
  slice: { ms: 40, segments: 4096, markers: 1 << 18 },
};

/**
 * Whether a spread redraw of `pic` strokes its curve and draws its markers in slices (more than
 * `staging.curveSamples` samples, x and y interleaved; both then in software).
 */
const longCurve = (pic: StaticScene['picture']): boolean =>
  screenBudget.on &&
  installedNearRect() !== null &&
  pic.samples.length > 2 * Math.max(staging.curveSamples, RASTER_SAMPLES);

/** What one cached part of the layer was drawn for; `drawn` false: nothing yet. */
interface PartKey {
  drawn: boolean;
  points: StaticScene['picture']['points'] | null;
  closed: boolean;
  showPolygon: boolean;
  view: View | null;
  width: number;
  height: number;
  dpr: number;
  live: LiveRegion | null;
  hint: string;
  /** The underlay drawn (the base holds it), and whether drawing was bounded by the canvas (screenBudget). */
  underlay: StaticScene['underlay'] | null;
  budget: boolean;
  /** The scene's version, for a part that must follow every change (the base under an underlay). */
  version: number;
}

function emptyKey(): PartKey {
  return {
    drawn: false,
    points: null,
    closed: false,
    showPolygon: false,
    view: null,
    width: 0,
    height: 0,
    dpr: 0,
    live: null,
    hint: '',
    underlay: null,
    budget: false,
    version: 0,
  };
}

/**
 * Whether `key` holds what `scene` would draw into the part (the version counting only if `followVersion`),
 * the live region taken as `live` and the points as `points`.
 */
function sameKey(
  key: PartKey,
  scene: StaticScene,
  followVersion: boolean,
  live = scene.live,
  points: PartKey['points'] = scene.picture.points,
): boolean {
  const pic = scene.picture;
  return (
    key.drawn &&
    key.points === points &&
    key.closed === pic.closed &&
    key.showPolygon === pic.showPolygon &&
    key.view === scene.view &&
    key.width === scene.width &&
    key.height === scene.height &&
    key.dpr === scene.dpr &&
    key.live === live &&
    key.hint === scene.hint &&
    key.underlay === (scene.underlay ?? null) &&
    key.budget === screenBudget.on &&
    (!followVersion || key.version === scene.version)
  );
}

function setKey(key: PartKey, scene: StaticScene): void {
  const pic = scene.picture;
  key.drawn = true;
  key.points = pic.points;
  key.closed = pic.closed;
  key.showPolygon = pic.showPolygon;
  key.view = scene.view;
  key.width = scene.width;
  key.height = scene.height;
  key.dpr = scene.dpr;
  key.live = scene.live;
  key.hint = scene.hint;
  key.underlay = scene.underlay ?? null;
  key.budget = screenBudget.on;
  key.version = scene.version;
}

/** How far a control point's stamp reaches from its centre, device px: the selection ring's and a pixel for its resampling. */
function stampReach(dpr: number): number {
  return (THEME.selectedRadius + THEME.pointRadius) * dpr + 2;
}

function context(canvas: OffscreenCanvas): OffscreenCanvasRenderingContext2D {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  return ctx;
}

/** Copies the whole of `from` onto `to` at the same device px, replacing what was there (`to` sized to it). */
function copyWhole(to: OffscreenCanvasRenderingContext2D, from: OffscreenCanvas): void {
  sizeTo(to.canvas, from.width, from.height);
  to.setTransform(1, 0, 0, 1, 0, 0);
  to.globalCompositeOperation = 'copy';
  to.drawImage(from, 0, 0);
  to.globalCompositeOperation = 'source-over';
}

function sizeTo(canvas: OffscreenCanvas, w: number, h: number): void {
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
}

/**
 * The cached background: grid, polygon, curve, markers and points, drawn to an offscreen canvas and
 * redrawn only when its version, the view, the size or the live region change. Of it, the base
 * (background, grid, underlay, polygon) and, on paths of more than DOT_BUDGET points, the control points
 * are kept on canvases of their own and redrawn only when what they show changes (the points, the view,
 * the size, the live region; the base also whenever an underlay is drawn, which settings change): a
 * tension or grain change, which moves neither, redraws only the curve and the markers between them. The
 * parts are put together as the whole layer was drawn: the base copied, then curve and markers drawn on
 * it, then the points canvas (points stamped onto a transparent canvas and composited once give the same
 * pixels as stamped onto the layer, up to rounding; small paths still stamp theirs onto the layer).
 *
 * With `spread` (the app's frames; not a single picture, such as a video's background), a redraw of a large
 * document (SPREAD_POINTS) the layer has not drawn yet, or whose last redraw took longer than `staging.ms`, is
 * spread over up to four updates: the points in two halves, then base and curve, then the markers, into a
 * second canvas that replaces the shown one when it is done. A document of more than `staging.curveSamples`
 * samples is spread whenever it is redrawn (a redo back to it may find its points cached and its last redraw
 * cheap, a small document's), over more: one that waits a frame when it is new (it lands in a long task of its
 * own), and its curve and its markers drawn in slices over as many as they take. Each frame's work then stays under the playback
 * clock's 100 ms clamp. A redraw begun is finished for the scene it began with, so a view that changes every frame
 * is still drawn, a few frames late; not one with a live region or under compare curves, which is drawn
 * whole at once (a drag then redraws the whole layer on every move). A press on such a document (a live
 * region begins, nothing else changed) redraws only the rectangle that leaving the region out changes, in its
 * own task (patch), when the layer shows the whole picture it kept the base and curve of; the end of a drag
 * there draws the region back in the same way, with every marker, in one task. Memory: the second canvas and
 * that copy, 4 bytes per device pixel each.
 */
export function createStaticLayer({ spread = false }: { readonly spread?: boolean } = {}): StaticLayer {
  // The layer shown (`shown`, which blit copies) and the one drawn into, swapped when a redraw is done: a
  // redraw spread over updates never shows half drawn.
  let shown = new OffscreenCanvas(1, 1);
  let drawing = new OffscreenCanvas(1, 1);
  let ctx = context(drawing);
  const baseCanvas = new OffscreenCanvas(1, 1);
  const baseCtx = context(baseCanvas);
  const pointsCanvas = new OffscreenCanvas(1, 1);
  const pointsCtx = context(pointsCanvas);
  const baseKey = emptyKey();
  const pointsKey = emptyKey();
  /**
   * With `spread`: base and curve as the last full picture of a large document drew them (before its markers
   * and points), for a press to patch into the split layer (patch) rather than redraw it all.
   */
  const linesCanvas = spread ? new OffscreenCanvas(1, 1) : null;
  const linesCtx = linesCanvas && context(linesCanvas);
  const linesKey = emptyKey();
  /** Where the points canvas is opaque (drawPath's opaqueInto), for the curve and markers under it to skip. */
  let pointsOpaque = createOccluder(1, 1);
  /** How many times the points canvas was drawn: pointsOpaque changes each time. */
  let pointsDrawn = 0;
  let hiddenMarkers: HiddenBox | null = null;
  let hiddenChanged: WorldRect | null = null;
  /** Whether the last update drew the points on pointsCanvas. */
  let pointsCached = false;
  /**
   * The occluder the base's polygon was drawn under (null: none) and pointsDrawn then: the base is redrawn
   * when either differs, so that it never leaves out what the points no longer cover.
   */
  let baseHiddenBy: Occluder | null = null;
  let baseUnderPoints = 0;
  /** The device-px rectangle of pointsCanvas that holds points: x0, y0, x1, y1 (exclusive). */
  const pointsRect = [0, 0, 0, 0];
  /** What the layer was last drawn for (copied, so the caller may reuse one scene record). */
  const last = {
    drawn: false,
    version: 0,
    view: null as View | null,
    width: 0,
    height: 0,
    dpr: 0,
    live: null as LiveRegion | null,
  };
  let rebuilds = 0;
  let split = false;
  let pending = false;
  /** Whether the redraw last finished was for a scene that has changed since (a spread redraw's). */
  let behind = false;
  /** The scene a redraw spread over updates draws (copied when it starts), and the stage it got to (0 … 4). */
  const target = {} as { -readonly [K in keyof StaticScene]: StaticScene[K] };
  let stage = 0;
  /** How long the redraw under way has taken so far, and the last one in all, ms. */
  let cost = 0;
  let lastCost = 0;
  /** The points the shown layer shows (its view: last.view), and the scene asked for since. */
  let shownPoints: StaticScene['picture']['points'] | null = null;
  let wanted: StaticScene | null = null;
  let leftOut: LiveRegion | null = null;

  /** The point a redraw's points in two updates are cut at (0: drawn in one). */
  let dotsHalf = 0;
  /** Where the curve's or the markers' next slice begins (0: none drawn yet). */
  let sliceFrom = 0;

  /** Draws part `range` of scene `s`'s `layers` (CURVE or MARKERS) onto the layer drawn into (drawPath's range). */
  function draw(
    s: StaticScene,
    part: PathPart,
    layers: PathLayers,
    hiddenBy: Occluder | null,
    range: readonly [number, number],
  ): void {
    setWorldTransform(ctx, s.view, s.dpr);
    drawPath(ctx, s.picture, s.view.scale, s.dpr, part, pathLayers({ ...layers, hiddenBy, range }));
  }

  /**
   * Draws `layers` (CURVE or MARKERS) of scene `s` from sliceFrom on, `step` segments or markers at a time, until
   * all `count` are drawn (true) or, with `step` finite, an update that began at `began` has taken
   * `staging.slice.ms` (false: the rest in the next).
   */
  function sliced(
    s: StaticScene,
    part: PathPart,
    layers: PathLayers,
    hiddenBy: Occluder | null,
    count: number,
    step: number,
    began: number,
  ): boolean {
    for (;;) {
      const to = sliceFrom + step;
      draw(s, part, layers, hiddenBy, [sliceFrom, to < count ? to : Infinity]);
      sliceFrom = to;
      if (to >= count) break;
      if (performance.now() - began > staging.slice.ms) return false;
    }
    sliceFrom = 0;
    return true;
  }

  /** Shows the layer drawn into, and draws into the one shown until now. */
  function swap(): void {
    [shown, drawing] = [drawing, shown];
    ctx = context(drawing);
  }

  /** Copies the part of the points canvas that holds points onto `target` (device px, identity transform). */
  function copyPoints(target: Ctx2D): void {
    const [x0, y0, x1, y1] = pointsRect as [number, number, number, number];
    target.setTransform(1, 0, 0, 1, 0, 0);
    if (x1 > x0 && y1 > y0) target.drawImage(pointsCanvas, x0, y0, x1 - x0, y1 - y0, x0, y0, x1 - x0, y1 - y0);
  }

  /** Sizes the points canvas and its occluder to w × h device px; true when the canvas was resized (cleared). */
  function sizePoints(w: number, h: number): boolean {
    const resized = pointsCanvas.width !== w || pointsCanvas.height !== h;
    if (resized) {
      sizeTo(pointsCanvas, w, h);
      pointsRect.fill(0);
    }
    if (pointsOpaque.width !== w || pointsOpaque.height !== h) pointsOpaque = createOccluder(w, h);
    return resized;
  }

  /**
   * Draws the control points onto pointsCanvas, and notes the part they cover: only that part is ever
   * copied from it, so only the part the last points covered needs clearing (a resize clears it all).
   */
  function drawPoints(
    scene: StaticScene,
    part: PathPart,
    w: number,
    h: number,
    range: readonly [number, number],
  ): void {
    if (range[1] === Infinity) {
      // Not what the canvas holds until the last part is drawn.
      pointsKey.drawn = false;
      sizePoints(w, h);
      pointsDrawn++;
      pointsCtx.setTransform(1, 0, 0, 1, 0, 0);
      const [cx0, cy0, cx1, cy1] = pointsRect as [number, number, number, number];
      if (cx1 > cx0 && cy1 > cy0) pointsCtx.clearRect(cx0, cy0, cx1 - cx0, cy1 - cy0);
    }
    setWorldTransform(pointsCtx, scene.view, scene.dpr);
    const layers = pathLayers({ ...POINTS_ALONE, opaqueInto: pointsOpaque, range });
    drawPath(pointsCtx, scene.picture, scene.view.scale, scene.dpr, part, layers);
    if (range[0] > 0) return;
    // The points' bounding box on the canvas, widened by a stamp's size and a pixel for its resampling.
    let x0 = Infinity,
      y0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity;
    for (const p of scene.picture.points) {
      if (p.x < x0) x0 = p.x;
      if (p.x > x1) x1 = p.x;
      if (p.y < y0) y0 = p.y;
      if (p.y > y1) y1 = p.y;
    }
    const t = pointsCtx.getTransform();
    const reach = stampReach(scene.dpr);
    pointsRect[0] = Math.max(0, Math.floor(t.a * x0 + t.e - reach));
    pointsRect[1] = Math.max(0, Math.floor(t.d * y0 + t.f - reach));
    pointsRect[2] = Math.min(w, Math.ceil(t.a * x1 + t.e + reach));
    pointsRect[3] = Math.min(h, Math.ceil(t.d * y1 + t.f + reach));
    setKey(pointsKey, scene);
    hiddenMarkers = hiddenUnder(scene);
    hiddenChanged = null;
  }

  /**
   * PathModel's hidden test for the points canvas as it is now, drawn for `scene` (a new function each time);
   * null until the helpers for large documents are installed (no marker then counts as hidden).
   */
  const hiddenUnder = (scene: StaticScene): HiddenBox | null =>
    installedNearRect()?.hiddenUnder(scene, pointsOpaque, stampReach(scene.dpr)) ?? null;

  /**
   * Whether `patch` can draw `scene`, on a large document whose markers are spread along the whole path: a
   * press on what the layer shows (a live region begins, nothing else changed), the layer showing the whole
   * picture with its base and curve kept in linesCanvas; or the end of the live region the split layer leaves
   * out, nothing else changed (the same version: only the region's point moved since it was drawn). Either way
   * the layer's points and base are those of the picture without the region.
   */
  function patchable(scene: StaticScene, wasSplit: boolean): boolean {
    const pic = scene.picture;
    const release = scene.live === null;
    /** The live region the parts were drawn without (at a release), and the points to compare their keys with. */
    const drawnFor = release ? last.live : null;
    // At a release, those they were drawn for: only the region's point has moved since (the same version).
    const points = (key: PartKey) => (release ? key.points : pic.points);
    return (
      staging.patch &&
      linesCanvas !== null &&
      installedNearRect() !== null &&
      !scene.underlay &&
      pic.markersAlongPath &&
      pic.showMarkers &&
      pic.markers.length > 0 &&
      (release
        ? drawnFor !== null && wasSplit && leftOut === drawnFor && pic.points.length > SPREAD_POINTS
        : !wasSplit && sameKey(linesKey, scene, true, null)) &&
      shows(scene, drawnFor) &&
      sameKey(pointsKey, scene, false, drawnFor, points(pointsKey)) &&
      sameKey(baseKey, scene, false, drawnFor, points(baseKey)) &&
      baseHiddenBy === pointsOpaque &&
      baseUnderPoints === pointsDrawn
    );
  }

  /**
   * A change patchable says it can draw, by redrawing only the rectangle its live region covers (patchRect) in
   * the points canvas, the base and the kept base and curve, each as the whole is drawn there, clipped to it.
   * A press leaves the region out there and shows the split layer (base and curve). A release draws it back in
   * where its points are now, into a copy of the split layer shown, and puts the whole layer together from that,
   * every marker and the points. Its cost is that rectangle (and at a release the markers), not the document:
   * on the heaviest document the schema accepts, the whole layer takes 120–190 ms in one task, or two or three
   * frames of 70–110 ms spread.
   */
  function patch(s: StaticScene): void {
    const release = s.live === null;
    const pic = s.picture;
    if (release) copyWhole(linesCtx!, shown);
    else pointsDrawn++;
    hiddenChanged = installedNearRect()!.patchRect(
      release ? { ...s, live: last.live } : s,
      stampReach(s.dpr),
      pointsCtx,
      pointsOpaque,
      baseCanvas,
      baseCtx,
      linesCtx!,
      release ? pointsRect : null,
    );
    hiddenMarkers = hiddenUnder(s);
    setKey(pointsKey, s);
    setKey(baseKey, s);
    setKey(linesKey, s);
    baseUnderPoints = pointsDrawn;
    copyWhole(ctx, linesCanvas!);
    if (release) {
      setWorldTransform(ctx, s.view, s.dpr);
      const markers = s.settledRuns ? { ...pic, markerRuns: s.settledRuns } : pic;
      drawPath(ctx, markers, s.view.scale, s.dpr, undefined, pathLayers({ ...MARKERS, hiddenBy: pointsOpaque }));
      copyPoints(ctx);
    }
    swap();
    split = !release;
    pointsCached = true;
    leftOut = s.live;
    shownPoints = pic.points;
    last.live = s.live;
    behind = false;
    rebuilds++;
  }

  /** Whether the layer last finished shows `scene`, its live region taken as `live`. */
  const shows = (scene: StaticScene, live = scene.live): boolean =>
    last.drawn &&
    last.version === scene.version &&
    last.view === scene.view &&
    last.width === scene.width &&
    last.height === scene.height &&
    last.dpr === scene.dpr &&
    last.live === live;

  return {
    get rebuilds() {
      return rebuilds;
    },
    get pending() {
      return pending || behind;
    },
    prepare(width, height, dpr) {
      const w = Math.max(1, Math.round(width * dpr));
      const h = Math.max(1, Math.round(height * dpr));
      if (sizePoints(w, h)) {
        pointsKey.drawn = false;
        pointsCtx.clearRect(0, 0, 1, 1);
      }
      prepareLargeDrawing(w, h);
    },
    get split() {
      return split;
    },
    get leftOut() {
      return leftOut;
    },
    get pointsOpaque() {
      return split ? pointsOpaque : null;
    },
    get hiddenMarkers() {
      return pointsCached ? hiddenMarkers : null;
    },
    get hiddenChanged() {
      return pointsCached ? hiddenChanged : null;
    },
    update(scene) {
      if (!pending && shows(scene)) {
        behind = false;
        return false;
      }
      wanted = scene;
      // A layer split last time shows no points of its own: it is not left showing until the next update.
      const wasSplit = split;
      const asked = scene.picture;
      const sameSize = last.width === scene.width && last.height === scene.height && last.dpr === scene.dpr;
      // Spread over updates: the points in two halves (when they have a canvas of their own), then base and
      // curve, then the markers (curve and markers in slices when long). A redraw begun is finished for the
      // scene it began with, whatever is asked for meanwhile, unless a live region begins or ends or an underlay
      // is asked for (then drawn whole at once). A live region that begins before its point moves (a press) is
      // patched in when it can be (patchable), else spread too: the shown layer is then the picture still, and
      // the frame draws no live region over it until the layer without it is done, at once when the point moves
      // first.
      if (pending && (scene.live !== target.live || scene.underlay)) pending = false;
      if (!pending && patchable(scene, wasSplit)) {
        patch(scene);
        return true;
      }
      if (!pending) {
        stage = 0;
        sliceFrom = 0;
        cost = 0;
        pending =
          spread &&
          !scene.underlay &&
          asked.points.length > SPREAD_POINTS &&
          (asked.points !== pointsKey.points || lastCost > staging.ms || longCurve(asked)) &&
          (scene.live === null
            ? // A split layer (a live region just ended) needs what the frame drew over it, below.
              !wasSplit || sameSize
            : last.live === null && !wasSplit && sameSize && scene.view === last.view && asked.points === shownPoints);
        if (pending) Object.assign(target, scene);
        if (pending && wasSplit) {
          // The shown layer lacks what the frame drew over it: the live region's lines, every marker, the
          // points layer and the live points. Drawn into it as the frame drew them, it shows alone meanwhile.
          const began = performance.now();
          const view = last.view!;
          const only = { kind: 'only', live: last.live! } as const;
          copyWhole(ctx, shown);
          setWorldTransform(ctx, view, last.dpr);
          drawPath(ctx, asked, view.scale, last.dpr, only, pathLayers({ ...LIVE_UNDER, hiddenBy: pointsOpaque }));
          copyPoints(ctx);
          setWorldTransform(ctx, view, last.dpr);
          drawPath(ctx, asked, view.scale, last.dpr, only, LIVE_POINTS);
          swap();
          split = false;
          leftOut = null;
          // The points outside the live region are those the layer was drawn with: it shows `asked`'s.
          shownPoints = asked.points;
          cost = performance.now() - began;
          return true;
        }
        // A document of that many samples lands in a long task of its own: its redraw starts a frame later.
        if (pending && asked.points !== shownPoints && longCurve(asked)) return false;
      }
      const s = pending ? target : scene;
      // The point of a live region moved: the layer without it is needed now.
      const hurry = pending && s.live !== null && scene.picture.points !== s.picture.points;
      const began = performance.now();
      const w = Math.max(1, Math.round(s.width * s.dpr));
      const h = Math.max(1, Math.round(s.height * s.dpr));
      const part = s.live ? ({ kind: 'except', live: s.live } as const) : ({ kind: 'all' } as const);
      const pic = s.picture;
      const splits = s.live !== null && pic.markersAlongPath && pic.showMarkers && pic.markers.length > 0;
      const cachePoints = splits || (screenBudget.on && pic.points.length > DOT_BUDGET);
      pointsCached = cachePoints;
      const hiddenBy = cachePoints ? pointsOpaque : null;
      /** Ends this update's part of a spread redraw: true when the rest waits for the next. */
      const pause = (next: number): boolean => {
        stage = next;
        cost += performance.now() - began;
        return pending && !hurry;
      };
      // The points first, when they have a canvas of their own: what is drawn under them then leaves out
      // what they will cover opaque (composited over it below, or by the frame when split). Spread with no
      // live region (a press stamps them in its own task), in two updates: the second half of them first (they
      // are stamped last to first).
      if (stage === 0) {
        dotsHalf = 0;
        if (cachePoints && !sameKey(pointsKey, s, false)) {
          dotsHalf = pending && !hurry && !s.live ? pic.points.length >> 1 : 0;
          drawPoints(s, part, w, h, [dotsHalf, Infinity]);
          if (pause(dotsHalf ? 1 : 2)) return true;
        }
      }
      if (stage === 1) {
        drawPoints(s, part, w, h, [0, dotsHalf]);
        if (pause(2)) return true;
      }
      if (stage < 3) {
        if (
          !sameKey(baseKey, s, s.underlay != null) ||
          baseHiddenBy !== hiddenBy ||
          (hiddenBy !== null && baseUnderPoints !== pointsDrawn)
        ) {
          sizeTo(baseCanvas, w, h);
          baseCtx.setTransform(1, 0, 0, 1, 0, 0);
          baseCtx.fillStyle = THEME.background;
          baseCtx.fillRect(0, 0, w, h);
          setScreenTransform(baseCtx, s.dpr);
          drawGrid(baseCtx, s.view, s.width, s.height);
          if (pic.points.length === 0) drawHint(baseCtx, s.hint, s.width, s.height);
          setWorldTransform(baseCtx, s.view, s.dpr);
          s.underlay?.(baseCtx, s.view.scale);
          drawPath(baseCtx, pic, s.view.scale, s.dpr, part, hiddenBy ? pathLayers({ ...BASE, hiddenBy }) : BASE);
          setKey(baseKey, s);
          baseHiddenBy = hiddenBy;
          baseUnderPoints = pointsDrawn;
        }
        copyWhole(ctx, baseCanvas);
        stage = 3;
      }
      // The curve of a path of more than staging.curveSamples samples in slices, in each update until it has
      // taken staging.slice.ms.
      const long = pending && !hurry && longCurve(pic);
      if (stage === 3) {
        const segments = pic.samples.length >= 4 ? (pic.samples.length / 2 - 1) / pic.grain : 0;
        if (!sliced(s, part, CURVE, hiddenBy, segments, long ? staging.slice.segments : Infinity, began)) {
          return pause(3);
        }
        if (linesCanvas !== null && s.live === null && !splits && cachePoints && pic.points.length > SPREAD_POINTS) {
          // Kept for a press (patch), with the polygon's lengths it starts the dashes from, made now rather than
          // in the press's task.
          copyWhole(linesCtx!, drawing);
          setKey(linesKey, s);
          const n = pic.points.length;
          if (pic.showPolygon) installedNearRect()?.polygonLengths(pic.points, pic.closed ? n : n - 1);
        }
        if (pause(4)) return true;
      }
      // The markers, of so long a curve in slices too.
      const markers = long && pic.showMarkers ? staging.slice.markers : Infinity;
      if (!splits && !sliced(s, part, MARKERS, hiddenBy, pic.markers.length >> 1, markers, began)) return pause(4);
      if (cachePoints) {
        if (!splits) copyPoints(ctx);
      } else {
        drawPath(ctx, pic, s.view.scale, s.dpr, part, POINTS);
      }
      swap();
      split = splits;
      leftOut = s.live;
      shownPoints = pic.points;
      pause(0);
      lastCost = cost;
      pending = false;
      last.drawn = true;
      last.version = s.version;
      last.view = s.view;
      last.width = s.width;
      last.height = s.height;
      last.dpr = s.dpr;
      last.live = s.live;
      behind = !shows(scene);
      rebuilds++;
      return true;
    },
    blit(to) {
      to.setTransform(1, 0, 0, 1, 0, 0);
      const from = last.view;
      const want = wanted;
      // While a redraw is under way: the shown layer, moved and scaled to the view, size and devicePixelRatio
      // asked for when it shows the same points (a pan, a zoom, a resize), the background around it.
      if (
        (pending || behind) &&
        want !== null &&
        from !== null &&
        shownPoints === want.picture.points &&
        (from !== want.view || shown.width !== to.canvas.width || shown.height !== to.canvas.height)
      ) {
        const k = want.view.scale / from.scale;
        const d = want.dpr;
        to.fillStyle = THEME.background;
        to.fillRect(0, 0, to.canvas.width, to.canvas.height);
        to.setTransform(
          (k * d) / last.dpr,
          0,
          0,
          (k * d) / last.dpr,
          d * (want.view.offsetX - k * from.offsetX),
          d * (want.view.offsetY - k * from.offsetY),
        );
      }
      to.drawImage(shown, 0, 0);
    },
    blitPoints(target) {
      if (split) copyPoints(target);
    },
  };
}
