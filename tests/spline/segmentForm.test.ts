import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSpline, splineFromCoefficients, type Point, type SplineOptions } from '../../src/spline';
import { blendingWeights } from '../../src/spline/basisMatrix';
import { segmentForm } from '../../src/spline/segmentForm';
import { segmentWindow } from '../../src/spline/segmentWindow';
import { expectClose } from '../helpers/close';
import { splineOptions } from '../helpers/splineArbitraries';

const P: Point[] = [
  { x: 0, y: 0 },
  { x: 100, y: 50 },
  { x: 200, y: -20 },
  { x: 300, y: 80 },
  { x: 400, y: 10 },
];

const optionsOf = (o: SplineOptions) => ({
  kind: o.kind,
  tension: o.tension ?? 0.5,
  closed: o.closed ?? false,
  ends: o.ends ?? 'reflect',
});

describe('segmentWindow', () => {
  it('has no window for a segment that does not exist', () => {
    expect(segmentWindow([], { kind: 'cardinal', closed: false, ends: 'reflect' }, 0)).toBeNull();
    expect(segmentWindow(P, { kind: 'cardinal', closed: false, ends: 'reflect' }, 4)).toBeNull();
    expect(segmentWindow(P, { kind: 'cardinal', closed: false, ends: 'none' }, 2)).toBeNull();
    expect(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, -1)).toBeNull();
  });

  it('marks the reflected phantoms 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂ of an open curve', () => {
    const first = segmentWindow(P, { kind: 'cardinal', closed: false, ends: 'reflect' }, 0)!;
    expect(first[0]).toEqual({ x: -100, y: -50, role: 'phantom', index: 0 });
    expect(first.slice(1).map((w) => [w.role, w.index])).toEqual([
      ['point', 0],
      ['point', 1],
      ['point', 2],
    ]);
    const last = segmentWindow(P, { kind: 'b-spline', closed: false, ends: 'reflect' }, 3)!;
    expect(last[3]).toEqual({ x: 500, y: -60, role: 'phantom', index: 4 });
    const dup = segmentWindow(P, { kind: 'cardinal', closed: false, ends: 'duplicate' }, 0)!;
    expect(dup[0]).toEqual({ x: 0, y: 0, role: 'phantom', index: 0 });
  });

  it('wraps round a closed curve and names Bézier anchors and handles', () => {
    const closed = segmentWindow(P, { kind: 'cardinal', closed: true, ends: 'reflect' }, 0)!;
    expect(closed.map((w) => w.index)).toEqual([4, 0, 1, 2]);
    const bez = segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, 0)!;
    expect(bez.map((w) => w.role)).toEqual(['anchor', 'handle', 'handle', 'anchor']);
    // The second piece of five points is linear (P₃, P₄): no full window.
    expect(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, 1)).toBeNull();
  });
});

describe('segmentForm', () => {
  it('is null for a segment the spline does not have', () => {
    const spline = createSpline(P, { kind: 'cardinal' });
    expect(segmentForm(spline, P, optionsOf({ kind: 'cardinal' }), 4)).toBeNull();
    expect(segmentForm(spline, P, optionsOf({ kind: 'cardinal' }), 0.5)).toBeNull();
  });

  it('U·M·B is the segment at every u, for every kind, end rule and closed flag', () => {
    fc.assert(
      fc.property(
        splineOptions(fc.constantFrom(0, 0.2, 0.5, 1.2)),
        fc.array(fc.record({ x: fc.integer({ min: -500, max: 500 }), y: fc.integer({ min: -500, max: 500 }) }), {
          minLength: 2,
          maxLength: 9,
        }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (options, points, u) => {
          const spline = createSpline(points, options);
          for (let s = 0; s < spline.segmentCount; s++) {
            const form = segmentForm(spline, points, optionsOf(options), s)!;
            const w = blendingWeights(form.matrix, u);
            const x = form.window.reduce((sum, b, i) => sum + w[i]! * b.x, 0);
            const y = form.window.reduce((sum, b, i) => sum + w[i]! * b.y, 0);
            const p = spline.point(s, u);
            expectClose(x, p.x, 1e-9, `x of segment ${s}`);
            expectClose(y, p.y, 1e-9, `y of segment ${s}`);
          }
        },
      ),
      { seed: 20_261_216, numRuns: 200 },
    );
  });

  it('a leftover Bézier piece and a kind without one matrix get their own Bernstein form', () => {
    const spline = createSpline(P, { kind: 'bezier' });
    const tail = segmentForm(spline, P, optionsOf({ kind: 'bezier' }), 1)!;
    expect(tail.fixed).toBe(false);
    expect(tail.window.map((w) => w.role)).toEqual(['derived', 'derived', 'derived', 'derived']);
    // The linear piece P₃ → P₄ elevated to a cubic: its Bézier points lie at thirds of the chord.
    expect(tail.window[1]!.x).toBeCloseTo(300 + 100 / 3, 12);
    // A spline of some other kind (here given by its coefficients) is shown in its own form.
    const own = splineFromCoefficients(Float64Array.from([1, 2, 3, 4, 5, 6, 7, 8]));
    const form = segmentForm(own, [], { kind: 'natural', tension: 0.5, closed: false, ends: 'reflect' }, 0)!;
    expect(form.fixed).toBe(false);
    const w = blendingWeights(form.matrix, 0.3);
    const x = form.window.reduce((sum, b, i) => sum + w[i]! * b.x, 0);
    expectClose(x, own.point(0, 0.3).x);
  });
});
