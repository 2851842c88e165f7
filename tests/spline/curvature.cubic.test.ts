import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createSpline, splineFromCoefficients } from '../../src/spline';
import { curvature, curvatureComb } from '../../src/spline/curvature';
import { expectClose } from '../helpers/close';
import { randomWalk } from '../helpers/cubicSpline';

/** P′ and P″ of segment s at u, expanded term by term from the power basis ([ax, bx, cx, dx, ay, by, cy, dy]). */
function derivatives(c: Float64Array, s: number, u: number): [number, number, number, number] {
  const [ax, bx, cx, , ay, by, cy] = Array.from(c.subarray(8 * s, 8 * s + 8));
  return [
    3 * ax! * u * u + 2 * bx! * u + cx!,
    3 * ay! * u * u + 2 * by! * u + cy!,
    6 * ax! * u + 2 * bx!,
    6 * ay! * u + 2 * by!,
  ];
}

/** κ = (x′y″ − y′x″) / |P′|³ from the expanded derivatives. */
function referenceCurvature(c: Float64Array, s: number, u: number): number {
  const [dx, dy, ddx, ddy] = derivatives(c, s, u);
  return (dx * ddy - dy * ddx) / Math.hypot(dx, dy) ** 3;
}

const coefficient = fc.double({ min: -300, max: 300, noNaN: true });

describe('curvature of a full cubic', () => {
  it('of x = u³ − u² + 2u, y = −u³ + 2u² + u is −14/13^(3/2) at u = 1 and −0.5/8.125^(3/2) at u = ½', () => {
    const cubic = splineFromCoefficients(Float64Array.from([1, -1, 2, 0, -1, 2, 1, 0]));
    // u = 1: P′ = (3, 2), P″ = (4, −2). u = ½: P′ = (1.75, 2.25), P″ = (1, 1).
    expectClose(curvature(cubic, 0, 1), -14 / 13 ** 1.5);
    expectClose(curvature(cubic, 0, 0.5), -0.5 / 8.125 ** 1.5);
  });

  it('is (x′y″ − y′x″)/|P′|³ for any cubic, at any u, in any segment', () => {
    fc.assert(
      fc.property(fc.array(coefficient, { minLength: 16, maxLength: 16 }), fc.double({ min: 0, max: 1 }), (v, u) => {
        const c = Float64Array.from(v);
        const spline = splineFromCoefficients(c);
        for (const s of [0, 1]) {
          const [dx, dy] = derivatives(c, s, u);
          fc.pre(Math.hypot(dx, dy) > 1e-3);
          expectClose(curvature(spline, s, u), referenceCurvature(c, s, u), 1e-9, `segment ${s}`);
        }
      }),
      { seed: 211, numRuns: 100 },
    );
  });
});

describe('curvatureComb of a full cubic', () => {
  it('puts every tooth at P(u) with its tip at P − scale·κ·N, segment after segment', () => {
    const spline = createSpline(randomWalk(6, 17), { kind: 'cardinal', tension: 0.3 });
    const c = spline.coefficients;
    const teeth = 5;
    const scale = 1500;
    const comb = curvatureComb(spline, teeth, scale);
    expect(comb.length).toBe(4 * spline.segmentCount * (teeth + 1));
    for (let s = 0; s < spline.segmentCount; s++) {
      for (let k = 0; k <= teeth; k++) {
        const u = k / teeth;
        const w = 4 * (s * (teeth + 1) + k);
        const p = spline.point(s, u);
        const [dx, dy] = derivatives(c, s, u);
        const speed = Math.hypot(dx, dy);
        const len = -scale * referenceCurvature(c, s, u);
        const what = `segment ${s} tooth ${k}`;
        expectClose(comb[w]!, p.x, 1e-9, `${what} x`);
        expectClose(comb[w + 1]!, p.y, 1e-9, `${what} y`);
        expectClose(comb[w + 2]!, p.x + (len * -dy) / speed, 1e-9, `${what} tip x`);
        expectClose(comb[w + 3]!, p.y + (len * dx) / speed, 1e-9, `${what} tip y`);
      }
    }
  });

  it('has a tooth of length 0 where the curve stops (a cusp), not NaN', () => {
    // (t², t³) with t = u − ½: P′ = 0 at u = ½, the middle tooth of 2.
    const cusp = splineFromCoefficients(Float64Array.from([0, 1, -1, 0.25, 1, -1.5, 0.75, -0.125]));
    const comb = curvatureComb(cusp, 2, 100);
    expect(Array.from(comb.slice(4, 8))).toEqual([0, 0, 0, 0]);
    expect(Array.from(comb).every(Number.isFinite)).toBe(true);
    const still = splineFromCoefficients(Float64Array.from([0, 0, 0, 3, 0, 0, 0, 4]));
    expect(Array.from(curvatureComb(still, 1, 100))).toEqual([3, 4, 3, 4, 3, 4, 3, 4]);
  });

  it('reuses a buffer of exactly the size, leaves a larger one’s tail alone, and never writes into a smaller one', () => {
    const spline = createSpline(randomWalk(4, 5), { kind: 'b-spline' });
    const size = 4 * spline.segmentCount * 4;
    const expected = Array.from(curvatureComb(spline, 3, 10));

    const exact = new Float64Array(size);
    const inExact = curvatureComb(spline, 3, 10, exact);
    expect(inExact.buffer).toBe(exact.buffer);
    expect(Array.from(inExact)).toEqual(expected);

    const larger = new Float64Array(size + 8).fill(-1);
    expect(Array.from(curvatureComb(spline, 3, 10, larger))).toEqual(expected);
    expect(Array.from(larger.subarray(size))).toEqual(new Array<number>(8).fill(-1));

    const smaller = new Float64Array(size - 1).fill(-1);
    const inNew = curvatureComb(spline, 3, 10, smaller);
    expect(inNew.buffer).not.toBe(smaller.buffer);
    expect(Array.from(inNew)).toEqual(expected);
    expect(Array.from(smaller).every((v) => v === -1)).toBe(true);
  });
});
