/**
 * ∫ₐᵇ |P′(u)| du for one cubic segment by Gauss–Legendre quadrature whose order is chosen in advance from a
 * proven error bound, so no evaluation is spent on a rejected estimate.
 *
 * For real u, P′ written as a complex number P′ₓ + i·P′ᵧ = A u² + B u + C (A, B, C complex) factors as
 * A(u − z₁)(u − z₂), so the speed is |P′(u)| = |A|·|u − z₁|·|u − z₂| and its square is the real quartic
 * |A|²(u − z₁)(u − z̄₁)(u − z₂)(u − z̄₂). The speed is therefore analytic everywhere except at the branch
 * points z₁, z̄₁, z₂, z̄₂ — a near-cusp is a zero z close to the real axis. On an interval [a, b] the speed
 * is analytic inside the Bernstein ellipse E_ρ (foci a and b) that passes through the nearest zero, and
 * there |speed| ≤ M. Gauss–Legendre with n nodes then errs by at most
 *   ((b − a)/2) · (64/15) · M · ρ^(−2n) / (1 − ρ^(−2))
 * (Trefethen, Approximation Theory and Approximation Practice, Theorem 19.3; also "Is Gauss quadrature
 * better than Clenshaw–Curtis?", SIAM Review 50, 2008). The integrator takes the smallest n ≤
 * MAX_NODES meeting the tolerance; where none does (a zero too close), it bisects — the tolerance halved
 * for each half — so intervals shrink towards a near-cusp until the zero is relatively far away.
 */

import * as ellipse from './bernsteinRho';
import * as rules from './gaussLegendreRule';

// Bound to module constants once at load: the inner loop reads them per node and per interval, and under
// Vitest's module transform (npm run bench, the unit tests) each use of an imported name is a getter call
// on the exporting module, which made parameterize about 3× slower. A bundled build hoists them anyway.
const { rhoOf, semiMajorSquared } = ellipse;
const { MAX_NODES, NODES, OFFSET, WEIGHTS } = rules;

/**
 * Largest ρ used. It keeps R and M finite where P′ has no zeros (ρ = ∞) or they are far away; a larger ρ
 * would still lower the bound (as ρ^(2 − 2n) for n ≥ 2), but at ρ = 64 one to four nodes already suffice.
 */
const RHO_CAP = 64;
/** e² of the ellipse with ρ = RHO_CAP, e = (ρ + 1/ρ)/2 its semi-major axis (see semiMajorSquared). */
export const SEMI_MAJOR_SQUARED_CAP = ((RHO_CAP + 1 / RHO_CAP) / 2) ** 2;
/** ρ and e of the capped ellipse, as rhoOf and Math.sqrt compute them from SEMI_MAJOR_SQUARED_CAP. */
const RHO_OF_CAP = rhoOf(SEMI_MAJOR_SQUARED_CAP);
const SEMI_MAJOR_CAP = Math.sqrt(SEMI_MAJOR_SQUARED_CAP);
/** Bisections stop at intervals this narrow (u is in [0, 1]): below it rounding dominates any rule. */
const MIN_HALF_WIDTH = 1e-15;
const BOUND_FACTOR = 64 / 15;

/**
 * The fewest nodes n ∈ [1, MAX_NODES] whose Gauss–Legendre error bound h·(64/15)·M·ρ^(−2n) / (1 − ρ^(−2))
 * is within `tol`, or under the rounding of the sum itself (4ε·h·M, where more nodes cannot help); 0 when
 * none is. `hm2` is (h·M)², for a half-width h and M ≥ |P′| on the Bernstein ellipse of parameter ρ > 1.
 * Squares throughout: no square root for M.
 */
export function fewestGaussNodes(hm2: number, rho: number, tol: number): number {
  const shrink = 1 / (rho * rho);
  const lead = BOUND_FACTOR / (1 - shrink);
  let bound2 = lead * lead * hm2;
  const shrink2 = shrink * shrink;
  const tol2 = tol * tol;
  const floor2 = 16 * Number.EPSILON * Number.EPSILON * hm2;
  for (let n = 1; n <= MAX_NODES; n++) {
    bound2 *= shrink2;
    if (bound2 <= tol2 || bound2 <= floor2) return n;
  }
  return 0;
}

/**
 * Pending intervals of speedIntegral: (a, b, tolerance) triples. Each bisection replaces an interval by its
 * two halves and the left one is taken next, so at most one interval per level waits: with half-widths
 * from ½ down to MIN_HALF_WIDTH that is under 51 entries.
 */
const STACK_ENTRIES = 64;
const stack = new Float64Array(3 * STACK_ENTRIES);

const single = new Float64Array(1);

/**
 * ∫ₐᵇ |P′(u)| du over [a, b] ⊂ [0, 1] of one segment, within `tolerance` (absolute) of the exact value up
 * to rounding (see the module comment); the integral from b to a is its negative. "Up to rounding" means
 * that of evaluating P′ at the nodes: about 1e-16 relative in general, more on a tiny interval beside a
 * near-cusp, where P′ itself is computed with cancellation.
 * @param zeros the segment's zeros from speedZeros, at zeros[at … at + 3].
 * @param tolerance absolute, ≥ 0 (0 asks for the value to rounding).
 * @returns NaN when a coefficient is not finite.
 * @throws RangeError when a limit is not finite or the tolerance is negative or NaN.
 */
export function speedIntegral(
  coefficients: Float64Array,
  offset: number,
  zeros: Float64Array,
  at: number,
  a: number,
  b: number,
  tolerance: number,
): number {
  if (a > b) return -speedIntegral(coefficients, offset, zeros, at, b, a, tolerance);
  speedIntegrals(coefficients, offset, zeros, at, a, b, 1, tolerance, single, 0);
  return single[0]!;
}

/**
 * The integrals of |P′(u)| over `parts` equal pieces of [a, b] ⊂ [0, 1] (a ≤ b) of one segment, written to
 * out[outAt … outAt + parts − 1], each within tolerance / parts of its exact value (see speedIntegral):
 * one call for all of a segment's table entries. NaN entries when a coefficient is not finite.
 * @throws RangeError when a limit is not finite, a > b, the tolerance is negative or NaN, or parts is not a
 * positive integer.
 */
export function speedIntegrals(
  coefficients: Float64Array,
  offset: number,
  zeros: Float64Array,
  at: number,
  a: number,
  b: number,
  parts: number,
  tolerance: number,
  out: Float64Array,
  outAt: number,
): void {
  if (!(Number.isFinite(a) && Number.isFinite(b) && a <= b)) {
    throw new RangeError(`Integration limits must be finite numbers with a ≤ b, got ${a} and ${b}.`);
  }
  if (!(tolerance >= 0)) throw new RangeError(`The tolerance must be a number ≥ 0, got ${tolerance}.`);
  if (!(Number.isInteger(parts) && parts >= 1)) {
    throw new RangeError(`The number of parts must be a positive integer, got ${parts}.`);
  }
  const co = coefficients;
  const p2x = 3 * co[offset]!;
  const p1x = 2 * co[offset + 1]!;
  const p0x = co[offset + 2]!;
  const p2y = 3 * co[offset + 4]!;
  const p1y = 2 * co[offset + 5]!;
  const p0y = co[offset + 6]!;
  // A NaN or infinite coefficient would fail every acceptance test and bisect without end: its integral is NaN.
  if (!Number.isFinite(p2x + p1x + p0x + p2y + p1y + p0y)) {
    for (let part = 0; part < parts; part++) out[outAt + part] = NaN;
    return;
  }
  const z1x = zeros[at]!;
  const z1y = zeros[at + 1]!;
  const z2x = zeros[at + 2]!;
  const z2y = zeros[at + 3]!;
  const abs2x = Math.abs(p2x);
  const abs2y = Math.abs(p2y);
  const width = (b - a) / parts;
  for (let part = 0; part < parts; part++) {
    let sum = 0;
    stack[0] = a + part * width;
    stack[1] = part === parts - 1 ? b : a + (part + 1) * width;
    stack[2] = tolerance / parts;
    let top = 1;
    while (top > 0) {
      top--;
      const lo = stack[3 * top]!;
      const hi = stack[3 * top + 1]!;
      const tol = stack[3 * top + 2]!;
      const c = (lo + hi) / 2;
      const h = (hi - lo) / 2;
      // The nearest zero sets the ellipse (NaN, an absent zero, never wins the comparisons). Its semi-major
      // axis e (in units of h) is at least |z − c|/h, since |w − 1| + |w + 1| ≥ |2w|: a zero at least
      // SEMI_MAJOR_CAP·h away leaves the cap, which skips the square roots on short intervals.
      const lim = SEMI_MAJOR_SQUARED_CAP * h * h;
      const q1x = z1x - c;
      const q2x = z2x - c;
      let e2 = SEMI_MAJOR_SQUARED_CAP;
      let rho = RHO_OF_CAP;
      let e = SEMI_MAJOR_CAP;
      if (q1x * q1x + z1y * z1y < lim || q2x * q2x + z2y * z2y < lim) {
        const e1 = semiMajorSquared(z1x, z1y, c, h);
        if (e1 < e2) e2 = e1;
        const e3 = semiMajorSquared(z2x, z2y, c, h);
        if (e3 < e2) e2 = e3;
        rho = rhoOf(e2);
        e = Math.sqrt(e2);
      }
      // |P′(c + w)| per coordinate ≤ |P′(c)| + |P″(c)|·|w| + |p₂|·|w|²: M on a disc of radius R about c.
      const d0x = Math.abs((p2x * c + p1x) * c + p0x);
      const d0y = Math.abs((p2y * c + p1y) * c + p0y);
      const d1x = Math.abs(2 * p2x * c + p1x);
      const d1y = Math.abs(2 * p2y * c + p1y);
      let n = 0;
      if (rho > 1) {
        const R = h * e; // the ellipse's semi-major axis
        const mx = d0x + (d1x + abs2x * R) * R;
        const my = d0y + (d1y + abs2y * R) * R;
        n = fewestGaussNodes(h * h * (mx * mx + my * my), rho, tol);
      }
      if (n === 0) {
        // Any rule with positive weights errs by at most (b − a)·max|P′| on [a, b] (the speed is ≥ 0): enough
        // on a tiny interval at a zero. Otherwise bisect.
        const mx = d0x + (d1x + abs2x * h) * h;
        const my = d0y + (d1y + abs2y * h) * h;
        // (The stack test never fires for [a, b] ⊂ [0, 1]; it keeps a wider interval within the stack.)
        if (4 * h * h * (mx * mx + my * my) <= tol * tol || h <= MIN_HALF_WIDTH || top + 2 > STACK_ENTRIES) {
          n = 1;
        } else {
          // The right half goes below the left, which is popped next.
          stack[3 * top] = c;
          stack[3 * top + 1] = hi;
          stack[3 * top + 2] = tol / 2;
          stack[3 * top + 3] = lo;
          stack[3 * top + 4] = c;
          stack[3 * top + 5] = tol / 2;
          top += 2;
          continue;
        }
      }
      let s = 0;
      for (let j = OFFSET[n]!, end = OFFSET[n + 1]!; j < end; j++) {
        const u = c + h * NODES[j]!;
        const dx = (p2x * u + p1x) * u + p0x;
        const dy = (p2y * u + p1y) * u + p0y;
        s += WEIGHTS[j]! * Math.sqrt(dx * dx + dy * dy);
      }
      sum += s * h;
    }
    out[outAt + part] = sum;
  }
}
