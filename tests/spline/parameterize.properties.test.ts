import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { newArcPoint, parameterize, reparameterize, type ArcLength } from '../../src/spline/parameterize';
import { createSpline } from '../../src/spline/createSpline';
import { affectedSegments } from '../../src/spline/affectedSegments';
import type { Point, SplineKind, SplineOptions } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { ENDS, SPLINE_KINDS } from '../../src/spline/types';

const KINDS: readonly SplineKind[] = SPLINE_KINDS;

const pointArb = fc.record({
  x: fc.integer({ min: -500, max: 500 }),
  y: fc.integer({ min: -500, max: 500 }),
});
/** Point sets with deliberate duplicates (a repeated point makes a cusp or a zero-length stretch). */
const pointsArb = fc
  .array(fc.tuple(pointArb, fc.integer({ min: 1, max: 3 })), { minLength: 2, maxLength: 12 })
  .map((pairs) => pairs.flatMap(([p, times]) => Array.from({ length: times === 3 ? 2 : 1 }, () => ({ ...p }))));
const optionsArb: fc.Arbitrary<SplineOptions> = fc.record({
  kind: fc.constantFrom(...KINDS),
  tension: fc.constantFrom(0, 0.5, 1, 2),
  closed: fc.boolean(),
  ends: fc.constantFrom(...ENDS),
});

/** Points along a gentle sine wave (amplitude 120 px, wavelength 1,130 px), spaced 24–56 px apart: a smooth path. */
function sineWave(n: number): Point[] {
  return Array.from({ length: n }, (_, i) => {
    const x = 40 * i + 8 * Math.sin(1.7 * i);
    return { x, y: 120 * Math.sin(x / 180) };
  });
}

describe('parameterize: invariants on random curves of every kind, duplicates included', () => {
  it('at() is finite, monotone in s, and distanceAt inverts it (within 1e-9 of the length)', () => {
    fc.assert(
      fc.property(
        pointsArb,
        optionsArb,
        fc.constantFrom('gauss' as const, 'simpson' as const),
        (points, options, method) => {
          const spline = createSpline(points, options);
          if (spline.segmentCount === 0) return;
          const arc = parameterize(spline, { method });
          expect(Number.isFinite(arc.length)).toBe(true);
          let previous = -1;
          const out = newArcPoint();
          for (let k = 0; k <= 40; k++) {
            const s = (k / 40) * arc.length;
            const p = arc.at(s, out);
            for (const v of [p.x, p.y, p.angle, p.u, p.tx, p.ty]) expect(Number.isFinite(v)).toBe(true);
            const position = p.segment + p.u;
            expect(position).toBeGreaterThanOrEqual(previous);
            previous = position;
            expect(Math.abs(arc.distanceAt(p.segment, p.u) - s)).toBeLessThanOrEqual(1e-9 * Math.max(1, arc.length));
          }
        },
      ),
      { seed: 1234, numRuns: 150 },
    );
  });

  it('simpson and gauss agree to 1e-9 of the length', () => {
    fc.assert(
      fc.property(pointsArb, optionsArb, (points, options) => {
        const spline = createSpline(points, options);
        const g = parameterize(spline, { method: 'gauss' }).length;
        const s = parameterize(spline, { method: 'simpson' }).length;
        expect(Math.abs(g - s)).toBeLessThanOrEqual(1e-9 * Math.max(1, g));
      }),
      { seed: 99, numRuns: 150 },
    );
  });

  it('a zero-length segment between two others takes its angle from the nearest neighbour', () => {
    // Bézier: P0 … P3 a curve, then P3 repeated three times (a segment that is one point), then a curve.
    const points: Point[] = [
      { x: 0, y: 0 },
      { x: 50, y: 0 },
      { x: 100, y: 0 },
      { x: 150, y: 0 },
      { x: 150, y: 0 },
      { x: 150, y: 0 },
      { x: 150, y: 0 },
      { x: 150, y: 50 },
      { x: 150, y: 100 },
      { x: 150, y: 150 },
    ];
    const arc = parameterize(createSpline(points, { kind: 'bezier' }));
    expect(arc.segmentCount).toBe(3);
    expectClose(arc.length, 300, 1e-12);
    expectClose(arc.distanceAt(1, 0.5), 150, 1e-12);
    expectClose(arc.atParameter(0.4).angle, 0, 1e-12); // segment 1 at u = 0.2: nearer its start
    expectClose(arc.atParameter(0.6).angle, Math.PI / 2, 1e-12); // segment 1 at u = 0.8: nearer its end
    // s = 150 skips the point segment: it is the start of the last segment (u = 0 to rounding), heading +y.
    const start = arc.at(150);
    expect(start.segment).toBe(2);
    expect(start.u).toBeLessThan(1e-12);
    expectClose(start.angle, Math.PI / 2, 1e-12);
  });
});

describe('parameterize: stepping at 60 Hz', () => {
  // (Bézier is left out: through these points its joints are corners, where a chord is shorter than the arc.)
  it('at(v·t) steps are within 0.01% of v/60 on smooth paths (uneven segments, the C¹ kinds)', () => {
    const v = 200;
    for (const kind of ['cardinal', 'blended-parabola', 'b-spline'] as const) {
      const arc = parameterize(createSpline(sineWave(30), { kind }));
      const out = newArcPoint();
      let px = arc.at(0, out).x;
      let py = out.y;
      for (let k = 1; (k * v) / 60 <= arc.length; k++) {
        arc.at((k * v) / 60, out);
        const step = Math.hypot(out.x - px, out.y - py);
        if (Math.abs(step - v / 60) > 1e-4 * (v / 60)) expect.fail(`${kind}: step ${k} is ${step} px, not ${v / 60}`);
        px = out.x;
        py = out.y;
      }
    }
  });

  it('with arc length off (atParameter) the same path steps unevenly: speed follows the segment lengths', () => {
    const arc = parameterize(createSpline(sineWave(30), { kind: 'cardinal' }));
    const frames = Math.round((arc.length / 200) * 60);
    const steps: number[] = [];
    for (let k = 1; k <= frames; k++)
      steps.push(arc.atParameter(k / frames).distance - arc.atParameter((k - 1) / frames).distance);
    expect(Math.max(...steps) / Math.min(...steps)).toBeGreaterThan(1.5);
    expectClose(
      steps.reduce((a, b) => a + b, 0),
      arc.length,
      1e-12,
    );
  });
});

describe('parameterize: atParameter and out', () => {
  it('atParameter maps f uniformly in segment + u, clamped, with its arc distance', () => {
    const arc = parameterize(createSpline(sineWave(5), { kind: 'cardinal' }));
    expect(arc.segmentCount).toBe(4);
    expect(arc.atParameter(-1)).toMatchObject({ segment: 0, u: 0, distance: 0 });
    expect(arc.atParameter(0.625)).toMatchObject({ segment: 2, u: 0.5 });
    expectClose(arc.atParameter(0.625).distance, arc.distanceAt(2, 0.5), 1e-15);
    const end = arc.atParameter(2);
    expect(end).toMatchObject({ segment: 3, u: 1 });
    expectClose(end.distance, arc.length, 1e-12);
  });

  it('at and atParameter fill and return the out record', () => {
    const arc = parameterize(createSpline(sineWave(5), { kind: 'b-spline' }));
    const out = newArcPoint();
    expect(arc.at(10, out)).toBe(out);
    expect(arc.atParameter(0.5, out)).toBe(out);
  });
});

describe('reparameterize', () => {
  const same = (a: ArcLength, b: ArcLength): void => {
    expect(a.length).toBe(b.length);
    for (let k = 0; k <= 20; k++) {
      const s = (k / 20) * a.length;
      expect(a.at(s)).toEqual(b.at(s));
    }
  };

  it('after one point moves, recomputing only the affected segments equals a full parameterize', () => {
    fc.assert(
      fc.property(
        fc.array(pointArb, { minLength: 4, maxLength: 20 }),
        optionsArb,
        fc.nat(),
        pointArb,
        fc.constantFrom('gauss' as const, 'simpson' as const, 'chords' as const),
        (points, options, pick, moved, method) => {
          const before = createSpline(points, options);
          if (before.segmentCount === 0) return;
          const index = pick % points.length;
          const edited = points.map((p, i) => (i === index ? moved : p));
          const after = createSpline(edited, options);
          const range = affectedSegments(points.length, options, index);
          const incremental = reparameterize(parameterize(before, { method }), after, range.first, range.last);
          const full = parameterize(after, { method });
          same(incremental, full);
          expect(incremental.method).toBe(method);
          // Built in the previous table's arrays: the same table, twice in a row (a drag's moves).
          const previous = parameterize(before, { method });
          const once = reparameterize(previous, after, range.first, range.last, true);
          same(once, full);
          const back = reparameterize(once, before, range.first, range.last, true);
          same(back, parameterize(before, { method }));
        },
      ),
      { seed: 77, numRuns: 150 },
    );
  });

  it('falls back to a full parameterize when the segment count changed', () => {
    const a = createSpline(sineWave(6), { kind: 'cardinal' });
    const b = createSpline(sineWave(7), { kind: 'cardinal' });
    same(reparameterize(parameterize(a, { method: 'simpson' }), b, 0, 0), parameterize(b, { method: 'simpson' }));
  });

  it('an empty range reuses every length; a range out of bounds is a RangeError', () => {
    const a = createSpline(sineWave(6), { kind: 'cardinal' });
    const arc = parameterize(a);
    same(reparameterize(arc, a, 0, -1), arc);
    expect(() => reparameterize(arc, a, 0, 5)).toThrow(/first/);
    expect(() => reparameterize(arc, a, -1, 0)).toThrow(RangeError);
    expect(() => reparameterize(arc, a, 0.5, 1)).toThrow(RangeError);
  });
});
