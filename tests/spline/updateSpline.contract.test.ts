import { describe, expect, it } from 'vitest';
import { createSpline, updateSpline, type Point, type SplineOptions } from '../../src/spline';
import { ENDS } from '../../src/spline/types';

/** 41 points with distinct coordinates: 40 segments open (with phantoms), 41 closed. */
const A: Point[] = Array.from({ length: 41 }, (_, i) => ({ x: 25 * i, y: 60 * Math.sin(0.7 * i) }));
/** A with two points moved: one inside the range passed to updateSpline, one far from it. */
function moved(inside: number, outside: number): Point[] {
  return A.map((p, i) => (i === inside || i === outside ? { x: p.x + 7, y: p.y - 11 } : p));
}

/** Each segment's 8 numbers: whose are they, `a` (from b) or `b`'s, or neither. */
function sources(got: Float64Array, a: Float64Array, b: Float64Array): string[] {
  const out: string[] = [];
  for (let s = 0; s < got.length / 8; s++) {
    const seg = (c: Float64Array) => Array.from(c.subarray(8 * s, 8 * s + 8));
    const g = seg(got);
    const sameA = g.every((v, k) => v === seg(a)[k]);
    const sameB = g.every((v, k) => v === seg(b)[k]);
    out.push(sameA && sameB ? 'both' : sameA ? 'previous' : sameB ? 'new' : 'neither');
  }
  return out;
}

/** What updateSpline should give segment s for the range first … last (mod count): recomputed, else copied. */
function expected(count: number, first: number, last: number, fresh: Float64Array, old: Float64Array): string[] {
  const inRange = new Set<number>();
  for (let r = first; r <= last; r++) inRange.add(r % count);
  return Array.from({ length: count }, (_, s) => {
    const seg = (c: Float64Array) => Array.from(c.subarray(8 * s, 8 * s + 8));
    const same = seg(fresh).every((v, k) => v === seg(old)[k]);
    return same ? 'both' : inRange.has(s) ? 'new' : 'previous';
  });
}

const WINDOWED: SplineOptions[] = [
  ...ENDS.map((ends): SplineOptions => ({ kind: 'cardinal', ends })),
  { kind: 'b-spline', ends: 'none' },
  { kind: 'blended-parabola', ends: 'duplicate' },
  { kind: 'catmull-rom', alpha: 1 },
  { kind: 'kochanek-bartels', kb: { tension: 0.3, bias: -0.2 }, tcb: [{ continuity: 0.5 }] },
];

describe('updateSpline: segments first … last are computed, the others copied from previous', () => {
  it('open, for every windowed kind and end mode: in the middle and at both ends', () => {
    for (const options of WINDOWED) {
      const previous = createSpline(A, options);
      const count = previous.segmentCount;
      for (const [first, last, inside, outside] of [
        [18, 21, 20, 3],
        [0, 2, 0, 30],
        [count - 3, count - 1, 40, 10],
      ] as const) {
        const points = moved(inside, outside);
        const fresh = createSpline(points, options).coefficients;
        const got = updateSpline(previous, points, options, first, last).coefficients;
        expect(sources(got, previous.coefficients, fresh), `${JSON.stringify(options)} ${first} … ${last}`).toEqual(
          expected(count, first, last, fresh, previous.coefficients),
        );
      }
    }
  });

  it('closed: a range past the last segment wraps to segment 0', () => {
    for (const options of WINDOWED) {
      const closed = { ...options, closed: true };
      const previous = createSpline(A, closed);
      const count = previous.segmentCount;
      expect(count).toBe(41);
      for (const [first, last, inside, outside] of [
        [39, 41, 0, 20],
        [10, 12, 11, 30],
        [0, 1, 0, 25],
      ] as const) {
        const points = moved(inside, outside);
        const fresh = createSpline(points, closed).coefficients;
        const got = updateSpline(previous, points, closed, first, last).coefficients;
        expect(sources(got, previous.coefficients, fresh), `${JSON.stringify(closed)} ${first} … ${last}`).toEqual(
          expected(count, first, last, fresh, previous.coefficients),
        );
      }
    }
  });
});

describe('updateSpline: what it builds anew (the whole of createSpline)', () => {
  it('a run of more than a quarter of the segments; a quarter exactly is still copied around', () => {
    const options: SplineOptions = { kind: 'cardinal' };
    const previous = createSpline(A, options);
    expect(previous.segmentCount).toBe(40);
    const points = moved(20, 3);
    const fresh = createSpline(points, options).coefficients;
    const quarter = updateSpline(previous, points, options, 15, 24).coefficients;
    expect(sources(quarter, previous.coefficients, fresh)).toEqual(expected(40, 15, 24, fresh, previous.coefficients));
    expect(sources(quarter, previous.coefficients, fresh)).toContain('previous');
    const over = updateSpline(previous, points, options, 15, 25).coefficients;
    expect(Array.from(over)).toEqual(Array.from(fresh));
  });

  it('natural and Bézier, whatever the range, and a previous spline of another segment count', () => {
    for (const options of [{ kind: 'natural' }, { kind: 'bezier' }, { kind: 'natural', closed: true }] as const) {
      const previous = createSpline(A, options);
      const points = moved(20, 3);
      const got = updateSpline(previous, points, options, 19, 20);
      expect(Array.from(got.coefficients)).toEqual(Array.from(createSpline(points, options).coefficients));
    }
    const shorter = createSpline(A.slice(0, 40), { kind: 'cardinal' });
    const points = moved(20, 3);
    const got = updateSpline(shorter, points, { kind: 'cardinal' }, 19, 20);
    expect(Array.from(got.coefficients)).toEqual(Array.from(createSpline(points, { kind: 'cardinal' }).coefficients));
  });
});
