/**
 * Adaptive Simpson quadrature of an integrand on an interval: the arc-length code's 'simpson' method
 * integrates the speed |P′(u)| of one cubic segment, u ∈ [0, 1], with it (the 'gauss' method has its own
 * bounded rule, speedIntegral.ts). It stops where its own error estimate is within the absolute tolerance;
 * it is a recursive bisection with a depth cap, so a kink (a cusp's |P′|) or a zero integrand cannot loop
 * forever.
 */

/** A real integrand; called many times, so it should not allocate. */
export type Integrand = (x: number) => number;

/** Deepest bisection: intervals down to 2⁻⁴⁰ of the start. */
const MAX_DEPTH = 40;
/** Bisections always made before an estimate may be accepted (guards against a lucky first agreement). */
const SIMPSON_MIN_DEPTH = 2;
/** Differences this small relative to the estimate are rounding noise: refining further cannot help. */
const ROUNDING = 4 * Number.EPSILON;

/**
 * ∫ₐᵇ f by adaptive Simpson with Richardson extrapolation (Lyness 1969): an interval is accepted when the
 * two half-interval estimates differ from the whole by at most 15·tol (error ≈ difference / 15), the
 * tolerance halving with each bisection.
 * @param tolerance absolute, ≥ 0 (0 refines until the estimates agree to rounding, or to the depth cap).
 */
export function adaptiveSimpson(f: Integrand, a: number, b: number, tolerance: number): number {
  if (a === b) return 0;
  const fa = f(a);
  const fm = f((a + b) / 2);
  const fb = f(b);
  const whole = ((b - a) / 6) * (fa + 4 * fm + fb);
  return simpsonStep(f, a, b, fa, fm, fb, whole, tolerance, 0);
}

function simpsonStep(
  f: Integrand,
  a: number,
  b: number,
  fa: number,
  fm: number,
  fb: number,
  whole: number,
  tolerance: number,
  depth: number,
): number {
  const m = (a + b) / 2;
  const h = (b - a) / 12;
  const flm = f((a + m) / 2);
  const frm = f((m + b) / 2);
  const left = h * (fa + 4 * flm + fm);
  const right = h * (fm + 4 * frm + fb);
  const delta = left + right - whole;
  const err = Math.abs(delta);
  const converged = err <= 15 * tolerance || err <= ROUNDING * Math.abs(whole);
  if (depth >= MAX_DEPTH || (depth >= SIMPSON_MIN_DEPTH && converged)) return left + right + delta / 15;
  const half = tolerance / 2;
  return (
    simpsonStep(f, a, m, fa, flm, fm, left, half, depth + 1) + simpsonStep(f, m, b, fm, frm, fb, right, half, depth + 1)
  );
}
