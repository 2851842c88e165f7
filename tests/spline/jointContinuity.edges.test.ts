import { describe, expect, it } from 'vitest';
import { createSpline, type Point, type SplineOptions } from '../../src/spline';
import { jointAtPoint, jointContinuity } from '../../src/spline/jointContinuity';
import { bezierSpline, randomWalk } from '../helpers/cubicSpline';

const JOINT = { before: 0, after: 1 } as const;

/**
 * Two Bézier segments meeting at `anchor`: the left one ends with P′ = 3·`left` (its last handle at
 * anchor − left), the right one starts with P′ = 3·`right`.
 */
function joinedAt(anchor: Point, left: Point, right: Point) {
  const minus = { x: anchor.x - left.x, y: anchor.y - left.y };
  const plus = { x: anchor.x + right.x, y: anchor.y + right.y };
  return bezierSpline([
    [{ x: anchor.x - 300, y: anchor.y - 200 }, { x: anchor.x - 200, y: anchor.y + 50 }, minus, anchor],
    [anchor, plus, { x: anchor.x + 200, y: anchor.y - 60 }, { x: anchor.x + 320, y: anchor.y + 10 }],
  ]);
}

/** The continuity of every interior joint of the curve. */
function interiorJoints(points: Point[], options: SplineOptions) {
  const spline = createSpline(points, options);
  const found = [];
  for (let i = 1; i < points.length - 1; i++) {
    const joint = jointAtPoint(points.length, spline.segmentCount, { closed: false, ends: 'reflect', ...options }, i);
    found.push(joint && jointContinuity(spline, joint));
  }
  return found;
}

describe('jointContinuity at the edges of its tolerances', () => {
  it('a straight B-spline through evenly spaced points is C² (P″ = 0 on both sides compares as equal)', () => {
    const line = [0, 1, 2, 3, 4].map((k) => ({ x: 40 * k, y: 30 * k }));
    expect(interiorJoints(line, { kind: 'b-spline' })).toEqual(['C2', 'C2', 'C2']);
  });

  it('keeps each kind’s continuity at a millionth and at a million times the size, far from the origin', () => {
    for (const size of [1e-3, 1e6]) {
      const points = randomWalk(7, 23).map((p) => ({ x: 5e3 * size + p.x * size, y: -2e3 * size + p.y * size }));
      expect(interiorJoints(points, { kind: 'b-spline' }), `B-spline × ${size}`).toEqual(new Array(5).fill('C2'));
      expect(interiorJoints(points, { kind: 'cardinal' }), `Cardinal × ${size}`).toEqual(new Array(5).fill('C1'));
    }
  });

  it('is G¹ when the tangents turn by a sine of at most 1e-7, C⁰ past it, whichever side is longer', () => {
    const anchor = { x: 120, y: -40 };
    for (const [l, r] of [
      [50, 100],
      [100, 50],
    ] as const) {
      for (const [sine, expected] of [
        [0, 'G1'],
        [0.8e-7, 'G1'],
        [-0.8e-7, 'G1'],
        [1.25e-7, 'C0'],
        [-1.25e-7, 'C0'],
        [1e-3, 'C0'],
      ] as const) {
        const cos = Math.sqrt(1 - sine * sine);
        // The left tangent at 30°, the right one turned from it by the angle whose sine is `sine`.
        const a = Math.PI / 6;
        const left = { x: l * Math.cos(a), y: l * Math.sin(a) };
        const right = {
          x: r * (Math.cos(a) * cos - Math.sin(a) * sine),
          y: r * (Math.sin(a) * cos + Math.cos(a) * sine),
        };
        expect(jointContinuity(joinedAt(anchor, left, right), JOINT), `|P′| ${l}:${r}, sine ${sine}`).toBe(expected);
      }
    }
  });

  it('is G¹ along a horizontal and along a vertical tangent', () => {
    const anchor = { x: 10, y: 20 };
    expect(jointContinuity(joinedAt(anchor, { x: 50, y: 0 }, { x: 100, y: 0 }), JOINT)).toBe('G1');
    expect(jointContinuity(joinedAt(anchor, { x: 0, y: -50 }, { x: 0, y: -100 }), JOINT)).toBe('G1');
  });

  it('is C⁰ where the curve turns back along its tangent, or stops on one side', () => {
    const anchor = { x: 10, y: 20 };
    expect(jointContinuity(joinedAt(anchor, { x: 30, y: 40 }, { x: -60, y: -80 }), JOINT)).toBe('C0');
    expect(jointContinuity(joinedAt(anchor, { x: 0, y: 0 }, { x: 60, y: 80 }), JOINT)).toBe('C0');
    expect(jointContinuity(joinedAt(anchor, { x: 60, y: 80 }, { x: 0, y: 0 }), JOINT)).toBe('C0');
  });
});

describe('jointAtPoint on closed curves and later Bézier anchors', () => {
  const closed = { kind: 'cardinal', closed: true, ends: 'reflect' } as const;

  it('wraps every point of a closed curve to the segments into and out of it', () => {
    for (let i = 0; i < 7; i++) {
      expect(jointAtPoint(7, 7, closed, i)).toEqual({ before: (i + 6) % 7, after: i });
    }
  });

  it('has no joint for an index outside the points or not an integer, closed or open', () => {
    for (const index of [-1, 7, 8, 2.5, Number.NaN]) {
      expect(jointAtPoint(7, 7, closed, index), `closed, index ${index}`).toBeNull();
      expect(jointAtPoint(7, 6, { ...closed, closed: false }, index), `open, index ${index}`).toBeNull();
    }
  });

  it('has no joint on a closed curve without segments', () => {
    expect(jointAtPoint(3, 0, closed, 1)).toBeNull();
  });

  it('finds the joint at every Bézier anchor, its handles standing for it', () => {
    // 10 points: 3 segments, interior anchors P₃ and P₆.
    const bezier = { kind: 'bezier', closed: false, ends: 'reflect' } as const;
    for (const i of [5, 6, 7]) expect(jointAtPoint(10, 3, bezier, i)).toEqual({ before: 1, after: 2 });
    for (const i of [2, 3, 4]) expect(jointAtPoint(10, 3, bezier, i)).toEqual({ before: 0, after: 1 });
    expect(jointAtPoint(10, 3, bezier, 9)).toBeNull();
  });
});
