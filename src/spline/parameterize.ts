import type { ArcLength } from './arcLength';
import { CHORDS_MEASURE } from './chordsMeasure';
import { CumulativeTable } from './cumulativeTable';
import { GAUSS_MEASURE } from './gaussMeasure';
import type { Measure } from './measure';
import { SIMPSON_MEASURE } from './simpsonMeasure';
import type { Spline } from './types';

export { newArcPoint, type ArcLength, type ArcPoint } from './arcLength';

/** How the arc-length table is integrated. */
export const ARC_METHODS = ['simpson', 'gauss', 'chords'] as const;
export type ArcMethod = (typeof ARC_METHODS)[number];

export interface ParameterizeOptions {
  /**
   * 'gauss' (default): adaptive Gauss–Legendre on |P′(u)| whose order and bisections are chosen from a proven
   * error bound (speedIntegral.ts). 'simpson': adaptive Simpson on |P′(u)|, split at the speed minima.
   * 'chords': summed chord lengths of a sampled polyline, as three.js does (approximate; kept for comparison).
   * The default is gauss because it is the faster at equal accuracy: `npm run bench` prints both, and the
   * README records the figures.
   */
  method?: ArcMethod;
  /**
   * Relative tolerance of each segment's length, in (0, 1e-3]; default 1e-10. Exact methods only. It is
   * taken relative to the segment's Bézier control polygon, which is at least its length; for 'gauss' it is
   * a proven bound on the error (up to rounding), for 'simpson' the rule's own estimate.
   */
  tolerance?: number;
  /** Chords per segment for 'chords', an integer in [1, 65536]; default 64. */
  chords?: number;
}

/** Each method's measure: every entry of ARC_METHODS has one, and nothing else does. */
export const MEASURES: { readonly [M in ArcMethod]: Measure } = {
  simpson: SIMPSON_MEASURE,
  gauss: GAUSS_MEASURE,
  chords: CHORDS_MEASURE,
};

const DEFAULT_TOLERANCE = 1e-10;
const DEFAULT_CHORDS = 64;

/** "'simpson', 'gauss' or 'chords'": the methods as a message lists them. */
const METHOD_LIST = ARC_METHODS.map((m) => `'${m}'`)
  .join(', ')
  .replace(/, ([^,]*)$/, ' or $1');

/**
 * Builds the arc-length table of a spline: the lengths of a method-chosen number of equal-u entries per segment
 * (four for the exact methods, one per chord for 'chords'), accumulated in one Float64Array across all segments.
 * @throws RangeError for a bad option, or a spline coefficient that is not a finite number.
 */
export function parameterize(spline: Spline, options: ParameterizeOptions = {}): ArcLength {
  const table = newTable(spline, options);
  table.measureSegments(0, spline.segmentCount - 1);
  return table;
}

/**
 * parameterize in steps: measures `perStep` segments (an integer ≥ 1), yields, and so on; returns the same
 * table parameterize builds. For long paths whose table would take one long task: the caller runs the
 * steps across tasks and may stop early (nothing is kept).
 * @throws RangeError as parameterize, from the first step.
 */
export function* parameterizeSteps(
  spline: Spline,
  options: ParameterizeOptions,
  perStep: number,
): Generator<void, ArcLength, void> {
  const table = newTable(spline, options);
  const n = spline.segmentCount;
  for (let first = 0; first < n; first += perStep) {
    yield;
    const last = Math.min(n, first + perStep) - 1;
    table.measureSegments(first, last, last === n - 1);
  }
  if (n === 0) table.measureSegments(0, -1);
  return table;
}

/** An empty table for `spline` with checked options and coefficients. */
function newTable(spline: Spline, options: ParameterizeOptions): CumulativeTable {
  const { method = 'gauss', tolerance = DEFAULT_TOLERANCE, chords = DEFAULT_CHORDS } = options;
  // Typed callers can pass only an ArcMethod, but a JS caller may pass anything: check it as unknown.
  const requested: unknown = method;
  if (!(ARC_METHODS as readonly unknown[]).includes(requested)) {
    throw new RangeError(`Arc-length method must be ${METHOD_LIST}, not ${String(requested)}.`);
  }
  if (!(tolerance > 0 && tolerance <= 1e-3)) {
    throw new RangeError(`Arc-length tolerance must be a number in (0, 1e-3], got ${tolerance}.`);
  }
  if (!(Number.isInteger(chords) && chords >= 1 && chords <= 65536)) {
    throw new RangeError(`Chords per segment must be an integer in [1, 65536], got ${chords}.`);
  }
  checkFinite(spline.coefficients, 0, spline.segmentCount - 1);
  return new CumulativeTable(spline, method, MEASURES[method], tolerance, chords, null);
}

/** Throws a RangeError naming the first segment in first … last with a coefficient that is not finite. */
function checkFinite(coefficients: Float64Array, first: number, last: number): void {
  for (let i = first; i <= last; i++) {
    for (let k = 8 * i; k < 8 * i + 8; k++) {
      if (!Number.isFinite(coefficients[k]!)) {
        throw new RangeError(`Segment ${i} has a coefficient that is not a finite number (${coefficients[k]}).`);
      }
    }
  }
}

/**
 * The table of `spline` after segments first … last changed (as `affectedSegments` reports them), reusing every
 * other segment's lengths from `previous` with its method and tolerance; the result equals a full parameterize.
 * The run is s mod segmentCount for s = first … last: 0 ≤ first < segmentCount, last − first < segmentCount
 * (a closed curve's run may wrap), empty when last < first. When the segment count differs, or `previous`
 * was not made by parameterize, it parameterizes in full. With `consume`, the new table takes over the
 * arrays of `previous` (whose distances it re-accumulates only from the first changed segment on) instead of
 * copying them, so that a change costs what the changed segments cost, not what the path's size costs; the
 * caller must not read `previous` after that. A throw leaves `previous` as it was.
 * @throws RangeError for a run outside those bounds, or a changed segment's coefficient that is not finite.
 */
export function reparameterize(
  previous: ArcLength,
  spline: Spline,
  first: number,
  last: number,
  consume = false,
): ArcLength {
  if (!(previous instanceof CumulativeTable)) return parameterize(spline);
  const { method, tolerance, chords } = previous;
  const n = spline.segmentCount;
  if (previous.segmentCount !== n) return parameterize(spline, { method, tolerance, chords });
  const table = new CumulativeTable(spline, method, previous.measure, tolerance, chords, previous, consume);
  if (last < first) {
    table.measureSegments(0, -1);
    return table;
  }
  if (!(Number.isInteger(first) && Number.isInteger(last) && first >= 0 && first < n && last - first < n)) {
    throw new RangeError(
      `Changed segments must be integers with 0 ≤ first < ${n} and last − first < ${n}, got ${first} … ${last}.`,
    );
  }
  if (last < n) {
    checkFinite(spline.coefficients, first, last);
    table.measureSegments(first, last);
  } else {
    checkFinite(spline.coefficients, first, n - 1);
    checkFinite(spline.coefficients, 0, last - n);
    table.measureSegments(first, n - 1, false);
    table.measureSegments(0, last - n);
  }
  return table;
}
