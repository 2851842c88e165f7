/**
 * @file What a redraw of a small rectangle of a large document needs (drawPath's `within`, the static layer's
 * press): the segments, edges and points near it found in loops of their own, so that it costs little more
 * than what it shows, and the rectangle a live region's leaving out changes, redrawn there. In the chunk of
 * the stamping at screen resolution (snappedDots.ts), and installed with it (useSnappedDots): until it is, a
 * press redraws the whole layer. With them come the markers' hidden test and disc tables (drawMarkers), and
 * the software stroke of a long curve (strokeRaster.ts).
 */
import type { Point } from '../spline';
import type { View } from '../view';
import { setScreenTransform, setWorldTransform } from './context';
import { drawGrid } from './drawGrid';
import { SNAP_STEPS, type Discs } from './drawMarkers';
import { createStrokeRaster } from './strokeRaster';
import { drawPath, LIVE_POINT_REACH, pathLayers, type LiveRegion, type PathPicture } from './drawPath';
import type { HiddenBox, WorldRect } from '../path';
import { segmentMayMeet } from '../path/segmentBound';
import { OCCLUDER_CELL, OCCLUDER_SHIFT, occluded, type Occluder } from './occluder';
import { THEME } from './theme';

/**
 * The indices a drawing `within` a rectangle looks at (segmentsNear, edgesNear, pointsNear, livePoints),
 * ascending: each returns a view of this buffer, grown as needed and reused, valid until the next call.
 */
let near = new Int32Array(1024);

function nearFor(count: number): Int32Array {
  if (near.length < count) near = new Int32Array(count);
  return near;
}

/**
 * The segments of a curve with power-basis `c` (`count` of them) that may meet left … right × top … bottom
 * (world px, segmentMayMeet): a few operations each, in a loop of its own, so that a small rectangle costs
 * little more than the segments near it.
 */
function segmentsNear(
  c: Float64Array,
  count: number,
  left: number,
  right: number,
  top: number,
  bottom: number,
): Int32Array {
  const out = nearFor(count);
  let m = 0;
  for (let i = 0; i < count; i++) if (segmentMayMeet(c, i, left, right, top, bottom)) out[m++] = i;
  return out.subarray(0, m);
}

/** The edges j = 0 … edges − 1 (from points[j] to the next) whose box meets the rectangle. */
function edgesNear(
  points: readonly Point[],
  edges: number,
  left: number,
  right: number,
  top: number,
  bottom: number,
): Int32Array {
  const out = nearFor(edges);
  const n = points.length;
  let m = 0;
  for (let j = 0; j < edges; j++) {
    const a = points[j]!;
    const b = points[j + 1 === n ? 0 : j + 1]!;
    if ((a.x < left && b.x < left) || (a.x > right && b.x > right)) continue;
    if ((a.y < top && b.y < top) || (a.y > bottom && b.y > bottom)) continue;
    out[m++] = j;
  }
  return out.subarray(0, m);
}

/** The points drawn live with point `index` of `n` (pointLive: LIVE_POINT_REACH either side), ascending. */
function livePoints(index: number, n: number, closed: boolean): Int32Array {
  const found: number[] = [];
  for (let d = -LIVE_POINT_REACH; d <= LIVE_POINT_REACH; d++) {
    const i = closed ? (((index + d) % n) + n) % n : index + d;
    if (i >= 0 && i < n && !found.includes(i)) found.push(i);
  }
  found.sort((a, b) => a - b);
  const out = nearFor(found.length);
  out.set(found);
  return out.subarray(0, found.length);
}

/** The segments of live region `live`'s curve (first … last, wrapping past the last of `count`), ascending. */
function liveSegments(live: LiveRegion, count: number): Int32Array {
  const span = live.last < live.first ? 0 : Math.min(count, live.last - live.first + 1);
  const out = nearFor(span);
  for (let d = 0; d < span; d++) out[d] = span === count ? d : (((live.first + d) % count) + count) % count;
  return out.subarray(0, span).sort();
}

/** The polygon edges (`edges` of them, edge j from point j to the next) at either side of point `index` of `n`. */
function liveEdges(index: number, n: number, edges: number, closed: boolean): Int32Array {
  const out = nearFor(2);
  let m = 0;
  for (const j of [closed ? (index - 1 + n) % n : index - 1, index])
    if (j >= 0 && j < edges && (m === 0 || out[0] !== j)) out[m++] = j;
  return out.subarray(0, m).sort();
}

/** The points in the rectangle. */
function pointsNear(points: readonly Point[], left: number, right: number, top: number, bottom: number): Int32Array {
  const out = nearFor(points.length);
  let m = 0;
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    if (p.x >= left && p.x <= right && p.y >= top && p.y <= bottom) out[m++] = i;
  }
  return out.subarray(0, m);
}

/** Per points array: the polygon's length up to each edge (element j: edges 0 … j − 1), for polygonLengths. */
const polygonLengthsOf = new WeakMap<readonly Point[], Float64Array>();

/** The lengths up to each of the `edges` edges of the polygon through `points`, and their sum (made once per array). */
function polygonLengths(points: readonly Point[], edges: number): Float64Array {
  let lengths = polygonLengthsOf.get(points);
  if (lengths?.length !== edges + 1) {
    lengths = new Float64Array(edges + 1);
    const n = points.length;
    for (let j = 0; j < edges; j++) {
      const a = points[j]!;
      const b = points[(j + 1) % n]!;
      lengths[j + 1] = lengths[j]! + Math.hypot(b.x - a.x, b.y - a.y);
    }
    polygonLengthsOf.set(points, lengths);
  }
  return lengths;
}

/**
 * The device-px rectangle (x0, y0, x1, y1, exclusive ends, within w × h) of what leaving `live` out of the
 * picture changes, world transform `view` at `dpr`: its curve segments, the polygon edges on either side of
 * its point, and the stamps of the points drawn live with it (LIVE_POINT_REACH, reaching `stampReach` device
 * px from their centres), each with its reach.
 */
function liveRect(
  pic: PathPicture,
  live: LiveRegion,
  view: View,
  dpr: number,
  w: number,
  h: number,
  stampReach: number,
): [number, number, number, number] {
  const k = dpr * view.scale,
    ox = dpr * view.offsetX,
    oy = dpr * view.offsetY;
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  const add = (x: number, y: number, reach: number): void => {
    const sx = k * x + ox,
      sy = k * y + oy;
    x0 = Math.min(x0, sx - reach);
    x1 = Math.max(x1, sx + reach);
    y0 = Math.min(y0, sy - reach);
    y1 = Math.max(y1, sy + reach);
  };
  const { points, samples, grain, closed } = pic;
  const lineReach = (Math.max(THEME.curveWidth, THEME.polygonWidth) / 2 + 1) * dpr + 1;
  const segments = samples.length >= 4 ? (samples.length / 2 - 1) / grain : 0;
  for (let r = live.first; r <= live.last && segments > 0; r++) {
    const i = r % segments;
    for (let j = 2 * i * grain; j <= 2 * (i + 1) * grain; j += 2) add(samples[j]!, samples[j + 1]!, lineReach);
  }
  // The polygon's edges on either side of the point end at its neighbours, which are among the live points.
  const reach = Math.max(stampReach, lineReach);
  for (const i of livePoints(live.index, points.length, closed)) add(points[i]!.x, points[i]!.y, reach);
  return [
    Math.max(0, Math.floor(x0)),
    Math.max(0, Math.floor(y0)),
    Math.min(w, Math.ceil(x1)),
    Math.min(h, Math.ceil(y1)),
  ];
}

/**
 * Marks the blocks of `occluder` that device-px rectangle r touches as not opaque, with the inner blocks that
 * counted on them (one and two blocks further: see snappedDots' settle).
 */
function uncover(occluder: Occluder, r: readonly [number, number, number, number]): void {
  const { cells, inner, inner2, stride } = occluder;
  const rows = cells.length / stride;
  const clear = (cells: Uint8Array, grow: number): void => {
    const c0 = Math.max(0, (r[0] >> OCCLUDER_SHIFT) - grow),
      c1 = Math.min(stride - 1, ((r[2] - 1) >> OCCLUDER_SHIFT) + grow);
    const r0 = Math.max(0, (r[1] >> OCCLUDER_SHIFT) - grow),
      r1 = Math.min(rows - 1, ((r[3] - 1) >> OCCLUDER_SHIFT) + grow);
    for (let row = r0; row <= r1; row++) cells.fill(0, row * stride + c0, row * stride + c1 + 1);
  };
  clear(cells, 0);
  clear(inner, 1);
  clear(inner2, 2);
}

/** Saves `c`'s state, then clips it to device-px rectangle r with the identity transform set. */
function clipTo(c: OffscreenCanvasRenderingContext2D, r: readonly [number, number, number, number]): void {
  c.save();
  c.setTransform(1, 0, 0, 1, 0, 0);
  c.beginPath();
  c.rect(r[0], r[1], r[2] - r[0], r[3] - r[1]);
  c.clip();
}

/** What the static layer's press draws for: its scene's picture, view, canvas size and live region. */
interface PatchScene {
  readonly picture: PathPicture;
  readonly view: View;
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
  readonly live: LiveRegion | null;
}

/** How far a marker reaches from its centre, device px at `dpr`: its disc and a pixel of anti-aliasing (hiddenUnder). */
const markerReach = (dpr: number): number => (THEME.markerRadius + 1.5) * dpr;

/**
 * Redraws, for scene `s`, the rectangle its live region's leaving out changes (liveRect; points stamped
 * `stampReach` device px) of the static layer's canvases, each as the whole is drawn there, clipped to it: the
 * control points but the live ones (what they covered in `occluder` no longer counts as hidden), then the
 * base (background, grid, polygon) and the kept base and curve (`lines`) under them. With `held` (the part of
 * the points canvas that holds points: x0, y0, x1, y1, widened to the rectangle), the region is drawn back in
 * rather than left out (its drag over, where its points are now); `occluder` is then left as it is, which
 * leaves out less than it could (the points only add opacity there). Returns, when the region was left out, the
 * world rectangle outside which the hidden test of the points canvas so drawn (hiddenUnder) says what the one
 * before said, for any box and with the region's point moving: what a marker's box reaches of the blocks the
 * rectangle uncovered, or of those the live points' stamps reach (PathModel.setHidden's `changed`); null otherwise.
 */
function patchRect(
  s: PatchScene,
  stampReach: number,
  points: OffscreenCanvasRenderingContext2D,
  occluder: Occluder,
  base: OffscreenCanvas,
  baseCtx: OffscreenCanvasRenderingContext2D,
  lines: OffscreenCanvasRenderingContext2D,
  held: number[] | null,
): WorldRect | null {
  const pic = s.picture;
  const rect = liveRect(pic, s.live!, s.view, s.dpr, base.width, base.height, stampReach);
  const [x0, y0, x1, y1] = rect;
  if (x1 <= x0 || y1 <= y0) return null;
  const restore = held !== null;
  if (restore) {
    // The moved points may lie beyond the part of the points canvas that held points.
    held[0] = Math.min(held[0]!, x0);
    held[1] = Math.min(held[1]!, y0);
    held[2] = Math.max(held[2]!, x1);
    held[3] = Math.max(held[3]!, y1);
  }
  const part = restore ? ({ kind: 'all' } as const) : ({ kind: 'except', live: s.live! } as const);
  const scale = s.view.scale;
  const layers = (lines: boolean, curve: boolean) =>
    pathLayers({
      lines,
      polygon: lines && !curve,
      curve,
      markers: false,
      points: !lines,
      hiddenBy: lines ? occluder : null,
      within: rect,
    });
  clipTo(points, rect);
  points.clearRect(x0, y0, x1 - x0, y1 - y0);
  setWorldTransform(points, s.view, s.dpr);
  drawPath(points, pic, scale, s.dpr, part, layers(false, false));
  points.restore();
  if (!restore) uncover(occluder, rect);
  clipTo(baseCtx, rect);
  baseCtx.fillStyle = THEME.background;
  baseCtx.fillRect(x0, y0, x1 - x0, y1 - y0);
  setScreenTransform(baseCtx, s.dpr);
  drawGrid(baseCtx, s.view, s.width, s.height);
  setWorldTransform(baseCtx, s.view, s.dpr);
  drawPath(baseCtx, pic, scale, s.dpr, part, layers(true, false));
  baseCtx.restore();
  clipTo(lines, rect);
  lines.drawImage(base, x0, y0, x1 - x0, y1 - y0, x0, y0, x1 - x0, y1 - y0);
  setWorldTransform(lines, s.view, s.dpr);
  drawPath(lines, pic, scale, s.dpr, part, layers(true, true));
  lines.restore();
  // Rasterised now, in this task (a one-pixel read-back), rather than when the next frame first copies them: on
  // the heaviest document the first frame after a press then took 22–26 ms, not 29–48 ms.
  points.getImageData(0, 0, 1, 1);
  lines.getImageData(0, 0, 1, 1);
  if (restore) return null;
  // The blocks uncovered lie within a block of the rectangle, and so do the live points' stamps with theirs
  // (they are inside it); a box counts what its markers reach; a pixel more against rounding.
  const grow = OCCLUDER_CELL + markerReach(s.dpr) + 1;
  const k = s.dpr * s.view.scale,
    ox = s.dpr * s.view.offsetX,
    oy = s.dpr * s.view.offsetY;
  return {
    left: (x0 - grow - ox) / k,
    top: (y0 - grow - oy) / k,
    right: (x1 + grow - ox) / k,
    bottom: (y1 + grow - oy) / k,
  };
}

/**
 * PathModel's hidden test (setHidden) for a points canvas drawn for scene `s`, opaque where `opaque` says, its
 * stamps reaching `stampReach` device px: whether a marker anywhere in a world box would lie under it, not
 * counting what the moving point and the points drawn live with it covered.
 */
function hiddenUnder(s: PatchScene, opaque: Occluder, stampReach: number): HiddenBox {
  // World px to this canvas's device px, and a marker's reach there (its disc and a pixel of anti-aliasing).
  const k = s.dpr * s.view.scale,
    ox = s.dpr * s.view.offsetX,
    oy = s.dpr * s.view.offsetY;
  const reach = markerReach(s.dpr);
  // A moving point's stamp, and those of the points drawn live with it, reach this far into the blocks
  // around them: what they made opaque there is not counted.
  const liveReach = stampReach + OCCLUDER_CELL;
  const { points, closed } = s.picture;
  const n = points.length;
  return (left, top, right, bottom, moving) => {
    const x0 = k * left + ox - reach,
      y0 = k * top + oy - reach,
      x1 = k * right + ox + reach,
      y1 = k * bottom + oy + reach;
    for (let d = -LIVE_POINT_REACH; moving >= 0 && d <= LIVE_POINT_REACH; d++) {
      const p = points[closed ? (moving + d + n) % n : moving + d];
      if (!p) continue;
      const cx = k * p.x + ox,
        cy = k * p.y + oy;
      if (cx + liveReach >= x0 && cx - liveReach <= x1 && cy + liveReach >= y0 && cy - liveReach <= y1) {
        return false;
      }
    }
    return occluded(opaque, x0, y0, x1, y1);
  };
}

let discCache: Discs | null = null;

/**
 * The disc tables drawMarkers draws markers with beyond its budget (Discs): the same coverage its exact loop
 * computes for a disc of radius R device px, with the centre moved by at most 1/(2·SNAP_STEPS) px, so that a
 * marker costs a table look-up per pixel instead of a square root. Kept for the last radius asked for.
 */
function discsFor(R: number): Discs {
  if (discCache?.radius === R) return discCache;
  const half = Math.ceil(R + 1);
  const side = 2 * half + 1;
  const alpha: Uint8Array[] = [];
  /** Per variant and row, the first and one past the last column with coverage (the rest adds nothing). */
  const spans: Uint8Array[] = [];
  for (let g = 0; g < SNAP_STEPS; g++) {
    for (let f = 0; f < SNAP_STEPS; f++) {
      const table = new Uint8Array(side * side);
      for (let py = 0; py < side; py++) {
        const dy = py - half + 0.5 - g / SNAP_STEPS;
        for (let px = 0; px < side; px++) {
          const dx = px - half + 0.5 - f / SNAP_STEPS;
          const c = R + 0.5 - Math.sqrt(dx * dx + dy * dy);
          table[py * side + px] = c <= 0 ? 0 : c >= 1 ? 255 : (c * 255 + 0.5) | 0;
        }
      }
      alpha.push(table);
      const span = new Uint8Array(2 * side);
      for (let py = 0; py < side; py++) {
        let a = 0;
        let b = side;
        while (a < side && table[py * side + a] === 0) a++;
        while (b > a && table[py * side + b - 1] === 0) b--;
        span[2 * py] = a;
        span[2 * py + 1] = b;
      }
      spans.push(span);
    }
  }
  discCache = { radius: R, half, alpha, spans };
  return discCache;
}

/** The helpers above, as one record (drawPath's useSnappedDots installs it). */
export const NEAR_RECT = {
  segmentsNear,
  edgesNear,
  pointsNear,
  livePoints,
  liveSegments,
  liveEdges,
  polygonLengths,
  patchRect,
  hiddenUnder,
  discsFor,
  /** The software stroke a long curve is drawn with (drawPath's RASTER_SAMPLES). */
  curveRaster: createStrokeRaster(),
};
export type NearRect = typeof NEAR_RECT;
