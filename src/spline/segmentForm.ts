import { basisMatrix, BEZIER_MATRIX } from './basisMatrix';
import { segmentWindow, type WindowOptions, type WindowPoint } from './segmentWindow';
import type { Point, Spline } from './types';

/** One segment written as P(u) = U·M·B: its matrix, its four points and whether M is the kind's own. */
export interface SegmentForm {
  /** M, 16 numbers row-major (see basisMatrix). */
  readonly matrix: Float64Array;
  /** B: the four points, world px. */
  readonly window: readonly WindowPoint[];
  /**
   * true: M is the kind's one fixed basis matrix and B the segment's window of control points. false: the
   * segment has a form of its own (a kind without one fixed matrix, or a Bézier piece of one or two leftover
   * points), written from its power-basis coefficients: B are its exact cubic Bézier points and M the
   * Bernstein matrix, so U·M·B is still exactly the segment, and M·B its coefficient matrix [a; b; c; d].
   */
  readonly fixed: boolean;
}

/**
 * The form P(u) = U·M·B of segment `segment`, for showing the math behind it.
 * @param spline the curve built from `points` with `options` (its coefficients give the own forms).
 * @returns null when the segment does not exist.
 */
export function segmentForm(
  spline: Spline,
  points: readonly Point[],
  options: WindowOptions & { readonly tension: number },
  segment: number,
): SegmentForm | null {
  if (!Number.isInteger(segment) || segment < 0 || segment >= spline.segmentCount) return null;
  const matrix = basisMatrix(options.kind, options.tension);
  const window = matrix ? segmentWindow(points, options, segment) : null;
  if (matrix && window) return { matrix, window, fixed: true };
  return { matrix: Float64Array.from(BEZIER_MATRIX), window: ownBezierPoints(spline, segment), fixed: false };
}

/**
 * The exact cubic Bézier points of a segment from its power-basis coefficients a u³ + b u² + c u + d:
 * B₀ = d, B₁ = d + c/3, B₂ = d + (2c + b)/3, B₃ = a + b + c + d (as toBezier.ts).
 */
function ownBezierPoints(spline: Spline, segment: number): WindowPoint[] {
  const k = spline.coefficients;
  const o = 8 * segment;
  const point = (axis: number, which: number): number => {
    const a = k[o + 4 * axis]!,
      b = k[o + 4 * axis + 1]!,
      c = k[o + 4 * axis + 2]!,
      d = k[o + 4 * axis + 3]!;
    return which === 0 ? d : which === 1 ? d + c / 3 : which === 2 ? d + (2 * c + b) / 3 : a + b + c + d;
  };
  return [0, 1, 2, 3].map((w) => ({ x: point(0, w), y: point(1, w), role: 'derived', index: -1 }));
}
