import type { View } from '../view';

/** A 2D drawing context: the page canvas's or an offscreen layer's. */
export type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

/** Makes world px the drawing unit on a canvas with `dpr` device px per CSS px. */
export function setWorldTransform(ctx: Ctx2D, view: View, dpr: number): void {
  ctx.setTransform(dpr * view.scale, 0, 0, dpr * view.scale, dpr * view.offsetX, dpr * view.offsetY);
}

/** Makes CSS px from the canvas's top-left the drawing unit. */
export function setScreenTransform(ctx: Ctx2D, dpr: number): void {
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
}
