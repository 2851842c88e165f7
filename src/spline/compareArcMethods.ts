/**
 * The arc-length methods side by side on one spline: the length each gives, its error against a
 * tight-tolerance reference, the time it takes and the speed evaluations it spends. Pure (no DOM); the
 * timings use performance.now(), which Node and browsers both have.
 */
import { countGaussEvaluations, countSimpsonEvaluations } from './countSpeedEvaluations';
import { parameterize, type ParameterizeOptions } from './parameterize';
import type { Spline } from './types';

// The High Resolution Time clock, global in browsers and Node; declared here so the math stays free of the DOM
// and Node type libraries (the package build has neither).
declare const performance: { now(): number };

/** The compared methods, in table order: the one list the table, its tests and its labels use. */
export const COMPARED_METHODS = ['gauss', 'simpson', 'drawn-chords', 'three-chords'] as const;
export type ComparedMethod = (typeof COMPARED_METHODS)[number];

/** Chords over the whole curve in three.js's default length table (Curve.arcLengthDivisions). */
export const THREE_DEFAULT_DIVISIONS = 200;
/** Relative tolerance of the exact methods as the app runs them (parameterize's default). */
export const METHOD_TOLERANCE = 1e-10;
/** Relative tolerance of the reference: the bounded Gauss rule, whose error bound is proven. */
export const REFERENCE_TOLERANCE = 1e-14;

/** One row of the comparison. */
export interface MethodRow {
  readonly method: ComparedMethod;
  /** Arc length, px. */
  readonly length: number;
  /** |length − reference| / reference (0 when the reference is 0). */
  readonly relativeError: number;
  /** Mean wall time of one measurement, ms. */
  readonly ms: number;
  /** Evaluations of the speed |P′(u)|: 0 for the chord methods, which evaluate points instead. */
  readonly speedEvaluations: number;
  /** Evaluations of the point P(u) (the chord methods' cost; 0 for the exact methods). */
  readonly pointEvaluations: number;
}

export interface MethodComparison {
  /** The reference length, px: Gauss–Legendre at REFERENCE_TOLERANCE. */
  readonly reference: number;
  readonly rows: readonly MethodRow[];
}

export interface CompareOptions {
  /** Samples per segment the curve is drawn with: the chords of the 'drawn-chords' row. */
  readonly grain: number;
  /** Each method is timed over repeated runs until this much time has passed, ms; default 20. */
  readonly timeBudgetMs?: number;
  /** At most this many timed runs per method; default 50. */
  readonly maxRuns?: number;
}

/**
 * The summed chords of three.js's default table: `divisions` chords at equal steps of the curve parameter
 * t ∈ [0, 1] over the whole curve, t mapped onto the segments uniformly (t · segmentCount = segment + u), as
 * CatmullRomCurve3.getLengths does; chords cross the joints where they fall.
 */
export function wholeCurveChords(spline: Spline, divisions: number): number {
  const n = spline.segmentCount;
  if (n === 0) return 0;
  let sum = 0;
  let last = spline.point(0, 0);
  for (let k = 1; k <= divisions; k++) {
    const tau = (k / divisions) * n;
    const segment = Math.min(n - 1, Math.floor(tau));
    const p = spline.point(segment, tau - segment);
    sum += Math.hypot(p.x - last.x, p.y - last.y);
    last = p;
  }
  return sum;
}

/** Mean ms of `run` over repeated runs (at least one) within the budget. */
function timeMs(run: () => void, budgetMs: number, maxRuns: number): number {
  const start = performance.now();
  let runs = 0;
  let now: number;
  do {
    run();
    runs++;
    now = performance.now();
  } while (runs < maxRuns && now - start < budgetMs);
  return (now - start) / runs;
}

function lengthOf(spline: Spline, options: ParameterizeOptions): number {
  return parameterize(spline, options).length;
}

/**
 * Measures `spline` with each compared method: Gauss–Legendre and Simpson as parameterize runs them
 * (tolerance 1e-10), chords over the drawn samples (`grain` per segment, parameterize's 'chords') and
 * three.js's default 200 chords over the whole curve. Lengths and times come from the real calls, the speed
 * evaluations from countSpeedEvaluations' twins.
 * @throws RangeError when the grain is not an integer in [1, 65536] (parameterize's check).
 */
export function compareArcMethods(spline: Spline, options: CompareOptions): MethodComparison {
  const { grain, timeBudgetMs = 20, maxRuns = 50 } = options;
  const reference = lengthOf(spline, { method: 'gauss', tolerance: REFERENCE_TOLERANCE });
  const segments = spline.segmentCount;
  const rows: MethodRow[] = [];
  const add = (method: ComparedMethod, measure: () => number, speedEvaluations: number, points: number): void => {
    const length = measure();
    const ms = timeMs(measure, timeBudgetMs, maxRuns);
    const relativeError = reference > 0 ? Math.abs(length - reference) / reference : 0;
    rows.push({ method, length, relativeError, ms, speedEvaluations, pointEvaluations: points });
  };
  for (const method of COMPARED_METHODS) {
    switch (method) {
      case 'gauss':
        add(
          method,
          () => lengthOf(spline, { method: 'gauss', tolerance: METHOD_TOLERANCE }),
          countGaussEvaluations(spline, METHOD_TOLERANCE).evaluations,
          0,
        );
        break;
      case 'simpson':
        add(
          method,
          () => lengthOf(spline, { method: 'simpson', tolerance: METHOD_TOLERANCE }),
          countSimpsonEvaluations(spline, METHOD_TOLERANCE).evaluations,
          0,
        );
        break;
      case 'drawn-chords':
        // `grain` new points per segment: each segment's first is its coefficient d, read, not evaluated.
        add(method, () => lengthOf(spline, { method: 'chords', chords: grain }), 0, segments * grain);
        break;
      case 'three-chords':
        add(
          method,
          () => wholeCurveChords(spline, THREE_DEFAULT_DIVISIONS),
          0,
          segments > 0 ? THREE_DEFAULT_DIVISIONS + 1 : 0,
        );
        break;
    }
  }
  return { reference, rows };
}
