import type { SplineKind } from './types';

/** One row of a basis matrix: the weights of the four window points for one power of u. */
export type BasisRow = readonly [number, number, number, number];

/**
 * A cubic basis: P(u) = [u³ u² u 1] · (matrix / divisor) · [W₀ W₁ W₂ W₃]ᵀ for a window of four points.
 * Row r holds the weights for u^(3−r); column c weights window point W_c. The divisor is kept apart (the
 * matrices are usually written ½[…] and ⅙[…]) so integer weights stay exact and each coefficient is rounded
 * once.
 */
export interface Basis {
  readonly matrix: readonly [BasisRow, BasisRow, BasisRow, BasisRow];
  readonly divisor: number;
}

/** Default cardinal tension τ: 0.5 is Catmull-Rom. */
export const DEFAULT_TENSION = 0.5;

/**
 * The cardinal basis M(τ), the usual matrix form of the cardinal spline (Catmull-Rom at τ = 0.5). The
 * tangent at window point W₁ is τ(W₂ − W₀).
 * τ is three.js's `tension`; d3-shape's cardinal tension t corresponds to τ = (1 − t)/2.
 * @param tension τ, any finite number (the app offers [0, 2]).
 */
export function cardinalBasis(tension: number): Basis {
  const t = tension;
  return {
    matrix: [
      [-t, 2 - t, t - 2, t],
      [2 * t, t - 3, 3 - 2 * t, -t],
      [-t, 0, t, 0],
      [0, 1, 0, 0],
    ],
    divisor: 1,
  };
}

/** Blended parabolas (Overhauser on uniform knots): identical to cardinal with τ = 0.5. */
export const BLENDED_PARABOLA_BASIS: Basis = {
  matrix: [
    [-1, 3, -3, 1],
    [2, -5, 4, -1],
    [-1, 0, 1, 0],
    [0, 2, 0, 0],
  ],
  divisor: 2,
};

/** Uniform cubic B-spline: approximating, C² at the joints. */
export const B_SPLINE_BASIS: Basis = {
  matrix: [
    [-1, 3, -3, 1],
    [3, -6, 3, 0],
    [-3, 0, 3, 0],
    [1, 4, 1, 0],
  ],
  divisor: 6,
};

/** Cubic Bézier (Bernstein) basis: the window is P₀, P₁, P₂, P₃ of one segment. */
export const BEZIER_BASIS: Basis = {
  matrix: [
    [-1, 3, -3, 1],
    [3, -6, 3, 0],
    [-3, 3, 0, 0],
    [1, 0, 0, 0],
  ],
  divisor: 1,
};

/**
 * The basis of a curve kind. A kind is its basis plus a windowing rule (see createSpline); the table
 * lives here so no kind needs a class of its own.
 * @param tension τ, used by 'cardinal' only.
 * @throws TypeError for 'catmull-rom' (α > 0 makes each segment's weights depend on its knot intervals),
 *   'kochanek-bartels' and 'natural': they have no single basis matrix, each segment has its own coefficients.
 */
export function basisFor(kind: SplineKind, tension: number = DEFAULT_TENSION): Basis {
  switch (kind) {
    case 'cardinal':
      return cardinalBasis(tension);
    case 'blended-parabola':
      return BLENDED_PARABOLA_BASIS;
    case 'b-spline':
      return B_SPLINE_BASIS;
    case 'bezier':
      return BEZIER_BASIS;
    case 'catmull-rom':
    case 'kochanek-bartels':
    case 'natural':
      throw new TypeError(
        `The ${kind} curve has no single basis matrix: each segment has its own coefficients (see createSpline).`,
      );
  }
}
