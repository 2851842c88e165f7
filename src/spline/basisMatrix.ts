import { basisFor, BEZIER_BASIS } from './bases';
import type { SplineKind } from './types';

/**
 * The kinds whose every segment is P(u) = U·M·W with one fixed matrix M for the whole curve (M depends on
 * the kind and, for Cardinal, on τ) and W the segment's window of four control points. A kind outside this
 * list (a non-uniform Catmull-Rom, Kochanek–Bartels, a natural spline) has a matrix of its own per segment:
 * see segmentForm, which then derives the segment's form from its power-basis coefficients.
 */
export const FIXED_MATRIX_KINDS: readonly SplineKind[] = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'];

/** Whether `kind` has one fixed basis matrix (see FIXED_MATRIX_KINDS). */
export function hasFixedMatrix(kind: SplineKind): boolean {
  return FIXED_MATRIX_KINDS.includes(kind);
}

/**
 * The basis matrix M of a kind as 16 decimal numbers, row-major, its factor (½, ⅙) multiplied in: row r
 * holds the weights of the window points for u^(3−r), column c the weights of window point W_c, so that
 * P(u) = [u³ u² u 1] · M · [W₀ W₁ W₂ W₃]ᵀ. Null for a kind without one fixed matrix.
 * @param tension τ, read by 'cardinal' only.
 */
export function basisMatrix(kind: SplineKind, tension: number, out = new Float64Array(16)): Float64Array | null {
  if (!hasFixedMatrix(kind)) return null;
  const { matrix, divisor } = basisFor(kind, tension);
  for (let r = 0; r < 4; r++) {
    const row = matrix[r]!;
    for (let c = 0; c < 4; c++) out[4 * r + c] = row[c]! / divisor;
  }
  return out;
}

/**
 * The blending weights of the four window points at u: w = U·M with U = [u³ u² u 1], so that
 * P(u) = Σ wᵢ·Wᵢ. Writes 4 numbers into `out` and returns it.
 * @param matrix 16 numbers, row-major (see basisMatrix).
 * @param u the segment parameter, u ∈ [0, 1].
 */
export function blendingWeights(matrix: ArrayLike<number>, u: number, out = new Float64Array(4)): Float64Array {
  const u2 = u * u;
  const u3 = u2 * u;
  for (let c = 0; c < 4; c++) {
    out[c] = u3 * matrix[c]! + u2 * matrix[4 + c]! + u * matrix[8 + c]! + matrix[12 + c]!;
  }
  return out;
}

/** The Bernstein (cubic Bézier) matrix, 16 numbers row-major: the form every cubic segment can be written in. */
export const BEZIER_MATRIX: readonly number[] = BEZIER_BASIS.matrix.flat();
