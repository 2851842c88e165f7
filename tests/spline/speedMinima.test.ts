import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { speedMinima } from '../../src/spline/speedMinima';
import { parameterize } from '../../src/spline/parameterize';
import { expectClose } from '../helpers/close';
import { handSpline } from '../helpers/cubicSpline';
import { compositeGauss, speedOf } from '../helpers/reference';

function minimaOf(values: number[]): number[] {
  const out = new Float64Array(2);
  const count = speedMinima(Float64Array.from(values), 0, out, 0);
  expect(Array.from(out.slice(count)).every(Number.isNaN)).toBe(true);
  return Array.from(out.slice(0, count));
}

/** The semicubical parabola (t², t³) with t = u − c: a cusp at u = c, in power-basis coefficients. */
function cuspAt(c: number): number[] {
  return [0, 1, -2 * c, c * c, 1, -3 * c, 3 * c * c, -c * c * c];
}
/** Its exact length over u ∈ [0, 1]: ∫|t|√(4 + 9t²) dt from −c to 1 − c. */
function cuspLength(c: number): number {
  const half = (t: number): number => ((4 + 9 * t * t) ** 1.5 - 8) / 27;
  return half(c) + half(1 - c);
}

describe('speedMinima', () => {
  it('a point, a constant-speed line and a speed that only grows have no interior minimum', () => {
    expect(minimaOf([0, 0, 0, 5, 0, 0, 0, 5])).toEqual([]);
    expect(minimaOf([0, 0, 3, 1, 0, 0, 4, 2])).toEqual([]);
    expect(minimaOf([0, 1, 0, 0, 0, 0, 0, 0])).toEqual([]); // x = u²: speed 2u, its minimum at the end
  });

  it('finds the zero-speed point of a line that reverses', () => {
    const [m] = minimaOf([0, -400, 400, 0, 0, 0, 0, 0]);
    expectClose(m!, 0.5, 1e-14);
  });

  it('finds a cusp wherever it lies', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.001, max: 0.999, noNaN: true }), (c) => {
        const found = minimaOf(cuspAt(c));
        expect(found).toHaveLength(1);
        expectClose(found[0]!, c, 1e-12);
      }),
      { seed: 5, numRuns: 100 },
    );
  });

  it('finds both zero-speed points of a line that reverses twice', () => {
    // x(u) = 4u³ − 6u² + 2.25u: x′ = 12(u − ¼)(u − ¾), forward, back, forward again.
    const found = minimaOf([4, -6, 2.25, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(2);
    expectClose(found[0]!, 0.25, 1e-12);
    expectClose(found[1]!, 0.75, 1e-12);
  });

  it('lets parameterize measure a cusp at any position, even next to a table node, to 1e-9', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.001, max: 0.999, noNaN: true }), (c) => {
        const exact = cuspLength(c);
        for (const method of ['gauss', 'simpson'] as const) {
          const arc = parameterize(handSpline(cuspAt(c)), { method });
          expect(Math.abs(arc.length - exact)).toBeLessThanOrEqual(1e-9 * exact);
        }
      }),
      { seed: 9, numRuns: 60 },
    );
    // A cusp just past (or just before) the table node at u = ¼: the hardest place for an unsplit rule.
    for (const c of [0.2501, 0.251, 0.2449]) {
      expect(Math.abs(parameterize(handSpline(cuspAt(c))).length - cuspLength(c))).toBeLessThanOrEqual(1e-9);
    }
  });

  it('lets parameterize measure a near-cusp (speed dipping to ε, sharp or shallow) to 1e-9', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.001, max: 0.999, noNaN: true }),
        fc.double({ min: -6, max: 0.5, noNaN: true }),
        (c, logEps) => {
          // (t² + ε·t, t³), t = u − c: |P′| ≈ ε near u = c.
          const eps = 10 ** logEps;
          const values = cuspAt(c);
          values[2]! += eps;
          values[3]! -= eps * c;
          const spline = handSpline(values);
          const exact = compositeGauss(speedOf(spline, 0), 0, c, 2048) + compositeGauss(speedOf(spline, 0), c, 1, 2048);
          for (const method of ['gauss', 'simpson'] as const) {
            expect(Math.abs(parameterize(spline, { method }).length - exact)).toBeLessThanOrEqual(1e-9 * exact);
          }
        },
      ),
      { seed: 13, numRuns: 40 },
    );
  });
});
