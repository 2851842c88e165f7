import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { affectedSegments, createSpline, updateSpline, type Point } from '../../src/spline';
import { splineOptions } from '../helpers/splineArbitraries';

const point = fc.record({
  x: fc.double({ min: -500, max: 500, noNaN: true }),
  y: fc.double({ min: -500, max: 500, noNaN: true }),
});

describe('updateSpline (one moved point, its segments only)', () => {
  it('nothing changed, or too few points for a segment: the same curve as createSpline', () => {
    for (const n of [0, 1, 2, 3]) {
      const points: Point[] = Array.from({ length: n }, (_, i) => ({ x: 10 * i, y: i * i }));
      const previous = createSpline(points, { kind: 'cardinal' });
      const next = updateSpline(previous, points, { kind: 'cardinal' }, 0, -1);
      expect(next.segmentCount).toBe(Math.max(0, n - 1));
      expect(next.coefficients).toEqual(createSpline(points, { kind: 'cardinal' }).coefficients);
    }
  });

  it('equals createSpline number for number, for every kind, end mode and closed flag', () => {
    fc.assert(
      fc.property(
        splineOptions(),
        fc.array(point, { minLength: 4, maxLength: 60 }),
        fc.nat(),
        point,
        (options, points, pick, to) => {
          const index = pick % points.length;
          const moved = points.slice();
          moved[index] = to;
          const range = affectedSegments(points.length, options, index);
          const previous = createSpline(points, options);
          const next = updateSpline(previous, moved, options, range.first, range.last);
          expect(next.segmentCount).toBe(previous.segmentCount);
          // Every number exactly equal (===: a segment whose weight on the point vanishes, which
          // affectedSegments leaves out, may hold 0 where a rebuild gives −0).
          const expected = createSpline(moved, options).coefficients;
          expect(next.coefficients.length).toBe(expected.length);
          for (let i = 0; i < expected.length; i++) {
            if (next.coefficients[i] !== expected[i])
              expect.fail(`coefficient ${i}: ${next.coefficients[i]} ≠ ${expected[i]}`);
          }
          // The previous curve is left as it was.
          expect(previous.coefficients).toEqual(createSpline(points, options).coefficients);
        },
      ),
      { numRuns: 600, seed: 16 },
    );
  });

  it("in place: the same numbers, written into the previous curve's array; a coefficient that is not finite leaves that array alone", () => {
    fc.assert(
      fc.property(
        splineOptions(),
        fc.array(point, { minLength: 8, maxLength: 60 }),
        fc.nat(),
        point,
        (options, points, pick, to) => {
          const index = pick % points.length;
          const moved = points.slice();
          moved[index] = to;
          const range = affectedSegments(points.length, options, index);
          const previous = createSpline(points, options);
          const copied = updateSpline(previous, moved, options, range.first, range.last);
          const next = updateSpline(previous, moved, options, range.first, range.last, true);
          // Number for number (!==, as above: 0 and −0 may differ from a rebuild's).
          expect(next.coefficients.length).toBe(copied.coefficients.length);
          for (let i = 0; i < copied.coefficients.length; i++) {
            if (next.coefficients[i] !== copied.coefficients[i])
              expect.fail(`coefficient ${i}: ${next.coefficients[i]} ≠ ${copied.coefficients[i]}`);
          }
        },
      ),
      { numRuns: 300, seed: 17 },
    );
    const points: Point[] = Array.from({ length: 30 }, (_, i) => ({ x: 10 * i, y: (i % 3) * 7 }));
    const previous = createSpline(points, { kind: 'cardinal' });
    const range = affectedSegments(30, { kind: 'cardinal' }, 15);
    const near = points.map((p, i) => (i === 15 ? { x: 200, y: 40 } : p));
    expect(updateSpline(previous, near, { kind: 'cardinal' }, range.first, range.last, true).coefficients).toBe(
      previous.coefficients,
    );
    const before = [...previous.coefficients];
    const huge = points.map((p, i) => (i === 15 ? { x: 1.7e308, y: -1.7e308 } : p));
    const far = updateSpline(previous, huge, { kind: 'cardinal' }, range.first, range.last, true);
    expect(far.coefficients).not.toBe(previous.coefficients);
    expect(far.coefficients.some((c) => !Number.isFinite(c))).toBe(true);
    expect([...previous.coefficients]).toEqual(before);
  });

  it('a non-finite coordinate in a changed window throws as createSpline does', () => {
    const points: Point[] = Array.from({ length: 30 }, (_, i) => ({ x: 10 * i, y: (i % 3) * 7 }));
    const previous = createSpline(points, { kind: 'cardinal' });
    const moved = points.slice();
    moved[15] = { x: Number.NaN, y: 0 };
    const range = affectedSegments(30, { kind: 'cardinal' }, 15);
    expect(() => updateSpline(previous, moved, { kind: 'cardinal' }, range.first, range.last)).toThrow(RangeError);
  });
});
