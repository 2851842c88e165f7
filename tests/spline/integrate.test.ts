import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { adaptiveSimpson } from '../../src/spline/integrate';
import { expectClose } from '../helpers/close';

const RULES = [['adaptiveSimpson', adaptiveSimpson]] as const;

describe('integrate', () => {
  it.each(RULES)('%s of anything over an empty interval is 0', (_, rule) => {
    expect(rule(() => 1, 0.3, 0.3, 1e-10)).toBe(0);
  });

  it.each(RULES)('%s of the zero function is 0 and stops', (_, rule) => {
    let calls = 0;
    expect(
      rule(
        () => {
          calls++;
          return 0;
        },
        0,
        1,
        0,
      ),
    ).toBe(0);
    expect(calls).toBeLessThan(100);
  });

  it.each(RULES)('%s meets its tolerance on smooth integrands with known integrals', (_, rule) => {
    const cases: [(x: number) => number, number, number, number][] = [
      [Math.exp, 0, 1, Math.E - 1],
      [(x) => Math.sqrt(1 + 9 * x * x), 0, 1, (3 * Math.sqrt(10) + Math.asinh(3)) / 6],
      [(x) => 1 / (1 + 25 * x * x), -1, 1, (2 / 5) * Math.atan(5)],
      [Math.sin, 0, Math.PI, 2],
    ];
    for (const [f, a, b, exact] of cases) {
      for (const tol of [1e-6, 1e-10, 1e-13]) {
        expect(Math.abs(rule(f, a, b, tol) - exact)).toBeLessThanOrEqual(Math.max(tol, 4e-16 * exact));
      }
    }
  });

  // parameterize's 'simpson' still splits its integrals at the speed minima (speedMinima), but Simpson's own
  // estimate sees a kink anywhere in an interval.
  it('adaptiveSimpson handles a kink (|x − c|, a cusp’s speed) to its tolerance', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.001, max: 0.999, noNaN: true }), (c) => {
        const exact = (c * c + (1 - c) * (1 - c)) / 2;
        expect(Math.abs(adaptiveSimpson((x) => Math.abs(x - c), 0, 1, 1e-11) - exact)).toBeLessThanOrEqual(1e-10);
      }),
      { seed: 31, numRuns: 40 },
    );
  });

  it.each(RULES)('%s integrates backwards with the opposite sign', (_, rule) => {
    expectClose(rule(Math.exp, 1, 0, 1e-12), 1 - Math.E, 1e-12);
  });
});

describe('adaptiveSimpson’s bisection', () => {
  /** The integral and how many times the integrand was called. */
  function counted(f: (x: number) => number, a: number, b: number, tolerance: number): [number, number] {
    let calls = 0;
    const value = adaptiveSimpson(
      (x) => {
        calls++;
        return f(x);
      },
      a,
      b,
      tolerance,
    );
    return [value, calls];
  }

  it('bisects twice before accepting, even when the first estimates agree: 3 + 2·(1 + 2 + 4) = 17 calls', () => {
    expect(counted(() => 0, 0, 1, 0)).toEqual([0, 17]);
    expect(counted(() => 2, -1, 3, 1)).toEqual([8, 17]);
  });

  it('is exact to rounding on quartics and quintics at the first accepted level (Richardson: S + (S − S₀)/15)', () => {
    // Plain composite Simpson on 8 intervals is off by ∫f⁗/180·h⁴ ≈ 3.3e-5 for x⁴; the extrapolated
    // estimate is Boole's rule, exact up to degree 5.
    const [quartic, quarticCalls] = counted((x) => x ** 4, 0, 1, 1);
    expectClose(quartic, 1 / 5, 1e-15);
    expect(quarticCalls).toBe(17);
    const [quintic] = counted((x) => x ** 5 - 2 * x ** 3, -1, 2, 1);
    expectClose(quintic, 64 / 6 - 1 / 6 - (2 * (16 - 1)) / 4, 1e-14);
  });

  it('accepts an interval whose estimates differ by exactly 15·tol ("at most", not "less than")', () => {
    // x⁴ on [0, 12]: every number below is exact in doubles. At depth 2 the intervals are 3 wide, and for a
    // quartic the halves differ from the whole by (15/16)·w⁵/120 = 243/128 on each (f⁗ = 24 everywhere); the
    // tolerance there is tol/4. With 15·tol/4 = 243/128 exactly, all four are accepted at once.
    const atBound = (4 * (243 / 128)) / 15;
    expect(15 * (atBound / 4)).toBe(243 / 128);
    const [value, calls] = counted((x) => x ** 4, 0, 12, atBound);
    expect(calls).toBe(17);
    expectClose(value, 12 ** 5 / 5, 1e-15);
    // Not vacuous: a hair below the bound, all four are bisected once more.
    expect(counted((x) => x ** 4, 0, 12, atBound * (1 - 1e-15))[1]).toBe(17 + 4 * 2 * 2);
  });

  it('accepts an interval whose estimates differ by exactly 4ε·|whole| at tolerance 0 (rounding, "at most")', () => {
    // f = 1 on [0, 12] except at 0.75, a quarter point of the depth-2 interval [0, 3] only, where it is
    // 1 + δ: there the halves sum to 3 + 4·¼·δ against the whole 3, so err = δ. Every number is exact in
    // doubles, and δ = 3·2⁻⁵⁰ makes err = 4ε·3 = 4ε·|whole| exactly. Elsewhere err = 0.
    const bumped = (delta: number) => (x: number) => (x === 0.75 ? 1 + delta : 1);
    const [value, calls] = counted(bumped(3 * 2 ** -50), 0, 12, 0);
    expect(calls).toBe(17);
    expectClose(value, 12, 1e-15);
    // Not vacuous: a bump one step larger is bisected further.
    expect(counted(bumped(4 * 2 ** -50), 0, 12, 0)[1]).toBeGreaterThan(17);
  });

  it('integrates an empty interval to 0 without calling the integrand', () => {
    expect(counted(() => 1, 0.3, 0.3, 1e-10)).toEqual([0, 0]);
  });

  it('stops bisecting a jump at depth 40: 3 + 2·(1 + 2 + 4 + 2·38) = 169 calls, within 2⁻⁴⁰ of the integral', () => {
    // With tolerance 0 only the interval holding the jump keeps failing; each level splits it in two.
    const c = Math.SQRT1_2;
    const [value, calls] = counted((x) => (x < c ? 0 : 1), 0, 1, 0);
    expect(calls).toBe(169);
    expect(Math.abs(value - (1 - c))).toBeLessThanOrEqual(2 ** -40);
  });

  it('stops at rounding with tolerance 0 on a smooth integrand, accurate to rounding', () => {
    const [value, calls] = counted(Math.exp, 0, 1, 0);
    expectClose(value, Math.E - 1, 1e-15);
    // Far from the 2⁴⁰ intervals of the depth cap: the rounding test stops it.
    expect(calls).toBeLessThan(20_000);
  });
});
