/**
 * Bernstein ellipses: the ellipse with foci at an interval's ends through a point z, measured by ρ (the sum of
 * its semi-axes over the interval's half-width). Gauss–Legendre's error on the interval falls as ρ^(−2n)
 * when the integrand is analytic inside it (see speedIntegral.ts).
 */

/**
 * e² for the ellipse with foci c ± h through z = (zx, zy), e its semi-major axis in units of h: with
 * w = (z − c)/h, e = (|w − 1| + |w + 1|)/2, and squaring gives e² = (|w|² + 1 + |w² − 1|)/2 (one square
 * root instead of two). NaN when z is NaN (absent).
 */
export function semiMajorSquared(zx: number, zy: number, c: number, h: number): number {
  const wx = (zx - c) / h;
  const wy = zy / h;
  const re = wx * wx - wy * wy - 1;
  const im = 2 * wx * wy;
  return (wx * wx + wy * wy + 1 + Math.sqrt(re * re + im * im)) / 2;
}

/** ρ = e + √(e² − 1) of the ellipse whose semi-major axis squared is e2 (so ρ + 1/ρ = 2e). */
export function rhoOf(e2: number): number {
  return Math.sqrt(e2) + Math.sqrt(Math.max(0, e2 - 1));
}

/**
 * ρ of the Bernstein ellipse of the interval with centre c and half-width h that passes through z = (zx, zy):
 * its semi-axes sum to ρ in units of h. 1 when z lies on the interval (up to rounding: near 1, ρ − 1 carries
 * about half the digits, which is harmless because no rule is accepted until ρ exceeds 1 by far more);
 * NaN when z is NaN (absent).
 */
export function bernsteinRho(zx: number, zy: number, c: number, h: number): number {
  return rhoOf(semiMajorSquared(zx, zy, c, h));
}
