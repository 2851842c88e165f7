import { describe, expect, it } from 'vitest';
import { ARC_METHODS, MEASURES, newArcPoint, parameterize, type ArcMethod } from '../../src/spline/parameterize';
import { createSpline } from '../../src/spline/createSpline';
import type { Point, Spline } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { bezierSpline, catmullRomSpline, handSpline, polylineSpline, randomWalk } from '../helpers/cubicSpline';
import { compositeGauss, referenceLengths, referencePointAt } from '../helpers/reference';

const EXACT: ArcMethod[] = ['gauss', 'simpson'];

/** x = 100·(3u² − 2u³): a straight 100 px with zero speed at both ends. */
const smoothstep = handSpline([-200, 300, 0, 0, 0, 0, 0, 0]);
/** x = 400·u(1 − u): out 100 px and back, reversing through zero speed at u = ½. */
const reversal = handSpline([0, -400, 400, 0, 0, 0, 0, 0]);
/** (t², t³) for t = 2u − 1: the semicubical parabola, a cusp at u = ½, length 2(13√13 − 8)/27. */
const cusp = handSpline([0, 4, -4, 1, 8, -12, 6, -1]);
const CUSP_LENGTH = (2 * (13 * Math.sqrt(13) - 8)) / 27;
/** Exact point of the semicubical parabola at arc distance s. */
function cuspPointAt(s: number): Point {
  const half = CUSP_LENGTH / 2;
  const t = Math.sign(s - half) * Math.sqrt((Math.cbrt(27 * Math.abs(s - half) + 8) ** 2 - 4) / 9);
  return { x: t * t, y: t * t * t };
}

/** A circle of radius r from four cubic Bézier quarter arcs (the classic k = 0.5523 approximation). */
function bezierCircle(r: number): Spline {
  const k = 0.5522847498307936 * r;
  return bezierSpline([
    [
      { x: r, y: 0 },
      { x: r, y: k },
      { x: k, y: r },
      { x: 0, y: r },
    ],
    [
      { x: 0, y: r },
      { x: -k, y: r },
      { x: -r, y: k },
      { x: -r, y: 0 },
    ],
    [
      { x: -r, y: 0 },
      { x: -r, y: -k },
      { x: -k, y: -r },
      { x: 0, y: -r },
    ],
    [
      { x: 0, y: -r },
      { x: k, y: -r },
      { x: r, y: -k },
      { x: r, y: 0 },
    ],
  ]);
}

describe('parameterize: degenerate inputs', () => {
  it('a spline with no segments has length 0 and no points to find', () => {
    const arc = parameterize(handSpline([]));
    expect(arc.length).toBe(0);
    expect(arc.segmentCount).toBe(0);
    expect(() => arc.at(0)).toThrow(RangeError);
    expect(() => arc.atParameter(0)).toThrow(RangeError);
    expect(() => arc.distanceAt(0, 0)).toThrow(RangeError);
  });

  it('a segment that is one point has length 0 and answers with that point and a finite angle', () => {
    for (const method of [...EXACT, 'chords'] as const) {
      const arc = parameterize(handSpline([0, 0, 0, 7, 0, 0, 0, -3]), { method });
      expect(arc.length).toBe(0);
      for (const s of [-1, 0, 1]) {
        const p = arc.at(s);
        expect([p.x, p.y, p.u, p.distance]).toEqual([7, -3, expect.any(Number), 0]);
        expect(Number.isFinite(p.angle)).toBe(true);
      }
      expect(arc.distanceAt(0, 0.5)).toBe(0);
    }
  });

  it('rejects an unknown method, a bad tolerance or chord count with a RangeError naming it', () => {
    const line = polylineSpline([
      { x: 0, y: 0 },
      { x: 1, y: 0 },
    ]);
    expect(() => parameterize(line, { method: 'euler' as ArcMethod })).toThrow(/method/);
    expect(() => parameterize(line, { tolerance: 0 })).toThrow(/tolerance/);
    expect(() => parameterize(line, { tolerance: Number.NaN })).toThrow(/tolerance/);
    expect(() => parameterize(line, { tolerance: 0.1 })).toThrow(RangeError);
    expect(() => parameterize(line, { method: 'chords', chords: 2.5 })).toThrow(/Chords/);
    expect(() => parameterize(line, { method: 'chords', chords: 0 })).toThrow(RangeError);
  });

  it('has one measure per listed method, and parameterize accepts exactly the listed methods', () => {
    expect(Object.keys(MEASURES).sort()).toEqual([...ARC_METHODS].sort());
    const line = polylineSpline([
      { x: 0, y: 0 },
      { x: 3, y: 4 },
    ]);
    for (const method of ARC_METHODS) {
      const arc = parameterize(line, { method });
      expect(arc.method).toBe(method);
      expectClose(arc.length, 5, 1e-14, `${method} length`);
    }
    // Near misses and names every object has (a lookup in the table alone would accept 'toString').
    for (const method of ['Gauss', 'gauss ', '', 'toString', 'constructor', '__proto__']) {
      expect(() => parameterize(line, { method: method as ArcMethod })).toThrow(
        `Arc-length method must be 'simpson', 'gauss' or 'chords', not ${method}.`,
      );
    }
  });

  it('distanceAt rejects a segment out of range or a NaN parameter, and clamps u', () => {
    const arc = parameterize(
      polylineSpline([
        { x: 0, y: 0 },
        { x: 10, y: 0 },
        { x: 10, y: 5 },
      ]),
    );
    expect(() => arc.distanceAt(2, 0)).toThrow(/Segment/);
    expect(() => arc.distanceAt(-1, 0)).toThrow(RangeError);
    expect(() => arc.distanceAt(0.5, 0)).toThrow(RangeError);
    expect(() => arc.distanceAt(0, Number.NaN)).toThrow(/NaN/);
    expect(arc.distanceAt(0, -3)).toBe(0);
    expectClose(arc.distanceAt(1, 4), 15);
  });
});

describe('parameterize: curves whose answer is known exactly', () => {
  it('a straight line has its exact length and at(s) walks it evenly', () => {
    for (const method of [...EXACT, 'chords'] as const) {
      const arc = parameterize(
        polylineSpline([
          { x: 0, y: 0 },
          { x: 300, y: 400 },
        ]),
        { method },
      );
      expectClose(arc.length, 500, 1e-14, `${method} length`);
      for (const s of [0, 1, 123.4, 250, 499.9, 500]) {
        const p = arc.at(s);
        expectClose(p.x, 0.6 * s, 1e-13, `${method} x at ${s}`);
        expectClose(p.y, 0.8 * s, 1e-13, `${method} y at ${s}`);
        expectClose(p.angle, Math.atan2(4, 3), 1e-15);
        expectClose(p.distance, s, 1e-15);
      }
    }
  });

  it('clamps s to [0, length]', () => {
    const arc = parameterize(
      polylineSpline([
        { x: 0, y: 0 },
        { x: 10, y: 0 },
        { x: 10, y: 10 },
      ]),
    );
    expect(arc.at(-5)).toMatchObject({ x: 0, y: 0, segment: 0, u: 0, distance: 0 });
    expect(arc.at(1e9)).toMatchObject({ x: 10, y: 10, segment: 1, u: 1, distance: arc.length });
  });

  it('a line traversed with zero speed at both ends still maps s to x = s', () => {
    for (const method of EXACT) {
      const arc = parameterize(smoothstep, { method });
      expectClose(arc.length, 100, 1e-12, `${method} length`);
      for (let s = 0; s <= 100; s += 2.5) expectClose(arc.at(s).x, s, 1e-10, `${method} x at ${s}`);
      expectClose(arc.at(0).angle, 0);
      expectClose(arc.at(100).angle, 0);
    }
  });

  it('a path reversing through zero speed maps s to the exact point on both legs', () => {
    for (const method of EXACT) {
      const arc = parameterize(reversal, { method });
      expectClose(arc.length, 200, 1e-12, `${method} length`);
      for (let s = 0; s <= 200; s += 5) {
        const p = arc.at(s);
        expectClose(p.x, s <= 100 ? s : 200 - s, 1e-10, `${method} x at ${s}`);
        expect(p.y).toBe(0);
      }
      // Outbound heads +x, the way back −x; at the turning point the outgoing limit (−x) holds.
      expectClose(arc.at(50).angle, 0);
      expectClose(Math.abs(arc.at(150).angle), Math.PI);
      // distanceAt(0, ½) is a table node, so at() lands exactly on the zero-speed point.
      const turn = arc.at(arc.distanceAt(0, 0.5));
      expect([turn.u, turn.tx, turn.ty]).toEqual([0.5, 0, 0]);
      expectClose(Math.abs(turn.angle), Math.PI);
    }
  });

  it('the semicubical cusp has its closed-form length and points, and a limit angle at the cusp', () => {
    for (const method of EXACT) {
      const arc = parameterize(cusp, { method });
      expectClose(arc.length, CUSP_LENGTH, 1e-9, `${method} length`);
      for (let k = 0; k <= 40; k++) {
        const s = (k / 40) * CUSP_LENGTH;
        const p = arc.at(s);
        const q = cuspPointAt(s);
        expect(Math.hypot(p.x - q.x, p.y - q.y)).toBeLessThanOrEqual(1e-9 * CUSP_LENGTH);
      }
      const tip = arc.at(arc.distanceAt(0, 0.5));
      expectClose(tip.distance, CUSP_LENGTH / 2, 1e-9);
      expect([tip.x, tip.y, tip.tx, tip.ty]).toEqual([0, 0, 0, 0]);
      // Arriving along −x (x = t² falls while t < 0), leaving along +x: the outgoing limit is 0.
      expectClose(tip.angle, 0, 1e-12);
      expectClose(arc.at(CUSP_LENGTH / 2 - 1e-6).angle, Math.PI, 1e-2);
      expectClose(arc.at(CUSP_LENGTH / 2 + 1e-6).angle, 0, 1e-2);
      expectClose(arc.atParameter(0.5).angle, 0, 1e-12);
    }
  });
});

describe('parameterize: accuracy against independent high-precision references', () => {
  const circle = bezierCircle(200);
  const walk = catmullRomSpline(randomWalk(40, 11));
  const cases: [string, Spline][] = [
    ['a circle of four Bézier arcs', circle],
    ['a 40-point Catmull-Rom random walk', walk],
  ];

  // (The cusp's points are checked against its closed form above: the composite-Gauss reference point
  // loses accuracy on a panel that straddles the kink of |P′|; its length reference has a node there.)
  it.each([...cases, ['the semicubical cusp', cusp] as [string, Spline]])(
    'the length of %s is within 1e-9 of the reference (simpson and gauss)',
    (_, spline) => {
      const ref = referenceLengths(spline, 256).length;
      for (const method of EXACT) {
        const arc = parameterize(spline, { method });
        expect(Math.abs(arc.length - ref)).toBeLessThanOrEqual(1e-9 * ref);
      }
    },
  );

  it('the circle-like curve is within the known 0.03% of the true circle, the reference agreeing', () => {
    const arc = parameterize(circle);
    // The k = 0.5523 arcs overshoot the radius by at most 0.027%, so the length lies just above 2πr.
    expect(arc.length).toBeGreaterThan(2 * Math.PI * 200);
    expect(arc.length).toBeLessThan(2 * Math.PI * 200 * 1.0003);
    expectClose(
      arc.length,
      compositeGauss((t) => Math.hypot(...circleSpeed(t)), 0, 4, 1024),
      1e-12,
    );
  });

  it.each(cases)('at(s) on %s lands within 1e-6·length of the reference point', (_, spline) => {
    const { length, joints } = referenceLengths(spline, 256);
    const arc = parameterize(spline);
    const out = newArcPoint();
    for (let k = 0; k <= 24; k++) {
      const s = ((k + 0.37 * (k % 3)) / 25) * length;
      const p = arc.at(s, out);
      const q = referencePointAt(spline, joints, s);
      expect(Math.hypot(p.x - q.x, p.y - q.y)).toBeLessThanOrEqual(1e-6 * length);
    }
  });

  it('chords fall short of the true length (an inscribed polyline) and converge as chords are added', () => {
    const ref = referenceLengths(walk, 256).length;
    let previousError = Infinity;
    for (const chords of [2, 8, 32, 128]) {
      const error = ref - parameterize(walk, { method: 'chords', chords }).length;
      expect(error).toBeGreaterThan(0);
      expect(error).toBeLessThan(previousError);
      previousError = error;
    }
  });

  /** dP/dt of bezierCircle(200) with t ∈ [0, 4] running over its four arcs. */
  function circleSpeed(t: number): [number, number] {
    const segment = Math.min(3, Math.floor(t));
    const d = circle.derivative(segment, t - segment);
    return [d.x, d.y];
  }
});

describe('parameterize: every spline kind from createSpline', () => {
  const points = randomWalk(25, 5);
  const variants: [string, Parameters<typeof createSpline>[1]][] = [
    ['cardinal τ = 0.5 reflect', { kind: 'cardinal' }],
    ['cardinal τ = 1.5 duplicate', { kind: 'cardinal', tension: 1.5, ends: 'duplicate' }],
    ['cardinal τ = 0 closed', { kind: 'cardinal', tension: 0, closed: true }],
    ['blended-parabola none', { kind: 'blended-parabola', ends: 'none' }],
    ['b-spline reflect', { kind: 'b-spline' }],
    ['b-spline closed', { kind: 'b-spline', closed: true }],
    ['bezier open (with a partial last segment)', { kind: 'bezier' }],
    ['bezier closed', { kind: 'bezier', closed: true }],
  ];

  it.each(variants)('%s: length within 1e-9 of the reference, at(s) within 1e-6·length', (_, options) => {
    const spline = createSpline(points, options);
    expect(spline.segmentCount).toBeGreaterThan(0);
    const { length, joints } = referenceLengths(spline, 128);
    for (const method of EXACT) {
      expect(Math.abs(parameterize(spline, { method }).length - length)).toBeLessThanOrEqual(1e-9 * length);
    }
    const arc = parameterize(spline);
    for (let k = 1; k < 8; k++) {
      const s = (k / 8) * length;
      const p = arc.at(s);
      const q = referencePointAt(spline, joints, s, 16);
      expect(Math.hypot(p.x - q.x, p.y - q.y)).toBeLessThanOrEqual(1e-6 * length);
    }
  });
});
