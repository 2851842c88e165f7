import type { Settings } from '../document';
import { isClosed, type Point } from '../spline';
import { toScreen, type ScreenPoint, type View, type WorldPoint, world } from '../view';

/**
 * The index of the control point nearest to `at` within `radius` screen px, or -1. On a tie the later
 * point wins, as it is drawn on top.
 */
export function hitPoint(points: readonly Point[], view: View, at: ScreenPoint, radius: number): number {
  let best = -1;
  let bestD = radius * radius;
  for (let i = 0; i < points.length; i++) {
    const s = toScreen(view, points[i]!);
    const d = (s.x - at.x) ** 2 + (s.y - at.y) ** 2;
    if (d <= bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

/** Where a new point goes: its index in the point list and its world position. */
export interface Insertion {
  readonly index: number;
  readonly at: WorldPoint;
}

interface Nearest {
  d2: number;
  x: number;
  y: number;
  t: number;
}

/** Squared distance from (px, py) to the segment a–b, with the nearest point on it. */
function nearestOnSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number, out: Nearest): void {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = Math.max(0, Math.min(1, t));
  out.x = ax + t * dx;
  out.y = ay + t * dy;
  out.t = t;
  out.d2 = (px - out.x) ** 2 + (py - out.y) ** 2;
}

/** Polygon edges: j joins P_j and P_(j+1 mod n); the closing edge exists only on a closed path. */
function edgeCount(n: number, settings: Settings): number {
  return isClosed(n, settings) ? n : Math.max(0, n - 1);
}

/**
 * The control points a curve segment runs between, as an unwrapped index range [a, b] (index n means P₀
 * on a closed path): the polygon edges a … b − 1 are the ones the segment follows.
 */
export function segmentSpan(n: number, settings: Settings, segment: number): [number, number] {
  if (settings.kind === 'bezier') {
    const last = isClosed(n, settings) ? n : n - 1;
    return [3 * segment, Math.min(3 * segment + 3, last)];
  }
  // Windowed kinds: segment i uses Eᵢ … Eᵢ₊₃ and runs between its two inner points.
  const shift = isClosed(n, settings) || settings.ends !== 'none' ? 0 : 1;
  return [segment + shift, segment + shift + 1];
}

/**
 * The insertion for a point on the control polygon or the curve near `at` (within `radius` screen px):
 * on polygon edge j the new point becomes point j + 1; on the curve, it goes into the polygon edge nearest
 * to it among those the curve segment follows. Null when neither is near.
 * @param samples the curve's sampled polyline, world px, x and y interleaved, `grain` samples per segment.
 */
export function hitPath(
  points: readonly Point[],
  settings: Settings,
  samples: Float64Array,
  view: View,
  at: ScreenPoint,
  radius: number,
): Insertion | null {
  const n = points.length;
  const w = world((at.x - view.offsetX) / view.scale, (at.y - view.offsetY) / view.scale);
  const r2 = (radius / view.scale) ** 2;
  const near: Nearest = { d2: 0, x: 0, y: 0, t: 0 };
  let best: Insertion | null = null;
  let bestD = r2;
  const edges = edgeCount(n, settings);
  if (settings.showPolygon) {
    for (let j = 0; j < edges; j++) {
      const a = points[j]!;
      const b = points[(j + 1) % n]!;
      nearestOnSegment(w.x, w.y, a.x, a.y, b.x, b.y, near);
      if (near.d2 <= bestD) {
        bestD = near.d2;
        best = { index: j + 1, at: world(near.x, near.y) };
      }
    }
  }
  if (settings.showCurve && samples.length >= 4) {
    let bestK = -1;
    const count = samples.length / 2 - 1;
    let hx = 0,
      hy = 0;
    for (let k = 0; k < count; k++) {
      const o = 2 * k;
      nearestOnSegment(w.x, w.y, samples[o]!, samples[o + 1]!, samples[o + 2]!, samples[o + 3]!, near);
      if (near.d2 < bestD) {
        bestD = near.d2;
        bestK = k;
        hx = near.x;
        hy = near.y;
      }
    }
    if (bestK >= 0) {
      const segment = Math.floor(bestK / settings.grain);
      const [a, b] = segmentSpan(n, settings, segment);
      let edge = a;
      let edgeD = Infinity;
      for (let j = a; j < b && j < edges; j++) {
        const p = points[j % n]!;
        const q = points[(j + 1) % n]!;
        nearestOnSegment(hx, hy, p.x, p.y, q.x, q.y, near);
        if (near.d2 < edgeD) {
          edgeD = near.d2;
          edge = j;
        }
      }
      best = { index: Math.min(edge + 1, n), at: world(hx, hy) };
    }
  }
  return best;
}
