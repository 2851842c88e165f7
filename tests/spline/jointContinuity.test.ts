import { describe, expect, it } from 'vitest';
import { createSpline, type Point, type SplineOptions } from '../../src/spline';
import { jointAtPoint, jointContinuity } from '../../src/spline/jointContinuity';

const P: Point[] = [
  { x: 0, y: 0 },
  { x: 100, y: 80 },
  { x: 220, y: -30 },
  { x: 300, y: 90 },
  { x: 420, y: 20 },
  { x: 500, y: 120 },
  { x: 610, y: 0 },
];

function at(points: Point[], options: SplineOptions, index: number) {
  const spline = createSpline(points, options);
  const joint = jointAtPoint(points.length, spline.segmentCount, { closed: false, ends: 'reflect', ...options }, index);
  return joint && jointContinuity(spline, joint);
}

describe('jointAtPoint', () => {
  it('has no joint at an open end, out of range or with fewer than two segments', () => {
    const o = { kind: 'cardinal', closed: false, ends: 'reflect' } as const;
    expect(jointAtPoint(0, 0, o, 0)).toBeNull();
    expect(jointAtPoint(2, 1, o, 1)).toBeNull();
    expect(jointAtPoint(7, 6, o, 0)).toBeNull();
    expect(jointAtPoint(7, 6, o, 6)).toBeNull();
    expect(jointAtPoint(7, 6, o, 7)).toBeNull();
  });

  it('is between the segments into and out of the point, wrapping when closed', () => {
    expect(jointAtPoint(7, 6, { kind: 'cardinal', closed: false, ends: 'reflect' }, 3)).toEqual({
      before: 2,
      after: 3,
    });
    expect(jointAtPoint(7, 4, { kind: 'b-spline', closed: false, ends: 'none' }, 3)).toEqual({ before: 1, after: 2 });
    expect(jointAtPoint(7, 7, { kind: 'cardinal', closed: true, ends: 'reflect' }, 0)).toEqual({ before: 6, after: 0 });
    // Bézier: the anchor P₃, and its handles P₂ and P₄ stand for it.
    for (const i of [2, 3, 4]) {
      expect(jointAtPoint(7, 2, { kind: 'bezier', closed: false, ends: 'reflect' }, i)).toEqual({
        before: 0,
        after: 1,
      });
    }
  });
});

describe('jointContinuity', () => {
  it('a B-spline joint is C², a Cardinal and a blended-parabola joint C¹', () => {
    for (const i of [1, 2, 3, 4, 5]) {
      expect(at(P, { kind: 'b-spline' }, i)).toBe('C2');
      expect(at(P, { kind: 'cardinal', tension: 0.5 }, i)).toBe('C1');
      expect(at(P, { kind: 'cardinal', tension: 1.2 }, i)).toBe('C1');
      expect(at(P, { kind: 'blended-parabola' }, i)).toBe('C1');
    }
    expect(at(P, { kind: 'b-spline', closed: true }, 0)).toBe('C2');
  });

  it('a Bézier anchor is C⁰ with unaligned handles, G¹ with aligned ones of unequal length, C¹ mirrored', () => {
    const pts = P.map((p) => ({ ...p }));
    expect(at(pts, { kind: 'bezier' }, 3)).toBe('C0');
    // Handles P₂ and P₄ on one line through P₃ = (300, 90): P₄ = P₃ + 2(P₃ − P₂).
    pts[2] = { x: 250, y: 40 };
    pts[4] = { x: 400, y: 190 };
    expect(at(pts, { kind: 'bezier' }, 3)).toBe('G1');
    pts[4] = { x: 350, y: 140 };
    expect(at(pts, { kind: 'bezier' }, 3)).toBe('C1');
  });

  it('two segments that do not meet are not continuous', () => {
    const a = createSpline(P.slice(0, 4), { kind: 'bezier' });
    const b = createSpline([P[4]!, P[5]!, P[6]!, P[0]!], { kind: 'bezier' });
    const both = { ...a, segmentCount: 2, coefficients: Float64Array.from([...a.coefficients, ...b.coefficients]) };
    expect(jointContinuity(both, { before: 0, after: 1 })).toBe('none');
  });
});
