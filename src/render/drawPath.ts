import type { Point } from '../spline';
import type { Ctx2D } from './context';
import { dotStamp } from './dotStamp';
import type { drawSnappedDots, prepareSnappedDots } from './snappedDots';
import type { NearRect } from './nearRect';
import { screenBudget } from './screenBudget';
import { drawMarkers, prepareMarkers, useDiscs } from './drawMarkers';
import { liveMarkerRuns } from './liveRuns';
import { segmentBox } from '../path/segmentBox';
import { OCCLUDER_SHIFT, occluded, type Occluder } from './occluder';
import { curveTolerance } from './curveTolerance';
import { createPolylineSimplifier } from './polylineSimplifier';
import { THEME } from './theme';

/** What the static picture of a path shows: plain data, world px. */
export interface PathPicture {
  readonly points: readonly Point[];
  /** Whether the control polygon closes (closed was asked for and there are ≥ 3 points). */
  readonly closed: boolean;
  /** The curve's polyline, x/y interleaved, `grain` samples per segment (joints once). */
  readonly samples: Float64Array;
  /** The curve the samples lie on, in power basis (8 numbers per segment, as Spline.coefficients), if known. */
  readonly coefficients?: Float64Array;
  readonly grain: number;
  /**
   * Marker positions, x/y interleaved: spread along the whole path when `markersAlongPath` (arc length on),
   * else `density` per segment (segment i's at [2·density·i, 2·density·(i + 1))).
   */
  readonly markers: Float64Array;
  readonly density: number;
  /** Whether the markers belong to the whole path (any moving point moves them all) rather than to segments. */
  readonly markersAlongPath: boolean;
  /** Along the path: the arc length between consecutive markers, world px (so at most their distance apart). */
  readonly markerSpacing?: number;
  /** When only some markers along the path are current (a drag, PathModel.markerRuns): their [from, to) index pairs. */
  readonly markerRuns?: Int32Array | null;
  /** With markerRuns: of the markers in them, only those whose index is a multiple of this are current (1: all). */
  readonly markerStride?: number;
  readonly showPolygon: boolean;
  readonly showCurve: boolean;
  readonly showMarkers: boolean;
}

/**
 * The part of the picture that one moving point changes (a drag): the curve segments first … last
 * (inclusive; may run past the last segment on a closed curve, meaning mod segmentCount), their markers
 * (all the markers when they are spread along the whole path), the polygon edges on either side of the point and the points near it. The static layer leaves it out and
 * the frame draws it on top, so a drag redraws a few segments instead of the whole path.
 */
export interface LiveRegion {
  readonly index: number;
  readonly first: number;
  readonly last: number;
}

/** Points within this many indices of the moving one are drawn live (they may sit under a live segment). */
export const LIVE_POINT_REACH = 3;

/** Which part of the picture to draw: everything, everything but a live region, or only the region. */
export type PathPart = { kind: 'all' } | { kind: 'except'; live: LiveRegion } | { kind: 'only'; live: LiveRegion };

const ALL: PathPart = { kind: 'all' };

/** Which layers of the picture to draw: lines (polygon and curve), markers, control points. */
export interface PathLayers {
  readonly lines: boolean;
  readonly markers: boolean;
  readonly points: boolean;
  /** Of the lines, whether to draw the polygon and the curve (each, when omitted: as `lines` says). */
  readonly polygon?: boolean;
  readonly curve?: boolean;
  /** Whether the context is transparent wherever a control point can land (drawSnappedDots' ontoClear). */
  readonly pointsOntoClear?: boolean;
  /**
   * Where the control points will be composited opaque over the lines and markers drawn now (a layer drawn
   * later, at the same device px): polygon edges, curve runs and markers wholly hidden there may be left out.
   */
  readonly hiddenBy?: Occluder | null;
  /** Set to where the control points drawn leave the canvas opaque (nothing, when they are drawn one by one). */
  readonly opaqueInto?: Occluder;
  /**
   * Only what can show in this device-px rectangle of the canvas (x0, y0, x1, y1, exclusive ends) is drawn,
   * the rest left out as what lies off the canvas is: for a redraw of that rectangle alone, under a clip to
   * it. The control points are still stamped as they are for the whole canvas (at screen resolution when
   * there are more than DOT_BUDGET on it). Null: the whole canvas.
   */
  readonly within?: readonly [number, number, number, number] | null;
  /**
   * Of what is drawn in software (the static layer of a long path), only a part: segments from … to − 1 of a
   * curve stroked in software, markers from … to − 1, or control points stamped at screen
   * resolution from to − 1 down to from (drawSnappedDots' order). The first part begins the drawing, each
   * later one goes on with what the part before left open on the same context, and the last part composites
   * it, so that the parts give the pixels of one call. A later part whose drawing was not left open for it
   * (something drawn meanwhile) draws from the first. Points stamped one by one are drawn whole by the part
   * from 0. Omitted: everything.
   */
  readonly range?: readonly [number, number];
}

/**
 * `choice` with every field of PathLayers given, in one order: drawPath then always sees objects of one
 * shape, which keeps its optimised code (a new shape each call would undo it).
 */
export function pathLayers(choice: PathLayers): PathLayers {
  return {
    lines: choice.lines,
    markers: choice.markers,
    points: choice.points,
    polygon: choice.polygon ?? choice.lines,
    curve: choice.curve ?? choice.lines,
    pointsOntoClear: choice.pointsOntoClear ?? false,
    hiddenBy: choice.hiddenBy ?? null,
    opaqueInto: choice.opaqueInto,
    within: choice.within ?? null,
    range: choice.range,
  };
}

/** Every layer. */
export const ALL_LAYERS = pathLayers({ lines: true, markers: true, points: true });

function inRun(k: number, first: number, last: number, count: number): boolean {
  if (last < first || count === 0) return false;
  if (last - first + 1 >= count) return true;
  const r = (((k - first) % count) + count) % count;
  return r <= last - first;
}

/**
 * Draws the control polygon, the curve, the markers and the control points, in that order — all of it, or
 * all but / only a live region; of those, the `layers` asked for. The context must carry the world transform; `scale` (CSS px per world px)
 * keeps widths constant on screen and `dpr` keeps the stamped dots crisp.
 */
export function drawPath(
  ctx: Ctx2D,
  pic: PathPicture,
  scale: number,
  dpr: number,
  part: PathPart = ALL,
  layers: PathLayers = ALL_LAYERS,
): void {
  const px = 1 / scale;
  const { points, samples, markers, grain, density } = pic;
  const n = points.length;
  const segments = samples.length >= 4 ? (samples.length / 2 - 1) / grain : 0;
  const live = part.kind === 'all' ? null : part.live;
  const want = (isLive: boolean): boolean => part.kind === 'all' || (part.kind === 'only') === isLive;
  const segLive = (i: number): boolean => live !== null && inRun(i, live.first, live.last, segments);
  const pointLive = (i: number): boolean => {
    if (live === null) return false;
    const d = Math.abs(i - live.index);
    return Math.min(d, pic.closed ? n - d : d) <= LIVE_POINT_REACH;
  };
  const edgeLive = (j: number): boolean =>
    live !== null && (j === live.index || j === (pic.closed ? (live.index - 1 + n) % n : live.index - 1));

  // The part of the world on the canvas, widened by the largest thing drawn (a control point's stamp):
  // curve runs and points wholly outside it are left out, which changes no pixel.
  const t = ctx.getTransform();
  const margin = 2 * THEME.selectedRadius * px;
  const budget = screenBudget.on;
  const W = ctx.canvas.width,
    H = ctx.canvas.height;
  const canvasLeft = budget ? (0 - t.e) / t.a - margin : -Infinity;
  const canvasRight = budget ? (W - t.e) / t.a + margin : Infinity;
  const canvasTop = budget ? (0 - t.f) / t.d - margin : -Infinity;
  const canvasBottom = budget ? (H - t.f) / t.d + margin : Infinity;
  const within = layers.within ?? null;
  const left = within !== null ? (within[0] - t.e) / t.a - margin : canvasLeft;
  const right = within !== null ? (within[2] - t.e) / t.a + margin : canvasRight;
  const top = within !== null ? (within[1] - t.f) / t.d - margin : canvasTop;
  const bottom = within !== null ? (within[3] - t.f) / t.d + margin : canvasBottom;
  const hidden = budget ? (layers.hiddenBy ?? null) : null;
  toDevice[0] = t.a;
  toDevice[1] = t.e;
  toDevice[2] = t.d;
  toDevice[3] = t.f;
  // How far past a line what draws it reaches, device px: half its width and a pixel of anti-aliasing.
  const curveReach = (THEME.curveWidth / 2 + 1) * dpr;
  const polygonReach = (THEME.polygonWidth / 2 + 1) * dpr;
  // The curve's coefficients, which give each segment's exact box, when they are there for every segment.
  const coefficients =
    pic.coefficients !== undefined && pic.coefficients.length >= 8 * segments ? pic.coefficients : null;
  /** Whether segment i's samples can show on the canvas. */
  const onCanvas = (i: number): boolean => {
    // Most segments have an end on the canvas: then no need to look at the samples between.
    const first = 2 * i * grain,
      end = 2 * (i + 1) * grain;
    const fx = samples[first]!,
      fy = samples[first + 1]!,
      ex = samples[end]!,
      ey = samples[end + 1]!;
    if (
      (fx >= left && fx <= right && fy >= top && fy <= bottom) ||
      (ex >= left && ex <= right && ey >= top && ey <= bottom)
    )
      return true;
    // The segment's exact box holds its samples, and costs a few operations rather than a look at each.
    if (coefficients !== null) segmentBox(coefficients, i, box);
    else samplesBox(samples, first, end, box);
    return box[1]! >= left && box[0]! <= right && box[3]! >= top && box[2]! <= bottom;
  };

  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  if (layers.lines && layers.polygon !== false && pic.showPolygon && n >= 2) {
    ctx.strokeStyle = THEME.polygon;
    ctx.lineWidth = THEME.polygonWidth * px;
    ctx.setLineDash([4 * px, 3 * px]);
    const period = 7 * px;
    ctx.beginPath();
    const edges = pic.closed ? n : n - 1;
    let open = false;
    /** Length along the current run of edges, on which the dash pattern runs on; the path's dash offset. */
    let along = 0;
    let offset = 0;
    /** Whether the next visible edge starts a new subpath (a run's first, or the first after edges left out). */
    let move = true;
    // Within a rectangle, only the edges near it (in a list of their own) are looked at: each subpath's dash
    // offset then comes from the polygon's length up to its first edge, less that up to its run's first (after
    // the live edges left out).
    const nearby = within !== null ? nearRect : null;
    const lengths = nearby && nearby.polygonLengths(points, edges);
    // Of a live region alone, only its edges.
    const list = nearby
      ? nearby.edgesNear(points, edges, left, right, top, bottom)
      : part.kind === 'only' && nearRect
        ? nearRect.liveEdges(part.live.index, n, edges, pic.closed)
        : null;
    const prev = live === null ? -1 : pic.closed ? (live.index - 1 + n) % n : live.index - 1;
    for (let c = 0, last = -2, count = list ? list.length : edges; c < count; c++) {
      const j = list ? list[c]! : c;
      if (j !== last + 1) {
        move = true;
        open = false;
      }
      last = j;
      if (!want(edgeLive(j))) {
        open = false;
        continue;
      }
      const a = points[j]!;
      const b = points[(j + 1) % n]!;
      const length = lengths ? 0 : Math.hypot(b.x - a.x, b.y - a.y);
      if (!open) {
        along = 0;
        move = true;
        open = true;
      }
      // An edge wholly beyond one side of the canvas, or hidden, is left out; the visible edges after it start
      // a subpath whose dashes are offset by the length left out, so that every dash lands where it did.
      if (
        (a.x < left && b.x < left) ||
        (a.x > right && b.x > right) ||
        (a.y < top && b.y < top) ||
        (a.y > bottom && b.y > bottom) ||
        (hidden !== null &&
          boxHidden(
            hidden,
            a.x,
            a.y,
            Math.min(a.x, b.x),
            Math.min(a.y, b.y),
            Math.max(a.x, b.x),
            Math.max(a.y, b.y),
            polygonReach,
          ))
      ) {
        along += length;
        move = true;
        continue;
      }
      if (move) {
        let start = 0;
        if (lengths && live !== null && part.kind === 'except') {
          if (live.index < j) start = live.index + 1;
          else if (prev >= 0 && prev < j) start = prev + 1;
        }
        const o = (lengths ? lengths[j]! - lengths[start]! : along) % period;
        if (o !== offset) {
          ctx.stroke();
          ctx.beginPath();
          ctx.lineDashOffset = o;
          offset = o;
        }
        ctx.moveTo(a.x, a.y);
        move = false;
      }
      ctx.lineTo(b.x, b.y);
      along += length;
    }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineDashOffset = 0;
  }
  if (layers.lines && layers.curve !== false && pic.showCurve && segments > 0) {
    ctx.strokeStyle = THEME.curve;
    ctx.lineWidth = THEME.curveWidth * px;
    // Samples within a tenth of a device pixel of the line drawn past them are left out: the stroke then
    // covers the same pixels as every sample would, up to a few anti-aliasing levels (tests/e2e/curvePicture).
    const tolerance = curveTolerance.devicePx / (scale * dpr);
    // Beyond RASTER_SAMPLES samples (the static layer of a long path) the curve is stroked in software, in one
    // composite (strokeRaster.ts, installed with the helpers for large documents: useSnappedDots); else by the
    // context, in runs of about CHUNK samples: a software rasteriser strokes one huge self-overlapping path far
    // more slowly than many short ones, and round caps hide the seams.
    const curveRaster =
      budget && part.kind !== 'only' && samples.length / 2 > RASTER_SAMPLES ? (nearRect?.curveRaster ?? null) : null;
    const raster = curveRaster !== null;
    const sink = curveRaster ?? ctx;
    const [from, to] = (raster && layers.range) || [0, segments];
    const resume = from > 0 && openCurve === ctx;
    if (curveRaster && !resume) curveRaster.begin(ctx, THEME.curve, THEME.curveWidth * dpr);
    const perRun = raster ? Infinity : Math.max(1, Math.floor(CHUNK / grain));
    let run = 0;
    let drawing = resume && openRun;
    const endRun = (): void => {
      simplifier.end();
      if (!raster) ctx.stroke();
    };
    // Within a rectangle, only the segments near it (in a list of their own) are looked at, and of a live
    // region alone only its own; a gap between two of them ends a run, as a segment left out does.
    const list =
      nearRect === null
        ? null
        : part.kind === 'only'
          ? nearRect.liveSegments(part.live, segments)
          : within !== null && coefficients !== null
            ? nearRect.segmentsNear(coefficients, segments, left, right, top, bottom)
            : null;
    for (let c = resume ? from : 0, last = -2, count = list ? list.length : Math.min(to, segments); c < count; c++) {
      const i = list ? list[c]! : c;
      if (list && i !== last + 1 && drawing) {
        endRun();
        drawing = false;
      }
      last = i;
      if (
        !want(segLive(i)) ||
        (budget && !onCanvas(i)) ||
        (hidden !== null && strokeHidden(hidden, samples, coefficients, i, grain, curveReach))
      ) {
        if (drawing) endRun();
        drawing = false;
        continue;
      }
      if (!drawing || run >= perRun) {
        if (drawing) endRun();
        if (!raster) ctx.beginPath();
        const o = 2 * i * grain;
        simplifier.begin(sink, samples[o]!, samples[o + 1]!, tolerance);
        drawing = true;
        run = 0;
      }
      simplifier.run(samples, 2 * i * grain + 2, 2 * (i + 1) * grain);
      run++;
    }
    openCurve = to < segments ? ctx : null;
    openRun = drawing;
    if (!openCurve) {
      if (drawing) endRun();
      curveRaster?.end();
    }
  }
  if (layers.markers && pic.showMarkers && markers.length > 0 && density > 0) {
    if (!pic.markersAlongPath) {
      const runs =
        live === null ? undefined : liveMarkerRuns(live.first, live.last, segments, density, part.kind === 'only');
      drawMarkers(ctx, markers, THEME.markerRadius, THEME.marker, dpr, runs, hidden, 0, 1, layers.range);
    } else if (want(live !== null)) {
      const runs = pic.markerRuns ?? undefined;
      drawMarkers(
        ctx,
        markers,
        THEME.markerRadius,
        THEME.marker,
        dpr,
        runs,
        hidden,
        pic.markerSpacing,
        pic.markerStride,
        layers.range,
      );
    }
  }
  if (layers.opaqueInto) {
    layers.opaqueInto.cells.fill(0);
    layers.opaqueInto.inner.fill(0);
    layers.opaqueInto.inner2.fill(0);
  }
  if (layers.points && budget && snappedDots && n > DOT_BUDGET) {
    let visible = 0;
    for (let i = 0; i < n && visible <= DOT_BUDGET; i++) {
      const p = points[i]!;
      if (p.x >= canvasLeft && p.x <= canvasRight && p.y >= canvasTop && p.y <= canvasBottom) visible++;
    }
    if (visible > DOT_BUDGET) {
      const dot = dotStamp(THEME.pointRadius, THEME.point, THEME.pointStroke, 1.5, dpr);
      const onto = layers.pointsOntoClear === true;
      if ((within !== null || part.kind === 'only') && nearRect !== null) {
        // Only the points near the rectangle, or the few of a live region, in their order (which the stamping
        // composites in).
        const index = Int32Array.from(
          part.kind === 'only'
            ? nearRect.livePoints(part.live.index, n, pic.closed)
            : nearRect.pointsNear(points, left, right, top, bottom),
        );
        const subset = Array.from(index, (i) => points[i]!);
        snappedDots(ctx, subset, (k) => want(pointLive(index[k]!)), dot, dpr, onto, layers.opaqueInto);
        return;
      }
      snappedDots(ctx, points, (i) => want(pointLive(i)), dot, dpr, onto, layers.opaqueInto, layers.range);
      return;
    }
  }
  if (layers.points && n > 0 && !layers.range?.[0]) {
    const dot = dotStamp(THEME.pointRadius, THEME.point, THEME.pointStroke, 1.5, dpr);
    const size = dot.size * px;
    const near = NEAR_POINT * px;
    let lx = -Infinity,
      ly = -Infinity;
    for (let i = 0; i < n; i++) {
      const p = points[i]!;
      if (p.x < left || p.x > right || p.y < top || p.y > bottom || !want(pointLive(i))) continue;
      // A stamp within a sixteenth of a pixel of the one just drawn would cover the same pixels.
      if (budget && Math.abs(p.x - lx) < near && Math.abs(p.y - ly) < near) continue;
      lx = p.x;
      ly = p.y;
      ctx.drawImage(dot.canvas, p.x - size / 2, p.y - size / 2, size, size);
    }
  }
}

/** The world transform's numbers a, e, d, f (scale and offset), with which the two tests below map world px to device px. */
const toDevice = new Float64Array(4);

/**
 * Whether what is drawn within `reach` device px of the world box x0..x1 × y0..y1 lies wholly in blocks that
 * `hidden` covers. (x, y) is a point of the box: most boxes that show are rejected at once, as it lies
 * outside the blocks deep in the hidden part.
 */
function boxHidden(
  hidden: Occluder,
  x: number,
  y: number,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  reach: number,
): boolean {
  const a = toDevice[0]!,
    e = toDevice[1]!,
    d = toDevice[2]!,
    f = toDevice[3]!;
  const sx = a * x + e,
    sy = d * y + f;
  if (!(sx >= 0 && sy >= 0 && sx < hidden.width && sy < hidden.height)) return false;
  if (hidden.inner[(sy >> OCCLUDER_SHIFT) * hidden.stride + (sx >> OCCLUDER_SHIFT)] === 0) return false;
  return occluded(hidden, a * x0 + e - reach, d * y0 + f - reach, a * x1 + e + reach, d * y1 + f + reach);
}

const box = new Float64Array(4);

/**
 * Whether the curve's stroke along segment i (samples i·grain … (i + 1)·grain) is hidden, `reach` its half
 * width and a pixel: its samples' box, or with `coefficients` the segment's exact box, which holds them.
 */
function strokeHidden(
  hidden: Occluder,
  samples: Float64Array,
  coefficients: Float64Array | null,
  i: number,
  grain: number,
  reach: number,
): boolean {
  const first = 2 * i * grain;
  const fx = samples[first]!,
    fy = samples[first + 1]!;
  if (!boxHidden(hidden, fx, fy, fx, fy, fx, fy, 0)) return false;
  if (coefficients !== null) segmentBox(coefficients, i, box);
  else samplesBox(samples, first, 2 * (i + 1) * grain, box);
  return boxHidden(hidden, fx, fy, box[0]!, box[2]!, box[1]!, box[3]!, reach);
}

/** The box of samples first … end (x/y interleaved indices), written to `out` as [x from, x to, y from, y to]. */
function samplesBox(samples: Float64Array, first: number, end: number, out: Float64Array): void {
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity;
  for (let k = first; k <= end; k += 2) {
    const x = samples[k]!;
    const y = samples[k + 1]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  out[0] = x0;
  out[1] = x1;
  out[2] = y0;
  out[3] = y1;
}

/** Samples per stroked run of the curve. */
const CHUNK = 128;
/** A curve of more samples than this is stroked in software (strokeRaster.ts) in the static layer. */
export const RASTER_SAMPLES = 2000;
/** The context whose curve a part (range) left open for the next, and whether with a run open. */
let openCurve: Ctx2D | null = null;
let openRun = false;
/**
 * Control points on the canvas beyond this many are stamped at screen resolution (drawSnappedDots: within an
 * eighth of a device px of their place) rather than resampled one by one.
 */
export const DOT_BUDGET = 200;
/**
 * The stamping at screen resolution (snappedDots.ts), a chunk of its own installed by useSnappedDots: until
 * it is, every control point is stamped one by one, the picture the budget is measured against.
 */
let snappedDots: typeof drawSnappedDots | null = null;
let prepareDots: typeof prepareSnappedDots | null = null;
/** What a redraw `within` a rectangle finds what lies near it with (nearRect.ts); null until installed. */
let nearRect: NearRect | null = null;

/**
 * Installs the stamping at screen resolution for paths of more than DOT_BUDGET points on the canvas, and what
 * redraws of a small rectangle of a large path need (nearRect.ts): until then, `within` still draws only what
 * shows there, but after looking at everything. With the latter come the disc tables drawMarkers draws many
 * markers with (until then one by one) and the software stroke of a long curve (until then the context's).
 */
export function useSnappedDots(
  draw: typeof drawSnappedDots,
  prepare: typeof prepareSnappedDots,
  near: NearRect | null = null,
): void {
  snappedDots = draw;
  prepareDots = prepare;
  nearRect = near;
  useDiscs(near && near.discsFor);
}

/** The helpers useSnappedDots installed for redraws of a small rectangle (null: none yet). */
export function installedNearRect(): NearRect | null {
  return nearRect;
}

/**
 * Makes, for a target of width × height device px, the software rasters a large path draws with (markers;
 * curve and points once the helpers for large documents are installed) ahead of their first use: called while
 * a large document loads, so that its first frame does not pay for them.
 */
export function prepareLargeDrawing(width: number, height: number): void {
  prepareMarkers(width, height, THEME.marker);
  nearRect?.curveRaster.prepare(width, height, THEME.curve);
  prepareDots?.(width, height);
}
/** CSS px: a control point this close to the one drawn just before it is not stamped again. */
const NEAR_POINT = 1 / 16;
const simplifier = createPolylineSimplifier();

/** Highlights the selected control point with a ring and a filled centre (world transform set). */
export function drawSelection(ctx: Ctx2D, p: Point, scale: number): void {
  const px = 1 / scale;
  ctx.beginPath();
  ctx.arc(p.x, p.y, THEME.selectedRadius * px, 0, 2 * Math.PI);
  ctx.strokeStyle = THEME.selected;
  ctx.lineWidth = 2 * px;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(p.x, p.y, THEME.pointRadius * px, 0, 2 * Math.PI);
  ctx.fillStyle = THEME.selected;
  ctx.fill();
}

/** The hint an empty canvas shows, centred (screen transform set; width, height in CSS px). */
export function drawHint(ctx: Ctx2D, text: string, width: number, height: number): void {
  ctx.fillStyle = THEME.hint;
  ctx.font = '16px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, width / 2, height / 2);
}
