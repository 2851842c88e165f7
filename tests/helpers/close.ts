import { expect } from 'vitest';

/** The one tolerance used across the math tests unless a test states a looser or tighter one. */
export const TOL = 1e-12;

/** Asserts |actual − expected| ≤ tol · max(1, |expected|) (relative for large values, absolute near 0). */
export function expectClose(actual: number, expected: number, tol = TOL, what = 'value'): void {
  const err = Math.abs(actual - expected);
  const bound = tol * Math.max(1, Math.abs(expected));
  if (!(err <= bound)) {
    expect.fail(`${what}: ${actual} differs from ${expected} by ${err} (allowed ${bound})`);
  }
}

/** Asserts both coordinates of a point with expectClose. */
export function expectPointClose(
  actual: { x: number; y: number },
  expected: { x: number; y: number },
  tol = TOL,
  what = 'point',
): void {
  expectClose(actual.x, expected.x, tol, `${what}.x`);
  expectClose(actual.y, expected.y, tol, `${what}.y`);
}
