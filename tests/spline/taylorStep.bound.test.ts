import { describe, expect, it } from 'vitest';
import { taylorStep } from '../../src/spline/taylorStep';
import { arcReference, segmentWithZeros, zerosOf, type Complex } from '../helpers/complexSegment';

// taylorStep gives a step exactly when its proven bound vouches for eps (src/spline/taylorStep.ts): on the circle
// |δ| = ρ = 0.75·D (D the distance from u to the nearest zero of P′), M² = Σ |qₖ| ρᵏ with Q(δ) = |P′(u + δ)|²
// = Σ qₖ δᵏ, and the arc length left out by the degree-6 polynomial is at most M·|δ|·q⁶ / (7(1 − q)),
// q = |δ|/ρ. The bound is computed here from the zeros the segment was built with, apart from the code.

/** The bound above for a step δ from u on the segment c whose P′ has the zeros z1, z2. */
function bound(c: Float64Array, z1: Complex, z2: Complex, u: number, delta: number): number {
  const rho = 0.75 * Math.min(Math.hypot(u - z1.re, z1.im), Math.hypot(u - z2.re, z2.im));
  // P′(u + δ) = a + b·δ + e·δ² per coordinate.
  const a = [3 * c[0]! * u * u + 2 * c[1]! * u + c[2]!, 3 * c[4]! * u * u + 2 * c[5]! * u + c[6]!] as const;
  const b = [6 * c[0]! * u + 2 * c[1]!, 6 * c[4]! * u + 2 * c[5]!] as const;
  const e = [3 * c[0]!, 3 * c[4]!] as const;
  const dot = (p: readonly number[], r: readonly number[]): number => p[0]! * r[0]! + p[1]! * r[1]!;
  const q = [dot(a, a), 2 * dot(a, b), dot(b, b) + 2 * dot(a, e), 2 * dot(b, e), dot(e, e)];
  const m = Math.sqrt(q.reduce((sum, qk, k) => sum + Math.abs(qk) * rho ** k, 0));
  const x = Math.abs(delta) / rho;
  return (m * Math.abs(delta) * x ** 6) / (7 * (1 - x));
}

/** Four segments by the zeros of P′ (and its leading coefficient), near and far, on either side of [0, 1]. */
const SEGMENTS: [Complex, Complex, Complex][] = [
  [
    { re: 60, im: 20 },
    { re: 0.5, im: 0.3 },
    { re: 2, im: 1 },
  ],
  [
    { re: -40, im: 90 },
    { re: 0.2, im: -0.15 },
    { re: 0.9, im: 0.4 },
  ],
  [
    { re: 100, im: 0 },
    { re: 0.5, im: 0.6 },
    { re: 0.5, im: -0.6 },
  ],
  [
    { re: 25, im: -70 },
    { re: 1.3, im: 0.05 },
    { re: -0.4, im: 0.5 },
  ],
];

describe('taylorStep gives a step when, and only when, its bound vouches for eps', () => {
  it('eps = bound / 0.73: given, and the arc covered is g within eps; eps = bound / 1.05: NaN', () => {
    let cases = 0;
    const wrong: string[] = [];
    for (const [A, z1, z2] of SEGMENTS) {
      const c = segmentWithZeros(A, z1, z2);
      const zeros = zerosOf(c);
      const kinks = [z1.re, z2.re];
      for (const u of [0.1, 0.35, 0.6, 0.85]) {
        const rho = 0.75 * Math.min(Math.hypot(u - z1.re, z1.im), Math.hypot(u - z2.re, z2.im));
        // Steps of 5 % to 45 % of the circle's radius, either way (longer ones leave the polynomial too far from
        // the arc for Newton's three steps to reach a quarter of a loose eps).
        for (const step of [0.05, 0.15, 0.3, 0.45].flatMap((f) => [f * rho, -f * rho])) {
          if (u + step < 0 || u + step > 1) continue;
          cases++;
          const g = arcReference(c, u, u + step, kinks);
          const b = bound(c, z1, z2, u, step);
          const name = `A = ${A.re}${A.im >= 0 ? '+' : ''}${A.im}i, u = ${u}, step ${step.toFixed(5)}`;
          // Newton stops at a residual of eps / 4, which leaves 0.75 · eps for the bound.
          const eps = b / 0.73;
          const delta = taylorStep(c, 0, zeros, 0, u, g, eps);
          if (Number.isNaN(delta)) wrong.push(`${name}: NaN at eps = bound / 0.73`);
          else {
            const error = Math.abs(arcReference(c, u, u + delta, kinks) - g);
            if (!(error <= eps + 1e-14 * Math.abs(g))) wrong.push(`${name}: off by ${error / eps} eps`);
          }
          const refused = taylorStep(c, 0, zeros, 0, u, g, b / 1.05);
          if (!Number.isNaN(refused)) wrong.push(`${name}: a step at eps = bound / 1.05`);
        }
      }
    }
    expect(cases).toBe(118);
    expect(wrong).toEqual([]);
  });

  it('the δ⁶ term counts: steps where it exceeds eps = 1e-12 · g still cover g within eps', () => {
    // Found by a seeded search of the property test's space: here the polynomial's last term (v₅) moves the
    // arc covered by more than eps.
    const cases: [Complex, Complex, Complex, number, number][] = [
      [
        { re: -265.4987633228302, im: -255.38653135299683 },
        { re: 1.9215048849582672, im: -0.10656404495239258 },
        { re: 0.16202878952026367, im: -0.6354756355285645 },
        0.456,
        0.00637,
      ],
      [
        { re: -220.25656700134277, im: -297.3422348499298 },
        { re: 0.8036780841648579, im: 0.9483308792114258 },
        { re: -0.7090139389038086, im: 0.5021658837795258 },
        0.757,
        -0.00852,
      ],
      [
        { re: -253.61480712890625, im: -224.47927594184875 },
        { re: -0.44194191694259644, im: 1.249338299036026 },
        { re: 0.6822668313980103, im: 1.605566143989563 },
        0.583,
        0.013792,
      ],
    ];
    for (const [A, z1, z2, u, step] of cases) {
      const c = segmentWithZeros(A, z1, z2);
      const g = arcReference(c, u, u + step, [z1.re, z2.re]);
      const eps = 1e-12 * Math.abs(g);
      const delta = taylorStep(c, 0, zerosOf(c), 0, u, g, eps);
      expect(delta).not.toBeNaN();
      expect(Math.abs(arcReference(c, u, u + delta, [z1.re, z2.re]) - g)).toBeLessThanOrEqual(
        eps + 1e-14 * Math.abs(g),
      );
    }
  });
});

describe('taylorStep: tolerances and zeros it cannot vouch for', () => {
  it('a NaN tolerance is never met: NaN, on a line and on a curve', () => {
    // P(u) = (30u, 40u): constant speed 50, no zeros of P′.
    const line = Float64Array.from([0, 0, 30, 0, 0, 0, 40, 0]);
    expect(taylorStep(line, 0, zerosOf(line), 0, 0.3, 10, NaN)).toBeNaN();
    const c = segmentWithZeros({ re: 60, im: 20 }, { re: 0.5, im: 1.5 }, { re: 2, im: 1 });
    expect(taylorStep(c, 0, zerosOf(c), 0, 0.3, 0.05, NaN)).toBeNaN();
  });

  it('P′ linear (one zero, the other slot NaN): the one zero bounds the step, in either slot', () => {
    // P′ = 40·(u − (0.5 + 0.05i)) as a complex number: a quadratic segment (no u³ term).
    const c = Float64Array.from([0, 20, -20, 0, 0, 0, -2, 0]);
    const z = { re: 0.5, im: 0.05 };
    for (const zeros of [Float64Array.from([NaN, NaN, z.re, z.im]), Float64Array.from([z.re, z.im, NaN, NaN])]) {
      // From u = 0.3 the zero is 0.206 away, the circle's radius 0.155: a step of 0.01 in u is given within
      // eps, one of 0.17 (inside the zero's distance, where the Taylor series still converges) is NaN.
      const short = arcReference(c, 0.3, 0.31, [z.re]);
      const delta = taylorStep(c, 0, zeros, 0, 0.3, short, 1e-6 * short);
      expect(Math.abs(arcReference(c, 0.3, 0.3 + delta, [z.re]) - short)).toBeLessThanOrEqual(1e-6 * short);
      const long = arcReference(c, 0.3, 0.47, [z.re]);
      expect(taylorStep(c, 0, zeros, 0, 0.3, long, 1e-3 * long)).toBeNaN();
    }
  });
});
