/**
 * One Gauss–Legendre rule for every sub-interval of a table entry. Inverting arc length integrates the speed
 * |P′(u)| over pieces [a, b] of one entry [u0, u1]; choosing each piece's rule from speedIntegral's error bound
 * (two ellipse parameters, their square roots, a search over the node count) costs more than the integral
 * itself, so the rule is chosen once per entry, when the table is built.
 *
 * Why one rule serves every piece: the Bernstein ellipse E_ρ of [a, b] is {z : |z − a| + |z − b| < (b − a)·e}
 * with e = (ρ + 1/ρ)/2 ≥ 1. Moving b right by δ raises the left side by at most δ and the right side by e·δ,
 * and likewise for a, so for the same ρ the ellipse of a sub-interval lies inside the ellipse of the entry.
 * Where the speed is analytic inside the entry's ellipse and bounded there by M, it is so inside each piece's,
 * and Gauss–Legendre's error bound on a piece of half-width h, h·(64/15)·M·ρ^(−2n) / (1 − ρ^(−2)) (the bound
 * speedIntegral.ts uses; Trefethen, Approximation Theory and Approximation Practice, Theorem 19.3), is at most
 * the entry's: the n that meets a tolerance on the entry meets it on every piece.
 */

import * as ellipse from './bernsteinRho';
import * as rules from './gaussLegendreRule';
import * as integral from './speedIntegral';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { rhoOf, semiMajorSquared } = ellipse;
const { NODES, OFFSET, WEIGHTS } = rules;

// speedIntegral's cap and node count, so that an entry's rule is the one speedIntegral would choose for it whole.
const { fewestGaussNodes, SEMI_MAJOR_SQUARED_CAP } = integral;

/**
 * The fewest nodes n ∈ [1, MAX_NODES] such that the n-point Gauss–Legendre rule integrates the speed of the
 * segment at `offset` over every sub-interval of [u0, u1] within `tolerance` (absolute, px) by the proven
 * bound above (or within the rounding of the sum, as speedIntegral stops); 0 when no rule up to MAX_NODES
 * does (a zero of P′ too close: speedIntegral bisects there).
 * @param zeros the segment's zeros from speedZeros, at zeros[at … at + 3].
 */
export function subintervalNodes(
  coefficients: Float64Array,
  offset: number,
  zeros: Float64Array,
  at: number,
  u0: number,
  u1: number,
  tolerance: number,
): number {
  const co = coefficients;
  const p2x = 3 * co[offset]!;
  const p1x = 2 * co[offset + 1]!;
  const p0x = co[offset + 2]!;
  const p2y = 3 * co[offset + 4]!;
  const p1y = 2 * co[offset + 5]!;
  const p0y = co[offset + 6]!;
  const c = (u0 + u1) / 2;
  const h = (u1 - u0) / 2;
  if (!(h > 0)) return 0;
  // The nearest zero sets the ellipse (NaN, an absent zero, never wins the comparisons).
  let e2 = SEMI_MAJOR_SQUARED_CAP;
  const e1 = semiMajorSquared(zeros[at]!, zeros[at + 1]!, c, h);
  if (e1 < e2) e2 = e1;
  const e3 = semiMajorSquared(zeros[at + 2]!, zeros[at + 3]!, c, h);
  if (e3 < e2) e2 = e3;
  const rho = rhoOf(e2);
  if (!(rho > 1)) return 0;
  // |P′(c + w)| per coordinate ≤ |P′(c)| + |P″(c)|·|w| + |p₂|·|w|² on the disc |w| ≤ R, which holds the ellipse.
  const R = h * Math.sqrt(e2);
  const mx = Math.abs((p2x * c + p1x) * c + p0x) + (Math.abs(2 * p2x * c + p1x) + Math.abs(p2x) * R) * R;
  const my = Math.abs((p2y * c + p1y) * c + p0y) + (Math.abs(2 * p2y * c + p1y) + Math.abs(p2y) * R) * R;
  return fewestGaussNodes(h * h * (mx * mx + my * my), rho, tolerance);
}

/**
 * ∫ₐᵇ |P′(u)| du by the n-point Gauss–Legendre rule (1 ≤ n ≤ MAX_NODES), where P′(u) = (p2·u + p1)·u + p0 per
 * coordinate; negative when b < a. Exact to the tolerance of subintervalNodes when [a, b] lies in the entry
 * whose rule n is.
 */
export function subintervalIntegral(
  p2x: number,
  p1x: number,
  p0x: number,
  p2y: number,
  p1y: number,
  p0y: number,
  a: number,
  b: number,
  n: number,
): number {
  const c = (a + b) / 2;
  const h = (b - a) / 2;
  let s = 0;
  for (let j = OFFSET[n]!, end = OFFSET[n + 1]!; j < end; j++) {
    const u = c + h * NODES[j]!;
    const dx = (p2x * u + p1x) * u + p0x;
    const dy = (p2y * u + p1y) * u + p0y;
    s += WEIGHTS[j]! * Math.sqrt(dx * dx + dy * dy);
  }
  return s * h;
}
