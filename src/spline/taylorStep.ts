/**
 * A bounded arc-length step: from a point u where the arc distance is known, the δ with s(u + δ) − s(u) = g,
 * solved on the Taylor polynomial of s about u, with a proven bound on what the polynomial leaves out. It needs
 * no integral, so an inversion whose first guess is close ends after one integral (see gaussMeasure.ts).
 *
 * The speed is v = √Q with Q(δ) = |P′(u + δ)|², a quartic in δ whose complex zeros are z − u for the zeros z,
 * z̄ of P′ (speedZeros). On the disc |δ| < D, D the distance from u to the nearest zero, Q has no zero, so v is
 * analytic there and its Taylor series v = Σ vₖ δᵏ converges. Its coefficients follow from v² = Q:
 * v₀ = √q₀ and vₖ = (qₖ − Σⱼ₌₁ᵏ⁻¹ vⱼ vₖ₋ⱼ) / (2 v₀). On the circle |δ| = ρ < D, |v|² = |Q| ≤ Σ |qₖ| ρᵏ =: M²,
 * so Cauchy's estimate gives |vₖ| ≤ M / ρᵏ, and the arc length s(u + δ) − s(u) = Σ vₖ δᵏ⁺¹/(k + 1) differs
 * from its terms up to k = TERMS − 1 by at most M·|δ|·q^TERMS / ((TERMS + 1)(1 − q)), q = |δ|/ρ < 1.
 */

/** Taylor terms of the speed kept (v₀ … v₅): the arc length's polynomial has degree 6. */
const TERMS = 6;
/** The circle of Cauchy's estimate has this fraction of the distance to the nearest zero as its radius. */
const RADIUS = 0.75;
/** Most Newton steps on the polynomial; each about squares the error of a start that is already close. */
const POLISH = 3;

/**
 * The δ with s(u + δ) − s(u) = g on the segment at `offset`, to within `eps` px of arc length by the bound
 * above (with ρ = RADIUS · D), starting from the second-order step; NaN when the bound cannot vouch for eps (δ too
 * long for the distance to the nearest zero of P′, or the speed at u zero).
 * @param zeros the segment's zeros from speedZeros, at zeros[at … at + 3].
 * @param g arc distance to cover from u, px (negative: backwards).
 * @param eps allowed error in arc distance, px.
 */
export function taylorStep(
  coefficients: Float64Array,
  offset: number,
  zeros: Float64Array,
  at: number,
  u: number,
  g: number,
  eps: number,
): number {
  io[0] = u;
  io[1] = g;
  io[2] = eps;
  taylorStepIo(coefficients, offset, zeros, at, io);
  return io[0];
}

/** taylorStep's arguments and result, passed through taylorStepIo. */
const io = new Float64Array(3);

/**
 * taylorStep with its numbers passed in a Float64Array: u, g and eps read from io[0], io[1] and io[2], the δ
 * (or NaN) written to io[0]. For a caller in a hot loop: V8 does not inline a function this large, and a number
 * passed to or returned from a call that is not inlined is boxed on the heap, an allocation each.
 */
export function taylorStepIo(
  coefficients: Float64Array,
  offset: number,
  zeros: Float64Array,
  at: number,
  io: Float64Array,
): void {
  const u = io[0]!;
  const g = io[1]!;
  const eps = io[2]!;
  const co = coefficients;
  const p2x = 3 * co[offset]!;
  const p1x = 2 * co[offset + 1]!;
  const p2y = 3 * co[offset + 4]!;
  const p1y = 2 * co[offset + 5]!;
  // P′(u + δ) = a + b·δ + p₂·δ² per coordinate.
  const ax = (p2x * u + p1x) * u + co[offset + 2]!;
  const ay = (p2y * u + p1y) * u + co[offset + 6]!;
  const bx = 2 * p2x * u + p1x;
  const by = 2 * p2y * u + p1y;
  const q0 = ax * ax + ay * ay;
  if (!(q0 > 0)) {
    io[0] = NaN;
    return;
  }
  const q1 = 2 * (ax * bx + ay * by);
  const q2 = bx * bx + by * by + 2 * (ax * p2x + ay * p2y);
  const q3 = 2 * (bx * p2x + by * p2y);
  const q4 = p2x * p2x + p2y * p2y;
  const v0 = Math.sqrt(q0);
  const half = 0.5 / v0;
  const v1 = q1 * half;
  const v2 = (q2 - v1 * v1) * half;
  const v3 = (q3 - 2 * v1 * v2) * half;
  const v4 = (q4 - 2 * v1 * v3 - v2 * v2) * half;
  const v5 = -2 * (v1 * v4 + v2 * v3) * half;
  // s(u + δ) − s(u) = δ·(v₀ + s₂·δ + … + s₆·δ⁵) with sₖ = vₖ₋₁/k. (Multiplying by a rounded 1/k errs by an
  // ulp of a coefficient, far below any tolerance here.)
  const s2 = 0.5 * v1;
  const s3 = v2 * (1 / 3);
  const s4 = 0.25 * v3;
  const s5 = 0.2 * v4;
  const s6 = v5 * (1 / 6);
  // From the second-order step (Newton's with the curvature term, in the form without cancellation), Newton
  // on the polynomial until its residual is a quarter of eps; the polynomials are evaluated in Estrin's form,
  // which is shorter in dependent steps than Horner's.
  const disc = v0 * v0 + 2 * v1 * g;
  let d = disc >= 0 ? (2 * g) / (v0 + Math.sqrt(disc)) : g / v0;
  let residual: number;
  for (let step = 0; ; step++) {
    const dd = d * d;
    residual = d * (v0 + s2 * d + dd * (s3 + s4 * d + dd * (s5 + s6 * d))) - g;
    if (Math.abs(residual) <= 0.25 * eps || step === POLISH) break;
    const slope = v0 + v1 * d + dd * (v2 + v3 * d + dd * (v4 + v5 * d));
    if (!(slope > 0)) {
      io[0] = NaN;
      return;
    }
    d -= residual / slope;
  }
  // The nearest zero of P′ (NaN, an absent zero, never wins the comparison). With none within 1e154 (the
  // squares overflow), v is analytic on the unit disc, which holds every step inside [0, 1].
  const e1x = u - zeros[at]!;
  const e1y = zeros[at + 1]!;
  const e2x = u - zeros[at + 2]!;
  const e2y = zeros[at + 3]!;
  const d1 = e1x * e1x + e1y * e1y;
  const d2 = e2x * e2x + e2y * e2y;
  let far = Infinity;
  if (d1 < far) far = d1;
  if (d2 < far) far = d2;
  const length = Math.abs(d);
  // Both zeros absent: P′ is constant, v₁ … v₅ are 0 and so is everything left out.
  if (Number.isNaN(zeros[at]!) && Number.isNaN(zeros[at + 2]!)) {
    io[0] = Math.abs(residual) <= eps ? d : NaN;
    return;
  }
  const rho = far < Infinity ? RADIUS * Math.sqrt(far) : 1;
  if (!(length < rho)) {
    io[0] = NaN;
    return;
  }
  const m = Math.sqrt(q0 + rho * (Math.abs(q1) + rho * (Math.abs(q2) + rho * (Math.abs(q3) + rho * q4))));
  // The bound M·|δ|·q⁶ / (7(1 − q)) with q = |δ|/ρ, multiplied out: M·|δ|⁷ ≤ room · 7·ρ⁵·(ρ − |δ|).
  const l2 = length * length;
  const r2 = rho * rho;
  const room = eps - Math.abs(residual);
  io[0] = m * length * l2 * l2 * l2 <= room * (TERMS + 1) * r2 * r2 * rho * (rho - length) ? d : NaN;
}
