import type { WindowPoint } from '../spline/segmentWindow';
import type { Point } from '../spline/types';
import type { Ctx2D } from './context';
import { WINDOW_COLOURS } from './windowSlots';

const SEGMENT = 'rgba(245, 158, 11, 0.55)';
const COMB = 'rgba(124, 58, 237, 0.55)';
const COMB_EDGE = 'rgba(124, 58, 237, 0.9)';
const POINT = '#1d2433';

/** What the math view marks on the canvas, world px; each part null when not shown. */
export interface MathOverlay {
  /** The current segment's polyline, x/y interleaved. */
  readonly segment: Float64Array | null;
  /** Its window: the four points B of P(u) = U·M·B. */
  readonly window: readonly WindowPoint[] | null;
  /** The point under u, P(u). */
  readonly point: Point | null;
  /** Curvature comb teeth, [px, py, tipX, tipY] each, `combTeeth` + 1 per segment (see curvatureComb). */
  readonly comb: Float64Array | null;
  readonly combTeeth: number;
}

/**
 * Draws the math view's marks over the path (world transform set; `scale` = screen px per world px, so
 * line widths and radii stay in CSS px): the curvature comb with its envelope, the current segment
 * highlighted, its window's four points joined by a dashed line (phantoms hollow, labelled W₀ … W₃), and
 * P(u) as a ringed dot.
 */
export function drawMathOverlay(ctx: Ctx2D, overlay: MathOverlay, scale: number): void {
  const px = 1 / scale;
  ctx.save();
  const { comb, segment, window, point } = overlay;
  if (comb && comb.length >= 4) drawComb(ctx, comb, overlay.combTeeth + 1, px);
  if (segment && segment.length >= 4) {
    ctx.beginPath();
    ctx.moveTo(segment[0]!, segment[1]!);
    for (let i = 2; i < segment.length; i += 2) ctx.lineTo(segment[i]!, segment[i + 1]!);
    ctx.strokeStyle = SEGMENT;
    ctx.lineWidth = 9 * px;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.stroke();
  }
  if (window) drawWindow(ctx, window, px);
  if (point) {
    ctx.beginPath();
    ctx.arc(point.x, point.y, 7 * px, 0, 2 * Math.PI);
    ctx.strokeStyle = POINT;
    ctx.lineWidth = 2 * px;
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(point.x, point.y, 2.5 * px, 0, 2 * Math.PI);
    ctx.fillStyle = POINT;
    ctx.fill();
  }
  ctx.restore();
}

function drawComb(ctx: Ctx2D, comb: Float64Array, perSegment: number, px: number): void {
  ctx.beginPath();
  for (let i = 0; i < comb.length; i += 4) {
    ctx.moveTo(comb[i]!, comb[i + 1]!);
    ctx.lineTo(comb[i + 2]!, comb[i + 3]!);
  }
  ctx.strokeStyle = COMB;
  ctx.lineWidth = px;
  ctx.stroke();
  // The envelope through the tips, one piece per segment, so a jump in κ at a C¹ joint shows as a gap.
  ctx.beginPath();
  const stride = 4 * perSegment;
  for (let s = 0; s < comb.length; s += stride) {
    ctx.moveTo(comb[s + 2]!, comb[s + 3]!);
    for (let i = s + 4; i < s + stride; i += 4) ctx.lineTo(comb[i + 2]!, comb[i + 3]!);
  }
  ctx.strokeStyle = COMB_EDGE;
  ctx.lineWidth = 1.5 * px;
  ctx.stroke();
}

const LABELS = ['W₀', 'W₁', 'W₂', 'W₃'] as const;

function drawWindow(ctx: Ctx2D, window: readonly WindowPoint[], px: number): void {
  ctx.beginPath();
  for (let i = 0; i < window.length; i++) {
    const w = window[i]!;
    if (i === 0) ctx.moveTo(w.x, w.y);
    else ctx.lineTo(w.x, w.y);
  }
  ctx.setLineDash([4 * px, 4 * px]);
  ctx.strokeStyle = POINT;
  ctx.lineWidth = px;
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.font = `${13 * px}px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif`;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'bottom';
  for (let i = 0; i < window.length; i++) {
    const w = window[i]!;
    const colour = WINDOW_COLOURS[i]!;
    ctx.beginPath();
    const r = 6 * px;
    ctx.rect(w.x - r, w.y - r, 2 * r, 2 * r);
    ctx.lineWidth = 2.5 * px;
    ctx.strokeStyle = colour;
    ctx.stroke();
    if (w.role !== 'phantom' && w.role !== 'derived') {
      ctx.fillStyle = colour;
      ctx.globalAlpha = 0.25;
      ctx.fill();
      ctx.globalAlpha = 1;
    }
    ctx.fillStyle = colour;
    ctx.fillText(LABELS[i]!, w.x + 8 * px, w.y - 6 * px);
  }
}
