/**
 * The range of a(u) = p·u³ + q·u² + r·u + w over u ∈ [0, 1], exactly: the ends and the roots of a′ inside
 * (0, 1). Writes [min, max] to `out[at]`, `out[at + 1]`.
 */
function cubicRange(p: number, q: number, r: number, w: number, out: Float64Array, at: number): void {
  const end = p + q + r + w;
  out[at] = w < end ? w : end;
  out[at + 1] = w < end ? end : w;
  // a′(u) = 3p·u² + 2q·u + r.
  const A = 3 * p;
  const B = 2 * q;
  if (A === 0) {
    if (B !== 0) widen(p, q, r, w, -r / B, out, at);
  } else {
    const disc = B * B - 4 * A * r;
    if (disc >= 0) {
      const root = Math.sqrt(disc);
      widen(p, q, r, w, (-B - root) / (2 * A), out, at);
      widen(p, q, r, w, (-B + root) / (2 * A), out, at);
    }
  }
}

/** Widens the range [out[at], out[at + 1]] to hold a(u), for u inside (0, 1). */
function widen(p: number, q: number, r: number, w: number, u: number, out: Float64Array, at: number): void {
  if (!(u > 0 && u < 1)) return;
  const v = ((p * u + q) * u + r) * u + w;
  if (v < out[at]!) out[at] = v;
  if (v > out[at + 1]!) out[at + 1] = v;
}

/**
 * The exact bounding box of segment `i` of a curve with power-basis `coefficients` (8 per segment: x's
 * p, q, r, w, then y's), written to `out` as [x from, x to, y from, y to].
 */
export function segmentBox(coefficients: Float64Array, i: number, out: Float64Array): void {
  const c = coefficients;
  const o = 8 * i;
  cubicRange(c[o]!, c[o + 1]!, c[o + 2]!, c[o + 3]!, out, 0);
  cubicRange(c[o + 4]!, c[o + 5]!, c[o + 6]!, c[o + 7]!, out, 2);
}
