import type { View } from '../view';
import type { Ctx2D } from './context';
import { THEME } from './theme';

/**
 * A subtle grid in world coordinates whose spacing follows the zoom (steps of 1, 2, 5 × 10ᵏ world px,
 * never closer than about 24 CSS px); every fifth line is a little stronger.
 * Draws in CSS px: set a screen transform first. width, height: the canvas size, CSS px.
 */
export function drawGrid(ctx: Ctx2D, view: View, width: number, height: number): void {
  const minWorld = 24 / view.scale;
  const pow = 10 ** Math.floor(Math.log10(minWorld));
  const step = [1, 2, 5, 10].map((m) => m * pow).find((s) => s >= minWorld) ?? 10 * pow;
  const px = step * view.scale;
  for (const major of [false, true]) {
    ctx.beginPath();
    const k0x = Math.ceil(-view.offsetX / px);
    for (let k = k0x, x = k * px + view.offsetX; x <= width; k++, x += px) {
      if ((k % 5 === 0) !== major) continue;
      const sx = Math.round(x) + 0.5;
      ctx.moveTo(sx, 0);
      ctx.lineTo(sx, height);
    }
    const k0y = Math.ceil(-view.offsetY / px);
    for (let k = k0y, y = k * px + view.offsetY; y <= height; k++, y += px) {
      if ((k % 5 === 0) !== major) continue;
      const sy = Math.round(y) + 0.5;
      ctx.moveTo(0, sy);
      ctx.lineTo(width, sy);
    }
    ctx.strokeStyle = major ? THEME.gridMajor : THEME.grid;
    ctx.lineWidth = 1;
    ctx.stroke();
  }
}
