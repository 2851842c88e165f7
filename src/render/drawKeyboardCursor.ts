import type { Point } from '../spline/types';
import type { Ctx2D } from './context';
import { THEME } from './theme';

/** Radius of the keyboard cursor's ring and length of its cross arms, CSS px. */
const RING = 11;
const ARM = 17;

/**
 * Draws the keyboard cursor at `p` (world px, world transform set, zoom `scale`): a ring with a cross, at
 * a constant size on screen, dark on a light outline so it reads on the grid and on the curve alike.
 */
export function drawKeyboardCursor(ctx: Ctx2D, p: Point, scale: number): void {
  const px = 1 / scale;
  ctx.save();
  ctx.beginPath();
  ctx.arc(p.x, p.y, RING * px, 0, 2 * Math.PI);
  ctx.moveTo(p.x - ARM * px, p.y);
  ctx.lineTo(p.x - (RING - 4) * px, p.y);
  ctx.moveTo(p.x + (RING - 4) * px, p.y);
  ctx.lineTo(p.x + ARM * px, p.y);
  ctx.moveTo(p.x, p.y - ARM * px);
  ctx.lineTo(p.x, p.y - (RING - 4) * px);
  ctx.moveTo(p.x, p.y + (RING - 4) * px);
  ctx.lineTo(p.x, p.y + ARM * px);
  ctx.lineCap = 'round';
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 5 * px;
  ctx.stroke();
  ctx.strokeStyle = THEME.selected;
  ctx.lineWidth = 2 * px;
  ctx.stroke();
  ctx.restore();
}
