import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { taylorStep } from '../../src/spline/taylorStep';
import { abs, arcReference as reference, complexArb, segmentWithZeros, zerosOf } from '../helpers/complexSegment';

describe('taylorStep', () => {
  it('gives NaN where the speed at u is zero (a cusp)', () => {
    // The semicubical cusp (t², t³), t = 2u − 1: P′(½) = 0.
    const cusp = Float64Array.from([0, 4, -4, 1, 8, -12, 6, -1]);
    expect(taylorStep(cusp, 0, zerosOf(cusp), 0, 0.5, 0.01, 1e-9)).toBeNaN();
  });

  it('on a straight line at constant speed, steps by g / speed exactly', () => {
    // P(u) = (30u, 40u): speed 50 everywhere, P′ has no zeros.
    const line = Float64Array.from([0, 0, 30, 0, 0, 0, 40, 0]);
    expect(taylorStep(line, 0, zerosOf(line), 0, 0.3, 10, 1e-12)).toBeCloseTo(0.2, 15);
    expect(taylorStep(line, 0, zerosOf(line), 0, 0.3, -5, 1e-12)).toBeCloseTo(-0.1, 15);
  });

  it('declines a step too long for the distance to the nearest zero of P′', () => {
    const c = segmentWithZeros({ re: 60, im: 20 }, { re: 0.5, im: 0.01 }, { re: 2, im: 1 });
    // From u = 0.4 the zero at 0.5 + 0.01i is 0.1 away; a step of about 0.2 cannot be vouched for.
    const g = reference(c, 0.4, 0.6, [0.5, 2]);
    expect(taylorStep(c, 0, zerosOf(c), 0, 0.4, g, 1e-9 * g)).toBeNaN();
  });

  it('accepts a short step on a smooth segment', () => {
    const c = segmentWithZeros({ re: 60, im: 20 }, { re: 0.5, im: 1.5 }, { re: 2, im: 1 });
    const g = reference(c, 0.3, 0.301, [0.5, 2]);
    const delta = taylorStep(c, 0, zerosOf(c), 0, 0.3, g, 1e-12 * g);
    expect(Math.abs(delta - 0.001)).toBeLessThanOrEqual(1e-12);
  });

  it('whenever it gives a step, the arc length covered is g within eps (zeros at any distance)', () => {
    let ran = 0;
    let taken = 0;
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        complexArb(-1, 2),
        complexArb(-1, 2),
        fc.integer({ min: 0, max: 1000 }).map((k) => k / 1000),
        fc.integer({ min: -5000, max: 5000 }).map((k) => k / 1e5),
        fc.constantFrom(1e-6, 1e-9, 1e-12),
        (A, z1, z2, u, step, relative) => {
          fc.pre(abs(A) > 1 && u + step >= 0 && u + step <= 1 && step !== 0);
          ran++;
          const c = segmentWithZeros(A, z1, z2);
          const g = reference(c, u, u + step, [z1.re, z2.re]);
          const eps = relative * Math.abs(g);
          const delta = taylorStep(c, 0, zerosOf(c), 0, u, g, eps);
          if (Number.isNaN(delta)) return;
          taken++;
          const covered = reference(c, u, u + delta, [z1.re, z2.re]);
          expect(Math.abs(covered - g)).toBeLessThanOrEqual(eps + 1e-14 * Math.abs(g));
        },
      ),
      { seed: 5101, numRuns: 400 },
    );
    // The property is not vacuous: more than a quarter of the runs take a step (a fraction of the runs made,
    // so that a run with fewer runs, MUTATION_RUNS_CAP, holds too).
    expect(taken).toBeGreaterThan(ran / 4);
  });
});
