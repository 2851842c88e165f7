import { describe, expect, it } from 'vitest';
import { CumulativeTable } from '../../src/spline/cumulativeTable';
import { parameterize, reparameterize } from '../../src/spline/parameterize';
import { polylineSpline } from '../helpers/cubicSpline';
import { expectClose } from '../helpers/close';
import { countCumulative, gaussTable } from '../helpers/tableWork';

// The table's cost, as its documentation states it: at(s) searches only the short range of node indices its
// bucket index gives (not the whole table), and a table that takes over another's arrays re-accumulates the
// distances only from the first changed segment on. Counted through a Proxy on the table's cumulative array.

/** 1,000 straight segments of 10 px along x: 4,000 table entries of 2.5 px, one per bucket. */
const long = Array.from({ length: 1001 }, (_, i) => ({ x: 10 * i, y: 0 }));

describe('CumulativeTable: the work of at(s) and of a table built in place', () => {
  it('at(s) on 4,000 equal entries reads 4 node distances, not a binary search of the table', () => {
    const arc = gaussTable(long);
    arc.at(0); // fills the bucket index
    const counter = countCumulative(arc);
    // Node distances (k · 2.5 px, where a distance sits on the first node of its bucket) and others.
    const distances = [0, 2.5, 1235, 5000, 7777.5, 9997.5, 1234.5, 7777.7, 9999, 10_000];
    for (const s of distances) expectClose(arc.at(s).x, s, 1e-9);
    // Per call at most: the two guards of the bucket's range (its first node, the node after its last), one
    // step of the search within the range of 2 nodes, and the entry's start. A search of the whole table
    // takes 12 steps.
    expect(counter.reads).toBeLessThanOrEqual(4 * distances.length);
  });

  it('a table taking over the arrays of the previous one re-accumulates from the first changed segment only', () => {
    const points = long.slice(0, 101);
    const previous = gaussTable(points);
    const counter = countCumulative(previous);
    const moved = polylineSpline(points.map((p, i) => (i === 60 ? { x: p.x, y: 30 } : p)));
    // Point 60 moved: segments 59 and 60 changed, entries 236 … 239 and 240 … 243 of 4 per segment.
    const next = reparameterize(previous, moved, 59, 60, true);
    if (!(next instanceof CumulativeTable)) throw new Error('reparameterize builds a CumulativeTable');
    expect(next.cumulative).toBe(previous.cumulative);
    expect(next.lengths).toBe(previous.lengths);
    // cumulative[237] … cumulative[400] rewritten, the 236 nodes before the changed segments kept.
    expect(counter.writes).toEqual(Array.from({ length: 400 - 236 }, (_, i) => 237 + i));
    const full = parameterize(moved, { method: 'gauss' });
    expect(next.length).toBe(full.length);
    for (const s of [0, 590, 600, 650, full.length]) expect(next.at(s)).toEqual(full.at(s));
  });

  it('a table built from the previous one without consume leaves the previous one as it was', () => {
    const points = long.slice(0, 101);
    const previous = gaussTable(points);
    const before = parameterize(polylineSpline(points), { method: 'gauss' });
    const moved = polylineSpline(points.map((p, i) => (i === 60 ? { x: p.x, y: 30 } : p)));
    const next = reparameterize(previous, moved, 59, 60);
    if (!(next instanceof CumulativeTable)) throw new Error('reparameterize builds a CumulativeTable');
    expect(next.lengths).not.toBe(previous.lengths);
    expect(next.cumulative).not.toBe(previous.cumulative);
    expect(previous.length).toBe(before.length);
    for (const s of [0, 590, 600, 650, before.length]) expect(previous.at(s)).toEqual(before.at(s));
  });

  it('in place, an empty run of changed segments rewrites no distance', () => {
    const previous = gaussTable(long.slice(0, 101));
    const counter = countCumulative(previous);
    const length = previous.length;
    const next = reparameterize(previous, previous.spline, 0, -1, true);
    expect(counter.writes).toEqual([]);
    expect(next.length).toBe(length);
  });

  it('in place, a run that wraps past the last segment rewrites each distance once', () => {
    // A closed polyline of 100 segments; point 0 (= point 100) moved: segments 99 and 0 changed, the run 99 … 100.
    const points = Array.from({ length: 101 }, (_, i) => ({ x: 100 * Math.cos(i / 16), y: 100 * Math.sin(i / 16) }));
    points[100] = { ...points[0]! };
    const previous = gaussTable(points);
    const counter = countCumulative(previous);
    const movedPoints = points.map((p, i) => (i === 0 || i === 100 ? { x: p.x + 40, y: p.y } : p));
    const moved = polylineSpline(movedPoints);
    const next = reparameterize(previous, moved, 99, 100, true);
    expect(counter.writes).toEqual(Array.from({ length: 400 }, (_, i) => i + 1));
    const full = parameterize(moved, { method: 'gauss' });
    expect(next.length).toBe(full.length);
    for (const s of [0, 10, full.length / 2, full.length - 10, full.length]) expect(next.at(s)).toEqual(full.at(s));
  });
});
