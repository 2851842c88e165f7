import { writeHermite } from './hermite';

/**
 * Chords shorter than this, px, count as zero length: a point on top of its neighbour (a double click). As in
 * d3-shape's curveCatmullRom (src/curve/catmullRom.js, which tests the knot interval against 1e-12), the end
 * derivative on the side of a zero-length chord is 0, so coincident points never divide by zero. For α < 1
 * that is the limit as the chord shrinks; for α = 1 (chordal) the limit would depend on the direction of
 * the vanishing chord, which rounding decides, so the threshold sits well above rounding at the largest
 * coordinates (1e9 px, where one ulp is about 1e-7 px) and well below any two points a person places.
 */
export const KNOT_EPSILON = 1e-6;
const EPSILON_SQUARED = KNOT_EPSILON * KNOT_EPSILON;

/**
 * Non-uniform (Barry–Goldman) Catmull-Rom over the window points E: segment i runs from E[i+1] to E[i+2]
 * with knot intervals dⱼ = |Eⱼ₊₁ − Eⱼ|^α. Its end derivatives, scaled to u ∈ [0, 1], are
 * m₁ = (d₁²(W₁ − W₀) + d₀²(W₂ − W₁)) / (d₀(d₀ + d₁)) and m₂ = (d₁²(W₃ − W₂) + d₂²(W₂ − W₁)) / (d₂(d₁ + d₂))
 * (Yuksel, Schaefer & Keyser 2011, "Parameterization and applications of Catmull–Rom curves"; the same
 * tangents as three.js's CatmullRomCurve3 initNonuniformCatmullRom and d3's Bézier control points).
 * @param alpha α ∈ (0, 1]; α = 0 is the uniform curve, built as cardinal τ = 0.5 by createSpline.
 */
export function fillCatmullRom(
  out: Float64Array,
  count: number,
  ex: Float64Array,
  ey: Float64Array,
  alpha: number,
): void {
  if (count === 0) return;
  // d[k] = |E[k+1] − E[k]|^α from the squared distance; 0 for a zero-length chord. Square roots for the
  // centripetal and chordal presets: Math.pow is several times slower than Math.sqrt.
  const d = new Float64Array(count + 2);
  const half = alpha / 2;
  for (let k = 0; k < count + 2; k++) {
    const dx = ex[k + 1]! - ex[k]!;
    const dy = ey[k + 1]! - ey[k]!;
    const d2 = dx * dx + dy * dy;
    d[k] =
      d2 <= EPSILON_SQUARED ? 0 : alpha === 0.5 ? Math.sqrt(Math.sqrt(d2)) : alpha === 1 ? Math.sqrt(d2) : d2 ** half;
  }
  for (let i = 0; i < count; i++) {
    const d0 = d[i]!,
      d1 = d[i + 1]!,
      d2 = d[i + 2]!;
    const o = 8 * i;
    // Weights of (W₁ − W₀), (W₂ − W₁) in m₁ and of (W₃ − W₂), (W₂ − W₁) in m₂.
    let a0 = 0,
      a1 = 0,
      b0 = 0,
      b1 = 0;
    if (d0 > 0) {
      const den = d0 * (d0 + d1);
      a0 = (d1 * d1) / den;
      a1 = (d0 * d0) / den;
    }
    if (d2 > 0) {
      const den = d2 * (d1 + d2);
      b0 = (d1 * d1) / den;
      b1 = (d2 * d2) / den;
    }
    for (let axis = 0; axis < 2; axis++) {
      const e = axis === 0 ? ex : ey;
      const w0 = e[i]!,
        w1 = e[i + 1]!,
        w2 = e[i + 2]!,
        w3 = e[i + 3]!;
      const m1 = a0 * (w1 - w0) + a1 * (w2 - w1);
      const m2 = b0 * (w3 - w2) + b1 * (w2 - w1);
      writeHermite(out, o + 4 * axis, w1, w2, m1, m2);
    }
  }
}
