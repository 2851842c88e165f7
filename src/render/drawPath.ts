import type { Point } from '../spline';
import type { Ctx2D } from './context';
import { THEME } from './theme';

/** What the static picture of a path shows: plain data, world px. */
export interface PathPicture {
  readonly points: readonly Point[];
  /** Whether the control polygon closes (closed was asked for and there are ≥ 3 points). */
  readonly closed: boolean;
  /** The curve's polyline, x/y interleaved. */
  readonly samples: Float64Array;
  /** Marker positions, x/y interleaved. */
  readonly markers: Float64Array;
  readonly showPolygon: boolean;
  readonly showCurve: boolean;
  readonly showMarkers: boolean;
}

/**
 * Draws the control polygon, the curve, the markers and the control points, in that order.
 * The context must carry the world transform; `scale` (CSS px per world px) keeps widths constant on screen.
 */
export function drawPath(ctx: Ctx2D, pic: PathPicture, scale: number): void {
  const px = 1 / scale;
  const { points, samples, markers } = pic;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  if (pic.showPolygon && points.length >= 2) {
    ctx.beginPath();
    ctx.moveTo(points[0]!.x, points[0]!.y);
    for (let i = 1; i < points.length; i++) ctx.lineTo(points[i]!.x, points[i]!.y);
    if (pic.closed) ctx.closePath();
    ctx.strokeStyle = THEME.polygon;
    ctx.lineWidth = THEME.polygonWidth * px;
    ctx.setLineDash([4 * px, 3 * px]);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (pic.showCurve && samples.length >= 4) {
    ctx.beginPath();
    ctx.moveTo(samples[0]!, samples[1]!);
    for (let k = 2; k < samples.length; k += 2) ctx.lineTo(samples[k]!, samples[k + 1]!);
    ctx.strokeStyle = THEME.curve;
    ctx.lineWidth = THEME.curveWidth * px;
    ctx.stroke();
  }
  if (pic.showMarkers && markers.length > 0) {
    const r = THEME.markerRadius * px;
    ctx.beginPath();
    for (let k = 0; k < markers.length; k += 2) {
      const x = markers[k]!;
      const y = markers[k + 1]!;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fillStyle = THEME.marker;
    ctx.fill();
  }
  if (points.length > 0) {
    const r = THEME.pointRadius * px;
    ctx.beginPath();
    for (const p of points) {
      ctx.moveTo(p.x + r, p.y);
      ctx.arc(p.x, p.y, r, 0, 2 * Math.PI);
    }
    ctx.fillStyle = THEME.point;
    ctx.fill();
    ctx.strokeStyle = THEME.pointStroke;
    ctx.lineWidth = 1.5 * px;
    ctx.stroke();
  }
}

/** Highlights the selected control point with a ring and a filled centre (world transform set). */
export function drawSelection(ctx: Ctx2D, p: Point, scale: number): void {
  const px = 1 / scale;
  ctx.beginPath();
  ctx.arc(p.x, p.y, THEME.selectedRadius * px, 0, 2 * Math.PI);
  ctx.strokeStyle = THEME.selected;
  ctx.lineWidth = 2 * px;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(p.x, p.y, THEME.pointRadius * px, 0, 2 * Math.PI);
  ctx.fillStyle = THEME.selected;
  ctx.fill();
}

/** The hint an empty canvas shows, centred (screen transform set; width, height in CSS px). */
export function drawHint(ctx: Ctx2D, text: string, width: number, height: number): void {
  ctx.fillStyle = THEME.hint;
  ctx.font = '16px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, width / 2, height / 2);
}
