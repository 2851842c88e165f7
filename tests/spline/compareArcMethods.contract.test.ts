import { afterEach, describe, expect, it, vi } from 'vitest';
import {
  METHOD_TOLERANCE,
  REFERENCE_TOLERANCE,
  THREE_DEFAULT_DIVISIONS,
  compareArcMethods,
  wholeCurveChords,
} from '../../src/spline/compareArcMethods';
import { countGaussEvaluations, countSimpsonEvaluations } from '../../src/spline/countSpeedEvaluations';
import { createSpline } from '../../src/spline/createSpline';
import { parameterize } from '../../src/spline/parameterize';
import { expectClose } from '../helpers/close';
import { handSpline, randomWalk } from '../helpers/cubicSpline';

/** P(u) = (300u, 400u): speed 500 everywhere, length 500, control polygon 500. */
const line = handSpline([0, 0, 300, 0, 0, 0, 400, 0]);

/** Replaces performance.now by a clock reading `times[k]` on its k-th call (the last value after that). */
function fakeClock(times: (k: number) => number): void {
  let k = 0;
  vi.spyOn(performance, 'now').mockImplementation(() => times(k++));
}

afterEach(() => {
  vi.restoreAllMocks();
});

describe('compareArcMethods: the constants and the rows', () => {
  it('states its tolerances and three.js’s division count', () => {
    expect(METHOD_TOLERANCE).toBe(1e-10);
    expect(REFERENCE_TOLERANCE).toBe(1e-14);
    expect(THREE_DEFAULT_DIVISIONS).toBe(200);
  });

  it('the reference is parameterize’s Gauss length at 1e-14, each exact row parameterize’s at 1e-10', () => {
    const spline = createSpline(randomWalk(12, 3), { kind: 'catmull-rom' });
    const { reference, rows } = compareArcMethods(spline, { grain: 5, timeBudgetMs: 0, maxRuns: 1 });
    expect(reference).toBe(parameterize(spline, { method: 'gauss', tolerance: 1e-14 }).length);
    expect(rows[0]!.length).toBe(parameterize(spline, { method: 'gauss', tolerance: 1e-10 }).length);
    expect(rows[1]!.length).toBe(parameterize(spline, { method: 'simpson', tolerance: 1e-10 }).length);
    expect(rows[0]!.speedEvaluations).toBe(countGaussEvaluations(spline, 1e-10).evaluations);
    expect(rows[1]!.speedEvaluations).toBe(countSimpsonEvaluations(spline, 1e-10).evaluations);
    expect(rows.map((r) => r.pointEvaluations)).toEqual([0, 0, 5 * 11, 201]);
    expect(rows[2]!.speedEvaluations).toBe(0);
    expect(rows[3]!.speedEvaluations).toBe(0);
    expect(rows[3]!.length).toBe(wholeCurveChords(spline, 200));
  });

  it('a spline without segments: no point evaluated by either chord row', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    expect(wholeCurveChords(empty, 200)).toBe(0);
    const { rows } = compareArcMethods(empty, { grain: 8, timeBudgetMs: 0, maxRuns: 1 });
    expect(rows.map((r) => [r.pointEvaluations, r.speedEvaluations])).toEqual([
      [0, 0],
      [0, 0],
      [0, 0],
      [0, 0],
    ]);
  });
});

describe('compareArcMethods: timing (performance.now replaced by a clock the test controls)', () => {
  it('each row is timed until the budget has passed: the mean over the runs made', () => {
    // Readings 0, 1, 3, 6, 10, 15, 21, 28, 36, 45, 55, …: the gauss row starts at 0 and stops at 21 (≥ 20 ms
    // after 6 runs); the simpson row starts at 28 and stops at 55 (27 ms after 3 runs).
    fakeClock((k) => (k * (k + 1)) / 2);
    const { rows } = compareArcMethods(line, { grain: 2 });
    expect(rows[0]!.ms).toBe(21 / 6);
    expect(rows[1]!.ms).toBe(27 / 3);
  });

  it('at most maxRuns runs, and at least one however small the budget', () => {
    fakeClock((k) => (k * (k + 1)) / 2);
    expect(compareArcMethods(line, { grain: 2, timeBudgetMs: 20, maxRuns: 4 }).rows[0]!.ms).toBe(10 / 4);
    vi.restoreAllMocks();
    fakeClock((k) => 5 * k);
    expect(compareArcMethods(line, { grain: 2, timeBudgetMs: 0, maxRuns: 50 }).rows[0]!.ms).toBe(5);
  });

  it('stops as soon as the budget has passed, a reading exactly at the budget included', () => {
    // Readings 0, 1, 3, 6, 10, 15, …: with a 10 ms budget the fourth run ends at 10 ms, which is the budget.
    fakeClock((k) => (k * (k + 1)) / 2);
    expect(compareArcMethods(line, { grain: 2, timeBudgetMs: 10 }).rows[0]!.ms).toBe(10 / 4);
  });

  it('by default 20 ms and 50 runs', () => {
    // A clock that moves 1 ms once and then stands still: the budget never passes, so the run cap ends it.
    fakeClock((k) => (k === 0 ? 0 : 1));
    expect(compareArcMethods(line, { grain: 2 }).rows[0]!.ms).toBe(1 / 50);
    vi.restoreAllMocks();
    // 19.5 ms after the first run, 39 after the second: the 20 ms budget ends it after two runs.
    fakeClock((k) => 19.5 * k);
    expect(compareArcMethods(line, { grain: 2, maxRuns: 50 }).rows[0]!.ms).toBe(39 / 2);
  });
});

describe('speed evaluation counts, worked by hand on a straight segment', () => {
  it('Gauss: constant speed and no zeros give ρ = 64; per entry the fewest nodes whose bound meets the tolerance', () => {
    // Entry half-width h = 1/8, M = 500: the bound (64/15)/(1 − 64⁻²)·h·M·64^(−2n) is 266.7 · 4096^(−n) px,
    // against 500 · tolerance / 4 per entry: n = 2 at 1e-4, 3 at 1e-10, 4 at 1e-14; four entries.
    expect(countGaussEvaluations(line, 1e-4)).toEqual({ length: expect.closeTo(500, 10) as number, evaluations: 8 });
    expect(countGaussEvaluations(line, 1e-10).evaluations).toBe(12);
    expect(countGaussEvaluations(line, 1e-14).evaluations).toBe(16);
    expectClose(countGaussEvaluations(line, 1e-14).length, 500, 1e-15, 'length');
  });

  it('Simpson: no speed minimum to split at; each entry 3 evaluations, then 2 per step down to depth 2', () => {
    // Each entry: f(a), f(m), f(b), then steps at depth 0, 1 (twice) and 2 (four times), 2 evaluations each.
    expect(countSimpsonEvaluations(line, 1e-10).evaluations).toBe(4 * (3 + 2 * 7));
    expectClose(countSimpsonEvaluations(line, 1e-10).length, 500, 1e-15, 'length');
  });

  it('a spline without segments costs nothing', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    expect(countGaussEvaluations(empty, 1e-10)).toEqual({ length: 0, evaluations: 0 });
    expect(countSimpsonEvaluations(empty, 1e-10)).toEqual({ length: 0, evaluations: 0 });
  });
});
