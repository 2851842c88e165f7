import { isClosed } from './isClosed';
import { kbWeights } from './kochanekBartels';
import { resolveOptions } from './resolveOptions';
import { segmentCountFor } from './segmentCountFor';
import type { SplineOptions } from './types';

/**
 * A run of segment indices, inclusive. The segments are s mod segmentCount for s = first … last, where
 * 0 ≤ first < segmentCount and last − first < segmentCount: on a closed curve the run may wrap past the
 * last segment (last ≥ segmentCount); on an open curve it never does. Empty when last < first.
 */
export interface SegmentRange {
  readonly first: number;
  readonly last: number;
}

const EMPTY: SegmentRange = Object.freeze({ first: 0, last: -1 });

/**
 * Which segments depend on control point `index`, so an editor can recompute only those when it moves.
 * Windowed kinds: an interior point feeds four segments (two for cardinal with τ = 0, whose outer window
 * weights vanish); the phantoms of 'reflect' / 'duplicate' depend on the two end points only and so add
 * nothing beyond the end segments. Closed curves wrap around. Bézier: an anchor feeds the two segments that
 * share it, an inner control point one. Catmull-Rom (α) reads the same windows as cardinal (its knot intervals
 * come from the window's own points); Kochanek–Bartels too, less the outer segments whose chord weight on the
 * point vanishes. Natural: every segment, as the C² system couples them all.
 * @param pointCount the number of control points, a non-negative integer.
 * @param index the control point, an integer in [0, pointCount).
 * @throws RangeError for a bad pointCount or index; the errors of resolveOptions.
 */
export function affectedSegments(pointCount: number, options: SplineOptions, index: number): SegmentRange {
  const count = segmentCountFor(pointCount, options);
  if (!Number.isInteger(index) || index < 0 || index >= pointCount) {
    throw new RangeError(`Point index ${String(index)} is out of range: use an integer in [0, ${pointCount - 1}].`);
  }
  if (count === 0) return EMPTY;
  const resolved = resolveOptions(options);
  const closed = isClosed(pointCount, resolved);
  let first: number;
  let last: number;
  if (resolved.kind === 'bezier') {
    // Segment k spans points 3k … 3k+3 of P₀ … Pₙ₋₁ (then P₀ again when closed).
    const k = Math.floor(index / 3);
    const anchor = index % 3 === 0;
    first = anchor ? k - 1 : k;
    last = k;
    if (closed && index === 0) first = -1; // P₀ also ends the last segment
  } else if (resolved.kind === 'natural') {
    // Every derivative of the C² system depends on every point.
    return { first: 0, last: count - 1 };
  } else {
    // Segment i uses the window Eᵢ … Eᵢ₊₃; P_index sits at E[e].
    const e = closed || resolved.ends !== 'none' ? index + 1 : index;
    const flat = resolved.kind === 'cardinal' && resolved.tension === 0;
    // With τ = 0 the weights of the window's outer points are all 0: only Eᵢ₊₁ and Eᵢ₊₂ count.
    first = flat ? e - 2 : e - 3;
    last = flat ? e - 1 : e;
    if (resolved.kind === 'kochanek-bartels') {
      // Segment e − 3 reads P_index only through the tangent arriving at P_index−1, segment e only through
      // the tangent leaving P_index+1; a vanishing chord weight there (T = 1, B = ±1 or C = −1) drops it.
      const w = new Float64Array(4);
      const n = pointCount;
      kbWeights(resolved, (index - 1 + n) % n, w);
      if (w[3] === 0 && (closed || index >= 1)) first++;
      kbWeights(resolved, (index + 1) % n, w);
      if (w[0] === 0 && (closed || index + 1 < n)) last--;
    }
  }
  if (closed) {
    if (last - first + 1 >= count) return { first: 0, last: count - 1 };
    const shift = Math.floor(first / count) * count;
    return { first: first - shift, last: last - shift };
  }
  first = Math.max(0, first);
  last = Math.min(count - 1, last);
  return last < first ? EMPTY : { first, last };
}
