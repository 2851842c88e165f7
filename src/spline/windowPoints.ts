import type { Ends } from './types';

/** The extended point sequence E of a windowed curve, one array per coordinate. */
export interface WindowPoints {
  readonly ex: Float64Array;
  readonly ey: Float64Array;
  /** E[k] is control point k − offset (mod n when closed): 1 with phantoms or closed, 0 for ends 'none'. */
  readonly offset: number;
}

/**
 * The points a windowed curve's segments read: segment i uses E[i] … E[i+3].
 * Closed: E = [Pₙ₋₁, P₀ … Pₙ₋₁, P₀, P₁]. Open: E = [phantom, P₀ … Pₙ₋₁, phantom] with the phantoms
 * 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂ ('reflect') or P₀ and Pₙ₋₁ ('duplicate'); ends 'none': E = P.
 * @param xs, ys at least two points (one phantom needs a neighbour).
 */
export function windowPoints(xs: Float64Array, ys: Float64Array, closed: boolean, ends: Ends): WindowPoints {
  const n = xs.length;
  if (closed) {
    // Segment i's window Pᵢ₋₁ … Pᵢ₊₂ (mod n) is then Eᵢ … Eᵢ₊₃.
    const ex = new Float64Array(n + 3);
    const ey = new Float64Array(n + 3);
    for (let k = 0; k < n + 3; k++) {
      const j = (k - 1 + n) % n;
      ex[k] = xs[j]!;
      ey[k] = ys[j]!;
    }
    return { ex, ey, offset: 1 };
  }
  if (ends === 'none') return { ex: xs, ey: ys, offset: 0 };
  const ex = new Float64Array(n + 2);
  const ey = new Float64Array(n + 2);
  ex.set(xs, 1);
  ey.set(ys, 1);
  const x0 = xs[0]!,
    y0 = ys[0]!,
    xl = xs[n - 1]!,
    yl = ys[n - 1]!;
  if (ends === 'reflect') {
    ex[0] = 2 * x0 - xs[1]!;
    ey[0] = 2 * y0 - ys[1]!;
    ex[n + 1] = 2 * xl - xs[n - 2]!;
    ey[n + 1] = 2 * yl - ys[n - 2]!;
  } else {
    ex[0] = x0;
    ey[0] = y0;
    ex[n + 1] = xl;
    ey[n + 1] = yl;
  }
  return { ex, ey, offset: 1 };
}
