/**
 * Adaptive quadrature of a smooth integrand on an interval (the arc-length code integrates the speed
 * |P′(u)| of one cubic segment, u ∈ [0, 1]). Both rules stop where their own error estimate is within the
 * absolute tolerance; both are recursive bisections with a depth cap, so a kink (a cusp's |P′|) or a
 * zero integrand cannot loop forever.
 */

/** A real integrand; called many times, so it should not allocate. */
export type Integrand = (x: number) => number;

/** Deepest bisection either rule makes: intervals down to 2⁻⁴⁰ of the start. */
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
    simpsonStep(f, a, m, fa, flm, fm, left, half, depth + 1) +
    simpsonStep(f, m, b, fm, frm, fb, right, half, depth + 1)
  );
}

/**
 * Credit the Gauss halves with an error of (difference / 15), the ratio of an h⁴ law, far short of the
 * h¹⁰ law's 1023 of the 5-point rule on a smooth integrand — a margin for integrands not yet in the
 * asymptotic regime (a bump being resolved). Kinks break even that: callers split at them.
 */
export const GAUSS_SAFETY = 15;

// 5-point Gauss–Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30): exact for polynomials of degree ≤ 9.
const X1 = 0.5384693101056831;
const X2 = 0.906179845938664;
const W0 = 0.5688888888888889;
const W1 = 0.47862867049936647;
const W2 = 0.23692688505618908;

/** ∫ₐᵇ f by the fixed 5-point Gauss–Legendre rule (5 evaluations). */
export function gauss5(f: Integrand, a: number, b: number): number {
  const c = (a + b) / 2;
  const r = (b - a) / 2;
  const d1 = r * X1;
  const d2 = r * X2;
  return r * (W0 * f(c) + W1 * (f(c - d1) + f(c + d1)) + W2 * (f(c - d2) + f(c + d2)));
}

/**
 * ∫ₐᵇ f by adaptive 5-point Gauss–Legendre: an interval is accepted when the sum of the two half-interval
 * rules differs from the whole-interval rule by at most GAUSS_SAFETY·tol, the tolerance halving with each
 * bisection. Like any Gauss rule it cannot see a kink lying nearer an interval's end than its outermost
 * node, and may then accept a wrong value: split the interval at known kinks first.
 * @param tolerance absolute, ≥ 0.
 */
export function adaptiveGauss(f: Integrand, a: number, b: number, tolerance: number): number {
  if (a === b) return 0;
  return gaussStep(f, a, b, gauss5(f, a, b), tolerance, 0);
}

/**
 * Continues adaptive 5-point Gauss–Legendre on [a, b] from a known estimate `whole` = gauss5(f, a, b)
 * (the same acceptance rule as adaptiveGauss, without re-evaluating the whole interval).
 */
export function refineGauss(f: Integrand, a: number, b: number, whole: number, tolerance: number): number {
  return a === b ? 0 : gaussStep(f, a, b, whole, tolerance, 0);
}

function gaussStep(f: Integrand, a: number, b: number, whole: number, tolerance: number, depth: number): number {
  const m = (a + b) / 2;
  const left = gauss5(f, a, m);
  const right = gauss5(f, m, b);
  const halves = left + right;
  const err = Math.abs(halves - whole);
  if (depth >= MAX_DEPTH || err <= GAUSS_SAFETY * tolerance || err <= ROUNDING * Math.abs(whole)) return halves;
  const half = tolerance / 2;
  return gaussStep(f, a, m, left, half, depth + 1) + gaussStep(f, m, b, right, half, depth + 1);
}
