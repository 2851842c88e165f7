import type { Ctx2D } from './context';

/** A software raster drawn in one drawImage: the canvas, its 2D context and the pixels written into it. */
export interface ScratchRaster {
  readonly canvas: OffscreenCanvas;
  readonly ctx: OffscreenCanvasRenderingContext2D;
  readonly image: ImageData;
}

/**
 * Puts the part x0..x1 × y0..y1 (device px, exclusive ends) of `r`'s pixels on its canvas and draws that
 * part onto `ctx` at the same device px (identity transform); nothing when the part is empty. Leaves the
 * context's state as it found it.
 */
export function blitScratch(ctx: Ctx2D, r: ScratchRaster, x0: number, y0: number, x1: number, y1: number): void {
  if (x1 <= x0 || y1 <= y0) return;
  r.ctx.putImageData(r.image, 0, 0, x0, y0, x1 - x0, y1 - y0);
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(r.canvas, x0, y0, x1 - x0, y1 - y0, x0, y0, x1 - x0, y1 - y0);
  ctx.restore();
}
