import fc from 'fast-check';
import { speedZeros } from '../../src/spline/speedZeros';
import { legendreRule } from './reference';

// One cubic segment's derivative as a complex quadratic, for the tests of speedZeros, bernsteinRho and
// speedIntegral: plain complex arithmetic, written apart from the code under test.

export interface Complex {
  re: number;
  im: number;
}
export const mul = (a: Complex, b: Complex): Complex => ({
  re: a.re * b.re - a.im * b.im,
  im: a.re * b.im + a.im * b.re,
});
export const add = (a: Complex, b: Complex): Complex => ({ re: a.re + b.re, im: a.im + b.im });
export const sub = (a: Complex, b: Complex): Complex => ({ re: a.re - b.re, im: a.im - b.im });
export const abs = (a: Complex): number => Math.hypot(a.re, a.im);

/** P′ of a segment as the complex quadratic P′ₓ + i·P′ᵧ = A u² + B u + C, evaluated at complex u. */
export function derivativeAt(c: Float64Array, u: Complex): Complex {
  const A = { re: 3 * c[0]!, im: 3 * c[4]! };
  const B = { re: 2 * c[1]!, im: 2 * c[5]! };
  const C = { re: c[2]!, im: c[6]! };
  return add(mul(add(mul(A, u), B), u), C);
}

/** Power-basis coefficients of a segment whose P′ is A(u − z₁)(u − z₂): zeros where we put them. */
export function segmentWithZeros(A: Complex, z1: Complex, z2: Complex): Float64Array {
  const P1 = mul(A, { re: -(z1.re + z2.re), im: -(z1.im + z2.im) });
  const P0 = mul(A, mul(z1, z2));
  return Float64Array.from([A.re / 3, P1.re / 2, P0.re, 11, A.im / 3, P1.im / 2, P0.im, -7]);
}

export function zerosOf(c: Float64Array): Float64Array {
  const out = new Float64Array(4);
  speedZeros(c, 0, out, 0);
  return out;
}

export function speed(c: Float64Array, u: number): number {
  return abs(derivativeAt(c, { re: u, im: 0 }));
}

export const complexArb = (min: number, max: number): fc.Arbitrary<Complex> =>
  fc.record({ re: fc.double({ min, max, noNaN: true }), im: fc.double({ min, max, noNaN: true }) });
/** Complex numbers with parts in [−range, range] on a grid of 1e-6. */
export const gridComplexArb = (range: number): fc.Arbitrary<Complex> => {
  const part = fc.integer({ min: -range * 1e6, max: range * 1e6 }).map((k) => k / 1e6);
  return fc.record({ re: part, im: part });
};

const RULE = legendreRule(20);

/**
 * ∫ₐᵇ speed du by 20-point Gauss on panels graded towards the real parts of the zeros of P′ (where the speed
 * has its kinks): an arc-length reference for a segment of segmentWithZeros.
 */
export function arcReference(c: Float64Array, a: number, b: number, zeros: readonly number[]): number {
  if (a > b) return -arcReference(c, b, a, zeros);
  const cuts = new Set<number>([a, b]);
  for (const re of zeros) {
    const r = Math.min(b, Math.max(a, re));
    cuts.add(r);
    for (let k = 1; k <= 60; k++) {
      if (r - 2 ** -k > a) cuts.add(r - 2 ** -k);
      if (r + 2 ** -k < b) cuts.add(r + 2 ** -k);
    }
  }
  const sorted = [...cuts].sort((p, q) => p - q);
  let sum = 0;
  for (let j = 0; j + 1 < sorted.length; j++) {
    const mid = (sorted[j]! + sorted[j + 1]!) / 2;
    const half = (sorted[j + 1]! - sorted[j]!) / 2;
    let s = 0;
    for (let k = 0; k < RULE.nodes.length; k++) s += RULE.weights[k]! * speed(c, mid + half * RULE.nodes[k]!);
    sum += half * s;
  }
  return sum;
}
