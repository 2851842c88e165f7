import { describe, expect, it } from 'vitest';
import { createSpline, sampleSpline } from '../../src/spline';
import { nearestPlace } from '../../src/ui/mathScrub';

const POINTS = [
  { x: 0, y: 0 },
  { x: 100, y: 80 },
  { x: 200, y: -40 },
  { x: 300, y: 60 },
];

describe('nearestPlace', () => {
  it('finds nothing on an empty curve or beyond the radius', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    expect(nearestPlace(empty, new Float64Array(0), 8, 0, 0, 10)).toBeNull();
    const spline = createSpline(POINTS, { kind: 'cardinal' });
    const samples = sampleSpline(spline, 8);
    expect(nearestPlace(spline, samples, 8, 150, 500, 10)).toBeNull();
  });

  it('gives the exact (segment, u) of a point on the curve, whatever the grain', () => {
    const spline = createSpline(POINTS, { kind: 'cardinal' });
    for (const grain of [1, 4, 16]) {
      const samples = sampleSpline(spline, grain);
      for (const [segment, u] of [
        [0, 0.25],
        [1, 0.6],
        [2, 0.9],
      ] as const) {
        const p = spline.point(segment, u);
        const found = nearestPlace(spline, samples, grain, p.x, p.y, 40);
        expect(found?.segment, `grain ${grain}`).toBe(segment);
        expect(Math.abs(found!.u - u), `grain ${grain} u`).toBeLessThan(1e-6);
      }
    }
  });

  it('off the curve, lands on the foot of the perpendicular', () => {
    const spline = createSpline(POINTS, { kind: 'cardinal' });
    const samples = sampleSpline(spline, 16);
    const p = spline.point(1, 0.5);
    const d = spline.derivative(1, 0.5);
    const len = Math.hypot(d.x, d.y);
    const found = nearestPlace(spline, samples, 16, p.x - (6 * d.y) / len, p.y + (6 * d.x) / len, 20)!;
    expect(found.segment).toBe(1);
    expect(Math.abs(found.u - 0.5)).toBeLessThan(1e-3);
  });
});
