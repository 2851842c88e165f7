import { describe, expect, it } from 'vitest';
import {
  COMPARED_METHODS,
  METHOD_TOLERANCE,
  THREE_DEFAULT_DIVISIONS,
  compareArcMethods,
  wholeCurveChords,
  type MethodRow,
} from '../../src/spline/compareArcMethods';
import { countGaussEvaluations, countSimpsonEvaluations } from '../../src/spline/countSpeedEvaluations';
import { createSpline } from '../../src/spline/createSpline';
import { parameterize } from '../../src/spline/parameterize';
import { SPLINE_KINDS, type Point, type Spline } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { handSpline, randomWalk } from '../helpers/cubicSpline';
import { compositeGauss, referenceLengths, speedOf } from '../helpers/reference';

/** The semicubical parabola (t², t³), t = 2u − 1: a cusp at u = ½. */
const cusp = handSpline([0, 4, -4, 1, 8, -12, 6, -1]);
const FAST = { timeBudgetMs: 0, maxRuns: 1 };

function row(rows: readonly MethodRow[], method: MethodRow['method']): MethodRow {
  const r = rows.find((x) => x.method === method);
  if (!r) throw new Error(`no ${method} row`);
  return r;
}

/** Sum of the control polygon lengths of every segment's Bézier form: the exact methods' tolerance scale. */
function polygonLength(spline: Spline): number {
  let sum = 0;
  for (let i = 0; i < spline.segmentCount; i++) {
    const p0 = spline.point(i, 0);
    const p3 = spline.point(i, 1);
    const d0 = spline.derivative(i, 0);
    const d1 = spline.derivative(i, 1);
    const p1 = { x: p0.x + d0.x / 3, y: p0.y + d0.y / 3 };
    const p2 = { x: p3.x - d1.x / 3, y: p3.y - d1.y / 3 };
    sum += Math.hypot(p1.x - p0.x, p1.y - p0.y) + Math.hypot(p2.x - p1.x, p2.y - p1.y);
    sum += Math.hypot(p3.x - p2.x, p3.y - p2.y);
  }
  return sum;
}

/**
 * A bound on arc − chord for the chord from (s0, u0) to (s1, u1): ℓ·Θ²/2, where ℓ is the arc's length and
 * Θ the total turning of the tangent along it (each point's deviation from the chord direction is at most
 * Θ, and 1 − cos θ ≤ θ²/2). Θ is summed from the tangent angle at 64 steps; ℓ from the reference.
 */
function chordBound(spline: Spline, pieces: readonly (readonly [number, number, number, number])[]): number {
  let bound = 0;
  for (const [s0, u0, s1, u1] of pieces) {
    let turning = 0;
    let ell = 0;
    let last: number | null = null;
    const steps = 64;
    for (let k = 0; k <= steps; k++) {
      const tau = s0 + u0 + ((s1 + u1 - s0 - u0) * k) / steps;
      const seg = Math.min(spline.segmentCount - 1, Math.floor(tau));
      const d = spline.derivative(seg, tau - seg);
      const angle = Math.atan2(d.y, d.x);
      if (last !== null) {
        let da = angle - last;
        da -= 2 * Math.PI * Math.round(da / (2 * Math.PI));
        turning += Math.abs(da);
      }
      last = angle;
    }
    for (let seg = s0; seg <= Math.min(s1, spline.segmentCount - 1); seg++) {
      const a = seg === s0 ? u0 : 0;
      const b = seg === s1 ? u1 : 1;
      if (b > a) ell += compositeGauss(speedOf(spline, seg), a, b, 4);
    }
    bound += (ell * turning * turning) / 2;
  }
  return bound;
}

describe('compareArcMethods', () => {
  it('gives every row a zero length on a spline without segments', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    const { reference, rows } = compareArcMethods(empty, { grain: 8, ...FAST });
    expect(reference).toBe(0);
    expect(rows.map((r) => r.method)).toEqual([...COMPARED_METHODS]);
    for (const r of rows) {
      expect(r.length).toBe(0);
      expect(r.relativeError).toBe(0);
    }
  });

  it('measures one straight segment exactly with every method', () => {
    const line = createSpline(
      [
        { x: 0, y: 0 },
        { x: 300, y: 400 },
      ],
      { kind: 'cardinal', tension: 0, ends: 'duplicate' },
    );
    const { reference, rows } = compareArcMethods(line, { grain: 8, ...FAST });
    expectClose(reference, 500, 1e-13, 'reference');
    for (const r of rows) expectClose(r.length, 500, 1e-12, r.method);
  });

  it('lengths agree with the reference within each method’s bound, on every kind', () => {
    const points = randomWalk(40, 1207);
    for (const kind of SPLINE_KINDS) {
      const spline = createSpline(points, { kind, tension: 0.5, ends: 'reflect' });
      const grain = 16;
      const { reference, rows } = compareArcMethods(spline, { grain, ...FAST });
      // The reference against an independent composite Gauss–Legendre (tests/helpers/reference.ts).
      expectClose(reference, referenceLengths(spline, 256).length, 1e-11, `${kind} reference`);
      const scale = polygonLength(spline);
      // Gauss: a proven bound, tolerance × the control polygon; Simpson: its estimate (a factor 10 slack).
      expect(Math.abs(row(rows, 'gauss').length - reference)).toBeLessThanOrEqual(METHOD_TOLERANCE * scale);
      expect(Math.abs(row(rows, 'simpson').length - reference)).toBeLessThanOrEqual(10 * METHOD_TOLERANCE * scale);
      // Chords are never longer than the arc, and short of it by at most Σ ℓ·Θ²/2.
      const drawn = row(rows, 'drawn-chords');
      expect(drawn.length).toBeLessThanOrEqual(reference * (1 + 1e-12));
      const drawnPieces: [number, number, number, number][] = [];
      for (let s = 0; s < spline.segmentCount; s++) {
        for (let k = 0; k < grain; k++) drawnPieces.push([s, k / grain, s, (k + 1) / grain]);
      }
      expect(reference - drawn.length).toBeLessThanOrEqual(chordBound(spline, drawnPieces) * (1 + 1e-9) + 1e-9);
      const three = row(rows, 'three-chords');
      expect(three.length).toBeLessThanOrEqual(reference * (1 + 1e-12));
      const threePieces: [number, number, number, number][] = [];
      const n = spline.segmentCount;
      for (let k = 0; k < THREE_DEFAULT_DIVISIONS; k++) {
        const t0 = (k / THREE_DEFAULT_DIVISIONS) * n;
        const t1 = ((k + 1) / THREE_DEFAULT_DIVISIONS) * n;
        const s0 = Math.min(n - 1, Math.floor(t0));
        const s1 = Math.min(n - 1, Math.floor(t1));
        threePieces.push([s0, t0 - s0, s1, t1 - s1]);
      }
      expect(reference - three.length).toBeLessThanOrEqual(chordBound(spline, threePieces) * (1 + 1e-9) + 1e-9);
      for (const r of rows) {
        expectClose(r.relativeError, Math.abs(r.length - reference) / reference, 1e-15, `${kind} ${r.method} error`);
        expect(r.ms).toBeGreaterThanOrEqual(0);
      }
    }
  });

  it('the drawn-chords row follows the grain and closes in on the reference as it grows', () => {
    const spline = createSpline(randomWalk(20, 77), { kind: 'cardinal', tension: 0.5 });
    const coarse = row(compareArcMethods(spline, { grain: 8, ...FAST }).rows, 'drawn-chords');
    const fine = row(compareArcMethods(spline, { grain: 64, ...FAST }).rows, 'drawn-chords');
    expect(coarse.length).not.toBe(fine.length);
    expect(fine.relativeError).toBeLessThan(coarse.relativeError);
    expect(coarse.length).toBe(parameterize(spline, { method: 'chords', chords: 8 }).length);
    expect(coarse.pointEvaluations).toBe(8 * spline.segmentCount);
    expect(fine.pointEvaluations).toBe(64 * spline.segmentCount);
    expect(coarse.speedEvaluations).toBe(0);
  });

  it('three.js’s 200 chords run over the whole curve, crossing joints, and do not depend on the grain', () => {
    const spline = createSpline(randomWalk(7, 5), { kind: 'cardinal', tension: 0.5 });
    // By hand: t = k / 200 over 6 segments.
    let sum = 0;
    let last: Point = spline.point(0, 0);
    for (let k = 1; k <= 200; k++) {
      const tau = (6 * k) / 200;
      const s = Math.min(5, Math.floor(tau));
      const p = spline.point(s, tau - s);
      sum += Math.hypot(p.x - last.x, p.y - last.y);
      last = p;
    }
    expectClose(wholeCurveChords(spline, 200), sum, 1e-14, 'chords');
    const a = row(compareArcMethods(spline, { grain: 4, ...FAST }).rows, 'three-chords');
    const b = row(compareArcMethods(spline, { grain: 100, ...FAST }).rows, 'three-chords');
    expect(a.length).toBe(b.length);
    expect(a.pointEvaluations).toBe(201);
  });

  it('refuses a grain parameterize refuses', () => {
    const spline = createSpline(randomWalk(5, 1), { kind: 'cardinal' });
    expect(() => compareArcMethods(spline, { grain: 0, ...FAST })).toThrow(RangeError);
  });
});

describe('speed evaluation counts', () => {
  it('follow the methods exactly: the counted lengths equal parameterize’s', () => {
    const splines: Spline[] = [cusp];
    for (const kind of SPLINE_KINDS) splines.push(createSpline(randomWalk(60, 31), { kind, tension: 0.5 }));
    // Uniformly random points: loops and near-cusps, where the Gauss rule bisects.
    const wild: Point[] = [];
    let seed = 9;
    for (let k = 0; k < 60; k++) {
      seed = (seed * 16807) % 2147483647;
      const x = (seed % 1000) + 0.5;
      seed = (seed * 16807) % 2147483647;
      wild.push({ x, y: (seed % 800) + 0.25 });
    }
    splines.push(createSpline(wild, { kind: 'cardinal', tension: 0.5 }));
    for (const spline of splines) {
      for (const tolerance of [1e-6, 1e-10, 1e-14]) {
        const g = countGaussEvaluations(spline, tolerance);
        expectClose(g.length, parameterize(spline, { method: 'gauss', tolerance }).length, 1e-14, 'gauss');
        const s = countSimpsonEvaluations(spline, tolerance);
        expectClose(s.length, parameterize(spline, { method: 'simpson', tolerance }).length, 1e-14, 'simpson');
        expect(g.evaluations).toBeGreaterThan(0);
        expect(s.evaluations).toBeGreaterThan(0);
      }
    }
  });

  it('grow as the tolerance tightens, and Gauss spends fewer than Simpson at 1e-10', () => {
    const spline = createSpline(randomWalk(80, 4), { kind: 'cardinal', tension: 0.5 });
    const loose = countGaussEvaluations(spline, 1e-4).evaluations;
    const tight = countGaussEvaluations(spline, 1e-12).evaluations;
    expect(tight).toBeGreaterThan(loose);
    expect(countSimpsonEvaluations(spline, 1e-12).evaluations).toBeGreaterThan(
      countSimpsonEvaluations(spline, 1e-4).evaluations,
    );
    expect(countGaussEvaluations(spline, 1e-10).evaluations).toBeLessThan(
      countSimpsonEvaluations(spline, 1e-10).evaluations,
    );
  });

  it('a straight segment needs few Gauss nodes: the bound accepts a low order at once', () => {
    const line = handSpline([0, 0, 300, 0, 0, 0, 400, 0]);
    const { length, evaluations } = countGaussEvaluations(line, 1e-10);
    expectClose(length, 500, 1e-13, 'length');
    // Constant speed, no zeros: the capped ellipse gives ρ = 64, a handful of nodes per entry.
    expect(evaluations).toBeLessThanOrEqual(2 * 8);
  });
});
