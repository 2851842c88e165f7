import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createSpline, newArcPoint, parameterize } from '../../src/spline';
import {
  GAUSS_MEASURE,
  dyadicPiece,
  entryIntegral,
  inversionIntegralCount,
  newtonStart,
  nodeSpeeds,
} from '../../src/spline/gaussMeasure';
import type { MeasuredTable } from '../../src/spline/measure';
import { subintervalIntegral, subintervalNodes } from '../../src/spline/subintervalRule';
import { handSpline, randomWalk, seededRandom } from '../helpers/cubicSpline';
import { arcReference, complexArb, segmentWithZeros, zerosOf } from '../helpers/complexSegment';
import { compositeGauss } from '../helpers/reference';

/** Entries per segment, and the per-segment layout of segmentData: 4 zeros of P′, then the entry nodes' speeds. */
const PER = 4;
const DATA = 4 + PER + 1;
/** Rules per entry: the whole entry, its two halves, its four quarters. */
const RULES = 7;

/** |P′(u)| of one segment's coefficients [ax, bx, cx, dx, ay, by, cy, dy]. */
function speedAt(c: readonly number[], u: number): number {
  const dx = (3 * c[0]! * u + 2 * c[1]!) * u + c[2]!;
  const dy = (3 * c[4]! * u + 2 * c[5]!) * u + c[6]!;
  return Math.hypot(dx, dy);
}

/** Arc length from a to b, by composite Gauss (independent of the module under test). */
function distance(c: readonly number[], a: number, b: number): number {
  return compositeGauss((u) => speedAt(c, u), a, b, 4);
}

/** The u ∈ [a, b] at arc distance r from a, by bisection on `distance`. */
function inverse(c: readonly number[], a: number, b: number, r: number): number {
  let lo = a;
  let hi = b;
  for (let i = 0; i < 56; i++) {
    const mid = 0.5 * (lo + hi);
    if (distance(c, a, mid) < r) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/** The gauss table of a one-segment spline. */
function tableOf(c: readonly number[]): MeasuredTable {
  return parameterize(handSpline(c)) as unknown as MeasuredTable;
}

/** The segment u ↦ P(ε·u): the first ε of P's parameter range, stretched over [0, 1]. */
function shrunk(c: readonly number[], eps: number): number[] {
  return [
    c[0]! * eps ** 3,
    c[1]! * eps ** 2,
    c[2]! * eps,
    c[3]!,
    c[4]! * eps ** 3,
    c[5]! * eps ** 2,
    c[6]! * eps,
    c[7]!,
  ];
}

/**
 * The largest error of newtonStart in units of the entry's width, over every entry, a start at the entry's
 * beginning and one 30% into it, and targets 20%, 50% and 80% of the way to the entry's end.
 */
function worstStartError(c: readonly number[]): number {
  const table = tableOf(c);
  let worst = 0;
  for (let entry = 0; entry < PER; entry++) {
    const u0 = entry / PER;
    const u1 = (entry + 1) / PER;
    for (const into of [0, 0.3]) {
      const ua = u0 + into / PER;
      const ra = distance(c, u0, ua);
      for (const t of [0.2, 0.5, 0.8]) {
        const r = ra + t * (table.lengths[entry]! - ra);
        const error = Math.abs(newtonStart(table, entry, r, ua, ra) - inverse(c, u0, u1, r)) * PER;
        worst = Math.max(worst, error);
      }
    }
  }
  return worst;
}

describe('nodeSpeeds', () => {
  it('stores |P′| at each entry node u = k / per after the four zeros', () => {
    const c = [3, -5, 7, 1, -2, 4, 6, 0, 1, 2, -30, 5, 0.5, -8, 2, 9];
    const table: MeasuredTable = {
      coefficients: Float64Array.from(c),
      tolerance: 1e-10,
      per: PER,
      lengths: new Float64Array(2 * PER),
      segmentData: new Float64Array(2 * DATA).fill(-1),
      entryRules: new Uint8Array(2 * PER * RULES),
    };
    nodeSpeeds(table, 1);
    const second = c.slice(8);
    expect([...table.segmentData.subarray(0, DATA + 4)]).toEqual(new Array(DATA + 4).fill(-1));
    for (let k = 0; k <= PER; k++) {
      expect(table.segmentData[DATA + 4 + k]).toBeCloseTo(speedAt(second, k / PER), 12);
    }
  });
});

describe('dyadicPiece', () => {
  /** The piece index of [x, y] by its definition: the smallest dyadic piece (down to quarters) holding it. */
  function reference(x: number, y: number): number {
    for (const parts of [4, 2]) {
      for (let i = 0; i < parts; i++) {
        if (i / parts <= Math.max(0, x) && Math.min(1, y) <= (i + 1) / parts) return parts - 1 + i;
      }
    }
    return 0;
  }

  it('gives worked pieces: the whole, halves, quarters, and the later piece when x = y is a boundary', () => {
    expect(dyadicPiece(0, 1)).toBe(0);
    expect(dyadicPiece(0.4, 0.6)).toBe(0);
    expect(dyadicPiece(0.2, 0.3)).toBe(1);
    expect(dyadicPiece(0.1, 0.5)).toBe(1);
    expect(dyadicPiece(0.5, 0.9)).toBe(2);
    expect(dyadicPiece(0.5, 1)).toBe(2);
    expect(dyadicPiece(0, 0.25)).toBe(3);
    expect(dyadicPiece(0.25, 0.5)).toBe(4);
    expect(dyadicPiece(0.5, 0.75)).toBe(5);
    expect(dyadicPiece(0.8, 1)).toBe(6);
    expect(dyadicPiece(0.25, 0.25)).toBe(4);
    expect(dyadicPiece(0.5, 0.5)).toBe(5);
    expect(dyadicPiece(1, 1)).toBe(6);
    // Rounding may put an end just outside [0, 1]: the end piece still holds it.
    expect(dyadicPiece(-1e-17, 0.1)).toBe(3);
    expect(dyadicPiece(0.9, 1 + 1e-16)).toBe(6);
    expect(dyadicPiece(-1e-17, 1 + 1e-16)).toBe(0);
  });

  it('is the smallest dyadic piece that holds [x, y]', () => {
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(unit, unit, (p, q) => {
        const x = Math.min(p, q);
        const y = Math.max(p, q);
        const piece = dyadicPiece(x, y);
        const parts = piece === 0 ? 1 : piece <= 2 ? 2 : 4;
        const i = piece - (parts - 1);
        expect(i / parts).toBeLessThanOrEqual(x);
        expect(y).toBeLessThanOrEqual((i + 1) / parts);
        if (x < y || x % 0.25 !== 0) expect(piece).toBe(reference(x, y));
      }),
      { numRuns: 2000, seed: 20261223 },
    );
  });
});

describe('the rule of an entry piece', () => {
  it("stores, at the piece's slot, the node count subintervalNodes gives that piece", () => {
    const c = [40, -90, 120, 0, -60, 30, 80, 0];
    const table = tableOf(c);
    const cases: [number, number, number, number][] = [
      // [entry, a, b, piece]
      [0, 0, 0.25, 0],
      [1, 0.25, 0.37, 1],
      [1, 0.39, 0.49, 2],
      [2, 0.5, 0.55, 3],
      [2, 0.57, 0.62, 4],
      [3, 0.88, 0.93, 5],
      [3, 0.94, 1, 6],
    ];
    for (const [entry, a, b, piece] of cases) {
      const slot = RULES * entry + piece;
      expect(table.entryRules[slot]).toBe(0);
      expect(entryIntegral(table, entry, a, b)).toBeCloseTo(distance(c, a, b), 9);
      // From b back to a: the same piece, the integral negated.
      expect(entryIntegral(table, entry, b, a)).toBeCloseTo(-distance(c, a, b), 9);
      const parts = piece === 0 ? 1 : piece <= 2 ? 2 : 4;
      const i = piece - (parts - 1);
      const from = (entry + i / parts) / PER;
      const to = (entry + (i + 1) / parts) / PER;
      const tolerance = table.tolerance * table.lengths[entry]!;
      const nodes = subintervalNodes(table.coefficients, 0, table.segmentData, 0, from, to, tolerance) || 255;
      expect(nodes).toBeGreaterThan(0);
      expect(table.entryRules[slot]).toBe(nodes);
      // The integral is that rule's Gauss sum over [a, b] itself.
      const k = table.coefficients;
      const gauss = subintervalIntegral(3 * k[0]!, 2 * k[1]!, k[2]!, 3 * k[4]!, 2 * k[5]!, k[6]!, a, b, nodes);
      expect(entryIntegral(table, entry, a, b)).toBe(gauss);
    }
  });
});

describe('newtonStart', () => {
  const curvy = [40, -90, 120, 0, -60, 30, 80, 0];

  it('starts at the near end when the target is within 5% of the span from it', () => {
    const table = tableOf(curvy);
    const sub = table.lengths[1]!;
    // From the entry's start: t = r / sub, exactly 0.05 and 0.95 at the thresholds.
    expect((0.05 * sub) / sub).toBe(0.05);
    expect((0.95 * sub) / sub).toBe(0.95);
    expect(newtonStart(table, 1, 0, 0.25, 0)).toBe(0.25);
    expect(newtonStart(table, 1, 0.05 * sub, 0.25, 0)).toBe(0.25);
    expect(newtonStart(table, 1, 0.051 * sub, 0.25, 0)).toBeGreaterThan(0.25);
    expect(newtonStart(table, 1, 0.949 * sub, 0.25, 0)).toBeLessThan(0.5);
    expect(newtonStart(table, 1, 0.95 * sub, 0.25, 0)).toBe(0.5);
    expect(newtonStart(table, 1, sub, 0.25, 0)).toBe(0.5);
    // From inside the entry, the span is what is left of it.
    const ua = 0.3;
    const ra = distance(curvy, 0.25, ua);
    const span = sub - ra;
    expect(newtonStart(table, 1, ra + 0.049 * span, ua, ra)).toBe(ua);
    expect(newtonStart(table, 1, ra + 0.051 * span, ua, ra)).toBeGreaterThan(ua);
    expect(newtonStart(table, 1, ra + 0.951 * span, ua, ra)).toBe(0.5);
    // Nothing left of the entry (the start is its end): the start itself.
    expect(newtonStart(table, 1, sub, 0.5, sub)).toBe(0.5);
  });

  it('is exact where the speed is constant, from an entry node and from inside an entry', () => {
    // P(u) = (300u, −400u): speed 500, so u(r) is linear and every interpolant of it is exact.
    const line = [0, 0, 300, 10, 0, 0, -400, 20];
    const table = tableOf(line);
    for (const [entry, ua] of [
      [0, 0],
      [2, 0.5],
      [2, 0.6],
      [3, 0.8],
    ] as const) {
      const ra = 500 * (ua - entry / PER);
      for (const t of [0.1, 0.37, 0.5, 0.8]) {
        const r = ra + t * (table.lengths[entry]! - ra);
        expect(newtonStart(table, entry, r, ua, ra)).toBeCloseTo(entry / PER + r / 500, 14);
      }
    }
  });

  it('takes the chord where a slope exceeds 3 in units of the chord (a near-cusp at the start)', () => {
    // P′(u) = (2(u − ¼), 3(u − ¼)²·k): the speed is ~0 at u = ¼, the start of entry 1.
    const c = [0, 1, -0.5, 0, 1, -0.75, 0.1875, 0];
    const table = tableOf(c);
    const sub = table.lengths[1]!;
    for (const t of [0.2, 0.5, 0.8]) {
      expect(newtonStart(table, 1, t * sub, 0.25, 0)).toBeCloseTo(0.25 + t / PER, 15);
    }
  });

  it('takes the cubic Hermite interpolant with the same end slopes where the quintic leaves (0, 1)', () => {
    // Found by a search over integer cubics: at t = 0.3 of entry 1 the quintic is 1.30 in the first, −0.054
    // in the second, so outside the entry; both slopes are ≤ 3.
    for (const c of [
      [96, 84, -73, 33, 6, 62, -27, -1],
      [-76, -52, 94, 60, 83, 7, -64, -87],
    ]) {
      const table = tableOf(c);
      const sub = table.lengths[1]!;
      const t = 0.3;
      const w = 1 / PER;
      const m0 = sub / (w * speedAt(c, 0.25));
      const m1 = sub / (w * speedAt(c, 0.5));
      expect(Math.max(m0, m1)).toBeLessThanOrEqual(3);
      const cubic = t * t * (3 - 2 * t) + t * (1 - t) * (m0 * (1 - t) - m1 * t);
      const guess = newtonStart(table, 1, t * sub, 0.25, 0);
      expect(guess).toBeCloseTo(0.25 + w * cubic, 12);
      expect(guess).toBeGreaterThan(0.25);
      expect(guess).toBeLessThan(0.5);
    }
  });

  it('lies in [ua, u1] for any cubic, cusps and loops included', () => {
    const coordinate = fc.double({ min: -500, max: 500, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(coordinate, { minLength: 8, maxLength: 8 }),
        fc.double({ min: 0.06, max: 0.94, noNaN: true }),
        fc.integer({ min: 0, max: 3 }),
        (c, t, entry) => {
          const table = tableOf(c);
          const sub = table.lengths[entry]!;
          const u0 = entry / PER;
          for (const into of [0, 0.5]) {
            const ua = u0 + into / PER;
            const ra = distance(c, u0, ua);
            const guess = newtonStart(table, entry, ra + t * (sub - ra), ua, ra);
            expect(guess).toBeGreaterThanOrEqual(ua);
            expect(guess).toBeLessThanOrEqual(u0 + 1 / PER);
          }
        },
      ),
      { numRuns: 300, seed: 1223 },
    );
  });

  it('converges at fifth order: quartering the entries divides its error by over 300 (quintic: 1,024)', () => {
    const random = seededRandom(5);
    for (let n = 0; n < 20; n++) {
      const c = Array.from({ length: 8 }, () => (random() - 0.5) * 400);
      const coarse = worstStartError(shrunk(c, 1 / 8));
      const fine = worstStartError(shrunk(c, 1 / 32));
      expect(fine).toBeLessThan(coarse / 300);
      expect(fine).toBeLessThan(1e-9);
    }
  });
});

describe('the inversion (invert, invertFrom)', () => {
  /** ∫ₐᵇ |P′| by the graded reference, towards the real parts of P′'s zeros. */
  function graded(c: Float64Array, a: number, b: number): number {
    const zeros = zerosOf(c);
    return arcReference(c, a, b, [zeros[0]!, zeros[2]!]);
  }

  const zero = (lo: number, hi: number) =>
    fc.record({
      re: fc.double({ min: lo, max: hi, noNaN: true }),
      im: fc.double({ min: -1e-3, max: 1e-3, noNaN: true }),
    });

  it('finds the u at distance r within 1e-10 of the segment length, cusps and near-cusps included', () => {
    fc.assert(
      fc.property(
        complexArb(-300, 300),
        zero(0, 1),
        zero(-0.5, 1.5),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 4, maxLength: 4 }),
        // Lengths of a pixel or less too, where a tolerance taken the wrong way round would be loose.
        fc.constantFrom(1, 1e-3),
        (A, z1, z2, fractions, scale) => {
          const c = segmentWithZeros({ re: scale * A.re, im: scale * A.im }, z1, z2);
          const table = parameterize(handSpline([...c])) as unknown as MeasuredTable;
          const total = graded(c, 0, 1);
          fc.pre(total > 1e-6);
          for (let entry = 0; entry < PER; entry++) {
            const u0 = entry / PER;
            const u1 = (entry + 1) / PER;
            const sub = table.lengths[entry]!;
            if (!(sub > 0)) continue;
            const r = fractions[entry]! * sub;
            const u = GAUSS_MEASURE.invert(table, 0, u0, u1, r, sub);
            expect(u).toBeGreaterThanOrEqual(u0);
            expect(u).toBeLessThanOrEqual(u1);
            expect(Math.abs(graded(c, u0, u) - r)).toBeLessThanOrEqual(1e-10 * total);
            // From a point part of the way there, whose distance is known: the same u.
            const ua = u0 + 0.5 * (u - u0);
            const ra = GAUSS_MEASURE.partial(table, 0, u0, ua, sub);
            const from = GAUSS_MEASURE.invertFrom(table, 0, u0, u1, r, sub, ua, ra);
            expect(Math.abs(graded(c, u0, from) - r)).toBeLessThanOrEqual(1e-10 * total);
          }
        },
      ),
      { numRuns: 200, seed: 231223 },
    );
  });
});

describe('the cost of an inversion', () => {
  /** Mean integrals per at(s) call over 20,000 seeded random distances on a cardinal spline through `points`. */
  function integralsPerCall(points: { x: number; y: number }[]): number {
    const arc = parameterize(createSpline(points, { kind: 'cardinal' }));
    const out = newArcPoint();
    const random = seededRandom(9);
    const before = inversionIntegralCount();
    for (let k = 0; k < 20_000; k++) arc.at(random() * arc.length, out);
    return (inversionIntegralCount() - before) / 20_000;
  }

  it('takes about one integral per at(s) call: 0.93 on a drawn walk, 1.10 on wild screen points', () => {
    // The benchmark's two paths (bench/arclength.bench.ts); the figures are what the inversion takes today.
    const random = seededRandom(20260213);
    const screen = Array.from({ length: 1000 }, () => ({ x: random() * 1920, y: random() * 1080 }));
    expect(integralsPerCall(randomWalk(1000, 7))).toBeLessThanOrEqual(0.94);
    expect(integralsPerCall(screen)).toBeLessThanOrEqual(1.11);
  });

  it('takes 1.62 integrals per inversion on segments with a cusp or a near-cusp', () => {
    // Where the speed nearly vanishes the Taylor step's bound fails more often and the second-order step
    // does the work: 100 seeded segments with a zero of P′ within 1e-3 of [0, 1], 9 targets per entry.
    const random = seededRandom(31);
    let inversions = 0;
    const before = inversionIntegralCount();
    for (let n = 0; n < 100; n++) {
      const A = { re: (random() - 0.5) * 600, im: (random() - 0.5) * 600 };
      const z1 = { re: random(), im: (random() - 0.5) * 2e-3 };
      const z2 = { re: random() * 2 - 0.5, im: (random() - 0.5) * 2e-3 };
      const table = tableOf([...segmentWithZeros(A, z1, z2)]);
      for (let entry = 0; entry < PER; entry++) {
        const sub = table.lengths[entry]!;
        for (let k = 1; k < 10; k++) {
          GAUSS_MEASURE.invert(table, 0, entry / PER, (entry + 1) / PER, (k / 10) * sub, sub);
          inversions++;
        }
      }
    }
    const perInversion = (inversionIntegralCount() - before) / inversions;
    expect(perInversion).toBeLessThanOrEqual(1.63);
    // Every target here is past 5% of its entry, so each inversion measures its first guess: at least one.
    expect(perInversion).toBeGreaterThanOrEqual(1);
  });

  it('takes no integral where the target is within 5% of a known end', () => {
    const table = tableOf([40, -90, 120, 0, -60, 30, 80, 0]);
    const sub = table.lengths[2]!;
    const before = inversionIntegralCount();
    GAUSS_MEASURE.invert(table, 0, 0.5, 0.75, 0.01 * sub, sub);
    GAUSS_MEASURE.invert(table, 0, 0.5, 0.75, 0.99 * sub, sub);
    expect(inversionIntegralCount() - before).toBe(0);
  });
});
