import { describe, expect, it } from 'vitest';
import { taylorStep } from '../../src/spline/taylorStep';
import { segmentWithZeros, speed } from '../helpers/complexSegment';

// P′ with a zero near the real axis at 0.5 + 0.02i and one far away at 3 + i: from u = 0.45 the near zero is
// 0.054 away, so the Taylor series of the speed converges only for |δ| < 0.054 and taylorStep's circle has
// radius 0.75 · 0.054 ≈ 0.040. Both zeros count, whichever slot of the zeros array holds the near one.
const near = { re: 0.5, im: 0.02 };
const far = { re: 3, im: 1 };
const c = segmentWithZeros({ re: 60, im: 20 }, near, far);

describe('taylorStep refuses a step longer than the nearest zero allows', () => {
  for (const [name, zeros] of [
    ['near zero first', Float64Array.from([near.re, near.im, far.re, far.im])],
    ['near zero second', Float64Array.from([far.re, far.im, near.re, near.im])],
  ] as const) {
    it(`${name}: a short step is given, a step past the circle is NaN`, () => {
      const v = speed(c, 0.45);
      // About 0.01 in u: inside the circle, with a loose tolerance it is taken.
      const short = taylorStep(c, 0, zeros, 0, 0.45, 0.01 * v, 1e-3 * 0.01 * v);
      expect(short).toBeGreaterThan(0.008);
      expect(short).toBeLessThan(0.013);
      // About 0.05 in u, past the radius 0.040, even with a loose tolerance.
      for (const relative of [1e-3, 1e-6]) {
        expect(taylorStep(c, 0, zeros, 0, 0.45, 0.05 * v, relative * 0.05 * v)).toBeNaN();
        expect(taylorStep(c, 0, zeros, 0, 0.45, -0.05 * v, relative * 0.05 * v)).toBeNaN();
      }
    });
  }
});
