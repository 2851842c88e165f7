import type { ArcMethod } from './arcMethods';

/** A point on the path found by arc distance or by spline parameter. Reused when passed as `out`. */
export interface ArcPoint {
  /** Position, px. */
  x: number;
  y: number;
  /**
   * Direction of travel, rad ∈ (−π, π]: atan2 of the exact tangent; where the tangent is zero (a cusp, a
   * duplicate point, a zero-length segment) the limit from the nearest point where it is not.
   */
  angle: number;
  /** Segment index ∈ [0, segmentCount − 1]. */
  segment: number;
  /** Spline parameter within the segment, ∈ [0, 1]. */
  u: number;
  /** Arc distance from the start of the path, px ∈ [0, length]. */
  distance: number;
  /** The exact tangent dP/du, px per unit u; exactly 0 where the speed is zero to rounding. */
  tx: number;
  ty: number;
}

/** The arc-length parameterisation of a spline: an immutable cumulative length table. */
export interface ArcLength {
  /** Total arc length, px. */
  readonly length: number;
  readonly segmentCount: number;
  readonly method: ArcMethod;
  /**
   * The point at arc distance s px (clamped to [0, length]; NaN counts as 0). Whatever the table's method,
   * the exact methods invert inside a sub-interval by Newton on bounded Gauss integrals, ending in a Taylor step
   * whose remainder is bounded (gaussMeasure.ts);
   * 'chords' interpolates linearly within its chord, as three.js does. Allocates nothing when `out` is given.
   * Throws a RangeError when there are no segments.
   */
  at(s: number, out?: ArcPoint): ArcPoint;
  /**
   * The point at fraction f ∈ [0, 1] (clamped) of the spline parameter: uniform in segment + u, so equal steps
   * in f are equal steps in parameter, not in distance (the "arc length off" mode). `distance` is its arc
   * distance. Throws a RangeError when there are no segments.
   */
  atParameter(f: number, out?: ArcPoint): ArcPoint;
  /** Arc distance, px, from the start of the path to (segment, u); u ∈ [0, 1] is clamped. */
  distanceAt(segment: number, u: number): number;
}

/** A fresh record for `at` / `atParameter`; allocate one and pass it as `out` on per-frame paths. */
export function newArcPoint(): ArcPoint {
  return { x: 0, y: 0, angle: 0, segment: 0, u: 0, distance: 0, tx: 0, ty: 0 };
}
