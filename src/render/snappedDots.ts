import type { Point } from '../spline';
import { blitScratch } from './blitScratch';
import type { Ctx2D } from './context';
import type { DotStamp } from './dotStamp';

/** Sub-pixel positions per device px along each axis that the snapped stamps are drawn for. */
const STEPS = 4;

interface Variants {
  readonly key: string;
  /** STEPS × STEPS stamps' RGBA bytes (straight alpha), the dot's centre at (half + fx/STEPS, half + fy/STEPS), index fy·STEPS + fx. */
  readonly stamps: Uint8ClampedArray[];
  /** The same stamps' pixels as 32-bit words (one per pixel, the platform's byte order), for whole-pixel copies. */
  readonly words: Uint32Array[];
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
  variants = { key, source: dot.canvas, stamps, words: stamps.map((b) => new Uint32Array(b.buffer)), half };
  return variants;
}

/** The scratch raster the dots are composited into, the target's size, and the part last written. */
let scratch: {
  canvas: OffscreenCanvas;
  ctx: OffscreenCanvasRenderingContext2D;
  image: ImageData;
  words: Uint32Array;
} | null = null;
let dirty: [number, number, number, number] = [0, 0, 0, 0];
/** Per cell of side × side device px, whether a dot of the current call wrote into it (see drawSnappedDots). */
let cells = new Uint8Array(0);

/**
 * Draws the control points `points[i]` that `keep(i)` accepts as the stamp `dot` at screen resolution, for
 * paths with more points on screen than drawImage calls can keep up with: each dot is one of STEPS × STEPS
 * pre-resampled sub-pixel variants of the stamp (so within
 * 1/(2·STEPS) of a device px of its place) composited source-over, in order, into a scratch raster in
 * software, which is then drawn in one drawImage (source-over is associative, so the result is that of
 * drawing the dots one by one). A dot at the very place of the one before it is skipped. The context
 * carries the world transform (scale and offset, no rotation); it is left as it was. With `ontoClear` (the
 * context transparent wherever a dot can land), the raster is put on it instead (putImageData: the same
 * pixels as drawing it over transparent ones, without the composite).
 */
export function drawSnappedDots(
  ctx: Ctx2D,
  points: readonly Point[],
  keep: (i: number) => boolean,
  dot: DotStamp,
  dpr: number,
  ontoClear = false,
): void {
  const { stamps, words, half } = variantsFor(dot, dpr);
  const side = 2 * half + 1;
  // The transform's numbers read once: each read of a DOMMatrix attribute is a call into the browser.
  const t = ctx.getTransform();
  const ta = t.a,
    te = t.e,
    td = t.d,
    tf = t.f;
  const W = ctx.canvas.width;
  const H = ctx.canvas.height;
  if (scratch?.canvas.width !== W || scratch.canvas.height !== H) {
    const canvas = new OffscreenCanvas(W, H);
    const c = canvas.getContext('2d');
    if (!c) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
    const image = new ImageData(W, H);
    scratch = { canvas, ctx: c, image, words: new Uint32Array(image.data.buffer) };
    dirty = [0, 0, 0, 0];
  }
  const data = scratch.image.data;
  const out = scratch.words;
  const [dx0, dy0, dx1, dy1] = dirty;
  for (let y = dy0; y < dy1; y++) out.fill(0, y * W + dx0, y * W + dx1);
  let x0 = W,
    y0 = H,
    x1 = 0,
    y1 = 0;
  let lastX = NaN,
    lastY = NaN;
  // A dot none of whose cells an earlier dot wrote into lands on transparent pixels only: its rows are copied
  // (the same words as the source-over below gives over transparent pixels).
  const columns = Math.ceil(W / side);
  const rows = Math.ceil(H / side);
  if (cells.length < columns * rows) cells = new Uint8Array(columns * rows);
  else cells.fill(0, 0, columns * rows);
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    const qx = Math.round((ta * p.x + te) * STEPS);
    const qy = Math.round((td * p.y + tf) * STEPS);
    if (qx === lastX && qy === lastY) continue;
    const ix = Math.floor(qx / STEPS) - half;
    const iy = Math.floor(qy / STEPS) - half;
    if (ix + side <= 0 || iy + side <= 0 || ix >= W || iy >= H || !keep(i)) continue;
    lastX = qx;
    lastY = qy;
    const variant = (qy - (iy + half) * STEPS) * STEPS + (qx - (ix + half) * STEPS);
    const stamp = stamps[variant]!;
    const stampWords = words[variant]!;
    const ax = Math.max(0, ix),
      bx = Math.min(W, ix + side);
    const ay = Math.max(0, iy),
      by = Math.min(H, iy + side);
    if (ax < x0) x0 = ax;
    if (ay < y0) y0 = ay;
    if (bx > x1) x1 = bx;
    if (by > y1) y1 = by;
    const c0 = Math.floor(ax / side),
      c1 = Math.floor((bx - 1) / side);
    const r0 = Math.floor(ay / side),
      r1 = Math.floor((by - 1) / side);
    let written = 0;
    for (let r = r0; r <= r1; r++) {
      for (let c = c0; c <= c1; c++) {
        written |= cells[r * columns + c]!;
        cells[r * columns + c] = 1;
      }
    }
    if (written === 0) {
      for (let y = ay; y < by; y++) {
        const s = (y - iy) * side - ix;
        out.set(stampWords.subarray(s + ax, s + bx), y * W + ax);
      }
      continue;
    }
    for (let y = ay; y < by; y++) {
      let s = 4 * ((y - iy) * side + (ax - ix));
      let d = 4 * (y * W + ax);
      for (let x = ax; x < bx; x++, s += 4, d += 4) {
        const sa = stamp[s + 3]!;
        if (sa === 0) continue;
        const da = data[d + 3]!;
        if (sa === 255 || da === 0) {
          out[d >> 2] = stampWords[s >> 2]!;
          continue;
        }
        // Source-over in straight alpha: a = sa + da·(1 − sa), c = (cs·sa + cd·da·(1 − sa)) / a.
        const k = (da * (255 - sa)) / 255;
        const a = sa + k;
        data[d] = (stamp[s]! * sa + data[d]! * k) / a;
        data[d + 1] = (stamp[s + 1]! * sa + data[d + 1]! * k) / a;
        data[d + 2] = (stamp[s + 2]! * sa + data[d + 2]! * k) / a;
        data[d + 3] = a;
      }
    }
  }
  const r = scratch;
  dirty = x1 > x0 ? [x0, y0, x1, y1] : [0, 0, 0, 0];
  if (x1 <= x0) return;
  if (ontoClear) ctx.putImageData(r.image, 0, 0, x0, y0, x1 - x0, y1 - y0);
  else blitScratch(ctx, r, x0, y0, x1, y1);
}
