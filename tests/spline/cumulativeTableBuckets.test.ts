import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CumulativeTable } from '../../src/spline/cumulativeTable';
import { createSpline } from '../../src/spline/createSpline';
import { newArcPoint, parameterize, reparameterize } from '../../src/spline/parameterize';
import type { Point } from '../../src/spline/types';

/** The entry at(s) must land in: the largest node j < entries with cumulative[j] ≤ d, by a plain scan. */
function expectedEntry(table: CumulativeTable, d: number): number {
  const n = table.lengths.length;
  let j = 0;
  while (j + 1 < n && table.cumulative[j + 1]! <= d) j++;
  return j;
}

const pointArb = fc.record({ x: fc.integer({ min: -400, max: 400 }), y: fc.integer({ min: -400, max: 400 }) });
/** Point sets with repeats, so that some entries have length 0 and several nodes share a distance. */
const pointsArb = fc
  .array(fc.tuple(pointArb, fc.integer({ min: 1, max: 3 })), { minLength: 2, maxLength: 20 })
  .map((pairs) => pairs.flatMap(([p, times]) => Array.from({ length: times }, (): Point => ({ ...p }))));

describe('at(s): the bucket index finds the same table entry as a search of the whole table', () => {
  it('at every node distance, a rounding step either side, the ends and random distances', () => {
    fc.assert(
      fc.property(
        pointsArb,
        fc.constantFrom('gauss' as const, 'chords' as const),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { maxLength: 20 }),
        (points, method, fractions) => {
          const spline = createSpline(points, { kind: 'cardinal' });
          if (spline.segmentCount === 0) return;
          const table = parameterize(spline, { method, chords: 8 });
          if (!(table instanceof CumulativeTable)) throw new Error('parameterize builds a CumulativeTable');
          const distances = [0, table.length, -1, table.length + 1, ...fractions.map((f) => f * table.length)];
          for (const c of table.cumulative) distances.push(c, c * (1 - Number.EPSILON), c * (1 + Number.EPSILON));
          const out = newArcPoint();
          // Collected, then asserted once: an expect per distance would dominate the test's time.
          const wrong: string[] = [];
          for (const s of distances) {
            const d = Math.min(table.length, Math.max(0, s));
            const j = expectedEntry(table, d);
            const p = table.at(s, out);
            const segment = Math.floor(j / table.per);
            const k = j - segment * table.per;
            if (p.segment !== segment || p.u < k / table.per || p.u > (k + 1) / table.per) {
              wrong.push(`s = ${s}: segment ${p.segment}, u ${p.u}; expected entry ${j}`);
            }
          }
          expect(wrong).toEqual([]);
        },
      ),
      { seed: 5301, numRuns: 150 },
    );
  });

  it('after reparameterize, and on a path of length 0', () => {
    const a = createSpline(
      Array.from({ length: 9 }, (_, i) => ({ x: 40 * i, y: 30 * Math.sin(i) })),
      { kind: 'cardinal' },
    );
    const moved = createSpline(
      Array.from({ length: 9 }, (_, i) => ({ x: 40 * i, y: i === 4 ? 300 : 30 * Math.sin(i) })),
      { kind: 'cardinal' },
    );
    const table = reparameterize(parameterize(a), moved, 2, 5);
    if (!(table instanceof CumulativeTable)) throw new Error('reparameterize builds a CumulativeTable');
    for (let k = 0; k <= 50; k++) {
      const s = (k / 50) * table.length;
      expect(table.at(s).segment).toBe(Math.floor(expectedEntry(table, s) / table.per));
    }
    const point = createSpline(
      [
        { x: 5, y: 5 },
        { x: 5, y: 5 },
        { x: 5, y: 5 },
      ],
      { kind: 'cardinal' },
    );
    const still = parameterize(point);
    expect(still.length).toBe(0);
    expect(still.at(0).segment).toBe(point.segmentCount - 1);
  });
});
