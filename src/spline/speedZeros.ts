/**
 * The complex zeros z₁, z₂ of one segment's P′, written as the complex quadratic P′ₓ + i·P′ᵧ = A u² + B u + C
 * = A(u − z₁)(u − z₂), to out[at … at + 3] as Re z₁, Im z₁, Re z₂, Im z₂ (they bound speedIntegral's error:
 * see speedIntegral.ts); an absent zero (P′ linear or constant) is NaN. Only |Im z| and the
 * distance to the real interval matter: each zero stands for itself and its conjugate.
 * @param coefficients power-basis coefficients, 8 per segment ([ax, bx, cx, dx, ay, by, cy, dy]).
 * @param offset index of the segment's first coefficient (8 · segment).
 */
export function speedZeros(coefficients: Float64Array, offset: number, out: Float64Array, at: number): void {
  const c = coefficients;
  const ax = 3 * c[offset]!;
  const ay = 3 * c[offset + 4]!;
  const bx = 2 * c[offset + 1]!;
  const by = 2 * c[offset + 5]!;
  const cx = c[offset + 2]!;
  const cy = c[offset + 6]!;
  // D = B² − 4AC and its square root, the sign taken along B so that q = −(B + √D)/2 does not cancel.
  const dr = bx * bx - by * by - 4 * (ax * cx - ay * cy);
  const di = 2 * bx * by - 4 * (ax * cy + ay * cx);
  const modulus = Math.sqrt(dr * dr + di * di);
  // √D = sr + i·si with sr² − si² = dr and 2·sr·si = di: take the larger part from (|D| ± dr)/2, which
  // does not cancel, and the other from di (computing both from |D| ± dr loses half the digits of the
  // smaller one when D is near the real axis).
  let sr: number;
  let si: number;
  if (dr >= 0) {
    sr = Math.sqrt((modulus + dr) / 2);
    si = sr > 0 ? di / (2 * sr) : 0;
  } else {
    si = Math.sqrt((modulus - dr) / 2);
    if (di < 0) si = -si;
    sr = di / (2 * si);
  }
  if (bx * sr + by * si < 0) {
    sr = -sr;
    si = -si;
  }
  const qx = -(bx + sr) / 2;
  const qy = -(by + si) / 2;
  const qq = qx * qx + qy * qy;
  const aa = ax * ax + ay * ay;
  out[at] = NaN;
  out[at + 1] = NaN;
  out[at + 2] = NaN;
  out[at + 3] = NaN;
  if (qq > 0) {
    // z₂ = C / q; z₁ = q / A (absent when A = 0: P′ is linear).
    out[at + 2] = (cx * qx + cy * qy) / qq;
    out[at + 3] = (cy * qx - cx * qy) / qq;
    if (aa > 0) {
      out[at] = (qx * ax + qy * ay) / aa;
      out[at + 1] = (qy * ax - qx * ay) / aa;
    }
  } else if (aa > 0) {
    // q = 0 means B = 0 and AC = 0, so C = 0: P′ = A u², a double zero at 0.
    out[at] = 0;
    out[at + 1] = 0;
    out[at + 2] = 0;
    out[at + 3] = 0;
  }
}
