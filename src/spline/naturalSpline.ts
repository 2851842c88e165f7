import { writeHermite } from './hermite';

/**
 * The natural cubic spline through P₀ … Pₙ₋₁ on uniform knots (u ∈ [0, 1] per segment), C² everywhere:
 * segment i is the Hermite segment from Pᵢ to Pᵢ₊₁ with the derivatives Dᵢ, Dᵢ₊₁ of the C² conditions
 * Dᵢ₋₁ + 4Dᵢ + Dᵢ₊₁ = 3(Pᵢ₊₁ − Pᵢ₋₁). Open: zero second derivative at both ends, 2D₀ + D₁ = 3(P₁ − P₀) and
 * Dₙ₋₂ + 2Dₙ₋₁ = 3(Pₙ₋₁ − Pₙ₋₂) (the curve of d3-shape's curveNatural); solved by the Thomas algorithm.
 * Closed (n ≥ 3): periodic, the cyclic system solved by Thomas plus a Sherman–Morrison correction
 * (Press et al., Numerical Recipes, §2.7 "cyclic tridiagonal systems"). O(n) time and memory.
 * Every point feeds every derivative, so moving one point changes every segment.
 * @param xs, ys n ≥ 2 points (n ≥ 3 when closed); segment count n − 1 open, n closed.
 */
export function fillNatural(out: Float64Array, xs: Float64Array, ys: Float64Array, closed: boolean): void {
  const n = xs.length;
  const dx = new Float64Array(n);
  const dy = new Float64Array(n);
  if (closed) {
    solvePeriodic(xs, dx);
    solvePeriodic(ys, dy);
  } else {
    solveOpen(xs, dx);
    solveOpen(ys, dy);
  }
  const count = closed ? n : n - 1;
  for (let i = 0; i < count; i++) {
    const k = i + 1 === n ? 0 : i + 1;
    writeHermite(out, 8 * i, xs[i]!, xs[k]!, dx[i]!, dx[k]!);
    writeHermite(out, 8 * i + 4, ys[i]!, ys[k]!, dy[i]!, dy[k]!);
  }
}

/**
 * Solves the open (natural) system for the derivatives d of p: diagonal [2, 4, …, 4, 2], off-diagonals 1.
 * Thomas algorithm: forward sweep into d (as the modified right side) with the modified super-diagonal in c.
 */
function solveOpen(p: Float64Array, d: Float64Array): void {
  const n = p.length;
  const c = new Float64Array(n);
  // Row 0: 2D₀ + D₁ = 3(P₁ − P₀).
  c[0] = 1 / 2;
  d[0] = (3 * (p[1]! - p[0]!)) / 2;
  for (let i = 1; i < n; i++) {
    const last = i === n - 1;
    const r = last ? 3 * (p[i]! - p[i - 1]!) : 3 * (p[i + 1]! - p[i - 1]!);
    const m = (last ? 2 : 4) - c[i - 1]!;
    c[i] = 1 / m;
    d[i] = (r - d[i - 1]!) / m;
  }
  for (let i = n - 2; i >= 0; i--) d[i] = d[i]! - c[i]! * d[i + 1]!;
}

/**
 * Solves the periodic system Dᵢ₋₁ + 4Dᵢ + Dᵢ₊₁ = 3(Pᵢ₊₁ − Pᵢ₋₁) (indices mod n, n ≥ 3). Written as
 * A = T + u vᵀ with u = (γ, 0, …, 0, 1), v = (1, 0, …, 0, 1/γ), γ = −4, so T is tridiagonal with diagonal
 * [8, 4, …, 4, 4.25]; then D = y − (v·y / (1 + v·z)) z for T y = r, T z = u.
 */
function solvePeriodic(p: Float64Array, d: Float64Array): void {
  const n = p.length;
  const gamma = -4;
  const c = new Float64Array(n);
  const z = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const r = 3 * (p[(i + 1) % n]! - p[(i - 1 + n) % n]!);
    const diag = i === 0 ? 4 - gamma : i === n - 1 ? 4 - 1 / gamma : 4;
    const u = i === 0 ? gamma : i === n - 1 ? 1 : 0;
    const m = i === 0 ? diag : diag - c[i - 1]!;
    c[i] = 1 / m;
    d[i] = i === 0 ? r / m : (r - d[i - 1]!) / m;
    z[i] = i === 0 ? u / m : (u - z[i - 1]!) / m;
  }
  for (let i = n - 2; i >= 0; i--) {
    d[i] = d[i]! - c[i]! * d[i + 1]!;
    z[i] = z[i]! - c[i]! * z[i + 1]!;
  }
  const factor = (d[0]! + d[n - 1]! / gamma) / (1 + z[0]! + z[n - 1]! / gamma);
  for (let i = 0; i < n; i++) d[i] = d[i]! - factor * z[i]!;
}
