import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { subintervalIntegral, subintervalNodes } from '../../src/spline/subintervalRule';
import { abs, arcReference as reference, complexArb, segmentWithZeros, zerosOf } from '../helpers/complexSegment';

/** subintervalIntegral with P′ taken from the segment's coefficients. */
function integral(c: Float64Array, a: number, b: number, nodes: number): number {
  return subintervalIntegral(3 * c[0]!, 2 * c[1]!, c[2]!, 3 * c[4]!, 2 * c[5]!, c[6]!, a, b, nodes);
}

describe('subintervalNodes', () => {
  it('is 0 for an empty interval and for one that holds a cusp', () => {
    const cusp = Float64Array.from([0, 4, -4, 1, 8, -12, 6, -1]); // (t², t³), t = 2u − 1: P′(½) = 0
    expect(subintervalNodes(cusp, 0, zerosOf(cusp), 0, 0.3, 0.3, 1e-9)).toBe(0);
    expect(subintervalNodes(cusp, 0, zerosOf(cusp), 0, 0.25, 0.75, 1e-9)).toBe(0);
  });

  it('needs few nodes on a straight line at constant speed (no zeros: the capped ellipse), each rule exact', () => {
    const line = Float64Array.from([0, 0, 30, 0, 0, 0, 40, 0]);
    const nodes = subintervalNodes(line, 0, zerosOf(line), 0, 0, 1, 1e-12);
    expect(nodes).toBeGreaterThanOrEqual(1);
    expect(nodes).toBeLessThanOrEqual(4);
    for (const n of [1, nodes]) expect(integral(line, 0.2, 0.7, n)).toBeCloseTo(25, 12);
  });

  it('needs more nodes for a tighter tolerance and for a zero nearer the interval', () => {
    const far = segmentWithZeros({ re: 60, im: 20 }, { re: 0.5, im: 2 }, { re: 3, im: 1 });
    const near = segmentWithZeros({ re: 60, im: 20 }, { re: 0.5, im: 0.2 }, { re: 3, im: 1 });
    const loose = subintervalNodes(far, 0, zerosOf(far), 0, 0, 0.5, 1e-4);
    const tight = subintervalNodes(far, 0, zerosOf(far), 0, 0, 0.5, 1e-12);
    const nearer = subintervalNodes(near, 0, zerosOf(near), 0, 0, 0.5, 1e-12);
    expect(loose).toBeGreaterThan(0);
    expect(tight).toBeGreaterThan(loose);
    expect(nearer).toBeGreaterThan(tight);
  });

  it("its rule meets the tolerance on every piece of the interval, the interval's rule for the pieces", () => {
    let ran = 0;
    let checked = 0;
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        complexArb(-1, 2),
        complexArb(-1, 2),
        fc.integer({ min: 0, max: 3 }),
        fc.integer({ min: 0, max: 1000 }),
        fc.integer({ min: 0, max: 1000 }),
        fc.constantFrom(1e-6, 1e-9, 1e-12),
        (A, z1, z2, quarter, p, q, relative) => {
          fc.pre(abs(A) > 1);
          ran++;
          const c = segmentWithZeros(A, z1, z2);
          const u0 = quarter / 4;
          const u1 = u0 + 0.25;
          const zeros = [z1.re, z2.re];
          const tolerance = relative * reference(c, u0, u1, zeros);
          const nodes = subintervalNodes(c, 0, zerosOf(c), 0, u0, u1, tolerance);
          if (nodes === 0) return;
          checked++;
          const a = u0 + (0.25 * Math.min(p, q)) / 1000;
          const b = u0 + (0.25 * Math.max(p, q)) / 1000;
          const exact = reference(c, a, b, zeros);
          const got = integral(c, a, b, nodes);
          expect(Math.abs(got - exact)).toBeLessThanOrEqual(tolerance + 1e-14 * exact);
          expect(integral(c, b, a, nodes)).toBeCloseTo(-got, 12);
        },
      ),
      { seed: 5201, numRuns: 400 },
    );
    // Not vacuous: more than half the runs have a rule to check (a fraction, so that a capped run holds too).
    expect(checked).toBeGreaterThan(ran / 2);
  });
});
