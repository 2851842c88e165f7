import { describe, expect, it } from 'vitest';
import { CumulativeTable } from '../../src/spline/cumulativeTable';
import type { Measure } from '../../src/spline/measure';
import { sampleEqualDistances } from '../../src/spline/sampleEqualDistances';
import { expectClose } from '../helpers/close';
import { countCumulative, gaussTable } from '../helpers/tableWork';

// The sweep's cost, as its documentation states it: the table entry of each distance is found by stepping
// forward from the previous one (after one search when `from` > 0), and inside an entry each point is inverted
// from the one before. Counted on the table itself: reads of `cumulative`, and calls of the measure's invert
// and invertFrom.

/** Counts the calls of the table's invert and invertFrom from now on (the results are the measure's own). */
function countInversions(arc: CumulativeTable): { invert: number; invertFrom: number } {
  const counter = { invert: 0, invertFrom: 0 };
  const { measure } = arc;
  const counting: Measure = {
    ...measure,
    invert: (...args) => {
      counter.invert++;
      return measure.invert(...args);
    },
    invertFrom: (...args) => {
      counter.invertFrom++;
      return measure.invertFrom(...args);
    },
  };
  Object.defineProperty(arc, 'measure', { value: counting });
  return counter;
}

/** 1,000 straight segments of 10 px along x: 4,000 table entries of 2.5 px. */
const long = Array.from({ length: 1001 }, (_, i) => ({ x: 10 * i, y: 0 }));

describe('sampleEqualDistances: the work of one sweep', () => {
  it('from > 0 near the end of a long table: the first entry is found by a search, not a walk from node 0', () => {
    const arc = gaussTable(long);
    expect(arc.lengths.length).toBe(4000);
    const reads = countCumulative(arc);
    const out = new Float64Array(2 * 1000);
    // Samples 997 … 999 at 9,970, 9,980 and 9,990 px.
    sampleEqualDistances(arc, 10, 1000, out, false, 997);
    for (let k = 997; k < 1000; k++) {
      expectClose(out[2 * k]!, 10 * k, 1e-9);
      expect(out[2 * k + 1]).toBe(0);
    }
    // A binary search of 4,000 nodes reads 12 of them (to node 3,988 at 9,970 px); sample 997 then reads node
    // 3,989 (past it) and its own node, samples 998 and 999 step over 4 entries each: 12 + 2 + 6 + 6 = 26 reads.
    // A walk from node 0 would read about 4,000.
    expect(reads.reads).toBeLessThanOrEqual(30);
  });

  it('from = 0: no search at all, only the entries the samples pass', () => {
    const arc = gaussTable(long);
    const reads = countCumulative(arc);
    const out = new Float64Array(4);
    // Samples at 0 and 1 px, both in entry 0: each reads node 1 (to see it is past) and node 0.
    sampleEqualDistances(arc, 1, 2, out);
    expectClose(out[2]!, 1, 1e-9);
    expect([out[0], out[1], out[3]]).toEqual([0, 0, 0]);
    expect(reads.reads).toBe(4);
  });

  it('inverts the first point of each entry afresh and every later one from the point before it', () => {
    // One straight segment of 100 px: the exact methods' 4 entries of 25 px.
    const arc = gaussTable([
      { x: 0, y: 0 },
      { x: 100, y: 0 },
    ]);
    expect(arc.per).toBe(4);
    const inversions = countInversions(arc);
    // 23 samples 5 px apart: 0 … 95 px, then 100 px (the end) three times, clamped. Entries 0, 1 and 2 hold 5
    // samples each, entry 3 (the last, which also takes the end) the other 8.
    const out = new Float64Array(2 * 23);
    sampleEqualDistances(arc, 5, 23, out);
    for (let k = 0; k < 23; k++) expectClose(out[2 * k]!, Math.min(100, 5 * k), 1e-9, `x of sample ${k}`);
    expect(inversions).toEqual({ invert: 4, invertFrom: 19 });
  });
});
