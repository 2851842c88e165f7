import { createSpline, splineFromCoefficients } from './createSpline';
import { isClosed } from './isClosed';
import { resolveOptions } from './resolveOptions';
import { segmentCountFor } from './segmentCountFor';
import type { Point, Spline, SplineOptions, Tcb } from './types';

/**
 * createSpline(points, options), from `previous` (the spline of the same options on points that differ
 * only where segments first … last read them; first … last inclusive, and past the last segment wrapping
 * as on a closed curve, as affectedSegments gives them): for the windowed kinds (cardinal, blended-parabola,
 * b-spline, catmull-rom, kochanek-bartels) only those segments are computed, from the few points their
 * windows read, and the other coefficients are copied. Each segment's coefficients come from the same
 * arithmetic on the same window, so the result equals createSpline's number for number. Natural splines
 * (every segment depends on every point), Bézier paths and runs over a quarter of the path are built anew.
 * With `inPlace`, the changed coefficients are written into `previous.coefficients` (which the result
 * shares; `previous` then describes the new curve too) rather than into a copy, unless one of them is not
 * finite: then a copy, so that the error the arc-length table throws for it leaves `previous` as it was.
 * @throws the errors of createSpline for the points the changed windows read.
 */
export function updateSpline(
  previous: Spline,
  points: readonly Point[],
  options: SplineOptions,
  first: number,
  last: number,
  inPlace = false,
): Spline {
  const resolved = resolveOptions(options);
  const n = points.length;
  const count = previous.segmentCount;
  if (
    resolved.kind === 'natural' ||
    resolved.kind === 'bezier' ||
    last < first ||
    4 * (last - first + 1) > count ||
    segmentCountFor(n, resolved) !== count
  ) {
    return createSpline(points, options);
  }
  const closed = isClosed(n, resolved);
  const tcb = options.tcb;
  let window: Point[];
  let windowTcb: (Tcb | undefined)[] | undefined;
  let windowOptions: SplineOptions;
  /** The segment of the whole curve that the window's segment 0 is (open curves). */
  let base: number;
  if (closed) {
    // Segment i reads Pᵢ₋₁ … Pᵢ₊₂ (mod n): an open curve without phantoms through P_{first−1} … P_{last+2}
    // has segment first + j as its segment j.
    window = [];
    windowTcb = tcb ? [] : undefined;
    for (let k = first - 1; k <= last + 2; k++) {
      const j = ((k % n) + n) % n;
      window.push(points[j]!);
      windowTcb?.push(tcb![j]);
    }
    windowOptions = { ...options, closed: false, ends: 'none', tcb: windowTcb };
    base = first;
  } else {
    // Segment i reads P_{i−o} … P_{i+3−o} (o = 1 with phantoms); the window's own phantoms are the curve's
    // where it reaches an end.
    const o = resolved.ends === 'none' ? 0 : 1;
    const a = Math.max(0, first - o);
    const b = Math.min(n, last + 4 - o);
    window = points.slice(a, b);
    windowOptions = { ...options, tcb: tcb?.slice(a, b) };
    base = a;
  }
  const part = createSpline(window, windowOptions).coefficients;
  let finite = true;
  for (let k = 0; k < part.length && finite; k++) finite = Number.isFinite(part[k]!);
  const coefficients = inPlace && finite ? previous.coefficients : previous.coefficients.slice();
  for (let r = first; r <= last; r++) {
    const i = r % count;
    const j = closed ? r - first : i - base;
    coefficients.set(part.subarray(8 * j, 8 * j + 8), 8 * i);
  }
  return splineFromCoefficients(coefficients);
}
