import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { controlPolygonLength } from '../../src/spline/controlPolygonLength';
import type { Point } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { bezierSpline } from '../helpers/cubicSpline';
import { compositeGauss, speedOf } from '../helpers/reference';

/** The power-basis coefficients of the cubic Bézier segments, as controlPolygonLength reads them. */
function coefficientsOf(...segments: (readonly [Point, Point, Point, Point])[]): Float64Array {
  return bezierSpline(segments).coefficients;
}

const distance = (p: Point, q: Point): number => Math.hypot(q.x - p.x, q.y - p.y);

describe('controlPolygonLength', () => {
  it('is 0 for a segment that stays at one point', () => {
    const p = { x: 40, y: -7 };
    expect(controlPolygonLength(coefficientsOf([p, p, p, p]), 0)).toBe(0);
  });

  it('is the sum of the three Bézier legs (5 + 13 + 25 px), wherever the segment starts', () => {
    // Legs (3, 4), (−12, 5) and (24, −7): each a different length, each with both coordinates non-zero.
    const b0 = { x: 100, y: 200 };
    const b1 = { x: b0.x + 3, y: b0.y + 4 };
    const b2 = { x: b1.x - 12, y: b1.y + 5 };
    const b3 = { x: b2.x + 24, y: b2.y - 7 };
    expectClose(controlPolygonLength(coefficientsOf([b0, b1, b2, b3]), 0), 5 + 13 + 25);
    const reversed = coefficientsOf([b3, b2, b1, b0]);
    expectClose(controlPolygonLength(reversed, 0), 43);
  });

  it('reads the segment at the offset, not the first one', () => {
    const o = { x: 0, y: 0 };
    const first = [o, { x: 1, y: 0 }, { x: 2, y: 0 }, { x: 3, y: 0 }] as const;
    const second = [
      { x: 3, y: 0 },
      { x: 3, y: 6 },
      { x: 11, y: 12 },
      { x: 11, y: 24 },
    ] as const;
    const c = coefficientsOf(first, second);
    expectClose(controlPolygonLength(c, 0), 3);
    expectClose(controlPolygonLength(c, 8), 6 + 10 + 12);
  });

  it('each leg counts by its own length: a leg along x, a leg along y, and a diagonal one', () => {
    const cases: [Point, Point, Point, Point, number][] = [
      [{ x: 0, y: 0 }, { x: 7, y: 0 }, { x: 7, y: 0 }, { x: 7, y: 0 }, 7],
      [{ x: 0, y: 0 }, { x: 0, y: 0 }, { x: 0, y: 9 }, { x: 0, y: 9 }, 9],
      [{ x: 0, y: 0 }, { x: 0, y: 0 }, { x: 0, y: 0 }, { x: -6, y: 8 }, 10],
      [{ x: 0, y: 0 }, { x: 0, y: 5 }, { x: 0, y: 5 }, { x: 0, y: 5 }, 5],
      [{ x: 0, y: 0 }, { x: 0, y: 0 }, { x: 4, y: 0 }, { x: 4, y: 0 }, 4],
      [{ x: 0, y: 0 }, { x: 0, y: 0 }, { x: 0, y: 0 }, { x: 0, y: -2 }, 2],
    ];
    for (const [b0, b1, b2, b3, length] of cases) {
      expectClose(controlPolygonLength(coefficientsOf([b0, b1, b2, b3]), 0), length, 1e-12, `${length} px leg`);
    }
  });

  it('bounds the arc length from above, and equals it on a straight segment with evenly spaced handles', () => {
    fc.assert(
      fc.property(
        // Whole pixels: fc.double's tiny values would give subnormal lengths that rounding dominates.
        fc.array(fc.integer({ min: -500, max: 500 }), { minLength: 8, maxLength: 8 }),
        (v) => {
          const pts: [Point, Point, Point, Point] = [
            { x: v[0]!, y: v[1]! },
            { x: v[2]!, y: v[3]! },
            { x: v[4]!, y: v[5]! },
            { x: v[6]!, y: v[7]! },
          ];
          const spline = bezierSpline([pts]);
          const polygon = controlPolygonLength(spline.coefficients, 0);
          expectClose(polygon, distance(pts[0], pts[1]) + distance(pts[1], pts[2]) + distance(pts[2], pts[3]), 1e-9);
          const arc = compositeGauss(speedOf(spline, 0), 0, 1, 256);
          expect(polygon).toBeGreaterThanOrEqual(arc - 1e-9 * (1 + arc));
        },
      ),
      { seed: 71, numRuns: 50 },
    );
    const line = coefficientsOf([
      { x: 0, y: 0 },
      { x: 10, y: 20 },
      { x: 20, y: 40 },
      { x: 30, y: 60 },
    ]);
    expectClose(controlPolygonLength(line, 0), Math.hypot(30, 60));
  });
});
