import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { affectedSegments, createSpline, type Point, type SplineOptions } from '../../src/spline';
import { splineOptions } from '../helpers/splineArbitraries';

/** The segment indices a range names (mod the segment count, as the range contract says). */
function members(range: { first: number; last: number }, count: number): number[] {
  const out: number[] = [];
  for (let s = range.first; s <= range.last; s++) out.push(s % count);
  return out.sort((a, b) => a - b);
}

/** Brute force: the segments whose coefficients change when point `index` moves by (dx, dy). */
function changedSegments(ps: readonly Point[], o: SplineOptions, index: number, dx: number, dy: number): number[] {
  const before = createSpline(ps, o);
  const moved = ps.map((p, k) => (k === index ? { x: p.x + dx, y: p.y + dy } : p));
  const after = createSpline(moved, o);
  const out: number[] = [];
  for (let i = 0; i < before.segmentCount; i++) {
    for (let k = 8 * i; k < 8 * i + 8; k++) {
      if (before.coefficients[k] !== after.coefficients[k]) {
        out.push(i);
        break;
      }
    }
  }
  return out;
}

/** Whether two consecutive points (cyclically) coincide before or after point `index` moves by (dx, dy). */
function hasCoincidentNeighbours(ps: readonly Point[], index: number, dx: number, dy: number): boolean {
  const moved = ps.map((p, k) => (k === index ? { x: p.x + dx, y: p.y + dy } : p));
  return [ps, moved].some((set) =>
    set.some((p, k) => {
      const q = set[(k + 1) % set.length]!;
      return set.length > 1 && p.x === q.x && p.y === q.y;
    }),
  );
}

describe('affectedSegments', () => {
  it('a bad point index or count throws a RangeError', () => {
    expect(() => affectedSegments(0, { kind: 'cardinal' }, 0)).toThrow(RangeError);
    expect(() => affectedSegments(4, { kind: 'cardinal' }, 4)).toThrow(RangeError);
    expect(() => affectedSegments(4, { kind: 'cardinal' }, -1)).toThrow(RangeError);
    expect(() => affectedSegments(4, { kind: 'cardinal' }, 1.5)).toThrow(RangeError);
    expect(() => affectedSegments(-2, { kind: 'cardinal' }, 0)).toThrow(RangeError);
    expect(() => affectedSegments(2.5, { kind: 'cardinal' }, 0)).toThrow(RangeError);
  });

  it('a curve without segments gives an empty range', () => {
    const r = affectedSegments(1, { kind: 'cardinal' }, 0);
    expect(r.last).toBeLessThan(r.first);
    const none = affectedSegments(3, { kind: 'b-spline', ends: 'none' }, 1);
    expect(none.last).toBeLessThan(none.first);
  });

  it('an interior cardinal point feeds four segments, an end point two', () => {
    expect(affectedSegments(10, { kind: 'cardinal' }, 5)).toEqual({ first: 3, last: 6 });
    expect(affectedSegments(10, { kind: 'cardinal' }, 0)).toEqual({ first: 0, last: 1 });
    expect(affectedSegments(10, { kind: 'cardinal' }, 9)).toEqual({ first: 7, last: 8 });
    // Ends 'none': P₅ sits in the windows of segments 2 … 5.
    expect(affectedSegments(10, { kind: 'b-spline', ends: 'none' }, 5)).toEqual({ first: 2, last: 5 });
  });

  it('cardinal with τ = 0 has vanishing outer weights: two segments per point', () => {
    expect(affectedSegments(10, { kind: 'cardinal', tension: 0 }, 5)).toEqual({ first: 4, last: 5 });
  });

  it('closed curves wrap around past the last segment', () => {
    expect(affectedSegments(6, { kind: 'cardinal', closed: true }, 0)).toEqual({ first: 4, last: 7 });
    expect(affectedSegments(3, { kind: 'b-spline', closed: true }, 1)).toEqual({ first: 0, last: 2 });
    // Closed Bézier over 6 points: P₀…P₃, P₃…P₅,P₀ — both segments touch P₀.
    expect(affectedSegments(6, { kind: 'bezier', closed: true }, 0)).toEqual({ first: 0, last: 1 });
    // Over 7 points: P₀…P₃, P₃…P₆, then the line P₆ → P₀: P₀ feeds segments 2 and 0.
    expect(affectedSegments(7, { kind: 'bezier', closed: true }, 0)).toEqual({ first: 2, last: 3 });
  });

  it('a Bézier anchor feeds the two segments sharing it, an inner control point one', () => {
    expect(affectedSegments(10, { kind: 'bezier' }, 3)).toEqual({ first: 0, last: 1 });
    expect(affectedSegments(10, { kind: 'bezier' }, 4)).toEqual({ first: 1, last: 1 });
    expect(affectedSegments(10, { kind: 'bezier' }, 9)).toEqual({ first: 2, last: 2 });
    expect(affectedSegments(10, { kind: 'bezier' }, 0)).toEqual({ first: 0, last: 0 });
  });

  it('names exactly the segments whose coefficients change when the point moves', () => {
    const coord = fc.integer({ min: -1000, max: 1000 });
    const delta = fc.integer({ min: 1, max: 200 }).chain((d) => fc.constantFrom(d, -d));
    const opts = splineOptions(fc.constantFrom(0, 0.5, 1, -0.25, 2, 0.3));
    fc.assert(
      fc.property(
        fc.array(fc.record({ x: coord, y: coord }), { minLength: 1, maxLength: 14 }),
        opts,
        fc.nat(),
        delta,
        delta,
        (ps, o, pick, dx, dy) => {
          const index = pick % ps.length;
          const range = affectedSegments(ps.length, o, index);
          const count = createSpline(ps, o).segmentCount;
          if (count === 0) {
            expect(range.last).toBeLessThan(range.first);
            return;
          }
          expect(range.first).toBeGreaterThanOrEqual(0);
          expect(range.first).toBeLessThan(count);
          expect(range.last - range.first).toBeLessThan(count);
          const changed = changedSegments(ps, o, index, dx, dy);
          // Catmull-Rom (α > 0) on a segment of zero length has zero end tangents, so it stops depending on
          // its outer window points: there the range may name more than changed, never less.
          if (o.kind === 'catmull-rom' && (o.alpha ?? 0.5) > 0 && hasCoincidentNeighbours(ps, index, dx, dy)) {
            expect(members(range, count)).toEqual(expect.arrayContaining(changed));
          } else {
            expect(members(range, count)).toEqual(changed);
          }
        },
      ),
      { seed: 0xaff5e9, numRuns: 1000 },
    );
  });
});
