import { describe, expect, it } from 'vitest';
import {
  createSpline,
  segmentCountFor,
  splineFromCoefficients,
  type Point,
  type SplineOptions,
} from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';
import { SPLINE_KINDS } from '../../src/spline/types';

const ALL_OPTIONS: readonly SplineOptions[] = [
  { kind: 'cardinal' },
  { kind: 'cardinal', ends: 'duplicate' },
  { kind: 'cardinal', ends: 'none' },
  { kind: 'cardinal', closed: true },
  { kind: 'blended-parabola' },
  { kind: 'blended-parabola', ends: 'none' },
  { kind: 'blended-parabola', closed: true },
  { kind: 'b-spline' },
  { kind: 'b-spline', ends: 'duplicate' },
  { kind: 'b-spline', ends: 'none' },
  { kind: 'b-spline', closed: true },
  { kind: 'bezier' },
  { kind: 'bezier', closed: true },
];

const pts = (...xy: number[]): Point[] => {
  const out: Point[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) out.push({ x: xy[i]!, y: xy[i + 1]! });
  return out;
};

const label = (o: SplineOptions): string => `${o.kind}${o.closed ? ' closed' : ''} ends=${o.ends ?? 'reflect'}`;

describe('degenerate inputs', () => {
  it.each(ALL_OPTIONS.map((o) => [label(o), o] as const))('no points give no segments (%s)', (_, o) => {
    const s = createSpline([], o);
    expect(s.segmentCount).toBe(0);
    expect(s.coefficients.length).toBe(0);
  });

  it.each(ALL_OPTIONS.map((o) => [label(o), o] as const))('one point gives no segments (%s)', (_, o) => {
    expect(createSpline(pts(3, 4), o).segmentCount).toBe(0);
  });

  it('two points give one segment with phantoms, none without, one linear Bézier', () => {
    const two = pts(0, 0, 10, 20);
    expect(createSpline(two, { kind: 'cardinal' }).segmentCount).toBe(1);
    expect(createSpline(two, { kind: 'cardinal', ends: 'duplicate' }).segmentCount).toBe(1);
    expect(createSpline(two, { kind: 'cardinal', ends: 'none' }).segmentCount).toBe(0);
    expect(createSpline(two, { kind: 'b-spline' }).segmentCount).toBe(1);
    expect(createSpline(two, { kind: 'bezier' }).segmentCount).toBe(1);
  });

  it('two points with reflect phantoms give the straight line between them', () => {
    // Window (−10,−20), (0,0), (10,20), (20,40): all collinear and evenly spaced, so every kind with
    // reflect phantoms is the line at uniform speed: cardinal τ=0.5 P(u) = 10u(1, 2).
    const s = createSpline(pts(0, 0, 10, 20), { kind: 'cardinal' });
    for (const u of [0, 0.25, 0.5, 1]) expectPointClose(s.point(0, u), { x: 10 * u, y: 20 * u });
    const b = createSpline(pts(0, 0, 10, 20), { kind: 'b-spline' });
    for (const u of [0, 0.25, 0.5, 1]) expectPointClose(b.point(0, u), { x: 10 * u, y: 20 * u });
  });

  it('closed with two points acts as open', () => {
    for (const kind of SPLINE_KINDS) {
      const open = createSpline(pts(0, 0, 10, 20), { kind });
      const closed = createSpline(pts(0, 0, 10, 20), { kind, closed: true });
      expect(closed.segmentCount).toBe(open.segmentCount);
      expect(Array.from(closed.coefficients)).toEqual(Array.from(open.coefficients));
    }
  });

  it('three points: n − 1 segments open, n closed, one with ends none, one Bézier', () => {
    const three = pts(0, 0, 10, 0, 10, 10);
    expect(createSpline(three, { kind: 'cardinal' }).segmentCount).toBe(2);
    expect(createSpline(three, { kind: 'cardinal', closed: true }).segmentCount).toBe(3);
    expect(createSpline(three, { kind: 'b-spline', ends: 'none' }).segmentCount).toBe(0);
    expect(createSpline(pts(0, 0, 10, 0, 10, 10, 0, 10), { kind: 'b-spline', ends: 'none' }).segmentCount).toBe(1);
    expect(createSpline(three, { kind: 'bezier' }).segmentCount).toBe(1);
    expect(createSpline(three, { kind: 'bezier', closed: true }).segmentCount).toBe(1);
  });

  it('Bézier segment count is ceil((n − 1)/3) open and ceil(n/3) closed', () => {
    const expected = [
      [2, 1, 1],
      [3, 1, 1],
      [4, 1, 2],
      [5, 2, 2],
      [6, 2, 2],
      [7, 2, 3],
      [8, 3, 3],
    ] as const;
    for (const [n, open, closed] of expected) {
      const p = Array.from({ length: n }, (_, i) => ({ x: i, y: i * i }));
      expect(createSpline(p, { kind: 'bezier' }).segmentCount).toBe(open);
      expect(createSpline(p, { kind: 'bezier', closed: true }).segmentCount).toBe(closed);
    }
  });

  it('coincident points give a finite curve that stays on the point', () => {
    const same = pts(5, 7, 5, 7, 5, 7, 5, 7);
    for (const o of ALL_OPTIONS) {
      const s = createSpline(same, o);
      expect(s.segmentCount).toBeGreaterThan(0);
      for (let i = 0; i < s.segmentCount; i++) {
        for (const u of [0, 0.3, 1]) {
          expectPointClose(s.point(i, u), { x: 5, y: 7 }, 1e-12, label(o));
          expectPointClose(s.derivative(i, u), { x: 0, y: 0 }, 1e-12, label(o));
        }
      }
    }
  });

  it('a duplicated interior point is interpolated and keeps the curve finite', () => {
    const s = createSpline(pts(0, 0, 10, 0, 10, 0, 20, 5), { kind: 'cardinal' });
    expect(s.segmentCount).toBe(3);
    expectPointClose(s.point(1, 0), { x: 10, y: 0 });
    expectPointClose(s.point(1, 1), { x: 10, y: 0 });
    expect(Array.from(s.coefficients).every(Number.isFinite)).toBe(true);
  });

  it('collinear points keep every kind on their line', () => {
    // Points on y = 2x + 1, unevenly spaced.
    const line = [0, 1, 3, 7, 8].map((x) => ({ x, y: 2 * x + 1 }));
    for (const o of ALL_OPTIONS) {
      const s = createSpline(line, o);
      for (let i = 0; i < s.segmentCount; i++) {
        for (const u of [0, 0.2, 0.5, 0.9, 1]) {
          const p = s.point(i, u);
          expectClose(p.y, 2 * p.x + 1, 1e-13, label(o));
        }
      }
    }
  });
});

describe('bad input', () => {
  it('a non-finite coordinate throws a RangeError naming its index', () => {
    expect(() => createSpline(pts(0, 0, 1, 1, Number.NaN, 2), { kind: 'cardinal' })).toThrow(RangeError);
    expect(() => createSpline(pts(0, 0, 1, 1, Number.NaN, 2), { kind: 'cardinal' })).toThrow(/Point 2/);
    expect(() => createSpline(pts(0, Infinity), { kind: 'bezier' })).toThrow(/Point 0/);
    expect(() => createSpline(pts(0, 0, 1, -Infinity), { kind: 'b-spline' })).toThrow(/Point 1/);
  });

  it('a non-finite coordinate throws even when there would be no segments', () => {
    expect(() => createSpline(pts(Number.NaN, 0), { kind: 'cardinal', ends: 'none' })).toThrow(RangeError);
  });

  it('a non-finite tension throws a RangeError', () => {
    for (const tension of [Number.NaN, Infinity, -Infinity]) {
      expect(() => createSpline(pts(0, 0, 1, 1), { kind: 'cardinal', tension })).toThrow(RangeError);
    }
  });

  it('an unknown kind or ends mode throws a TypeError', () => {
    expect(() => createSpline([], { kind: 'hermite' as never })).toThrow(TypeError);
    expect(() => createSpline([], { kind: 'cardinal', ends: 'mirror' as never })).toThrow(TypeError);
  });

  it('a segment index out of range or not an integer throws a RangeError', () => {
    const s = createSpline(pts(0, 0, 1, 1, 2, 0), { kind: 'cardinal' });
    for (const bad of [-1, 2, 0.5, Number.NaN, Infinity]) {
      expect(() => s.point(bad, 0)).toThrow(RangeError);
      expect(() => s.derivative(bad, 0)).toThrow(RangeError);
    }
    expect(() => createSpline([], { kind: 'cardinal' }).point(0, 0)).toThrow(RangeError);
  });

  it('u outside [0, 1] is clamped', () => {
    const s = createSpline(pts(0, 0, 1, 1, 2, 0), { kind: 'cardinal' });
    expect(s.point(0, -3)).toEqual(s.point(0, 0));
    expect(s.point(1, 7)).toEqual(s.point(1, 1));
    expect(s.derivative(0, -Infinity)).toEqual(s.derivative(0, 0));
    expect(s.derivative(1, 2)).toEqual(s.derivative(1, 1));
  });

  it('u = NaN throws a RangeError rather than returning NaN', () => {
    const s = createSpline(pts(0, 0, 1, 1, 2, 0), { kind: 'cardinal' });
    expect(() => s.point(0, Number.NaN)).toThrow(RangeError);
  });
});

describe('segmentCountFor', () => {
  it('agrees with createSpline for every kind, mode and count 0 … 10', () => {
    for (const o of ALL_OPTIONS) {
      for (let n = 0; n <= 10; n++) {
        const p = Array.from({ length: n }, (_, i) => ({ x: i, y: (i * 7) % 5 }));
        expect(segmentCountFor(n, o), `${label(o)} n=${n}`).toBe(createSpline(p, o).segmentCount);
      }
    }
  });

  it('counts n − 1 segments with phantoms, n − 3 without, n closed; bezier one per three points', () => {
    expect(segmentCountFor(10, { kind: 'cardinal' })).toBe(9);
    expect(segmentCountFor(10, { kind: 'b-spline', ends: 'none' })).toBe(7);
    expect(segmentCountFor(10, { kind: 'blended-parabola', closed: true })).toBe(10);
    expect(segmentCountFor(10, { kind: 'bezier' })).toBe(3);
    expect(segmentCountFor(10, { kind: 'bezier', closed: true })).toBe(4);
  });

  it('a point count that is not a non-negative integer throws a RangeError', () => {
    expect(() => segmentCountFor(-1, { kind: 'cardinal' })).toThrow(RangeError);
    expect(() => segmentCountFor(2.5, { kind: 'cardinal' })).toThrow(RangeError);
  });
});

describe('splineFromCoefficients', () => {
  it('evaluates P(u) = a u³ + b u² + c u + d per coordinate', () => {
    // x = u³ + 2u² + 3u + 4, y = −u + 5: at u = 0.5, x = 0.125 + 0.5 + 1.5 + 4, x′ = 0.75 + 2 + 3.
    const s = splineFromCoefficients(new Float64Array([1, 2, 3, 4, 0, 0, -1, 5]));
    expect(s.segmentCount).toBe(1);
    expectPointClose(s.point(0, 0.5), { x: 6.125, y: 4.5 });
    expectPointClose(s.derivative(0, 0.5), { x: 5.75, y: -1 });
  });

  it('a length that is not a multiple of 8 throws a RangeError', () => {
    expect(() => splineFromCoefficients(new Float64Array(7))).toThrow(RangeError);
  });
});
