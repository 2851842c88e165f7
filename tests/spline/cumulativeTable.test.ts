import { describe, expect, it } from 'vitest';
import { parameterize } from '../../src/spline/parameterize';
import { handSpline } from '../helpers/cubicSpline';
import { expectClose } from '../helpers/close';

/** 0 → 10 px along x, then a segment that stays at (10, 0), then 10 → 30 px. */
const withStop = handSpline([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 0, 0, 0, 20, 10, 0, 0, 0, 0]);

describe('CumulativeTable: the messages of bad queries', () => {
  it('a segment index out of range names the range and the index', () => {
    const arc = parameterize(withStop);
    for (const bad of [-1, 3, 1.5]) {
      expect(() => arc.distanceAt(bad, 0)).toThrow(
        new RangeError(`Segment index must be an integer in [0, 2], got ${bad}.`),
      );
    }
    expect(() => arc.distanceAt(0, Number.NaN)).toThrow(
      new RangeError('The spline parameter u must be a number in [0, 1], got NaN.'),
    );
  });

  it('a path with no segments says it needs more control points, from at and atParameter', () => {
    const arc = parameterize(handSpline([]));
    const message = new RangeError('The path has no segments: it needs more control points.');
    expect(() => arc.at(0)).toThrow(message);
    expect(() => arc.atParameter(0.5)).toThrow(message);
  });
});

describe('CumulativeTable: the ends and zero-length entries', () => {
  for (const method of ['gauss', 'simpson', 'chords'] as const) {
    it(`${method}: NaN and negative distances are the start, beyond the length the end`, () => {
      const arc = parameterize(withStop, { method });
      expectClose(arc.length, 30);
      for (const s of [Number.NaN, -5, 0])
        expect(arc.at(s)).toMatchObject({ x: 0, y: 0, segment: 0, u: 0, distance: 0 });
      const end = arc.at(31);
      expect(end).toMatchObject({ segment: 2, u: 1, distance: arc.length });
      expectClose(end.x, 30);
    });

    it(`${method}: distanceAt clamps u and is the node distance at the entry edges`, () => {
      const arc = parameterize(withStop, { method });
      expect(arc.distanceAt(1, 0)).toBe(arc.distanceAt(0, 1));
      expect(arc.distanceAt(1, 0.6)).toBe(arc.distanceAt(0, 1));
      expectClose(arc.distanceAt(0, 1), 10);
      expectClose(arc.distanceAt(2, 0.5), 20);
      expect(arc.distanceAt(2, 2)).toBe(arc.distanceAt(2, 1));
      expectClose(arc.distanceAt(2, 1), 30);
    });
  }

  it('a stop at the end puts s = length at u = 1 of the stop; one at the start is skipped, s = 0 in the next segment', () => {
    const arc = parameterize(handSpline([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 0]));
    expect(arc.at(10)).toMatchObject({ segment: 1, u: 1, x: 10, y: 0 });
    const start = parameterize(handSpline([0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 10, 5, 0, 0, 0, 0]));
    expect(start.at(0)).toMatchObject({ segment: 1, u: 0, x: 5 });
    expect(start.at(4)).toMatchObject({ segment: 1, x: 9 });
  });

  it('atParameter clamps f and maps f = 1 to the end of the last segment', () => {
    const arc = parameterize(withStop);
    expect(arc.atParameter(1)).toMatchObject({ segment: 2, u: 1 });
    expect(arc.atParameter(Infinity)).toMatchObject({ segment: 2, u: 1 });
    expect(arc.atParameter(-Infinity)).toMatchObject({ segment: 0, u: 0, distance: 0 });
    const p = arc.atParameter(0.5);
    expect(p).toMatchObject({ segment: 1, u: 0.5, x: 10 });
    expectClose(p.distance, 10);
  });
});
