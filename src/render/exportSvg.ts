import type { PathDocument } from '../document/types';
import { splineOptions } from '../path';
import { bezierControlPoints, createSpline, isClosed } from '../spline';
import { bezierPathData } from './bezierPathData';
import { THEME } from './theme';

/** Decimals kept in SVG numbers: 1e-6 px, far below anything a renderer or a plotter resolves. */
const DECIMALS = 6;
const SCALE = 10 ** DECIMALS;

/**
 * A coordinate as SVG text, rounded to 1e-6 px, shortest form ("12.5", not "12.500000"), never NaN,
 * never "-0". A non-finite input is a bug upstream (documents are validated), so it throws.
 */
export function formatNumber(v: number): string {
  if (!Number.isFinite(v)) throw new RangeError(`exportSvg: cannot write the non-finite number ${v}.`);
  // Large values are already integral at 1e-6 resolution in a double; rounding would only add error.
  const r = Math.abs(v) < 1e9 ? Math.round(v * SCALE) / SCALE : v;
  return String(r + 0);
}

/** Escapes text for XML content and attribute values. */
export function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

export interface SvgExportOptions {
  /** The document's title in the SVG's <title>; default "Pathlab path". */
  title?: string;
  /** Space around the content, px; default 24. */
  margin?: number;
}

/**
 * The document as a standalone SVG file (pure string building, no DOM): the curve as an exact
 * cubic-Bézier path (`M` then one `C` per segment, from the spline's exact Bézier control points, so
 * cardinal, blended-parabola, B-spline and Bézier segments are all reproduced exactly), the control
 * polygon, and the control points, in world px. The viewBox frames the control points and the Bézier
 * control points (the curve lies in their convex hull) plus `margin`. Layers are groups with ids
 * (`curve`, `polygon`, `points`) so a vector editor can hide or restyle them.
 */
export function exportSvg(doc: PathDocument, options: SvgExportOptions = {}): string {
  const { points, settings } = doc;
  const margin = options.margin ?? 24;
  const spline = createSpline(points, splineOptions(settings, points));
  const cp = bezierControlPoints(spline);

  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  const grow = (x: number, y: number): void => {
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  };
  for (const p of points) grow(p.x, p.y);
  for (let i = 0; i < cp.length; i += 2) grow(cp[i]!, cp[i + 1]!);
  if (minX > maxX) {
    minX = maxX = minY = maxY = 0; // empty document: a blank square around the origin
  }
  const f = formatNumber;
  const x0 = minX - margin;
  const y0 = minY - margin;
  const w = Math.max(maxX - minX + 2 * margin, 1);
  const h = Math.max(maxY - minY + 2 * margin, 1);

  const d = bezierPathData(spline);

  const polygonClosed = isClosed(points.length, settings);
  const polyPoints = points.map((p) => `${f(p.x)},${f(p.y)}`).join(' ');
  const title = escapeXml(options.title ?? 'Pathlab path');
  const r = THEME.pointRadius;

  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${f(x0)} ${f(y0)} ${f(w)} ${f(h)}" width="${f(w)}" height="${f(h)}">`,
    `  <title>${title}</title>`,
    `  <desc>${escapeXml(`${points.length} control points, ${settings.kind} curve, ${spline.segmentCount} segments.`)}</desc>`,
  ];
  if (points.length >= 2) {
    const tag = polygonClosed ? 'polygon' : 'polyline';
    lines.push(
      `  <g id="polygon" fill="none" stroke="${THEME.polygon}" stroke-width="${THEME.polygonWidth}">`,
      `    <${tag} points="${polyPoints}"/>`,
      '  </g>',
    );
  }
  if (d) {
    lines.push(
      `  <g id="curve" fill="none" stroke="${THEME.curve}" stroke-width="${THEME.curveWidth}" stroke-linecap="round" stroke-linejoin="round">`,
      `    <path d="${d}"/>`,
      '  </g>',
    );
  }
  if (points.length) {
    lines.push(`  <g id="points" fill="${THEME.point}" stroke="${THEME.pointStroke}" stroke-width="1.5">`);
    for (const p of points) lines.push(`    <circle cx="${f(p.x)}" cy="${f(p.y)}" r="${r}"/>`);
    lines.push('  </g>');
  }
  lines.push('</svg>', '');
  return lines.join('\n');
}
