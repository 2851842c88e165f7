import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { motionSeries } from '../../src/motion/motionSeries';
import { createSpline, parameterize } from '../../src/spline';
import { expectClose } from '../helpers/close';

const points = [
  { x: 0, y: 0 },
  { x: 30, y: 0 },
  { x: 400, y: 60 },
  { x: 420, y: 300 },
];
const spline = createSpline(points, { kind: 'cardinal' });
const arc = parameterize(spline);
const linear = (u: number) => u;
const accelerate = (u: number) => 1 - Math.cos((Math.PI * u) / 2);

describe('motion series: degenerate input', () => {
  it('is null for a path without segments, without length or with no speed', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    expect(
      motionSeries({ arc: parameterize(empty), spline: empty, arcLength: true, speed: 200, fraction: linear }),
    ).toBeNull();
    const dot = createSpline(
      [
        { x: 5, y: 5 },
        { x: 5, y: 5 },
      ],
      { kind: 'cardinal' },
    );
    expect(
      motionSeries({ arc: parameterize(dot), spline: dot, arcLength: true, speed: 200, fraction: linear }),
    ).toBeNull();
    expect(motionSeries({ arc, spline, arcLength: true, speed: 0, fraction: linear })).toBeNull();
  });

  it('takes at least two samples', () => {
    const s = motionSeries({ arc, spline, arcLength: true, speed: 100, fraction: linear, samples: 1 });
    expect(s?.distance.length).toBe(2);
  });
});

describe('motion series with arc-length parameterisation', () => {
  it('lasts length / speed and runs from 0 to the full length', () => {
    const s = motionSeries({ arc, spline, arcLength: true, speed: 250, fraction: linear })!;
    expectClose(s.duration, arc.length / 250);
    expectClose(s.distance[0]!, 0);
    expectClose(s.distance[s.distance.length - 1]!, arc.length, 1e-12);
    expect(s.target).toBe(250);
    expect(s.length).toBe(arc.length);
  });

  it('has a constant speed equal to the target with the uniform profile', () => {
    const s = motionSeries({ arc, spline, arcLength: true, speed: 250, fraction: linear })!;
    for (const v of s.speed) expectClose(v, 250, 1e-8);
  });

  it('follows the profile law: accelerate gives v = (π/2)·(L/T)·sin(πu/2)', () => {
    const s = motionSeries({ arc, spline, arcLength: true, speed: 200, fraction: accelerate, samples: 11 })!;
    for (let k = 0; k < 11; k++) {
      const u = k / 10;
      expectClose(s.speed[k]!, 200 * (Math.PI / 2) * Math.sin((Math.PI * u) / 2), 1e-6, `u = ${u}`);
      expectClose(s.distance[k]!, arc.length * accelerate(u), 1e-12);
    }
  });
});

describe('motion series uniform in the spline parameter', () => {
  it('varies in speed with the segment lengths even with the uniform profile', () => {
    const s = motionSeries({ arc, spline, arcLength: false, speed: 200, fraction: linear })!;
    const max = Math.max(...s.speed);
    const min = Math.min(...s.speed);
    expect(max / min).toBeGreaterThan(3);
  });

  it('integrates to the distance it reports: trapezoid of v(t) ≈ s(t) (property)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 50, max: 400 }), fc.boolean(), (speed, accel) => {
        const fraction = accel ? accelerate : linear;
        const s = motionSeries({ arc, spline, arcLength: false, speed, fraction, samples: 2001 })!;
        const dt = s.duration / 2000;
        let integral = 0;
        for (let k = 1; k <= 2000; k++) integral += ((s.speed[k - 1]! + s.speed[k]!) / 2) * dt;
        expectClose(integral, s.distance[2000]!, 1e-4);
      }),
      { seed: 5157, numRuns: 20 },
    );
  });

  it('averages the target speed over one traversal', () => {
    const s = motionSeries({ arc, spline, arcLength: false, speed: 180, fraction: linear })!;
    expectClose(s.distance[s.distance.length - 1]! / s.duration, 180, 1e-9);
  });
});
