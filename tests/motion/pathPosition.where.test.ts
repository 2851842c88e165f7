import { describe, expect, it } from 'vitest';
import { createPathPosition, pathPosition, type SplineParameter } from '../../src/motion/pathPosition';
import { createSpline, parameterize } from '../../src/spline';
import { expectClose } from '../helpers/close';

// One cubic Bézier along x with control points 0, 10, 30, 60: its speed varies, so u is not the fraction.
const bezier = createSpline(
  [0, 10, 30, 60].map((x) => ({ x, y: 0 })),
  { kind: 'bezier' },
);

describe('path position: where on the spline it lies', () => {
  it('uniform in the parameter: segment and u of fraction · segments, the last segment at u = 1 for 1', () => {
    const spline = createSpline(
      [0, 10, 30, 60, 100].map((x) => ({ x, y: 0 })),
      { kind: 'cardinal' },
    );
    const arc = parameterize(spline);
    const where: SplineParameter = { segment: -1, u: -1 };
    pathPosition(arc, spline, false, 0.625, createPathPosition(), where);
    expect(where).toEqual({ segment: 2, u: 0.5 });
    pathPosition(arc, spline, false, 1, createPathPosition(), where);
    expect(where).toEqual({ segment: 3, u: 1 });
    pathPosition(arc, spline, false, 0, createPathPosition(), where);
    expect(where).toEqual({ segment: 0, u: 0 });
  });

  it('by arc length: the segment and u of the table’s point at fraction · length', () => {
    const spline = bezier;
    const table = parameterize(spline);
    const where: SplineParameter = { segment: -1, u: -1 };
    const p = pathPosition(table, spline, true, 0.5, createPathPosition(), where);
    const at = table.at(0.5 * table.length);
    expect(where).toEqual({ segment: 0, u: at.u });
    expect(at.u).not.toBeCloseTo(0.5, 2);
    expectClose(p.distance, 0.5 * table.length);
    expectClose(p.x, at.x);
  });

  it('is (0, 0) on a path with no segments', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    const where: SplineParameter = { segment: 4, u: 0.5 };
    pathPosition(parameterize(empty), empty, true, 0.5, createPathPosition(), where);
    expect(where).toEqual({ segment: 0, u: 0 });
  });

  it('reads an infinite fraction as 0, like NaN', () => {
    const arc = parameterize(bezier);
    for (const arcLength of [true, false]) {
      for (const fraction of [Infinity, -Infinity]) {
        const p = pathPosition(arc, bezier, arcLength, fraction);
        expect(p.distance).toBe(0);
        expectClose(p.x, 0);
      }
    }
  });
});
