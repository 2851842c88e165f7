import { blendingWeights } from '../spline/basisMatrix';
import type { Ctx2D } from './context';
import { WINDOW_COLOURS } from './windowSlots';

const AXIS = '#6b7385';
const TEXT = '#1d2433';
const FONT = '11px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
const PAD = { left: 30, right: 8, top: 8, bottom: 18 };
const STEPS = 64;
const scratch = new Float64Array(4);

/** The value range a plot of `matrix`'s blending functions shows: [min, max] over u ∈ [0, 1], with 0 and 1. */
export function basisPlotRange(matrix: ArrayLike<number>): [number, number] {
  let lo = 0;
  let hi = 1;
  for (let k = 0; k <= STEPS; k++) {
    const w = blendingWeights(matrix, k / STEPS, scratch);
    for (let c = 0; c < 4; c++) {
      lo = Math.min(lo, w[c]!);
      hi = Math.max(hi, w[c]!);
    }
  }
  return [lo, hi];
}

/**
 * Draws the four blending functions wᵢ(u) = (U·M)ᵢ of a basis matrix over u ∈ [0, 1] into a `width` ×
 * `height` box (CSS px, screen transform set): axes at w = 0 and 1, u ticks at 0, ½, 1, each curve in its
 * window point's colour.
 * @param range the value range, from basisPlotRange.
 */
export function drawBasisPlot(
  ctx: Ctx2D,
  width: number,
  height: number,
  matrix: ArrayLike<number>,
  range: readonly [number, number],
): void {
  const [lo, hi] = range;
  const x = (u: number): number => PAD.left + u * (width - PAD.left - PAD.right);
  const y = (w: number): number => PAD.top + ((hi - w) / (hi - lo)) * (height - PAD.top - PAD.bottom);
  ctx.clearRect(0, 0, width, height);
  ctx.font = FONT;
  ctx.lineWidth = 1;
  ctx.strokeStyle = AXIS;
  ctx.fillStyle = TEXT;
  ctx.beginPath();
  for (const w of [0, 1]) {
    ctx.moveTo(x(0), y(w));
    ctx.lineTo(x(1), y(w));
  }
  ctx.moveTo(x(0), y(lo));
  ctx.lineTo(x(0), y(hi));
  ctx.stroke();
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const w of [0, 1]) ctx.fillText(String(w), x(0) - 4, y(w));
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const u of [0, 0.5, 1]) ctx.fillText(u === 0.5 ? 'u = ½' : String(u), x(u), height - PAD.bottom + 4);
  ctx.lineWidth = 2;
  for (let c = 0; c < 4; c++) {
    ctx.beginPath();
    for (let k = 0; k <= STEPS; k++) {
      const u = k / STEPS;
      const w = blendingWeights(matrix, u, scratch)[c]!;
      if (k === 0) ctx.moveTo(x(u), y(w));
      else ctx.lineTo(x(u), y(w));
    }
    ctx.strokeStyle = WINDOW_COLOURS[c]!;
    ctx.stroke();
  }
}

/**
 * Marks u on the plot: a vertical line and a dot on each curve at its weight (same box and range as
 * drawBasisPlot, drawn over it).
 */
export function drawBasisMarker(
  ctx: Ctx2D,
  width: number,
  height: number,
  matrix: ArrayLike<number>,
  range: readonly [number, number],
  u: number,
): void {
  const [lo, hi] = range;
  const px = PAD.left + u * (width - PAD.left - PAD.right);
  const y = (w: number): number => PAD.top + ((hi - w) / (hi - lo)) * (height - PAD.top - PAD.bottom);
  ctx.beginPath();
  ctx.moveTo(px, y(hi));
  ctx.lineTo(px, y(lo));
  ctx.strokeStyle = TEXT;
  ctx.lineWidth = 1;
  ctx.stroke();
  const w = blendingWeights(matrix, u, scratch);
  for (let c = 0; c < 4; c++) {
    ctx.beginPath();
    ctx.arc(px, y(w[c]!), 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = WINDOW_COLOURS[c]!;
    ctx.fill();
  }
}
