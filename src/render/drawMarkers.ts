import { blitScratch } from './blitScratch';
import type { Ctx2D } from './context';
import { OCCLUDER_CELL as CELL, OCCLUDER_SHIFT as CELL_SHIFT, type Occluder } from './occluder';
import { screenBudget } from './screenBudget';

/**
 * The scratch raster the markers are drawn into: a device-px RGBA buffer of the target's size, filled with
 * the marker colour at alpha 0, so a marker only writes alpha bytes. Shared by every call (the static
 * layer and the frame draw one after the other); resized to the target canvas.
 */
interface Raster {
  canvas: OffscreenCanvas;
  ctx: OffscreenCanvasRenderingContext2D;
  image: ImageData;
  words: Uint32Array;
  /** The buffer's empty pixel (marker colour, alpha 0) as one word. */
  empty: number;
  colour: string;
}

let raster: Raster | null = null;

/** Markers beyond this many are drawn from pre-computed discs at 1/SNAP_STEPS px positions (useDiscs). */
const SNAP_BUDGET = 1000;
export const SNAP_STEPS = 4;

/**
 * The coverage of a disc of radius `radius` device px centred at (f/SNAP_STEPS, g/SNAP_STEPS) px into its centre
 * pixel, for each f, g (variant g·SNAP_STEPS + f), over the pixels within `half` of it (row-major, side
 * 2·half + 1), with each row's first and one past its last column with coverage (`spans`, two per row).
 */
export interface Discs {
  readonly radius: number;
  readonly half: number;
  readonly alpha: readonly Uint8Array[];
  readonly spans: readonly Uint8Array[];
}

/**
 * What makes the disc tables for a radius (nearRect.ts's discsFor, in the chunk of the stamping at screen
 * resolution, installed with it by useSnappedDots); until then markers are drawn one by one, the picture the
 * tables are measured against.
 */
let discTables: ((radius: number) => Discs) | null = null;

/** Installs what makes the disc tables (see discTables); null: none. */
export function useDiscs(make: ((radius: number) => Discs) | null): void {
  discTables = make;
}

/**
 * Markers closer than this to the last one drawn, in device px along both axes, are left out: the coverage
 * they would add to an edge pixel is at most NEAR·√2 ≈ 9 % of a pixel more than the drawn disc's, and
 * only where such markers overlap, so markers packed thousands to a pixel (a long path zoomed out) cost
 * what the path's length on screen costs rather than what their number costs.
 */
const NEAR = 1 / 16;

/**
 * How close along a path (world px) markers drawn at `devicePerWorld` device px per world px are when they
 * cannot be told apart: those within NEAR of one drawn are left out (PathModel.setViewport's `near`). 0 when
 * everything is drawn one by one.
 */
export function markerNear(devicePerWorld: number): number {
  return screenBudget.on ? NEAR / devicePerWorld : 0;
}

function rasterFor(width: number, height: number, colour: string): Raster {
  if (raster && raster.canvas.width === width && raster.canvas.height === height && raster.colour === colour)
    return raster;
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  const image = new ImageData(width, height);
  const rgb = Number.parseInt(colour.slice(1), 16);
  // Byte order independent: write one pixel's bytes, read the word back.
  image.data.set([(rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255, 0], 0);
  const words = new Uint32Array(image.data.buffer);
  const empty = words[0]!;
  words.fill(empty);
  raster = { canvas, ctx, image, words, empty, colour };
  return raster;
}

/**
 * Makes the markers' raster for a target of width × height device px in `colour` ahead of its first use, and
 * has the browser give its canvas pixels (a one-pixel put), so that a large document's first frame does not
 * pay for them.
 */
export function prepareMarkers(width: number, height: number, colour: string): void {
  const r = rasterFor(width, height, colour);
  r.ctx.putImageData(r.image, 0, 0, 0, 0, 1, 1);
}

/** The one run [0, count) that stands for every marker (rewritten per call). */
const EVERY = new Int32Array(2);

/**
 * The context a part of the markers (drawMarkers' `range`) left its drawing open for, and what the next part
 * goes on from: the box written so far (x0, y0, x1, y1, device px, exclusive ends) and the last disc's centre,
 * in device px and in 1/SNAP_STEPS px.
 */
let openFor: Ctx2D | null = null;
type Carried = [x0: number, y0: number, x1: number, y1: number, lx: number, ly: number, lqx: number, lqy: number];
let carried: Carried = [0, 0, 0, 0, 0, 0, 0, 0];

/** Empties box x0..x1 × y0..y1 (device px, exclusive ends) of `r` again. */
function clearBox(r: Raster, [x0, y0, x1, y1]: Carried): void {
  const W = r.canvas.width;
  for (let y = y0; y < y1; y++) r.words.fill(r.empty, y * W + x0, y * W + x1);
}

/**
 * Draws round markers of `radius` CSS px in `colour` ('#rrggbb') at the world points `markers` (x/y
 * interleaved), the ones `keep` accepts (all when omitted): a test of the marker index k, or runs ([from, to)
 * index pairs, ascending and disjoint, as PathModel.markerRuns) whose markers alone are visited, so that
 * the few current markers of a long path during a drag cost their own count, not the path's — with the
 * context's current world transform (scale and offset, no rotation). The discs are rasterised in software
 * into a reused buffer (coverage-antialiased at their exact sub-pixel position; overlapping discs take the larger
 * coverage) and composited in one drawImage: thousands of markers cost about a millisecond and a half,
 * where as many stamped or filled dots cost 10–20 ms in a software-rendering browser. Beyond SNAP_BUDGET
 * markers, a marker centred deep inside the blocks that `hiddenBy` (made for this canvas) says a layer drawn
 * later covers is left out, with the markers after it that `spacing` (world px, an upper bound on the distance
 * between consecutive markers; 0: none known) puts within a block of it; with `spacing`, the markers after
 * one off the canvas that cannot have reached it yet are passed over unread. With runs and a `stride` > 1,
 * only the markers in them whose index is a multiple of it are read (the others are not current: see
 * PathModel.markerStride). With `range`, only markers from … to − 1 (drawPath's range: parts that give the pixels
 * of one call; to: Infinity for the last part).
 */
export function drawMarkers(
  ctx: Ctx2D,
  markers: Float64Array,
  radius: number,
  colour: string,
  dpr: number,
  keep?: ((k: number) => boolean) | Int32Array,
  hiddenBy?: Occluder | null,
  spacing = 0,
  stride = 1,
  [first, last]: readonly [number, number] = [0, Infinity],
): void {
  const W = ctx.canvas.width;
  const H = ctx.canvas.height;
  const hidden = hiddenBy?.width === W && hiddenBy.height === H ? hiddenBy : null;
  // Gone on with only on the context and raster it was left open on (prepareMarkers may have made a new one).
  const resume = first > 0 && openFor === ctx && raster!.canvas.width === W && raster!.canvas.height === H;
  // A drawing left open and not gone on with (something drawn meanwhile) is emptied first.
  if (openFor && !resume) clearBox(raster!, carried);
  const r = rasterFor(W, H, colour);
  const data = r.image.data;
  // The transform's numbers read once: each read of a DOMMatrix attribute is a call into the browser.
  const t = ctx.getTransform();
  const ta = t.a,
    te = t.e,
    td = t.d,
    tf = t.f;
  const R = radius * dpr;
  const reach = R + 1;
  const budget = screenBudget.on;
  const discs = budget && markers.length / 2 > SNAP_BUDGET && discTables !== null ? discTables(R) : null;
  const inner = discs !== null && hidden !== null && R + 1.5 < CELL ? hidden.inner : null;
  const inner2 = inner !== null ? hidden!.inner2 : null;
  const near = budget ? NEAR : 0;
  // The box written, the last disc rasterised (device px: a marker within NEAR of it adds (almost) nothing and
  // is skipped) and where it was centred (1/SNAP_STEPS px): as a part before left them, or none yet.
  let [x0, y0, x1, y1, lx, ly, lqx, lqy]: Carried = resume ? carried : [W, H, 0, 0, -Infinity, -Infinity, NaN, NaN];
  const count = markers.length / 2;
  const test = typeof keep === 'function' ? keep : null;
  let runs = keep instanceof Int32Array ? keep : null;
  // Markers that follow one centred in an inner2 block and lie less than a block from it are hidden too:
  // consecutive markers are at most `spacing` world px apart, so the next `jump` are.
  const jump = spacing > 0 && test === null ? Math.max(0, Math.ceil(CELL / (spacing * Math.abs(ta))) - 1) : 0;
  // Markers after one that lies off the canvas, `out` device px beyond its reach, are off it too while
  // consecutive markers, at most `spacing` world px apart, cannot have come back.
  const step = budget && spacing > 0 && test === null ? spacing * Math.abs(ta) : 0;
  // And the markers after one drawn that lie within NEAR of it are left out without being looked at.
  const nearJump =
    discs !== null && spacing > 0 && test === null ? Math.max(0, Math.ceil(NEAR / (spacing * Math.abs(ta))) - 1) : 0;
  if (runs === null) {
    EVERY[1] = count;
    runs = EVERY;
  }
  for (let p = 0; p + 1 < runs.length; p += 2) {
    const to = Math.min(count, last, runs[p + 1]!);
    for (let k = Math.max(resume ? first : 0, runs[p]!); k < to; k++) {
      if (stride > 1 && k % stride !== 0) {
        k += stride - (k % stride);
        if (k >= to) break;
      }
      if (test && !test(k)) continue;
      const cx = ta * markers[2 * k]! + te;
      const cy = td * markers[2 * k + 1]! + tf;
      if (step > 0) {
        const out = Math.max(-(cx + reach + 1), cx - reach - 1 - W, -(cy + reach + 1), cy - reach - 1 - H);
        if (out > 0) {
          k += Math.ceil(out / step) - 1;
          continue;
        }
      }
      if (Math.abs(cx - lx) < near && Math.abs(cy - ly) < near) continue;
      // Deep in what `hiddenBy` covers, one look-up: the disc lies within a block of its centre's.
      if (inner !== null && cx >= 0 && cy >= 0 && cx < W && cy < H) {
        const cell = (cy >> CELL_SHIFT) * hidden!.stride + (cx >> CELL_SHIFT);
        if (inner[cell] === 1) {
          if (inner2![cell] === 1) k += jump;
          continue;
        }
      }
      // The pixels whose centres lie within R + 0.5 of the centre (the others get no coverage).
      const ax = Math.max(0, Math.floor(cx - reach)),
        bx = Math.min(W, Math.ceil(cx + R) + 1);
      const ay = Math.max(0, Math.floor(cy - reach)),
        by = Math.min(H, Math.ceil(cy + R) + 1);
      if (ax >= bx || ay >= by) continue;
      lx = cx;
      ly = cy;
      if (ax < x0) x0 = ax;
      if (ay < y0) y0 = ay;
      if (bx > x1) x1 = bx;
      if (by > y1) y1 = by;
      if (discs !== null) {
        // The disc centred on the nearest 1/SNAP_STEPS of a pixel, from the table.
        const qx = Math.round(cx * SNAP_STEPS);
        const qy = Math.round(cy * SNAP_STEPS);
        // The disc rasterised last, again: it adds nothing (overlapping discs take the larger coverage).
        if (qx === lqx && qy === lqy) {
          k += nearJump;
          continue;
        }
        lqx = qx;
        lqy = qy;
        const ix = Math.floor(qx / SNAP_STEPS);
        const iy = Math.floor(qy / SNAP_STEPS);
        const variant = (qy - iy * SNAP_STEPS) * SNAP_STEPS + (qx - ix * SNAP_STEPS);
        const disc = discs.alpha[variant]!;
        const span = discs.spans[variant]!;
        const h = discs.half;
        const side = 2 * h + 1;
        const sx = Math.max(0, ix - h),
          ex = Math.min(W, ix + h + 1);
        const sy = Math.max(0, iy - h),
          ey = Math.min(H, iy + h + 1);
        if (sx < x0) x0 = sx;
        if (sy < y0) y0 = sy;
        if (ex > x1) x1 = ex;
        if (ey > y1) y1 = ey;
        for (let y = sy; y < ey; y++) {
          const py = y - iy + h;
          const from = Math.max(sx, ix - h + span[2 * py]!);
          const to = Math.min(ex, ix - h + span[2 * py + 1]!);
          let j = py * side + (from - ix + h);
          let i = 4 * (y * W + from) + 3;
          for (let x = from; x < to; x++, j++, i += 4) {
            const a = disc[j]!;
            if (a > data[i]!) data[i] = a;
          }
        }
        k += nearJump;
        continue;
      }
      for (let y = ay; y < by; y++) {
        const dy = y + 0.5 - cy;
        for (let x = ax; x < bx; x++) {
          const dx = x + 0.5 - cx;
          // Coverage of the pixel by the disc, linear over the last pixel of its edge.
          const c = R + 0.5 - Math.sqrt(dx * dx + dy * dy);
          if (c <= 0) continue;
          const a = c >= 1 ? 255 : (c * 255 + 0.5) | 0;
          const i = 4 * (y * W + x) + 3;
          if (a > data[i]!) data[i] = a;
        }
      }
    }
  }
  carried = [x0, y0, x1, y1, lx, ly, lqx, lqy];
  openFor = last < count ? ctx : null;
  if (openFor) return;
  blitScratch(ctx, r, x0, y0, x1, y1);
  // Cleared now, in the task that wrote it, not at the next call: after a full redraw of a large path that is
  // most of the canvas, which the first frame of a drag would otherwise pay for.
  clearBox(r, carried);
}
