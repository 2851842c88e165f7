import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { liveMarkerRuns } from '../../src/render/liveRuns';

/** Segment i in first … last, wrapping mod count (as drawPath tests each segment of a live region). */
function inRun(i: number, first: number, last: number, count: number): boolean {
  if (last < first || count === 0) return false;
  if (last - first + 1 >= count) return true;
  return (((i - first) % count) + count) % count <= last - first;
}

/** The marker indices the runs hold, one by one. */
function indices(runs: Int32Array): number[] {
  const out: number[] = [];
  for (let p = 0; p < runs.length; p += 2) for (let k = runs[p]!; k < runs[p + 1]!; k++) out.push(k);
  return out;
}

describe('liveMarkerRuns', () => {
  it('gives the markers of the live segments, or all the others, ascending and disjoint', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 30 }),
        fc.integer({ min: 0, max: 5 }),
        fc.integer({ min: -3, max: 40 }),
        fc.integer({ min: -2, max: 35 }),
        fc.boolean(),
        (count, density, first, span, only) => {
          const last = first + span;
          const runs = liveMarkerRuns(first, last, count, density, only);
          const expected: number[] = [];
          for (let k = 0; k < count * density; k++) {
            if (inRun(Math.floor(k / density), first, last, count) === only) expected.push(k);
          }
          expect(indices(runs)).toEqual(expected);
          for (let p = 0; p < runs.length; p += 2) {
            expect(runs[p]!).toBeLessThan(runs[p + 1]!);
            if (p > 0) expect(runs[p]!).toBeGreaterThan(runs[p - 1]!);
          }
        },
      ),
      { numRuns: 3000 },
    );
  });

  it('wraps past the last segment of a closed curve', () => {
    // Segments 8, 9, 0, 1 of 10, two markers each.
    expect([...liveMarkerRuns(8, 11, 10, 2, true)]).toEqual([0, 4, 16, 20]);
    expect([...liveMarkerRuns(8, 11, 10, 2, false)]).toEqual([4, 16]);
  });
});
