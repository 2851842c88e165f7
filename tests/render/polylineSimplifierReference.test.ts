import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { PathSink } from '../../src/render/strokeRaster';
import { createPolylineSimplifier, type PolylineSimplifier } from '../../src/render/polylineSimplifier';

/**
 * The simplifier with its state in closure variables: the same algorithm, written before the state moved
 * into a Float64Array (for V8's unboxed numbers). The typed array must change nothing that is drawn.
 */
function referenceSimplifier(): PolylineSimplifier {
  let target: PathSink | null = null;
  let tol = 0;
  let tol2 = 0;
  let ax = 0;
  let ay = 0;
  let lx = 0;
  let ly = 0;
  let pending = false;
  let cone = false;
  let rx = 0;
  let ry = 0;
  let cx = 0;
  let cy = 0;
  let farthest2 = 0;

  function run(samples: Float64Array, from: number, end: number): void {
    const sink = target;
    if (!(tol > 0)) {
      for (let k = from; k <= end; k += 2) sink?.lineTo(samples[k]!, samples[k + 1]!);
      return;
    }
    const t = tol;
    const t2 = tol2;
    let pax = ax,
      pay = ay,
      plx = lx,
      ply = ly,
      pend = pending,
      hasCone = cone,
      prx = rx,
      pry = ry,
      pcx = cx,
      pcy = cy,
      far2 = farthest2;
    for (let k = from; k <= end; k += 2) {
      const x = samples[k]!;
      const y = samples[k + 1]!;
      let dx = x - pax;
      let dy = y - pay;
      let d2 = dx * dx + dy * dy;
      if (d2 < far2 || (hasCone && d2 > t2 && (prx * dy - pry * dx < 0 || dx * pcy - dy * pcx < 0))) {
        sink?.lineTo(plx, ply);
        pax = plx;
        pay = ply;
        hasCone = false;
        far2 = 0;
        dx = x - pax;
        dy = y - pay;
        d2 = dx * dx + dy * dy;
      }
      if (d2 > t2) {
        const c = Math.sqrt(d2 - t2);
        const qlx = dx * c - dy * t;
        const qly = dx * t + dy * c;
        const qrx = dx * c + dy * t;
        const qry = dy * c - dx * t;
        if (!hasCone) {
          pcx = qlx;
          pcy = qly;
          prx = qrx;
          pry = qry;
          hasCone = true;
        } else {
          if (prx * qry - pry * qrx > 0) {
            prx = qrx;
            pry = qry;
          }
          if (qlx * pcy - qly * pcx > 0) {
            pcx = qlx;
            pcy = qly;
          }
        }
        far2 = d2;
      }
      plx = x;
      ply = y;
      pend = true;
    }
    ax = pax;
    ay = pay;
    lx = plx;
    ly = ply;
    pending = pend;
    cone = hasCone;
    rx = prx;
    ry = pry;
    cx = pcx;
    cy = pcy;
    farthest2 = far2;
  }

  const one = new Float64Array(2);
  return {
    begin(ctx, x, y, tolerance) {
      target = ctx;
      tol = tolerance;
      tol2 = tolerance * tolerance;
      ctx.moveTo(x, y);
      ax = x;
      ay = y;
      pending = false;
      cone = false;
      farthest2 = 0;
    },
    point(x, y) {
      one[0] = x;
      one[1] = y;
      run(one, 0, 0);
    },
    run,
    end() {
      if (pending) target?.lineTo(lx, ly);
      pending = false;
    },
  };
}

type Op =
  | { op: 'begin'; sink: number; x: number; y: number; tolerance: number }
  | { op: 'point'; x: number; y: number }
  | { op: 'run'; samples: number[]; from: number; end: number }
  | { op: 'end' };

/** Plays `ops` into `s`, recording every call each of two sinks receives. */
function play(s: PolylineSimplifier, ops: readonly Op[]): unknown[][] {
  const calls: unknown[][] = [];
  const sinks: PathSink[] = [0, 1].map((id) => ({
    moveTo: (x, y) => calls.push([id, 'M', x, y]),
    lineTo: (x, y) => calls.push([id, 'L', x, y]),
  }));
  for (const o of ops) {
    if (o.op === 'begin') s.begin(sinks[o.sink]!, o.x, o.y, o.tolerance);
    else if (o.op === 'point') s.point(o.x, o.y);
    else if (o.op === 'run') s.run(Float64Array.from(o.samples), o.from, o.end);
    else s.end();
  }
  return calls;
}

/** Same calls, argument for argument, with Object.is (NaN equals NaN, −0 differs from 0). */
function sameCalls(a: unknown[][], b: unknown[][]): boolean {
  return (
    a.length === b.length && a.every((c, i) => c.length === b[i]!.length && c.every((v, j) => Object.is(v, b[i]![j])))
  );
}

// Coordinates on a small grid (so that runs go straight, turn back and leave the cone often), any double,
// and the special values.
const coordinate = fc.oneof(
  { weight: 6, arbitrary: fc.integer({ min: -6, max: 6 }).map((k) => k / 2) },
  { weight: 2, arbitrary: fc.double({ min: -10, max: 10 }) },
  { weight: 1, arbitrary: fc.double() },
  { weight: 1, arbitrary: fc.constantFrom(NaN, Infinity, -Infinity, -0, 0, 1e-300, 1e300) },
);
const tolerance = fc.oneof(
  fc.constantFrom(0, -0, 0.1, 0.25, 0.5, 1, 3, NaN, Infinity, -1, 1e-300, 1e300),
  fc.double({ min: 0, max: 5 }),
);
const op: fc.Arbitrary<Op> = fc.oneof(
  {
    weight: 2,
    arbitrary: fc.record({
      op: fc.constant('begin' as const),
      sink: fc.integer({ min: 0, max: 1 }),
      x: coordinate,
      y: coordinate,
      tolerance,
    }),
  },
  { weight: 6, arbitrary: fc.record({ op: fc.constant('point' as const), x: coordinate, y: coordinate }) },
  {
    weight: 4,
    arbitrary: fc
      .tuple(fc.array(coordinate, { minLength: 1, maxLength: 24 }), fc.nat(), fc.nat())
      .map(([raw, a, b]) => {
        // An even number of coordinates; `from` and `end` even, in range, `from` at most one pair past `end`
        // (an empty run) and often equal to it (a run of one vertex).
        const samples = raw.length % 2 === 0 ? raw : [...raw, 0];
        const pairs = samples.length / 2;
        const from = a % pairs;
        const end = Math.max(from - 1, from + (b % (pairs - from + 1)) - 1, 0);
        return { op: 'run' as const, samples, from: 2 * from, end: 2 * Math.min(end, pairs - 1) };
      }),
  },
  { weight: 2, arbitrary: fc.constant({ op: 'end' as const }) },
);

describe('polyline simplifier, against its closure-variable form', () => {
  it('draws the same calls for any sequence of begin, point, run and end', () => {
    fc.assert(
      fc.property(fc.array(op, { maxLength: 40 }), (ops) => {
        expect(sameCalls(play(createPolylineSimplifier(), ops), play(referenceSimplifier(), ops))).toBe(true);
      }),
      { seed: 2026, numRuns: 5000 },
    );
  });

  it('the comparison can fail: the reference tells a changed tolerance from the one given', () => {
    const ops: Op[] = [
      { op: 'begin', sink: 0, x: 0, y: 0, tolerance: 0.25 },
      ...Array.from({ length: 8 }, (_, k): Op => ({ op: 'point', x: k + 1, y: (k % 2) * 0.4 })),
      { op: 'end' },
    ];
    const looser = ops.map((o) => (o.op === 'begin' ? { ...o, tolerance: 1 } : o));
    expect(sameCalls(play(createPolylineSimplifier(), ops), play(referenceSimplifier(), ops))).toBe(true);
    expect(sameCalls(play(createPolylineSimplifier(), looser), play(referenceSimplifier(), ops))).toBe(false);
  });
});
