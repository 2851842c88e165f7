import { setScreenTransform, type Ctx2D } from './context';
import { THEME } from './theme';

/**
 * The label the canvas shows while a large document's geometry is being computed ("Loading 100,000
 * points…"), on a panel at the top centre of a canvas `width` CSS px wide, device px per CSS px `dpr`.
 */
export function drawLoading(ctx: Ctx2D, text: string, width: number, dpr: number): void {
  setScreenTransform(ctx, dpr);
  ctx.font = '15px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const w = ctx.measureText(text).width + 24;
  ctx.fillStyle = THEME.background;
  ctx.globalAlpha = 0.9;
  ctx.fillRect(width / 2 - w / 2, 12, w, 30);
  ctx.globalAlpha = 1;
  ctx.strokeStyle = THEME.hint;
  ctx.lineWidth = 1;
  ctx.strokeRect(width / 2 - w / 2 + 0.5, 12.5, w - 1, 29);
  ctx.fillStyle = THEME.hint;
  ctx.fillText(text, width / 2, 27);
}
