import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { carWheelRadius, wheelAngle } from '../../src/render/car';
import { expectClose } from '../helpers/close';

describe('car wheels roll without slipping', () => {
  it('do not turn at distance 0, with a non-positive radius or a non-finite distance', () => {
    expect(wheelAngle(0, 6)).toBe(0);
    expect(wheelAngle(10, 0)).toBe(0);
    expect(wheelAngle(10, -3)).toBe(0);
    expect(wheelAngle(Number.NaN, 6)).toBe(0);
    expect(wheelAngle(-1e-20, 6)).toBe(0);
  });

  it('turn by s / r radians', () => {
    expectClose(wheelAngle(3, 6), 0.5);
    expectClose(wheelAngle(6 * Math.PI, 6), Math.PI);
  });

  it('make exactly one turn per circumference travelled', () => {
    const r = carWheelRadius(60);
    expectClose(wheelAngle(2 * Math.PI * r + 1e-3, r), 1e-3 / r, 1e-9);
  });

  it('have a radius that scales with the car: a tenth of its length', () => {
    expectClose(carWheelRadius(60), 6);
    expectClose(carWheelRadius(200), 20);
  });

  it('stay in [0, 2π) and agree with s / r modulo a turn for any distance (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: 0.5, max: 50, noNaN: true }),
        (s, r) => {
          const a = wheelAngle(s, r);
          expect(a).toBeGreaterThanOrEqual(0);
          expect(a).toBeLessThan(2 * Math.PI);
          // Same direction as s / r: the difference is a whole number of turns.
          const turns = (s / r - a) / (2 * Math.PI);
          expectClose(turns, Math.round(turns), 1e-6);
        },
      ),
      { seed: 5151, numRuns: 300 },
    );
  });
});
