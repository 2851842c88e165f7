import type { ArcLength } from './arcLength';
import { checkFinite, newTable, parameterizeWith, type ArcMethod, type ParameterizeOptions } from './arcMethods';
import { CHORDS_MEASURE } from './chordsMeasure';
import { CumulativeTable } from './cumulativeTable';
import { GAUSS_MEASURE } from './gaussMeasure';
import type { Measure } from './measure';
import { SIMPSON_MEASURE } from './simpsonMeasure';
import type { Spline } from './types';

export { newArcPoint, type ArcLength, type ArcPoint } from './arcLength';
export { ARC_METHODS, parameterizeWith, type ArcMethod, type Measures, type ParameterizeOptions } from './arcMethods';

/** Each method's measure: every entry of ARC_METHODS has one, and nothing else does. */
export const MEASURES: { readonly [M in ArcMethod]: Measure } = {
  simpson: SIMPSON_MEASURE,
  gauss: GAUSS_MEASURE,
  chords: CHORDS_MEASURE,
};

/**
 * Builds the arc-length table of a spline: the lengths of a method-chosen number of equal-u entries per segment
 * (four for the exact methods, one per chord for 'chords'), accumulated in one Float64Array across all segments.
 * @throws RangeError for a bad option, or a spline coefficient that is not a finite number.
 */
export function parameterize(spline: Spline, options: ParameterizeOptions = {}): ArcLength {
  return parameterizeWith(MEASURES, spline, options);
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
  const table = newTable(spline, options, MEASURES);
  const n = spline.segmentCount;
  for (let first = 0; first < n; first += perStep) {
    yield;
    const last = Math.min(n, first + perStep) - 1;
    table.measureSegments(first, last, last === n - 1);
  }
  if (n === 0) table.measureSegments(0, -1);
  return table;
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
