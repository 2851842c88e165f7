import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { speedIntegral, speedIntegrals } from '../../src/spline/speedIntegral';
import { splineFromCoefficients } from '../../src/spline/createSpline';
import { parameterize } from '../../src/spline/parameterize';
import { expectClose } from '../helpers/close';
import { abs, arcReference as reference, complexArb, segmentWithZeros, zerosOf } from '../helpers/complexSegment';
import { ARC_METHODS } from '../../src/spline/parameterize';

describe('speedIntegral', () => {
  it('meets its tolerance on segments with a zero planted at any distance from [0, 1], down to a true cusp', () => {
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        fc.double({ min: -0.2, max: 1.2, noNaN: true }),
        fc.integer({ min: 0, max: 14 }),
        complexArb(-2, 2),
        fc.constantFrom(1e-3, 1e-6, 1e-9, 1e-12),
        (A, r, decades, z2, relative) => {
          fc.pre(abs(A) > 1);
          const d = decades === 14 ? 0 : 10 ** -decades; // 14: exactly on the real line, a cusp
          const c = segmentWithZeros(A, { re: r, im: d }, z2);
          const exact = reference(c, 0, 1, [r, z2.re]);
          const tolerance = relative * exact;
          const got = speedIntegral(c, 0, zerosOf(c), 0, 0, 1, tolerance);
          expect(Math.abs(got - exact)).toBeLessThanOrEqual(tolerance + 1e-14 * exact);
        },
      ),
      { seed: 4103, numRuns: 400 },
    );
  });

  it('meets its tolerance on sub-intervals, and reversed limits give the negative', () => {
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        complexArb(-1.5, 1.5),
        complexArb(-1.5, 1.5),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (A, z1, z2, p, q) => {
          fc.pre(abs(A) > 1 && Math.abs(p - q) > 1e-6);
          const c = segmentWithZeros(A, { re: z1.re, im: z1.im / 1000 }, z2);
          const [a, b] = p < q ? [p, q] : [q, p];
          const exact = reference(c, a, b, [z1.re, z2.re]);
          const tolerance = 1e-9 * exact;
          const zeros = zerosOf(c);
          const got = speedIntegral(c, 0, zeros, 0, a, b, tolerance);
          expect(Math.abs(got - exact)).toBeLessThanOrEqual(tolerance + 1e-14 * exact);
          expect(speedIntegral(c, 0, zeros, 0, b, a, tolerance)).toBe(-got);
          expect(speedIntegral(c, 0, zeros, 0, a, a, tolerance)).toBe(0);
        },
      ),
      { seed: 4104, numRuns: 300 },
    );
  });

  it('the semicubical cusp (t², t³), t = 2u − 1, has its closed-form length', () => {
    const cusp = Float64Array.from([0, 4, -4, 1, 8, -12, 6, -1]);
    const exact = (2 * (13 * Math.sqrt(13) - 8)) / 27;
    for (const tolerance of [1e-4, 1e-8, 1e-12]) {
      expect(Math.abs(speedIntegral(cusp, 0, zerosOf(cusp), 0, 0, 1, tolerance) - exact)).toBeLessThanOrEqual(
        tolerance + 1e-15,
      );
    }
  });

  it('a tolerance below rounding still ends, with the value to rounding', () => {
    const c = segmentWithZeros({ re: 90, im: -40 }, { re: 0.4, im: 1e-7 }, { re: 0.6, im: -0.3 });
    const exact = reference(c, 0, 1, [0.4, 0.6]);
    expectClose(speedIntegral(c, 0, zerosOf(c), 0, 0, 1, 1e-300), exact, 1e-13);
    expectClose(speedIntegral(c, 0, zerosOf(c), 0, 0, 1, 0), exact, 1e-13);
  });

  it('on a tiny interval beside a near-cusp whose zero has a close neighbour, stays within the tolerance', () => {
    // P′ = 3(u − z₁)(u − z₂), z₁ = 0.3 + 1e-12·i, z₂ = 0.30000000405 + 0.5i (B² − 4AC nearly real). The exact
    // value over [0.2999999995, 0.3000000025] is 4.8750120849e-18 (40-digit arithmetic); the floor of
    // evaluating P′ in doubles there is about 1e-8 of it.
    const c = Float64Array.from([
      1, -0.900000006075, 0.27000000364349996, 11, 0, -0.7500000000014999, 0.4500000000009, -7,
    ]);
    const exact = 4.8750120849e-18;
    const got = speedIntegral(c, 0, zerosOf(c), 0, 0.2999999995, 0.3000000025, 1e-6 * exact);
    expect(Math.abs(got - exact)).toBeLessThanOrEqual(1e-6 * exact);
  });

  it('speedIntegrals gives each of its parts within its share of the tolerance', () => {
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        complexArb(-1.5, 1.5),
        complexArb(-1.5, 1.5),
        fc.integer({ min: 1, max: 7 }),
        (A, z1, z2, parts) => {
          fc.pre(abs(A) > 1);
          const c = segmentWithZeros(A, { re: z1.re, im: z1.im / 100 }, z2);
          const out = new Float64Array(parts + 2).fill(-1);
          const whole = reference(c, 0, 1, [z1.re, z2.re]);
          const tolerance = 1e-9 * whole;
          speedIntegrals(c, 0, zerosOf(c), 0, 0, 1, parts, tolerance, out, 1);
          expect([out[0], out[parts + 1]]).toEqual([-1, -1]);
          for (let k = 0; k < parts; k++) {
            const exact = reference(c, k / parts, (k + 1) / parts, [z1.re, z2.re]);
            expect(Math.abs(out[k + 1]! - exact)).toBeLessThanOrEqual(tolerance / parts + 1e-14 * whole);
          }
        },
      ),
      { seed: 4106, numRuns: 100 },
    );
  });

  it('returns NaN at once for a coefficient that is not finite, and rejects bad limits or tolerances', () => {
    const bad = Float64Array.from([1, NaN, 0, 0, 0, 1, 0, 0]);
    expect(speedIntegral(bad, 0, zerosOf(bad), 0, 0, 1, 1e-10)).toBeNaN();
    const good = Float64Array.from([1, 0, 1, 0, 0, 1, 0, 0]);
    const zeros = zerosOf(good);
    for (const [a, b] of [
      [NaN, 1],
      [0, Infinity],
      [-Infinity, 0],
    ] as const) {
      expect(() => speedIntegral(good, 0, zeros, 0, a, b, 1e-10)).toThrow(RangeError);
    }
    for (const tolerance of [-1e-10, NaN])
      expect(() => speedIntegral(good, 0, zeros, 0, 0, 1, tolerance)).toThrow(RangeError);
    expect(() => {
      speedIntegrals(good, 0, zeros, 0, 0, 1, 0, 1e-10, new Float64Array(1), 0);
    }).toThrow(RangeError);
    expect(() => {
      speedIntegrals(good, 0, zeros, 0, 1, 0, 1, 1e-10, new Float64Array(1), 0);
    }).toThrow(RangeError);
  });

  it('parameterize refuses a spline with a coefficient that is not finite, naming the segment', () => {
    const values = Float64Array.from([1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, Infinity, 0, 0]);
    for (const method of ARC_METHODS) {
      expect(() => parameterize(splineFromCoefficients(values), { method })).toThrow(/Segment 1 .*not a finite number/);
    }
  });

  it('a point segment has length 0 at any tolerance', () => {
    const point = Float64Array.from([0, 0, 0, 3, 0, 0, 0, 4]);
    expect(speedIntegral(point, 0, zerosOf(point), 0, 0, 1, 0)).toBe(0);
    expect(speedIntegral(point, 0, zerosOf(point), 0, 0.2, 0.9, 1e-10)).toBe(0);
  });
});
