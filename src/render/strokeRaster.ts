import { blitScratch } from './blitScratch';
import type { Ctx2D } from './context';

/** Where a polyline is streamed to: a 2D context's path, or the raster below. World px. */
export interface PathSink {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
}

/**
 * A polyline stroked in software: `begin`, then the vertices through `moveTo`/`lineTo` (world px, with the
 * transform `begin` read from the target), then `end` composites the stroke onto the target in one
 * drawImage. Every subpath between `begin` and `end` belongs to one stroke.
 */
export interface StrokeRaster extends PathSink {
  /**
   * Starts a stroke of `width` device px in `colour` ('#rrggbb') onto `target` (round joins and caps, as
   * drawPath's curve), with the target's current transform (scale and offset, no rotation).
   */
  begin(target: Ctx2D, colour: string, width: number): void;
  /** Composites what was stroked since `begin` onto the target; the target's state is left as it was. */
  end(): void;
  /**
   * Makes the buffer for a target of width × height device px in `colour` ahead of its first use, and has the
   * browser give its canvas pixels (a one-pixel put), so that a large document's first frame does not pay for them.
   */
  prepare(width: number, height: number, colour: string): void;
}

/**
 * Creates a stroke raster: a device-px RGBA buffer of the target's size holding the colour at alpha 0, into
 * which each segment writes the coverage of its capsule (the segment widened by half the width in every
 * direction: a stroke with round joins and caps is the union of its segments' capsules). A pixel's coverage
 * is w/2 + 0.5 − d, clamped to [0, 1], d the distance from its centre to the segment — a linear ramp over
 * the edge's last pixel, as drawMarkers' discs, within 5 % of the exact area coverage at any angle — and
 * overlapping capsules take the larger coverage, which is the coverage of the union: the stroke drawn once,
 * however often the path crosses itself. Stroking a long polyline this way costs a few operations per pixel
 * it covers, where a software-rendering browser's stroker took 11–18 ms for the 10,000 vertices of a
 * 1,000-point path (headless Chromium, software rendering).
 */
export function createStrokeRaster(): StrokeRaster {
  let canvas: OffscreenCanvas | null = null;
  let rctx: OffscreenCanvasRenderingContext2D | null = null;
  let image: ImageData | null = null;
  let words: Uint32Array | null = null;
  let colour = '';
  let empty = 0;
  /** The part written by this stroke: x0, y0, x1, y1 (exclusive); cleared again once composited. */
  let dx0 = 0,
    dy0 = 0,
    dx1 = 0,
    dy1 = 0;
  let target: Ctx2D | null = null;
  let a = 1,
    e = 0,
    d = 1,
    f = 0;
  let half = 1;
  let W = 0,
    H = 0;
  /** The previous vertex, device px. */
  let px = 0,
    py = 0;

  /** Makes the buffer and canvas for a target of w × h device px and `nextColour`, when they differ. */
  function allocate(w: number, h: number, nextColour: string): void {
    if (canvas?.width === w && canvas.height === h && colour === nextColour) return;
    canvas = new OffscreenCanvas(w, h);
    rctx = canvas.getContext('2d');
    if (!rctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
    image = new ImageData(w, h);
    const rgb = Number.parseInt(nextColour.slice(1), 16);
    // Byte order independent: write one pixel's bytes, read the word back.
    image.data.set([(rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255, 0], 0);
    words = new Uint32Array(image.data.buffer);
    empty = words[0]!;
    words.fill(empty);
    colour = nextColour;
  }

  /** Clears the part this stroke wrote. */
  function clear(): void {
    for (let y = dy0; y < dy1; y++) words!.fill(empty, y * W + dx0, y * W + dx1);
  }

  function capsule(x0: number, y0: number, x1: number, y1: number): void {
    const data = image!.data;
    const reach = half + 0.5;
    const outer2 = reach * reach;
    const inner = half - 0.5;
    const inner2 = inner > 0 ? inner * inner : -1;
    const ax = Math.max(0, Math.floor(Math.min(x0, x1) - reach)),
      bx = Math.min(W, Math.ceil(Math.max(x0, x1) + reach));
    const ay = Math.max(0, Math.floor(Math.min(y0, y1) - reach)),
      by = Math.min(H, Math.ceil(Math.max(y0, y1) + reach));
    if (ax >= bx || ay >= by) return;
    if (ax < dx0) dx0 = ax;
    if (ay < dy0) dy0 = ay;
    if (bx > dx1) dx1 = bx;
    if (by > dy1) dy1 = by;
    const vx = x1 - x0;
    const vy = y1 - y0;
    const v2 = vx * vx + vy * vy;
    const inv = v2 > 0 ? 1 / v2 : 0;
    for (let y = ay; y < by; y++) {
      const qy = y + 0.5 - y0;
      let i = 4 * (y * W + ax) + 3;
      for (let x = ax; x < bx; x++, i += 4) {
        const qx = x + 0.5 - x0;
        // The nearest point of the segment: the projection, clamped to the ends.
        let t = (qx * vx + qy * vy) * inv;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        const rx = qx - t * vx;
        const ry = qy - t * vy;
        const r2 = rx * rx + ry * ry;
        if (r2 >= outer2) continue;
        let c = 255;
        if (r2 > inner2) c = ((reach - Math.sqrt(r2)) * 255 + 0.5) | 0;
        if (c > data[i]!) data[i] = c;
      }
    }
  }

  return {
    begin(ctx, nextColour, width) {
      // A stroke begun and never ended (drawPath's range, its last part not drawn) is cleared first.
      if (target) clear();
      target = ctx;
      const w = ctx.canvas.width;
      const h = ctx.canvas.height;
      allocate(w, h, nextColour);
      W = w;
      H = h;
      const t = ctx.getTransform();
      a = t.a;
      e = t.e;
      d = t.d;
      f = t.f;
      half = width / 2;
      dx0 = W;
      dy0 = H;
      dx1 = 0;
      dy1 = 0;
    },
    moveTo(x, y) {
      // No cap here: the first segment's capsule holds it (a lone moveTo draws nothing, as in a canvas).
      px = a * x + e;
      py = d * y + f;
    },
    lineTo(x, y) {
      const nx = a * x + e;
      const ny = d * y + f;
      capsule(px, py, nx, ny);
      px = nx;
      py = ny;
    },
    prepare(width, height, nextColour) {
      // Not under a stroke left open (drawPath's range): its next part goes on in this buffer.
      if (target) return;
      allocate(width, height, nextColour);
      rctx!.putImageData(image!, 0, 0, 0, 0, 1, 1);
    },
    end() {
      if (target && canvas && rctx && image) blitScratch(target, { canvas, ctx: rctx, image }, dx0, dy0, dx1, dy1);
      target = null;
      // Cleared now, in the task that wrote it, not at the next begin: after a full redraw of a large path that
      // is most of the canvas, which a press's small redraw would otherwise pay for.
      clear();
    },
  };
}
