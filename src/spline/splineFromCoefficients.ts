// A Spline over a coefficient array: what createSpline returns, and the path model's spline before it has
// its math (no segments).
import type { Point, Spline } from './types';

/**
 * Wraps a coefficient array (8 per segment, [ax, bx, cx, dx, ay, by, cy, dy]) as a Spline.
 * The array is owned by the spline from then on.
 */
export function splineFromCoefficients(coefficients: Float64Array): Spline {
  if (coefficients.length % 8 !== 0) {
    throw new RangeError(`Coefficients come 8 per segment; got ${coefficients.length} numbers.`);
  }
  const segmentCount = coefficients.length / 8;
  const c = coefficients;
  const offset = (segment: number): number => {
    if (!Number.isInteger(segment) || segment < 0 || segment >= segmentCount) {
      throw new RangeError(
        segmentCount === 0
          ? `Segment ${String(segment)} does not exist: this spline has no segments.`
          : `Segment ${String(segment)} is out of range: use an integer in [0, ${segmentCount - 1}].`,
      );
    }
    return 8 * segment;
  };
  const clamp = (u: number): number => {
    if (Number.isNaN(u)) throw new RangeError('The curve parameter u is NaN; use a number in [0, 1].');
    return u < 0 ? 0 : u > 1 ? 1 : u;
  };
  return Object.freeze({
    segmentCount,
    coefficients,
    point(segment: number, u: number): Point {
      const o = offset(segment);
      const t = clamp(u);
      return {
        x: ((c[o]! * t + c[o + 1]!) * t + c[o + 2]!) * t + c[o + 3]!,
        y: ((c[o + 4]! * t + c[o + 5]!) * t + c[o + 6]!) * t + c[o + 7]!,
      };
    },
    derivative(segment: number, u: number): Point {
      const o = offset(segment);
      const t = clamp(u);
      return {
        x: (3 * c[o]! * t + 2 * c[o + 1]!) * t + c[o + 2]!,
        y: (3 * c[o + 4]! * t + 2 * c[o + 5]!) * t + c[o + 6]!,
      };
    },
  });
}
