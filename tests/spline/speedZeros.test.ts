import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { expectClose } from '../helpers/close';
import {
  abs,
  complexArb,
  derivativeAt,
  gridComplexArb,
  segmentWithZeros,
  speed,
  sub,
  zerosOf,
  type Complex,
} from '../helpers/complexSegment';

describe('speedZeros', () => {
  it('finds the zeros of P′, so that |P′(u)| = |A|·|u − z₁|·|u − z₂| on the real line', () => {
    fc.assert(
      // Zeros on a 1e-6 grid: fc.double's tiny values would push the coefficients into subnormal numbers.
      fc.property(complexArb(-400, 400), gridComplexArb(3), gridComplexArb(3), (A, z1, z2) => {
        fc.pre(abs(A) > 1e-3);
        const c = segmentWithZeros(A, z1, z2);
        const z = zerosOf(c);
        const found = [
          { re: z[0]!, im: z[1]! },
          { re: z[2]!, im: z[3]! },
        ];
        const scale = abs(A) * (1 + abs(z1)) * (1 + abs(z2));
        // The residual at a computed zero is rounding-sized: ε times the size of the terms of P′ there.
        const B = { re: 2 * c[1]!, im: 2 * c[5]! };
        const C = { re: c[2]!, im: c[6]! };
        for (const root of found) {
          const terms = abs(A) * abs(root) ** 2 + abs(B) * abs(root) + abs(C);
          expect(abs(derivativeAt(c, root))).toBeLessThanOrEqual(1e-13 * terms);
        }
        for (const u of [-0.5, 0, 0.3, 0.77, 1, 2]) {
          const factored = abs(A) * abs(sub({ re: u, im: 0 }, found[0]!)) * abs(sub({ re: u, im: 0 }, found[1]!));
          expect(Math.abs(factored - speed(c, u)), `speed at ${u}`).toBeLessThanOrEqual(2e-9 * scale);
        }
      }),
      { seed: 4101, numRuns: 300 },
    );
  });

  it('keeps every digit of a zero when B² − 4AC is near the real axis (a near-cusp beside a far zero)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 300, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.integer({ min: 3, max: 14 }),
        fc.integer({ min: 3, max: 12 }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        fc.boolean(),
        (a, r, d, shift, y, flip) => {
          const z1 = { re: r, im: 10 ** -d };
          const z2 = { re: r + 10 ** -shift, im: flip ? -y : y };
          const c = segmentWithZeros({ re: a, im: 0 }, z1, z2);
          const z = zerosOf(c);
          const found = [
            { re: z[0]!, im: z[1]! },
            { re: z[2]!, im: z[3]! },
          ];
          // Either order; each planted zero is found to rounding of the coefficients (≈ 1e-16 here).
          const err = (p: Complex, q: Complex): number => Math.max(abs(sub(p, z1)), abs(sub(q, z2)));
          expect(Math.min(err(found[0]!, found[1]!), err(found[1]!, found[0]!))).toBeLessThanOrEqual(1e-13);
        },
      ),
      { seed: 4105, numRuns: 300 },
    );
  });

  it('a linear P′ has one zero, a constant one none, and A·u² a double zero at 0', () => {
    // x = u², y = 2u: P′ = 2u + 2i as a complex number, zero at u = −i.
    const linear = zerosOf(Float64Array.from([0, 1, 0, 0, 0, 0, 2, 0]));
    expect(Number.isNaN(linear[0]!) && Number.isNaN(linear[1]!)).toBe(true);
    expectClose(linear[2]!, 0, 1e-15);
    expectClose(Math.abs(linear[3]!), 1, 1e-15);
    expect(Array.from(zerosOf(Float64Array.from([0, 0, 3, 1, 0, 0, 4, 2]))).every(Number.isNaN)).toBe(true);
    expect(Array.from(zerosOf(Float64Array.from([0, 0, 0, 5, 0, 0, 0, 5]))).every(Number.isNaN)).toBe(true);
    expect(Array.from(zerosOf(Float64Array.from([1, 0, 0, 0, 2, 0, 0, 0])))).toEqual([0, 0, 0, 0]);
  });
});
