import { describe, expect, it } from 'vitest';
import { motionSeries, rate } from '../../src/motion/motionSeries';
import { createSpline, parameterize } from '../../src/spline';
import { expectClose } from '../helpers/close';

/** u² on [0, 1] and NaN outside it: a law that cannot be evaluated past the ends of the traversal. */
const square = (u: number): number => (u < 0 || u > 1 ? Number.NaN : u * u);

describe('rate: d fraction / du', () => {
  it('is exact for a quadratic and never evaluates the law outside [0, 1], at or near either end', () => {
    // The second-order differences are exact for u², so only rounding (≈ 1e-11 at h = 1e-5) is left.
    for (const u of [0, 1e-6, 5e-6, 1e-5, 0.25, 0.5, 1 - 1e-5, 1 - 5e-6, 1 - 1e-6, 1]) {
      expectClose(rate(square, u), 2 * u, 1e-9, `rate at ${u}`);
    }
  });
});

describe('motionSeries: samples and the profile', () => {
  const spline = createSpline(
    [
      { x: 0, y: 0 },
      { x: 120, y: 0 },
    ],
    { kind: 'cardinal' },
  );
  const arc = parameterize(spline);
  const linear = (u: number): number => u;

  it('takes 241 samples by default and a whole number of them otherwise', () => {
    expect(motionSeries({ arc, spline, arcLength: true, speed: 60, fraction: linear })?.speed.length).toBe(241);
    const s = motionSeries({ arc, spline, arcLength: true, speed: 60, fraction: linear, samples: 5.9 })!;
    expect(s.distance.length).toBe(5);
    expect(s.speed.length).toBe(5);
    expectClose(s.duration, 2);
    expect(Array.from(s.distance).map((d) => Math.round(d * 1e9) / 1e9)).toEqual([0, 30, 60, 90, 120]);
  });

  it('clamps a law that overshoots [0, 1] to the ends of the path', () => {
    const overshoot = (u: number): number => 1.5 * u - 0.25;
    const s = motionSeries({ arc, spline, arcLength: true, speed: 60, fraction: overshoot, samples: 3 })!;
    expectClose(s.distance[0]!, 0);
    expectClose(s.distance[1]!, 60, 1e-9);
    expectClose(s.distance[2]!, 120, 1e-9);
    expectClose(s.speed[1]!, 90, 1e-6);
  });

  it('is null for a negative or NaN speed', () => {
    for (const speed of [-60, Number.NaN]) {
      expect(motionSeries({ arc, spline, arcLength: true, speed, fraction: linear })).toBeNull();
    }
  });
});
