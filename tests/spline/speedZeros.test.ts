import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { speedZeros } from '../../src/spline/speedZeros';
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

describe('speedZeros of a segment inside others', () => {
  it('finds the planted zeros of the segment at the offset, writes only its four slots, in any quadrant of B² − 4AC', () => {
    fc.assert(
      fc.property(
        complexArb(-400, 400),
        gridComplexArb(3),
        gridComplexArb(3),
        fc.integer({ min: 0, max: 2 }),
        fc.integer({ min: 0, max: 3 }),
        (A, z1, z2, segment, at) => {
          fc.pre(abs(A) > 1e-2 && abs(sub(z1, z2)) > 1e-2);
          const all = new Float64Array(24);
          for (let s = 0; s < 3; s++)
            all.set(segmentWithZeros({ re: 5, im: -2 }, { re: 9, im: 9 }, { re: -8, im: 7 }), 8 * s);
          all.set(segmentWithZeros(A, z1, z2), 8 * segment);
          const out = new Float64Array(8).fill(-1);
          speedZeros(all, 8 * segment, out, at);
          const found = [
            { re: out[at]!, im: out[at + 1]! },
            { re: out[at + 2]!, im: out[at + 3]! },
          ];
          const err = (p: Complex, q: Complex): number => Math.max(abs(sub(p, z1)), abs(sub(q, z2)));
          const scale = (1 + abs(z1) + abs(z2)) * (1 + 1 / abs(sub(z1, z2)));
          expect(Math.min(err(found[0]!, found[1]!), err(found[1]!, found[0]!))).toBeLessThanOrEqual(1e-11 * scale);
          for (let k = 0; k < 8; k++) if (k < at || k > at + 3) expect(out[k], `slot ${k}`).toBe(-1);
        },
      ),
      { seed: 4107, numRuns: 300 },
    );
  });

  it('finds each zero with its sign when B² − 4AC is real (either sign) or purely imaginary (either sign)', () => {
    // D = A²(z₁ − z₂)²; with A = 1 it is real positive (two real zeros), real negative (a conjugate pair) or ±i
    // (z₁ − z₂ = e^{±iπ/4}); the other A turn it by arg A² (−3 and 2i: real again, 1.5 − i: off the axes).
    const h = Math.SQRT1_2;
    const cases: [Complex, Complex][] = [
      [
        { re: 0.75, im: 0 },
        { re: 0.25, im: 0 },
      ],
      [
        { re: 0.5, im: 0.3 },
        { re: 0.5, im: -0.3 },
      ],
      [
        { re: 0.2 + h, im: 0.1 + h },
        { re: 0.2, im: 0.1 },
      ],
      [
        { re: 0.2 + h, im: 0.1 - h },
        { re: 0.2, im: 0.1 },
      ],
      [
        { re: 0.2, im: 0.1 },
        { re: 0.2 + h, im: 0.1 + h },
      ],
    ];
    for (const [z1, z2] of cases) {
      for (const A of [
        { re: 1, im: 0 },
        { re: -3, im: 0 },
        { re: 0, im: 2 },
        { re: 1.5, im: -1 },
      ]) {
        const z = zerosOf(segmentWithZeros(A, z1, z2));
        const found = [
          { re: z[0]!, im: z[1]! },
          { re: z[2]!, im: z[3]! },
        ];
        const err = (p: Complex, q: Complex): number => Math.max(abs(sub(p, z1)), abs(sub(q, z2)));
        const what = `A ${A.re}${A.im >= 0 ? '+' : ''}${A.im}i, zeros ${JSON.stringify([z1, z2])}: ${Array.from(z).join(', ')}`;
        expect(Math.min(err(found[0]!, found[1]!), err(found[1]!, found[0]!)), what).toBeLessThanOrEqual(1e-14);
      }
    }
  });

  it('keeps every digit of a near and a far zero when √D lies exactly on an axis and B leans along the other', () => {
    // P′ = u² + B u + C (A = 1) with B nearly ∓i (resp. 1) and C tiny, built so that Im D = 2·Re B·Im B − 4·Im C
    // is exactly 0: √D = ±i·s (D < 0) or ±s (D > 0), its other part exactly 0. The sign of √D must follow B's
    // part along that axis, or q = −(B + √D)/2 cancels and the far zero C/q loses digits. References by the
    // quadratic formula with the cancelling difference written out: 1 − s = (1 − s²)/(1 + s).
    const e = 2 ** -40;
    const rel = (p: Complex, q: Complex): number => abs(sub(p, q)) / abs(q);
    for (const c of [1e-8, 3e-7, 1e-10]) {
      // B = e − i, C = c − i·e/2: D = e² − 1 − 4c < 0, s = √−D.
      const s1 = Math.sqrt(1 + 4 * c - e * e);
      // B = 1 − i·e, C = c − i·e/2: D = 1 − e² − 4c > 0, s = √D.
      const s2 = Math.sqrt(1 - 4 * c - e * e);
      const cases: [number[], Complex, Complex][] = [
        [
          [1 / 3, e / 2, c, 0, 0, -0.5, -e / 2, 0],
          { re: -e / 2, im: (1 + s1) / 2 },
          { re: -e / 2, im: (e * e - 4 * c) / (1 + s1) / 2 },
        ],
        [
          [1 / 3, 0.5, c, 0, 0, -e / 2, -e / 2, 0],
          { re: -(1 + s2) / 2, im: e / 2 },
          { re: -(e * e + 4 * c) / (1 + s2) / 2, im: e / 2 },
        ],
      ];
      for (const [values, z1, z2] of cases) {
        const z = zerosOf(Float64Array.from(values));
        const found = [
          { re: z[0]!, im: z[1]! },
          { re: z[2]!, im: z[3]! },
        ];
        const err = (p: Complex, q: Complex): number => Math.max(rel(p, z1), rel(q, z2));
        const what = `[${values.join(', ')}]: ${Array.from(z).join(', ')}`;
        expect(Math.min(err(found[0]!, found[1]!), err(found[1]!, found[0]!)), what).toBeLessThanOrEqual(1e-14);
      }
    }
  });

  it('finds a double zero, where B² − 4AC is exactly 0 (√D = 0 must not become 0/0)', () => {
    // P′ = 3(u − ½)²: A = 3, B = −3, C = ¾, so D = 9 − 9 = 0 exactly.
    // (+ 0 reads −0 as 0: the sign of a zero imaginary part does not matter.)
    expect(Array.from(zerosOf(Float64Array.from([1, -1.5, 0.75, 0, 0, 0, 0, 0])), (v) => v + 0)).toEqual([
      0.5, 0, 0.5, 0,
    ]);
  });
});
