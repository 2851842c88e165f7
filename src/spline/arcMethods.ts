// The arc-length methods' names and options, and parameterize over any set of measures: what measuring a
// path needs besides the measures themselves, so that a bundle can leave out the methods it loads later
// (parameterize.ts has them all).
import type { ArcLength } from './arcLength';
import { CumulativeTable } from './cumulativeTable';
import type { Measure } from './measure';
import { ARC_METHODS, type ArcMethod, type Spline } from './types';

export { ARC_METHODS, type ArcMethod };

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

/** Measures by method: some of them (parameterizeWith), or all of them (MEASURES). */
export type Measures = { readonly [M in ArcMethod]?: Measure };

const DEFAULT_TOLERANCE = 1e-10;
const DEFAULT_CHORDS = 64;

/** "'simpson', 'gauss' or 'chords'": the methods as a message lists them. */
const METHOD_LIST = ARC_METHODS.map((m) => `'${m}'`)
  .join(', ')
  .replace(/, ([^,]*)$/, ' or $1');

/**
 * parameterize with only the methods of `measures`, for an app that loads the others' code when first
 * needed: a bundle that imports this and not parameterize leaves out every measure `measures` does not name.
 * @throws RangeError as parameterize, and for a method that `measures` lacks.
 */
export function parameterizeWith(measures: Measures, spline: Spline, options: ParameterizeOptions = {}): ArcLength {
  const table = newTable(spline, options, measures);
  table.measureSegments(0, spline.segmentCount - 1);
  return table;
}

/** An empty table for `spline` with checked options and coefficients, measured with `measures`. */
export function newTable(spline: Spline, options: ParameterizeOptions, measures: Measures): CumulativeTable {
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
  const measure = measures[method];
  if (!measure) throw new RangeError(`The '${method}' arc-length method is not loaded.`);
  checkFinite(spline.coefficients, 0, spline.segmentCount - 1);
  return new CumulativeTable(spline, method, measure, tolerance, chords, null);
}

/** Throws a RangeError naming the first segment in first … last with a coefficient that is not finite. */
export function checkFinite(coefficients: Float64Array, first: number, last: number): void {
  for (let i = first; i <= last; i++) {
    for (let k = 8 * i; k < 8 * i + 8; k++) {
      if (!Number.isFinite(coefficients[k]!)) {
        throw new RangeError(`Segment ${i} has a coefficient that is not a finite number (${coefficients[k]}).`);
      }
    }
  }
}
