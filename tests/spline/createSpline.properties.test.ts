import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSpline, sampleSpline, type Ends, type Point, type Spline, type Tcb } from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';
import { splineOptions } from '../helpers/splineArbitraries';
import { ENDS } from '../../src/spline/types';

// Seeded, so a failure reproduces; fast-check prints the shrunk counterexample.
const RUNS = { seed: 0x5eed2026, numRuns: 300 } as const;

const coord = fc.double({ min: -1000, max: 1000, noNaN: true });
const point = fc.record({ x: coord, y: coord });
const points = (minLength: number, maxLength = 12) => fc.array(point, { minLength, maxLength });
const tension = fc.oneof(fc.constantFrom(0, 0.5, 1, 2), fc.double({ min: -1, max: 2, noNaN: true }));
const endsArb = fc.constantFrom<Ends>(...ENDS);
const options = splineOptions(tension);

/** The largest coordinate magnitude, at least 1: errors are judged relative to it. */
const scaleOf = (ps: readonly Point[]): number => ps.reduce((m, p) => Math.max(m, Math.abs(p.x), Math.abs(p.y)), 1);

/** Points compared after dividing by the scale of the input, so the tolerance is relative to the drawing. */
function near(actual: Point, expected: Point, scale: number, what: string, tol = 1e-12 * 16): void {
  expectPointClose(
    { x: actual.x / scale, y: actual.y / scale },
    { x: expected.x / scale, y: expected.y / scale },
    tol,
    what,
  );
}

/** The window points of segment i, rebuilt here from createSpline's documented rules (not from its code). */
function windowOf(ps: readonly Point[], ends: Ends, closed: boolean, i: number): Point[] {
  const n = ps.length;
  if (closed && n >= 3) return [-1, 0, 1, 2].map((k) => ps[(((i + k) % n) + n) % n]!);
  let e: Point[];
  const first = ps[0]!,
    second = ps[1]!,
    last = ps[n - 1]!,
    before = ps[n - 2]!;
  if (ends === 'none') e = [...ps];
  else if (ends === 'duplicate') e = [first, ...ps, last];
  else
    e = [
      { x: 2 * first.x - second.x, y: 2 * first.y - second.y },
      ...ps,
      { x: 2 * last.x - before.x, y: 2 * last.y - before.y },
    ];
  return e.slice(i, i + 4);
}

/** Second derivative from the power-basis coefficients: P″(u) = 6a·u + 2b. */
function second(s: Spline, i: number, u: number): Point {
  const c = s.coefficients;
  return { x: 6 * c[8 * i]! * u + 2 * c[8 * i + 1]!, y: 6 * c[8 * i + 4]! * u + 2 * c[8 * i + 5]! };
}

/** Pairs (i, i+1) of consecutive segments, including (last, 0) when the curve is closed. */
function joints(s: Spline, closed: boolean): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < s.segmentCount; i++) out.push([i, i + 1]);
  if (closed && s.segmentCount > 1) out.push([s.segmentCount - 1, 0]);
  return out;
}

describe('interpolating kinds (cardinal, blended-parabola)', () => {
  const interp = fc.record({
    kind: fc.constantFrom<'cardinal' | 'blended-parabola'>('cardinal', 'blended-parabola'),
    tension,
    closed: fc.boolean(),
    ends: endsArb,
  });

  it('pass through their control points', () => {
    fc.assert(
      fc.property(points(2), interp, (ps, o) => {
        const s = createSpline(ps, o);
        const n = ps.length;
        const closed = o.closed && n >= 3;
        const offset = !closed && o.ends === 'none' ? 1 : 0;
        for (let i = 0; i < s.segmentCount; i++) {
          near(s.point(i, 0), ps[i + offset]!, scaleOf(ps), `segment ${i} start`);
          near(s.point(i, 1), ps[(i + offset + 1) % n]!, scaleOf(ps), `segment ${i} end`);
        }
      }),
      RUNS,
    );
  });

  it('are C¹ at every joint (and at the closing joint)', () => {
    fc.assert(
      fc.property(points(2), interp, (ps, o) => {
        const s = createSpline(ps, o);
        const scale = scaleOf(ps) * 8; // tangents are up to 2τ times the coordinate range
        for (const [i, j] of joints(s, o.closed && ps.length >= 3)) {
          near(s.point(i, 1), s.point(j, 0), scale, `C0 at ${i}|${j}`);
          near(s.derivative(i, 1), s.derivative(j, 0), scale, `C1 at ${i}|${j}`);
        }
      }),
      RUNS,
    );
  });

  it('blended-parabola equals cardinal with τ = 0.5 to 1e-12', () => {
    const unit = fc.record({
      x: fc.double({ min: -1, max: 1, noNaN: true }),
      y: fc.double({ min: -1, max: 1, noNaN: true }),
    });
    fc.assert(
      fc.property(fc.array(unit, { minLength: 2, maxLength: 12 }), fc.boolean(), endsArb, (ps, closed, ends) => {
        const b = createSpline(ps, { kind: 'blended-parabola', closed, ends });
        const c = createSpline(ps, { kind: 'cardinal', tension: 0.5, closed, ends });
        expect(b.segmentCount).toBe(c.segmentCount);
        for (let k = 0; k < b.coefficients.length; k++) {
          expectClose(b.coefficients[k]!, c.coefficients[k]!, 1e-12, `coefficient ${k}`);
        }
        for (let i = 0; i < b.segmentCount; i++) {
          for (const u of [0, 0.25, 0.5, 0.75, 1]) {
            expectPointClose(b.point(i, u), c.point(i, u), 1e-12, `point ${i} at ${u}`);
            expectPointClose(b.derivative(i, u), c.derivative(i, u), 1e-12, `derivative ${i} at ${u}`);
          }
        }
      }),
      RUNS,
    );
  });
});

describe('b-spline', () => {
  const bOpts = fc.record({ closed: fc.boolean(), ends: endsArb });

  it('is C² at every joint', () => {
    fc.assert(
      fc.property(points(2), bOpts, (ps, o) => {
        const s = createSpline(ps, { kind: 'b-spline', ...o });
        const scale = scaleOf(ps) * 8;
        for (const [i, j] of joints(s, o.closed && ps.length >= 3)) {
          near(s.point(i, 1), s.point(j, 0), scale, `C0 at ${i}|${j}`);
          near(s.derivative(i, 1), s.derivative(j, 0), scale, `C1 at ${i}|${j}`);
          near(second(s, i, 1), second(s, j, 0), scale, `C2 at ${i}|${j}`);
        }
      }),
      RUNS,
    );
  });

  it('stays in the convex hull of its window', () => {
    fc.assert(
      fc.property(points(2), bOpts, fc.double({ min: 0, max: 1, noNaN: true }), (ps, o, u) => {
        const s = createSpline(ps, { kind: 'b-spline', ...o });
        const slack = 1e-12 * 16 * scaleOf(ps) * 3;
        for (let i = 0; i < s.segmentCount; i++) {
          const w = windowOf(ps, o.ends, o.closed, i);
          const p = s.point(i, u);
          // p is in the hull iff no direction separates it: test the normals and directions of every
          // pair of window points (these include every hull edge normal, also for a collinear window).
          for (const a of w) {
            for (const b of w) {
              const dx = b.x - a.x,
                dy = b.y - a.y;
              const len = Math.hypot(dx, dy);
              if (len === 0) continue;
              for (const [nx, ny] of [
                [-dy / len, dx / len],
                [dy / len, -dx / len],
                [dx / len, dy / len],
                [-dx / len, -dy / len],
              ] as const) {
                const reach = Math.max(...w.map((q) => nx * q.x + ny * q.y));
                expect(nx * p.x + ny * p.y, `segment ${i} at u=${u}`).toBeLessThanOrEqual(reach + slack);
              }
            }
          }
          // A window of coincident points: the curve is that point.
          if (w.every((q) => q.x === w[0]!.x && q.y === w[0]!.y)) near(p, w[0]!, scaleOf(ps), 'coincident');
        }
      }),
      RUNS,
    );
  });
});

describe('bezier', () => {
  it('segments start and end on their anchors with derivative 3(P₁ − P₀) and 3(P₃ − P₂)', () => {
    fc.assert(
      fc.property(points(2, 14), fc.boolean(), (ps, closedAsked) => {
        const closed = closedAsked && ps.length >= 3;
        const s = createSpline(ps, { kind: 'bezier', closed });
        const q = closed ? [...ps, ps[0]!] : ps; // the point sequence the segments run over
        const scale = scaleOf(ps) * 8;
        expect(s.segmentCount).toBe(Math.ceil((q.length - 1) / 3));
        for (let k = 0; k < s.segmentCount; k++) {
          const piece = q.slice(3 * k, 3 * k + 4);
          const [p0, p1] = piece as [Point, Point];
          const pl = piece[piece.length - 1]!,
            pb = piece[piece.length - 2]!;
          const degree = piece.length - 1;
          near(s.point(k, 0), p0, scale, `segment ${k} start`);
          near(s.point(k, 1), pl, scale, `segment ${k} end`);
          near(
            s.derivative(k, 0),
            { x: degree * (p1.x - p0.x), y: degree * (p1.y - p0.y) },
            scale,
            `segment ${k} P′(0)`,
          );
          near(
            s.derivative(k, 1),
            { x: degree * (pl.x - pb.x), y: degree * (pl.y - pb.y) },
            scale,
            `segment ${k} P′(1)`,
          );
        }
      }),
      RUNS,
    );
  });
});

describe('every kind', () => {
  it('translating the points translates the curve', () => {
    fc.assert(
      fc.property(points(0), options, coord, coord, (ps, o, tx, ty) => {
        const s = createSpline(ps, o);
        const t = createSpline(
          ps.map((p) => ({ x: p.x + tx, y: p.y + ty })),
          o,
        );
        expect(t.segmentCount).toBe(s.segmentCount);
        const scale = (scaleOf(ps) + Math.abs(tx) + Math.abs(ty)) * 8;
        for (let i = 0; i < s.segmentCount; i++) {
          for (const u of [0, 0.3, 0.5, 1]) {
            const p = s.point(i, u);
            near(t.point(i, u), { x: p.x + tx, y: p.y + ty }, scale, `point ${i} at ${u}`);
            near(t.derivative(i, u), s.derivative(i, u), scale, `derivative ${i} at ${u}`);
          }
        }
      }),
      RUNS,
    );
  });

  it('reversing the points reverses the curve (symmetric ends)', () => {
    fc.assert(
      fc.property(points(2), options, (ps0, o) => {
        // Bézier reverses only when every segment is a full cubic, i.e. n − 1 is a multiple of 3.
        const ps = o.kind === 'bezier' ? ps0.slice(0, ps0.length - ((ps0.length - 1) % 3)) : ps0;
        const opts = o.kind === 'bezier' ? { ...o, closed: false } : o;
        const s = createSpline(ps, opts);
        // Kochanek–Bartels run backwards swaps the leaving and arriving tangents: bias changes sign and
        // each point keeps its own override.
        const flip = (t: Tcb | undefined): Tcb | undefined =>
          t === undefined ? undefined : { ...t, ...(t.bias === undefined ? {} : { bias: -t.bias }) };
        const own = Array.from({ length: ps.length }, (_, k) => opts.tcb?.[k]);
        const reversedOpts =
          opts.kind === 'kochanek-bartels' ? { ...opts, kb: flip(opts.kb), tcb: own.reverse().map(flip) } : opts;
        const r = createSpline([...ps].reverse(), reversedOpts);
        const count = s.segmentCount;
        expect(r.segmentCount).toBe(count);
        const closed = opts.closed === true && ps.length >= 3;
        const scale = scaleOf(ps) * 8;
        for (let k = 0; k < count; k++) {
          // Closed windowed: reversed segment k runs along original segment n − 2 − k (mod n).
          const i = closed ? (((count - 2 - k) % count) + count) % count : count - 1 - k;
          for (const u of [0, 0.2, 0.5, 1]) {
            near(r.point(k, u), s.point(i, 1 - u), scale, `segment ${k} at ${u}`);
            const d = s.derivative(i, 1 - u);
            near(r.derivative(k, u), { x: -d.x, y: -d.y }, scale, `derivative ${k} at ${u}`);
          }
        }
      }),
      RUNS,
    );
  });

  it('is never NaN or infinite, even for large coordinates', () => {
    const big = fc.double({ min: -1e9, max: 1e9, noNaN: true });
    fc.assert(
      fc.property(fc.array(fc.record({ x: big, y: big }), { maxLength: 12 }), options, (ps, o) => {
        const s = createSpline(ps, o);
        expect(Array.from(s.coefficients).every(Number.isFinite)).toBe(true);
        expect(Array.from(sampleSpline(s, 7)).every(Number.isFinite)).toBe(true);
        for (let i = 0; i < s.segmentCount; i++) {
          const d = s.derivative(i, 0.5);
          expect(Number.isFinite(d.x) && Number.isFinite(d.y)).toBe(true);
        }
      }),
      RUNS,
    );
  });

  it('derivative() matches a central finite difference', () => {
    fc.assert(
      fc.property(points(2), options, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (ps, o, u) => {
        const s = createSpline(ps, o);
        const h = 1e-5;
        // Truncation error of the central difference of a cubic is |a|·h² ≤ ~1e4·1e-10; rounding ~1e-8.
        for (let i = 0; i < s.segmentCount; i++) {
          const a = s.point(i, u + h);
          const b = s.point(i, u - h);
          const fd = { x: (a.x - b.x) / (2 * h), y: (a.y - b.y) / (2 * h) };
          near(s.derivative(i, u), fd, scaleOf(ps) * 8, `segment ${i} at ${u}`, 1e-8);
        }
      }),
      RUNS,
    );
  });
});
