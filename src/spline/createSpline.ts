import { fillCatmullRom } from './catmullRomAlpha';
import { createSplineWith, type KindFills } from './createSplineWith';
import { fillKochanekBartels } from './kochanekBartels';
import { fillNatural } from './naturalSpline';
import type { Point, Spline, SplineOptions } from './types';

export { createSplineWith, splineFromCoefficients, type KindFills } from './createSplineWith';

/** Every kind's fill. */
export const KIND_FILLS: KindFills = {
  natural: fillNatural,
  'kochanek-bartels': fillKochanekBartels,
  'catmull-rom': fillCatmullRom,
};

/**
 * Builds a piecewise cubic curve through (or near) the control points:
 * - cardinal, blended-parabola, b-spline are windowed: the points are extended to
 *   E = [phantom, P₀ … Pₙ₋₁, phantom] (ends 'reflect': 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂; 'duplicate': P₀ and
 *   Pₙ₋₁; 'none': no phantoms) and segment i uses Eᵢ … Eᵢ₊₃. Closed (n ≥ 3): n segments, window
 *   Pᵢ₋₁ … Pᵢ₊₂ mod n. Closed with fewer points acts as open.
 * - catmull-rom (α > 0) and kochanek-bartels use the same windows and ends, each segment a Hermite cubic
 *   with the tangents of its kind (catmullRomAlpha.ts, kochanekBartels.ts); catmull-rom with α = 0 is
 *   cardinal at τ = 0.5.
 * - natural: the C² interpolating cubic through P₀ … Pₙ₋₁ (n − 1 segments; closed n ≥ 3: periodic, n
 *   segments); `ends` does not apply (naturalSpline.ts).
 * - bezier: segment k uses P₃ₖ … P₃ₖ₊₃; one or two leftover points make a final linear or quadratic
 *   segment, stored exactly as a cubic in the power basis. Closed (n ≥ 3): the same over P₀ … Pₙ₋₁, P₀.
 * The power-basis coefficients of every segment are computed here, once.
 * @param points control points, world px; fewer than a kind needs give 0 segments (no exception).
 * @throws RangeError naming the index of a point with a non-finite coordinate, or for a non-finite
 *   tension, or an α / TCB value out of range (see resolveOptions); TypeError for a missing point or an
 *   unknown kind / ends mode.
 */
export function createSpline(points: readonly Point[], options: SplineOptions): Spline {
  return createSplineWith(KIND_FILLS, points, options);
}
