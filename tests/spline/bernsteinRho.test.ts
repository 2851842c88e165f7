import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bernsteinRho } from '../../src/spline/bernsteinRho';
import { expectClose } from '../helpers/close';
import { abs, add, complexArb, mul, sub } from '../helpers/complexSegment';

describe('bernsteinRho', () => {
  // ρ − 1 ≈ √(2(e − 1)) near the interval, so ρ carries about half the digits there (1e-8 absolute).
  it('is |w + √(w² − 1)| (the branch outside the unit disc) for w = (z − c)/h, to 1e-7', () => {
    fc.assert(
      fc.property(
        complexArb(-5, 5),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.01, max: 2, noNaN: true }),
        (z, c, h) => {
          const w = { re: (z.re - c) / h, im: z.im / h };
          const w2 = sub(mul(w, w), { re: 1, im: 0 });
          const r = Math.sqrt(abs(w2));
          const t = Math.atan2(w2.im, w2.re) / 2;
          const root = { re: r * Math.cos(t), im: r * Math.sin(t) };
          const expected = Math.max(abs(add(w, root)), abs(sub(w, root)));
          expectClose(bernsteinRho(z.re, z.im, c, h), expected, 1e-7, 'ρ');
        },
      ),
      { seed: 4102, numRuns: 300 },
    );
  });

  it('is 1 on the interval itself and NaN for an absent zero', () => {
    for (const x of [-1, -0.3, 0, 0.9, 1]) expect(bernsteinRho(x, 0, 0, 1)).toBe(1);
    expect(bernsteinRho(NaN, NaN, 0.5, 0.5)).toBeNaN();
  });
});
