import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  MAX_NODES,
  bernsteinRho,
  gaussLegendreRule,
  speedIntegral,
  speedIntegrals,
  speedZeros,
} from '../../src/spline/speedIntegral';
import { splineFromCoefficients } from '../../src/spline/createSpline';
import { parameterize } from '../../src/spline/parameterize';
import { expectClose } from '../helpers/close';
import { legendreRule } from '../helpers/reference';

interface Complex {
  re: number;
  im: number;
}
const mul = (a: Complex, b: Complex): Complex => ({ re: a.re * b.re - a.im * b.im, im: a.re * b.im + a.im * b.re });
const add = (a: Complex, b: Complex): Complex => ({ re: a.re + b.re, im: a.im + b.im });
const sub = (a: Complex, b: Complex): Complex => ({ re: a.re - b.re, im: a.im - b.im });
const abs = (a: Complex): number => Math.hypot(a.re, a.im);

/** P′ of a segment as the complex quadratic P′ₓ + i·P′ᵧ = A u² + B u + C, evaluated at complex u. */
function derivativeAt(c: Float64Array, u: Complex): Complex {
  const A = { re: 3 * c[0]!, im: 3 * c[4]! };
  const B = { re: 2 * c[1]!, im: 2 * c[5]! };
  const C = { re: c[2]!, im: c[6]! };
  return add(mul(add(mul(A, u), B), u), C);
}

/** Power-basis coefficients of a segment whose P′ is A(u − z₁)(u − z₂): zeros where we put them. */
function segmentWithZeros(A: Complex, z1: Complex, z2: Complex): Float64Array {
  const P1 = mul(A, { re: -(z1.re + z2.re), im: -(z1.im + z2.im) });
  const P0 = mul(A, mul(z1, z2));
  return Float64Array.from([A.re / 3, P1.re / 2, P0.re, 11, A.im / 3, P1.im / 2, P0.im, -7]);
}

function zerosOf(c: Float64Array): Float64Array {
  const out = new Float64Array(4);
  speedZeros(c, 0, out, 0);
  return out;
}

function speed(c: Float64Array, u: number): number {
  return abs(derivativeAt(c, { re: u, im: 0 }));
}

/**
 * High-precision ∫ₐᵇ speed, independent of the code under test: 20-point Gauss on panels graded
 * geometrically (ratio 2, down to 2⁻⁶⁰) towards the point of [a, b] nearest the real part of each zero,
 * so a near-cusp at distance d is met by panels no wider than about d.
 */
function reference(c: Float64Array, a: number, b: number, zeros: readonly number[]): number {
  const { nodes, weights } = legendreRule(20);
  const cuts = new Set<number>([a, b]);
  for (const re of zeros) {
    const r = Math.min(b, Math.max(a, re));
    cuts.add(r);
    for (let k = 1; k <= 60; k++) {
      const step = 2 ** -k;
      if (r - step > a) cuts.add(r - step);
      if (r + step < b) cuts.add(r + step);
    }
  }
  const sorted = [...cuts].sort((p, q) => p - q);
  let sum = 0;
  for (let j = 0; j + 1 < sorted.length; j++) {
    const lo = sorted[j]!;
    const hi = sorted[j + 1]!;
    const mid = (lo + hi) / 2;
    const half = (hi - lo) / 2;
    let s = 0;
    for (let k = 0; k < nodes.length; k++) s += weights[k]! * speed(c, mid + half * nodes[k]!);
    sum += half * s;
  }
  return sum;
}

const complexArb = (min: number, max: number): fc.Arbitrary<Complex> =>
  fc.record({ re: fc.double({ min, max, noNaN: true }), im: fc.double({ min, max, noNaN: true }) });
/** Complex numbers with parts in [−range, range] on a grid of 1e-6. */
const gridComplexArb = (range: number): fc.Arbitrary<Complex> => {
  const part = fc.integer({ min: -range * 1e6, max: range * 1e6 }).map((k) => k / 1e6);
  return fc.record({ re: part, im: part });
};

describe('gaussLegendreRule', () => {
  it('agrees with the test helper’s rule (the same Newton recurrence, written separately), weights positive, sum 2', () => {
    for (let n = 1; n <= MAX_NODES; n++) {
      const { nodes, weights } = gaussLegendreRule(n);
      const expected = legendreRule(n);
      const order = (xs: ArrayLike<number>): number[] => Array.from(xs).sort((p, q) => p - q);
      // legendreRule(1) starts Newton at cos(π·0.75/1.5) = 0, the exact node.
      const want = order(expected.nodes);
      order(nodes).forEach((x, i) => {
        expectClose(x, want[i]!, 1e-14, `n = ${n} node ${i}`);
      });
      expect(Array.from(weights).every((w) => w > 0)).toBe(true);
      expectClose(
        Array.from(weights).reduce((s, w) => s + w, 0),
        2,
        1e-14,
        `n = ${n} weight sum`,
      );
    }
  });

  it('rule n integrates every polynomial of degree ≤ 2n − 1 exactly, and not degree 2n', () => {
    for (let n = 1; n <= MAX_NODES; n++) {
      const { nodes, weights } = gaussLegendreRule(n);
      const integrate = (d: number): number => nodes.reduce((s, x, i) => s + weights[i]! * x ** d, 0);
      for (let d = 0; d <= 2 * n - 1; d++) {
        expectClose(integrate(d), d % 2 === 0 ? 2 / (d + 1) : 0, 1e-13, `n = ${n}, x^${d}`);
      }
      expect(Math.abs(integrate(2 * n) - 2 / (2 * n + 1))).toBeGreaterThan(1e-14);
    }
  });

  it('rejects a node count outside 1 … MAX_NODES', () => {
    for (const n of [0, MAX_NODES + 1, 2.5, NaN]) expect(() => gaussLegendreRule(n)).toThrow(RangeError);
  });
});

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
    for (const method of ['gauss', 'simpson', 'chords'] as const) {
      expect(() => parameterize(splineFromCoefficients(values), { method })).toThrow(/Segment 1 .*not a finite number/);
    }
  });

  it('a point segment has length 0 at any tolerance', () => {
    const point = Float64Array.from([0, 0, 0, 3, 0, 0, 0, 4]);
    expect(speedIntegral(point, 0, zerosOf(point), 0, 0, 1, 0)).toBe(0);
    expect(speedIntegral(point, 0, zerosOf(point), 0, 0.2, 0.9, 1e-10)).toBe(0);
  });
});
