/** A 2D drawing context: the page canvas's or an offscreen layer's. */
export type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

/** A pan/zoom transform in CSS px (screen = world · scale + offset), as src/editor's View. */
export interface ViewTransform {
  readonly scale: number;
  readonly offsetX: number;
  readonly offsetY: number;
}

/** Makes world px the drawing unit on a canvas with `dpr` device px per CSS px. */
export function setWorldTransform(ctx: Ctx2D, view: ViewTransform, dpr: number): void {
  ctx.setTransform(dpr * view.scale, 0, 0, dpr * view.scale, dpr * view.offsetX, dpr * view.offsetY);
}

/** Makes CSS px from the canvas's top-left the drawing unit. */
export function setScreenTransform(ctx: Ctx2D, dpr: number): void {
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
}
