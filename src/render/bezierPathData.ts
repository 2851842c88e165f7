import { bezierControlPoints, type Spline } from '../spline';
import { formatNumber } from './exportSvg';

/**
 * The spline as SVG/CSS path data, exactly: `M` then one `C` per segment from the spline's exact Bézier
 * control points (numbers to 1e-6 px), one subpath while segments join and a new `M` where a segment does
 * not start at the previous end. Empty for a spline without segments. The same text serves an SVG `d`
 * attribute and CSS `offset-path: path("…")`.
 */
export function bezierPathData(spline: Spline): string {
  const cp = bezierControlPoints(spline);
  const f = formatNumber;
  const d: string[] = [];
  let lastX = NaN;
  let lastY = NaN;
  for (let o = 0; o < cp.length; o += 8) {
    const sx = cp[o]!;
    const sy = cp[o + 1]!;
    if (!(
      Math.abs(sx - lastX) <= 1e-9 * Math.max(1, Math.abs(sx)) &&
      Math.abs(sy - lastY) <= 1e-9 * Math.max(1, Math.abs(sy))
    )) {
      d.push(`M${f(sx)} ${f(sy)}`);
    }
    d.push(`C${f(cp[o + 2]!)} ${f(cp[o + 3]!)} ${f(cp[o + 4]!)} ${f(cp[o + 5]!)} ${f(cp[o + 6]!)} ${f(cp[o + 7]!)}`);
    lastX = cp[o + 6]!;
    lastY = cp[o + 7]!;
  }
  return d.join(' ');
}

/**
 * The box around the curve, world px: around its Bézier control points (the curve lies in their convex
 * hull), grown by `margin` on every side. A unit box at the origin for a spline without segments.
 */
export function curveBox(spline: Spline, margin: number): { x: number; y: number; width: number; height: number } {
  const cp = bezierControlPoints(spline);
  if (cp.length === 0) return { x: 0, y: 0, width: 1, height: 1 };
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < cp.length; i += 2) {
    minX = Math.min(minX, cp[i]!);
    maxX = Math.max(maxX, cp[i]!);
    minY = Math.min(minY, cp[i + 1]!);
    maxY = Math.max(maxY, cp[i + 1]!);
  }
  return { x: minX - margin, y: minY - margin, width: maxX - minX + 2 * margin, height: maxY - minY + 2 * margin };
}
