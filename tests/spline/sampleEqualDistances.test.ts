import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createSpline } from '../../src/spline/createSpline';
import { newArcPoint, parameterize } from '../../src/spline/parameterize';
import { sampleEqualDistances } from '../../src/spline/sampleEqualDistances';
import { ENDS, SPLINE_KINDS, type SplineOptions } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { foreignArc } from '../helpers/foreignArc';

const pointArb = fc.record({ x: fc.integer({ min: -500, max: 500 }), y: fc.integer({ min: -500, max: 500 }) });
/** Point sets with deliberate duplicates (cusps, zero-length stretches). */
const pointsArb = fc
  .array(fc.tuple(pointArb, fc.boolean()), { minLength: 2, maxLength: 12 })
  .map((pairs) => pairs.flatMap(([p, twice]) => (twice ? [p, { ...p }] : [p])));
const optionsArb: fc.Arbitrary<SplineOptions> = fc.record({
  kind: fc.constantFrom(...SPLINE_KINDS),
  tension: fc.constantFrom(0, 0.5, 1),
  closed: fc.boolean(),
  ends: fc.constantFrom(...ENDS),
});

describe('sampleEqualDistances', () => {
  const line = parameterize(
    createSpline(
      [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
      ],
      { kind: 'cardinal' },
    ),
  );

  it('writes nothing for no samples, and throws on a path with no segments', () => {
    const out = new Float64Array([7, 7]);
    sampleEqualDistances(line, 10, 0, out);
    expect([...out]).toEqual([7, 7]);
    const empty = parameterize(createSpline([], { kind: 'cardinal' }));
    expect(() => {
      sampleEqualDistances(empty, 1, 1, out);
    }).toThrow(RangeError);
  });

  it('rejects a negative or non-finite step and a buffer too short', () => {
    const out = new Float64Array(4);
    for (const step of [-1, NaN, Infinity]) {
      expect(() => {
        sampleEqualDistances(line, step, 2, out);
      }).toThrow(RangeError);
    }
    expect(() => {
      sampleEqualDistances(line, 1, 3, out);
    }).toThrow(RangeError);
  });

  it('one sample is the start; with lastAtEnd it is the end', () => {
    const out = new Float64Array(2);
    sampleEqualDistances(line, 10, 1, out);
    expect([...out]).toEqual([0, 0]);
    sampleEqualDistances(line, 10, 1, out, true);
    expectClose(out[0]!, 100);
  });

  it('on a straight line the samples are k·step apart, clamped at the end', () => {
    const out = new Float64Array(2 * 13);
    sampleEqualDistances(line, 9, 13, out);
    for (let k = 0; k < 13; k++) {
      expectClose(out[2 * k]!, Math.min(100, 9 * k), 1e-10, `x of sample ${k}`);
      expect(out[2 * k + 1]).toBe(0);
    }
  });

  it('matches at(k·step) within 1e-9 of the length on random curves, cusps included, every method', () => {
    fc.assert(
      fc.property(
        pointsArb,
        optionsArb,
        fc.constantFrom('gauss' as const, 'simpson' as const, 'chords' as const),
        fc.integer({ min: 1, max: 120 }),
        fc.boolean(),
        (points, options, method, count, lastAtEnd) => {
          const spline = createSpline(points, options);
          if (spline.segmentCount === 0) return;
          const arc = parameterize(spline, { method });
          const step = arc.length / Math.max(1, count - 1);
          const swept = new Float64Array(2 * count);
          const fallback = new Float64Array(2 * count);
          sampleEqualDistances(arc, step, count, swept, lastAtEnd);
          sampleEqualDistances(foreignArc(arc), step, count, fallback, lastAtEnd);
          const p = newArcPoint();
          const tol = 1e-9 * Math.max(1, arc.length);
          for (let k = 0; k < count; k++) {
            arc.at(lastAtEnd && k === count - 1 ? arc.length : k * step, p);
            expect(Math.hypot(swept[2 * k]! - p.x, swept[2 * k + 1]! - p.y)).toBeLessThanOrEqual(tol);
            expect(fallback[2 * k]).toBe(p.x);
            expect(fallback[2 * k + 1]).toBe(p.y);
          }
        },
      ),
      { seed: 4321, numRuns: 100 },
    );
  });
});
