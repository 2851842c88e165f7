import { legendreRule } from './reference';

/**
 * The bounded Gauss–Legendre rule of speedIntegral.ts worked out independently of the code under test, so
 * that tests can pin the node counts and bisections the proven bound prescribes (not only that the result
 * meets its tolerance, which the bound's slack would let many wrong counts do):
 * - ρ of the Bernstein ellipse with foci c ± h through a zero z is |w + √(w² − 1)|, w = (z − c)/h, with the
 *   root that makes it ≥ 1 (complex arithmetic here; the code uses the semi-major axis e and one square root),
 *   capped at 64; e = (ρ + 1/ρ)/2.
 * - M per coordinate on the disc of radius R = h·e about c: |P′(c)| + |P″(c)|·R + |p₂|·R².
 * - Error of the n-point rule ≤ h·(64/15)·M·ρ^(−2n) / (1 − ρ^(−2)) (Trefethen, ATAP Theorem 19.3); the
 *   fewest n ≤ 24 within the tolerance, or within the rounding floor 4ε·h·M; none: 0.
 * - No rule: accept one node if 2h·M_h ≤ tolerance (M_h the disc bound at radius h) or h ≤ 1e-15, else
 *   bisect with half the tolerance on each half, the left half first.
 */

/** P′(u) = (p2·u + p1)·u + p0 per coordinate, from a segment's power-basis coefficients at `offset`. */
export interface Derivative {
  p2x: number;
  p1x: number;
  p0x: number;
  p2y: number;
  p1y: number;
  p0y: number;
}

export function derivativeOf(c: Float64Array, offset = 0): Derivative {
  return {
    p2x: 3 * c[offset]!,
    p1x: 2 * c[offset + 1]!,
    p0x: c[offset + 2]!,
    p2y: 3 * c[offset + 4]!,
    p1y: 2 * c[offset + 5]!,
    p0y: c[offset + 6]!,
  };
}

const MAX_NODES = 24;
const RHO_CAP = 64;

/** √z for complex z, principal branch. */
function csqrt(re: number, im: number): [number, number] {
  const r = Math.hypot(re, im);
  const s = Math.sqrt((r + Math.abs(re)) / 2);
  if (s === 0) return [0, 0];
  return re >= 0 ? [s, im / (2 * s)] : [Math.abs(im) / (2 * s), im >= 0 ? s : -s];
}

/** ρ of the Bernstein ellipse of [c − h, c + h] through z = (zx, zy); Infinity for an absent (NaN) zero. */
export function rhoThrough(zx: number, zy: number, c: number, h: number): number {
  if (Number.isNaN(zx) || Number.isNaN(zy)) return Infinity;
  const wx = (zx - c) / h;
  const wy = zy / h;
  const [sx, sy] = csqrt(wx * wx - wy * wy - 1, 2 * wx * wy);
  return Math.max(Math.hypot(wx + sx, wy + sy), Math.hypot(wx - sx, wy - sy));
}

/** The capped ρ of [c − h, c + h] for a segment's zeros (Re z₁, Im z₁, Re z₂, Im z₂). */
export function rhoOfInterval(zeros: ArrayLike<number>, at: number, c: number, h: number): number {
  return Math.min(
    RHO_CAP,
    rhoThrough(zeros[at]!, zeros[at + 1]!, c, h),
    rhoThrough(zeros[at + 2]!, zeros[at + 3]!, c, h),
  );
}

/** √(mx² + my²) with m = |P′(c)| + |P″(c)|·r + |p₂|·r² per coordinate: |P′| ≤ M on the disc |w − c| ≤ r. */
export function discBound(d: Derivative, c: number, r: number): number {
  const mx =
    Math.abs(d.p2x * c * c + d.p1x * c + d.p0x) + Math.abs(2 * d.p2x * c + d.p1x) * r + Math.abs(d.p2x) * r * r;
  const my =
    Math.abs(d.p2y * c * c + d.p1y * c + d.p0y) + Math.abs(2 * d.p2y * c + d.p1y) * r + Math.abs(d.p2y) * r * r;
  return Math.hypot(mx, my);
}

/** The bound h·(64/15)·M·ρ^(−2n) / (1 − ρ^(−2)) of the n-point rule on [c − h, c + h], for n = 1 … 24. */
export function errorBounds(d: Derivative, zeros: ArrayLike<number>, at: number, a: number, b: number): number[] {
  const c = (a + b) / 2;
  const h = (b - a) / 2;
  const rho = rhoOfInterval(zeros, at, c, h);
  const m = discBound(d, c, (h * (rho + 1 / rho)) / 2);
  const bounds: number[] = [];
  for (let n = 1; n <= MAX_NODES; n++) bounds.push((h * (64 / 15) * m * rho ** (-2 * n)) / (1 - rho ** -2));
  return bounds;
}

/** The fewest nodes whose bound is within `tolerance` or the rounding floor 4ε·h·M on [a, b]; 0 if none. */
export function nodesFor(d: Derivative, zeros: ArrayLike<number>, at: number, a: number, b: number, tolerance: number) {
  const c = (a + b) / 2;
  const h = (b - a) / 2;
  const rho = rhoOfInterval(zeros, at, c, h);
  if (!(rho > 1)) return 0;
  const floor = 4 * Number.EPSILON * h * discBound(d, c, (h * (rho + 1 / rho)) / 2);
  const bounds = errorBounds(d, zeros, at, a, b);
  const n = bounds.findIndex((bound) => bound <= tolerance || bound <= floor);
  return n + 1; // findIndex gives −1 when none: 0
}

/** One piece of the plan: [a, b] integrated with n nodes. */
export interface Piece {
  a: number;
  b: number;
  n: number;
}

/** The pieces speedIntegral's rule integrates [a, b] in, left to right, at absolute `tolerance`. */
export function planPieces(
  d: Derivative,
  zeros: ArrayLike<number>,
  at: number,
  a: number,
  b: number,
  tolerance: number,
) {
  const pieces: Piece[] = [];
  const visit = (lo: number, hi: number, tol: number): void => {
    const h = (hi - lo) / 2;
    let n = nodesFor(d, zeros, at, lo, hi, tol);
    if (n === 0) {
      if (2 * h * discBound(d, (lo + hi) / 2, h) <= tol || h <= 1e-15) n = 1;
      else {
        visit(lo, (lo + hi) / 2, tol / 2);
        visit((lo + hi) / 2, hi, tol / 2);
        return;
      }
    }
    pieces.push({ a: lo, b: hi, n });
  };
  visit(a, b, tolerance);
  return pieces;
}

const rules = new Map<number, { nodes: number[]; weights: number[] }>();

/** ∫ₐᵇ |P′| by the n-point Gauss–Legendre rule, with nodes from tests/helpers/reference.ts. */
export function gaussSum(d: Derivative, a: number, b: number, n: number): number {
  let rule = rules.get(n);
  if (!rule) rules.set(n, (rule = legendreRule(n)));
  const c = (a + b) / 2;
  const h = (b - a) / 2;
  let s = 0;
  for (let k = 0; k < n; k++) {
    const u = c + h * rule.nodes[k]!;
    s += rule.weights[k]! * Math.hypot(d.p2x * u * u + d.p1x * u + d.p0x, d.p2y * u * u + d.p1y * u + d.p0y);
  }
  return h * s;
}

/** The plan's value: the sum of its pieces' Gauss sums. */
export function planValue(d: Derivative, pieces: readonly Piece[]): number {
  return pieces.reduce((sum, p) => sum + gaussSum(d, p.a, p.b, p.n), 0);
}
