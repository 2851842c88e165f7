import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/createSpline';
import { CumulativeTable } from '../../src/spline/cumulativeTable';
import { newArcPoint, parameterize } from '../../src/spline/parameterize';
import { sampleEqualDistances } from '../../src/spline/sampleEqualDistances';
import { randomWalk } from '../helpers/cubicSpline';
import { foreignArc } from '../helpers/foreignArc';

const table = parameterize(createSpline(randomWalk(8, 11), { kind: 'catmull-rom' }));

/** The same arc behind an object that is not a CumulativeTable: sampleEqualDistances' general path. */
const wrapped = foreignArc(table);

describe('sampleEqualDistances: the buffer past the samples, and lastAtEnd, on both paths', () => {
  for (const [name, arc] of [
    ['a CumulativeTable (the sweep)', table],
    ['another ArcLength (at(s) per point)', wrapped],
  ] as const) {
    it(`${name}: writes 2 · count numbers and leaves the rest of out as it was`, () => {
      const out = new Float64Array(2 * 5 + 4).fill(-7);
      sampleEqualDistances(arc, arc.length / 10, 5, out);
      expect(Array.from(out.subarray(10))).toEqual([-7, -7, -7, -7]);
      for (let k = 0; k < 5; k++) {
        const p = table.at((k * arc.length) / 10, newArcPoint());
        expect(out[2 * k]).toBeCloseTo(p.x, 9);
        expect(out[2 * k + 1]).toBeCloseTo(p.y, 9);
      }
    });

    it(`${name}: with lastAtEnd the last sample is the path's end even when count · step falls short`, () => {
      const out = new Float64Array(2 * 4 + 2).fill(-7);
      // Steps of a fifth of the length: k = 3 would be at 3/5 of the path; lastAtEnd puts it at the end.
      sampleEqualDistances(arc, arc.length / 5, 4, out, true);
      const end = table.at(table.length, newArcPoint());
      expect(out[6]).toBeCloseTo(end.x, 9);
      expect(out[7]).toBeCloseTo(end.y, 9);
      const third = table.at((2 * table.length) / 5, newArcPoint());
      expect(out[4]).toBeCloseTo(third.x, 9);
      expect(Array.from(out.subarray(8))).toEqual([-7, -7]);
    });
  }
});

describe('sampleEqualDistances from > 0: the first point written has no previous point to start from', () => {
  for (const into of [0.02, 0.5, 0.98]) {
    it(`the first sample, ${into} of the way into table entry 1, is inverted afresh, as at(s) does`, () => {
      if (!(table instanceof CumulativeTable)) throw new Error('parameterize builds a CumulativeTable');
      // A step that puts sample 3 that far into entry 1 (between nodes 1 and 2 of the table).
      const s3 = table.cumulative[1]! + into * table.lengths[1]!;
      const out = new Float64Array(2 * 6);
      sampleEqualDistances(table, s3 / 3, 6, out, false, 3);
      for (let k = 3; k < 6; k++) {
        const p = table.at((k * s3) / 3, newArcPoint());
        expect(out[2 * k]).toBeCloseTo(p.x, 9);
        expect(out[2 * k + 1]).toBeCloseTo(p.y, 9);
      }
    });
  }

  it('a step below 1 px: the starting node is found at from · step, not beyond it', () => {
    const step = 0.25;
    const out = new Float64Array(2 * 200);
    sampleEqualDistances(table, step, 200, out, false, 160);
    for (let k = 160; k < 200; k += 13) {
      const p = table.at(k * step, newArcPoint());
      expect(out[2 * k]).toBeCloseTo(p.x, 9);
      expect(out[2 * k + 1]).toBeCloseTo(p.y, 9);
    }
  });
});
