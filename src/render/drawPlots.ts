// Distance–time and speed–time plots of one traversal: static curves (drawn once per series) and a marker
// at the present time (drawn every frame). Sizes in CSS px; the caller sets the device-pixel transform.
import type { MotionSeries } from '../motion';
import type { Ctx2D } from './context';
import { THEME } from './theme';

export type { MotionSeries };

/** A plot's drawing area, CSS px. */
export interface PlotBox {
  x: number;
  y: number;
  w: number;
  h: number;
}

const MARGIN_LEFT = 40;
const MARGIN_RIGHT = 8;
const TITLE = 16;
const AXIS = 14;
const GAP = 8;

/** Where the two plots go: distance on top, speed below. */
export interface PlotLayout {
  readonly distance: PlotBox;
  readonly speed: PlotBox;
}

/**
 * The two plot areas, distance on top and speed below, inside a canvas of width × height CSS px; written into
 * `out` when given (the marker is drawn every frame, so its layout is one reused record).
 */
export function plotLayout(
  width: number,
  height: number,
  out: PlotLayout = { distance: { x: 0, y: 0, w: 0, h: 0 }, speed: { x: 0, y: 0, w: 0, h: 0 } },
): PlotLayout {
  const w = Math.max(1, width - MARGIN_LEFT - MARGIN_RIGHT);
  const each = Math.max(1, (height - GAP - 2 * (TITLE + AXIS)) / 2);
  const { distance, speed } = out;
  distance.x = MARGIN_LEFT;
  distance.y = TITLE;
  distance.w = w;
  distance.h = each;
  speed.x = MARGIN_LEFT;
  speed.y = TITLE + each + AXIS + GAP + TITLE;
  speed.w = w;
  speed.h = each;
  return out;
}

const markerLayout = plotLayout(1, 1);

/** The smallest of 1, 2, 2.5, 5 × 10^k at or above v (> 0); 1 for v ≤ 0 or non-finite v. */
export function niceCeil(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 2.5, 5, 10]) {
    // A relative slack keeps an exact 200 at 200 despite log10 rounding.
    if (m * p >= v * (1 - 1e-12)) return m * p;
  }
  return 10 * p;
}

/** The series value at time t s (clamped to [0, duration]) by linear interpolation between samples. */
export function seriesAt(values: Float64Array, duration: number, t: number): number {
  const n = values.length;
  if (n === 0) return 0;
  if (n === 1 || !(duration > 0)) return values[0]!;
  const x = (Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), duration) / duration) * (n - 1);
  const k = Math.min(Math.floor(x), n - 2);
  const f = x - k;
  return values[k]! * (1 - f) + values[k + 1]! * f;
}

function maxOf(values: Float64Array): number {
  let m = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i]!;
    if (v > m) m = v;
  }
  return m;
}

/** Top of each plot's value axis for a series, and for a second series drawn with it when given. */
export function plotRanges(series: MotionSeries, second?: MotionSeries | null): { distance: number; speed: number } {
  const distance = Math.max(series.length, maxOf(series.distance), second ? maxOf(second.distance) : 0);
  const speed = Math.max(series.target, maxOf(series.speed), second ? maxOf(second.speed) : 0);
  return { distance: niceCeil(distance), speed: niceCeil(1.08 * speed) };
}

/** The second series' colour (the uniform-u car): the compare car's violet, translucent like the car. */
export const SECOND_SERIES_COLOUR = 'rgba(112, 72, 232, 0.85)';

function formatTick(v: number): string {
  if (v >= 10000) return `${Math.round(v / 1000)}k`;
  if (v >= 1000) return `${(v / 1000).toFixed(1).replace(/\.0$/, '')}k`;
  return Number.isInteger(v) ? String(v) : v.toFixed(1);
}

function frame(ctx: Ctx2D, box: PlotBox, title: string, top: number, duration: number): void {
  ctx.fillStyle = THEME.pointStroke;
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'alphabetic';
  ctx.fillText(title, box.x, box.y - 5);
  ctx.strokeStyle = THEME.gridMajor;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const f of [0, 0.5, 1]) {
    const y = Math.round(box.y + box.h * (1 - f)) + 0.5;
    ctx.moveTo(box.x, y);
    ctx.lineTo(box.x + box.w, y);
  }
  ctx.stroke();
  ctx.strokeStyle = THEME.polygon;
  ctx.beginPath();
  ctx.moveTo(box.x + 0.5, box.y);
  ctx.lineTo(box.x + 0.5, box.y + box.h + 0.5);
  ctx.lineTo(box.x + box.w, box.y + box.h + 0.5);
  ctx.stroke();
  ctx.fillStyle = THEME.hint;
  ctx.font = '10px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.fillText(formatTick(top), box.x - 4, box.y);
  ctx.fillText(formatTick(top / 2), box.x - 4, box.y + box.h / 2);
  ctx.fillText('0', box.x - 4, box.y + box.h);
  ctx.textBaseline = 'top';
  ctx.fillText(`${duration.toFixed(duration < 10 ? 1 : 0)} s`, box.x + box.w, box.y + box.h + 3);
  ctx.textAlign = 'left';
  ctx.fillText('0 s', box.x, box.y + box.h + 3);
}

function curve(ctx: Ctx2D, box: PlotBox, values: Float64Array, top: number, colour: string = THEME.curve): void {
  const n = values.length;
  ctx.beginPath();
  for (let k = 0; k < n; k++) {
    const x = box.x + (box.w * k) / (n - 1);
    const y = box.y + box.h * (1 - Math.min(values[k]! / top, 1.02));
    if (k === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.75;
  ctx.lineJoin = 'round';
  ctx.stroke();
}

/**
 * Draws the plots' axes and curves (or a hint with no series) on a cleared area of width × height; a
 * `second` series (another sprite's motion over the same traversal) is drawn under the first in violet.
 */
export function drawPlotsStatic(
  ctx: Ctx2D,
  width: number,
  height: number,
  series: MotionSeries | null,
  second?: MotionSeries | null,
): void {
  ctx.clearRect(0, 0, width, height);
  const layout = plotLayout(width, height);
  if (!series || series.distance.length < 2) {
    ctx.fillStyle = THEME.hint;
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText('Add two points to see the motion.', width / 2, height / 2);
    return;
  }
  const range = plotRanges(series, second);
  frame(ctx, layout.distance, 'Distance s(t), px', range.distance, series.duration);
  frame(ctx, layout.speed, 'Speed v(t), px/s', range.speed, series.duration);
  const b = layout.speed;
  const ty = Math.round(b.y + b.h * (1 - series.target / range.speed)) + 0.5;
  ctx.save();
  ctx.setLineDash([4, 3]);
  ctx.strokeStyle = THEME.marker;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(b.x, ty);
  ctx.lineTo(b.x + b.w, ty);
  ctx.stroke();
  ctx.restore();
  if (second && second.distance.length >= 2) {
    curve(ctx, layout.distance, second.distance, range.distance, SECOND_SERIES_COLOUR);
    curve(ctx, layout.speed, second.speed, range.speed, SECOND_SERIES_COLOUR);
  }
  curve(ctx, layout.distance, series.distance, range.distance);
  curve(ctx, layout.speed, series.speed, range.speed);
}

function marker(ctx: Ctx2D, box: PlotBox, fx: number, fy: number, colour: string = THEME.selected): void {
  const x = box.x + box.w * fx;
  const y = box.y + box.h * (1 - Math.min(fy, 1.02));
  ctx.beginPath();
  ctx.moveTo(Math.round(x) + 0.5, box.y);
  ctx.lineTo(Math.round(x) + 0.5, box.y + box.h);
  ctx.strokeStyle = 'rgba(37, 99, 235, 0.45)';
  ctx.lineWidth = 1;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
  ctx.fillStyle = colour;
  ctx.fill();
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  ctx.stroke();
}

/**
 * Draws the present-time markers (time t s into the traversal) over the static plots; `range` is
 * plotRanges(series, second), computed once per series rather than per frame. A `second` series (drawn
 * with drawPlotsStatic) gets its own dots at the same time.
 */
export function drawPlotsMarker(
  ctx: Ctx2D,
  width: number,
  height: number,
  series: MotionSeries,
  range: { distance: number; speed: number },
  t: number,
  second?: MotionSeries | null,
): void {
  if (series.distance.length < 2) return;
  const layout = plotLayout(width, height, markerLayout);
  const fx = Math.min(Math.max(t / series.duration, 0), 1);
  if (second && second.distance.length >= 2) {
    const d = seriesAt(second.distance, second.duration, t) / range.distance;
    marker(ctx, layout.distance, fx, d, SECOND_SERIES_COLOUR);
    marker(ctx, layout.speed, fx, seriesAt(second.speed, second.duration, t) / range.speed, SECOND_SERIES_COLOUR);
  }
  marker(ctx, layout.distance, fx, seriesAt(series.distance, series.duration, t) / range.distance);
  marker(ctx, layout.speed, fx, seriesAt(series.speed, series.duration, t) / range.speed);
}
