import type { Ctx2D } from './context';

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
  /** The part of canvas and buffer the last call wrote, device px: x0, y0, x1, y1 (exclusive); empty when x1 ≤ x0. */
  dirty: [number, number, number, number];
}

let raster: Raster | null = null;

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
  raster = { canvas, ctx, image, words, empty, colour, dirty: [0, 0, 0, 0] };
  return raster;
}

/**
 * Draws round markers of `radius` CSS px in `colour` ('#rrggbb') at the world points `markers` (x/y
 * interleaved), the ones `keep(k)` accepts (marker index k; all when omitted), with the context's current
 * world transform (scale and offset, no rotation). The discs are rasterised in software into a reused
 * buffer (coverage-antialiased at their exact sub-pixel position; overlapping discs take the larger
 * coverage) and composited in one drawImage: thousands of markers cost about a millisecond and a half,
 * where as many stamped or filled dots cost 10–20 ms in a software-rendering browser.
 */
export function drawMarkers(
  ctx: Ctx2D,
  markers: Float64Array,
  radius: number,
  colour: string,
  dpr: number,
  keep?: (k: number) => boolean,
): void {
  const W = ctx.canvas.width;
  const H = ctx.canvas.height;
  const r = rasterFor(W, H, colour);
  const { words, empty } = r;
  const data = r.image.data;
  const [px0, py0, px1, py1] = r.dirty;
  for (let y = py0; y < py1; y++) words.fill(empty, y * W + px0, y * W + px1);
  const t = ctx.getTransform();
  const R = radius * dpr;
  const reach = Math.ceil(R + 1);
  let x0 = W,
    y0 = H,
    x1 = 0,
    y1 = 0;
  for (let k = 0, n = markers.length / 2; k < n; k++) {
    if (keep && !keep(k)) continue;
    const cx = t.a * markers[2 * k]! + t.e;
    const cy = t.d * markers[2 * k + 1]! + t.f;
    const ax = Math.max(0, Math.floor(cx) - reach),
      bx = Math.min(W, Math.floor(cx) + reach + 1);
    const ay = Math.max(0, Math.floor(cy) - reach),
      by = Math.min(H, Math.floor(cy) + reach + 1);
    if (ax >= bx || ay >= by) continue;
    if (ax < x0) x0 = ax;
    if (ay < y0) y0 = ay;
    if (bx > x1) x1 = bx;
    if (by > y1) y1 = by;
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
  if (px1 > px0 && py1 > py0) r.ctx.clearRect(px0, py0, px1 - px0, py1 - py0);
  r.dirty = x1 > x0 ? [x0, y0, x1, y1] : [0, 0, 0, 0];
  if (x1 <= x0) return;
  r.ctx.putImageData(r.image, 0, 0, x0, y0, x1 - x0, y1 - y0);
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(r.canvas, x0, y0, x1 - x0, y1 - y0, x0, y0, x1 - x0, y1 - y0);
  ctx.restore();
}
