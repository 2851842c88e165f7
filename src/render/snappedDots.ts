import type { Point } from '../spline';
import { blitScratch } from './blitScratch';
import type { Ctx2D } from './context';
import type { DotStamp } from './dotStamp';
import { OCCLUDER_CELL, OCCLUDER_SHIFT, type Occluder } from './occluder';

// Installed with the stamping (drawPath's useSnappedDots): what a redraw of a small rectangle of a large path needs.
export { NEAR_RECT } from './nearRect';

/** Sub-pixel positions per device px along each axis that the snapped stamps are drawn for. */
const STEPS = 4;

interface Variants {
  readonly key: string;
  /** STEPS × STEPS stamps' RGBA bytes (straight alpha), the dot's centre at (half + fx/STEPS, half + fy/STEPS), index fy·STEPS + fx. */
  readonly stamps: Uint8ClampedArray[];
  /** The same stamps' pixels as 32-bit words (one per pixel, the platform's byte order), for whole-pixel copies. */
  readonly words: Uint32Array[];
  /** Per stamp and row, the first and one past the last column of non-transparent pixels (a disc's row is one run). */
  readonly spans: Uint8Array[];
  /** Half the stamp's side, device px, a whole number (the side is 2·half + 1). */
  readonly half: number;
  readonly source: OffscreenCanvas;
}

let variants: Variants | null = null;

function variantsFor(dot: DotStamp, dpr: number): Variants {
  const key = `${dot.size}|${dpr}`;
  if (variants?.key === key && variants.source === dot.canvas) return variants;
  const half = Math.round((dot.size * dpr) / 2);
  const side = 2 * half + 1;
  const canvas = new OffscreenCanvas(side, side);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  const stamps: Uint8ClampedArray[] = [];
  for (let fy = 0; fy < STEPS; fy++) {
    for (let fx = 0; fx < STEPS; fx++) {
      ctx.clearRect(0, 0, side, side);
      // The stamp resampled at the sub-pixel offset, as drawPath's drawImage draws it.
      ctx.drawImage(dot.canvas, fx / STEPS, fy / STEPS, 2 * half, 2 * half);
      stamps.push(ctx.getImageData(0, 0, side, side).data);
    }
  }
  const spans = stamps.map((stamp) => {
    const span = new Uint8Array(2 * side);
    for (let y = 0; y < side; y++) {
      let a = 0;
      let b = side;
      while (a < side && stamp[4 * (y * side + a) + 3] === 0) a++;
      while (b > a && stamp[4 * (y * side + b - 1) + 3] === 0) b--;
      span[2 * y] = a;
      span[2 * y + 1] = b;
    }
    return span;
  });
  variants = { key, source: dot.canvas, stamps, words: stamps.map((b) => new Uint32Array(b.buffer)), spans, half };
  return variants;
}

/** Sets `to[k]` to 1 where block k and its eight neighbours are 1 in `from` (never on the canvas's edge). */
function erode(from: Uint8Array, to: Uint8Array, stride: number): void {
  const rows = from.length / stride;
  to.fill(0);
  for (let r = 1; r < rows - 1; r++) {
    for (let c = 1; c < stride - 1; c++) {
      const k = r * stride + c;
      to[k] =
        from[k - stride - 1]! &
        from[k - stride]! &
        from[k - stride + 1]! &
        from[k - 1]! &
        from[k]! &
        from[k + 1]! &
        from[k + stride - 1]! &
        from[k + stride]! &
        from[k + stride + 1]!;
    }
  }
}

/** Sets `occluder.inner` and `inner2` from its cells. */
export function settle(occluder: Occluder): void {
  erode(occluder.cells, occluder.inner, occluder.stride);
  erode(occluder.inner, occluder.inner2, occluder.stride);
}

/** The scratch raster the dots are composited into, the target's size: transparent between calls. */
let scratch: {
  canvas: OffscreenCanvas;
  ctx: OffscreenCanvasRenderingContext2D;
  image: ImageData;
  words: Uint32Array;
  /** One bit per pixel, 32 to a word, row by row (`stride` words a row): set where the pixel is opaque. */
  opaque: Uint32Array;
  stride: number;
  /** Per OCCLUDER_CELL-square block of pixels (`cellStride` a row), how many of its pixels are opaque. */
  cells: Uint8Array;
  cellStride: number;
} | null = null;

/** The scratch raster for a target of W × H device px, made when the size changes. */
function scratchFor(W: number, H: number): NonNullable<typeof scratch> {
  if (scratch?.canvas.width !== W || scratch.canvas.height !== H) {
    const canvas = new OffscreenCanvas(W, H);
    const c = canvas.getContext('2d');
    if (!c) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
    const image = new ImageData(W, H);
    const stride = Math.ceil(W / 32);
    const cellStride = Math.ceil(W / OCCLUDER_CELL);
    scratch = {
      canvas,
      ctx: c,
      image,
      words: new Uint32Array(image.data.buffer),
      opaque: new Uint32Array(stride * H),
      stride,
      cells: new Uint8Array(cellStride * Math.ceil(H / OCCLUDER_CELL)),
      cellStride,
    };
  }
  return scratch;
}

/**
 * The context a part of the dots (drawSnappedDots' `range`) left its drawing open for, and what the next part
 * goes on from: the box written so far (x0, y0, x1, y1, device px, exclusive ends) and the last dot's place
 * (1/STEPS px). The scratch's pixels, opaque bits and block counts stay as that part left them.
 */
let openFor: Ctx2D | null = null;
type Carried = [x0: number, y0: number, x1: number, y1: number, lastX: number, lastY: number];
let carried: Carried = [0, 0, 0, 0, 0, 0];

/** Empties box x0..x1 × y0..y1 (device px, exclusive ends) of the scratch raster `r` again. */
function clearBox(r: NonNullable<typeof scratch>, [x0, y0, x1, y1]: Carried): void {
  const W = r.canvas.width;
  for (let y = y0; y < y1; y++) {
    r.words.fill(0, y * W + x0, y * W + x1);
    r.opaque.fill(0, y * r.stride + (x0 >> 5), y * r.stride + ((x1 + 31) >> 5));
  }
}

/**
 * Makes the scratch raster for a target of width × height device px ahead of its first use, and has the
 * browser give its canvas pixels (a one-pixel put): a large document's first frame then does not pay for them.
 */
export function prepareSnappedDots(width: number, height: number): void {
  const r = scratchFor(width, height);
  r.ctx.putImageData(r.image, 0, 0, 0, 0, 1, 1);
}

/**
 * Draws the control points `points[i]` that `keep(i)` accepts as the stamp `dot` at screen resolution, for
 * paths with more points on screen than drawImage calls can keep up with: each dot is one of STEPS × STEPS
 * pre-resampled sub-pixel variants of the stamp (so within 1/(2·STEPS) of a device px of its place),
 * composited in software into a scratch raster, which is then drawn in one drawImage. The result is that of
 * drawing the dots one by one, in order, source-over (which is associative); a dot at the very place of the
 * one before it is skipped. The dots are composited front to back — the last first, each under what is there
 * (the same operator with the operands' roles swapped) — so that a pixel once opaque is final: a bitmap of
 * opaque pixels lets each row of a stamp skip them 32 at a time, and a dot costs the pixels it still changes
 * plus a test per row, not its whole area, however many dots overlap (a long path zoomed out stacks about a
 * hundred on each pixel). The context carries the world transform (scale and offset, no rotation); it is
 * left as it was. With `ontoClear` (the context transparent wherever a dot can land), the raster is put on it
 * instead (putImageData: the same pixels as drawing it over transparent ones, without the composite).
 * `opaqueInto`, when given (for a canvas of the context's size), is set to where the dots left the pixels
 * opaque, for what is drawn under them to leave out (occluder.ts). With `range`, only the points from to − 1 down
 * to from (drawPath's range: parts that give the pixels of one call, the last part from 0).
 */
export function drawSnappedDots(
  ctx: Ctx2D,
  points: readonly Point[],
  keep: (i: number) => boolean,
  dot: DotStamp,
  dpr: number,
  ontoClear = false,
  opaqueInto?: Occluder,
  [first, last]: readonly [number, number] = [0, Infinity],
): void {
  const { stamps, words, spans, half } = variantsFor(dot, dpr);
  const side = 2 * half + 1;
  // The transform's numbers read once: each read of a DOMMatrix attribute is a call into the browser.
  const t = ctx.getTransform();
  const ta = t.a,
    te = t.e,
    td = t.d,
    tf = t.f;
  const W = ctx.canvas.width;
  const H = ctx.canvas.height;
  // Gone on with only on the context and scratch it was left open on (prepareSnappedDots may have made another).
  const resume = last < points.length && openFor === ctx && scratch!.canvas.width === W && scratch!.canvas.height === H;
  // A drawing left open and not gone on with (something drawn meanwhile) is emptied first.
  if (openFor && !resume) clearBox(scratch!, carried);
  const r = scratchFor(W, H);
  const data = r.image.data;
  const out = r.words;
  const { opaque, stride, cells, cellStride } = r;
  if (!resume) cells.fill(0);
  // The box written and the last dot's place: as a part before left them, or none yet.
  let [x0, y0, x1, y1, lastX, lastY]: Carried = resume ? carried : [W, H, 0, 0, NaN, NaN];
  for (let i = (resume ? last : points.length) - 1; i >= first; i--) {
    const p = points[i]!;
    const qx = Math.round((ta * p.x + te) * STEPS);
    const qy = Math.round((td * p.y + tf) * STEPS);
    // Runs of dots at one place (with none drawn between) are drawn once, whichever end they are met from.
    if (qx === lastX && qy === lastY) continue;
    const ix = Math.floor(qx / STEPS) - half;
    const iy = Math.floor(qy / STEPS) - half;
    if (ix + side <= 0 || iy + side <= 0 || ix >= W || iy >= H || !keep(i)) continue;
    lastX = qx;
    lastY = qy;
    const variant = (qy - (iy + half) * STEPS) * STEPS + (qx - (ix + half) * STEPS);
    const stamp = stamps[variant]!;
    const stampWords = words[variant]!;
    const span = spans[variant]!;
    const ay = Math.max(0, iy),
      by = Math.min(H, iy + side);
    for (let y = ay; y < by; y++) {
      const row = y - iy;
      const from = Math.max(0, ix + span[2 * row]!);
      const to = Math.min(W, ix + span[2 * row + 1]!);
      if (from >= to) continue;
      if (from < x0) x0 = from;
      if (to > x1) x1 = to;
      if (y < y0) y0 = y;
      if (y >= y1) y1 = y + 1;
      const rowBits = y * stride;
      const rowStamp = row * side - ix;
      for (let w = from >> 5, lastWord = (to - 1) >> 5; w <= lastWord; w++) {
        const lo = w === from >> 5 ? from & 31 : 0;
        const hi = w === lastWord ? ((to - 1) & 31) + 1 : 32;
        // The pixels lo ≤ b < hi of this word that are not opaque yet.
        let m = ~opaque[rowBits + w]! & (hi === 32 ? -1 : (1 << hi) - 1) & -(1 << lo);
        while (m !== 0) {
          const low = m & -m;
          m ^= low;
          const x = (w << 5) | (31 - Math.clz32(low));
          const si = rowStamp + x;
          const d = y * W + x;
          const sa = stamp[4 * si + 3]!;
          if (sa === 0) continue;
          const da = data[4 * d + 3]!;
          if (da === 0) {
            out[d] = stampWords[si]!;
            if (sa === 255) {
              opaque[rowBits + w] = opaque[rowBits + w]! | low;
              const cell = (y >> OCCLUDER_SHIFT) * cellStride + (x >> OCCLUDER_SHIFT);
              cells[cell] = cells[cell]! + 1;
            }
            continue;
          }
          // Under, in straight alpha (the dot behind what is there): a = da + sa·(1 − da),
          // c = (cd·da + cs·sa·(1 − da)) / a.
          const k = (sa * (255 - da)) / 255;
          const a = da + k;
          const s = 4 * si;
          const o = 4 * d;
          data[o] = (data[o]! * da + stamp[s]! * k) / a;
          data[o + 1] = (data[o + 1]! * da + stamp[s + 1]! * k) / a;
          data[o + 2] = (data[o + 2]! * da + stamp[s + 2]! * k) / a;
          data[o + 3] = a;
          if (data[o + 3] === 255) {
            opaque[rowBits + w] = opaque[rowBits + w]! | low;
            const cell = (y >> OCCLUDER_SHIFT) * cellStride + (x >> OCCLUDER_SHIFT);
            cells[cell] = cells[cell]! + 1;
          }
        }
      }
    }
  }
  carried = [x0, y0, x1, y1, lastX, lastY];
  openFor = first > 0 ? ctx : null;
  if (openFor) return;
  if (opaqueInto?.width === W && opaqueInto.height === H) {
    const full = OCCLUDER_CELL * OCCLUDER_CELL;
    for (let k = 0; k < cells.length; k++) opaqueInto.cells[k] = cells[k] === full ? 1 : 0;
    settle(opaqueInto);
  }
  if (x1 <= x0) return;
  if (ontoClear) ctx.putImageData(r.image, 0, 0, x0, y0, x1 - x0, y1 - y0);
  else blitScratch(ctx, r, x0, y0, x1, y1);
  // Cleared now, in the task that wrote it, not at the next call: after the points of a large path that is most
  // of the canvas, which a press's small redraw would otherwise pay for.
  clearBox(r, carried);
}
