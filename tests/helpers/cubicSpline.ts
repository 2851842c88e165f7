import type { Point, Spline } from '../../src/spline/types';
import { seededRandom } from './random';

// Re-exported for the tests that already import it from here.
export { seededRandom };

/**
 * A Spline built straight from power-basis coefficients (8 per segment, [ax, bx, cx, dx, ay, by, cy, dy]),
 * independent of createSpline, for testing the arc-length code on curves whose geometry the test controls.
 */
export function handSpline(values: readonly number[]): Spline {
  if (values.length % 8 !== 0) throw new Error('8 coefficients per segment');
  const coefficients = Float64Array.from(values);
  const segmentCount = values.length / 8;
  const at = (i: number, k: number): number => coefficients[8 * i + k]!;
  const clamp = (u: number): number => Math.min(1, Math.max(0, u));
  const check = (i: number): void => {
    if (!(Number.isInteger(i) && i >= 0 && i < segmentCount)) throw new RangeError(`segment ${i}`);
  };
  return {
    segmentCount,
    coefficients,
    point(i: number, u: number): Point {
      check(i);
      const v = clamp(u);
      return {
        x: ((at(i, 0) * v + at(i, 1)) * v + at(i, 2)) * v + at(i, 3),
        y: ((at(i, 4) * v + at(i, 5)) * v + at(i, 6)) * v + at(i, 7),
      };
    },
    derivative(i: number, u: number): Point {
      check(i);
      const v = clamp(u);
      return {
        x: (3 * at(i, 0) * v + 2 * at(i, 1)) * v + at(i, 2),
        y: (3 * at(i, 4) * v + 2 * at(i, 5)) * v + at(i, 6),
      };
    },
  };
}

/** Power-basis coefficients of the cubic Bézier p0 p1 p2 p3, one coordinate: [a, b, c, d]. */
function bezierCoefficients(p0: number, p1: number, p2: number, p3: number): number[] {
  return [-p0 + 3 * p1 - 3 * p2 + p3, 3 * p0 - 6 * p1 + 3 * p2, -3 * p0 + 3 * p1, p0];
}

/** A spline of cubic Bézier segments, each given by its four control points. */
export function bezierSpline(segments: readonly (readonly [Point, Point, Point, Point])[]): Spline {
  const values: number[] = [];
  for (const [p0, p1, p2, p3] of segments) {
    values.push(...bezierCoefficients(p0.x, p1.x, p2.x, p3.x), ...bezierCoefficients(p0.y, p1.y, p2.y, p3.y));
  }
  return handSpline(values);
}

/** Straight segments from point to point (P(u) = A + u·(B − A), so the speed is constant per segment). */
export function polylineSpline(points: readonly Point[]): Spline {
  const values: number[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i]!;
    const b = points[i + 1]!;
    values.push(0, 0, b.x - a.x, a.x, 0, 0, b.y - a.y, a.y);
  }
  return handSpline(values);
}

/**
 * Open Catmull-Rom (τ = 0.5) through the points with reflected phantom ends, written out from the Hermite
 * form (tangent τ·(Pᵢ₊₁ − Pᵢ₋₁)), independently of createSpline.
 */
export function catmullRomSpline(points: readonly Point[]): Spline {
  const n = points.length;
  const p = (i: number): Point => {
    if (i < 0) return { x: 2 * points[0]!.x - points[1]!.x, y: 2 * points[0]!.y - points[1]!.y };
    if (i >= n) return { x: 2 * points[n - 1]!.x - points[n - 2]!.x, y: 2 * points[n - 1]!.y - points[n - 2]!.y };
    return points[i]!;
  };
  const segments: [Point, Point, Point, Point][] = [];
  for (let i = 0; i + 1 < n; i++) {
    const p0 = p(i - 1);
    const p1 = p(i);
    const p2 = p(i + 1);
    const p3 = p(i + 2);
    // Hermite → Bézier: inner control points P₁ + m₁/3 and P₂ − m₂/3 with m = τ·(next − previous).
    segments.push([
      p1,
      { x: p1.x + (p2.x - p0.x) / 6, y: p1.y + (p2.y - p0.y) / 6 },
      { x: p2.x - (p3.x - p1.x) / 6, y: p2.y - (p3.y - p1.y) / 6 },
      p2,
    ]);
  }
  return bezierSpline(segments);
}

/** n points of a random walk with steps of 20–120 px and turns up to ±100°, seeded. */
export function randomWalk(n: number, seed: number): Point[] {
  const rand = seededRandom(seed);
  const points: Point[] = [];
  let x = 0;
  let y = 0;
  let heading = 0;
  for (let i = 0; i < n; i++) {
    points.push({ x, y });
    heading += ((rand() - 0.5) * (200 * Math.PI)) / 180;
    const step = 20 + 100 * rand();
    x += step * Math.cos(heading);
    y += step * Math.sin(heading);
  }
  return points;
}
