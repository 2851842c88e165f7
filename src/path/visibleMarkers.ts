import type { ArcLength, Spline } from '../spline';
import { segmentBox } from './segmentBox';

/** A rectangle of the world, px: what the canvas shows, widened by the largest thing drawn there. */
export interface WorldRect {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/**
 * Whether a marker anywhere in the world box left … right × top … bottom (px) would be hidden where it is
 * drawn (under something opaque drawn over the markers): markers only there need not be current. `moving`:
 * the index of a point that moved since what hides them was drawn (−1: none); what that point, and the points
 * drawn with it while it moves, covered is not counted as hiding anything.
 */
export type HiddenBox = (left: number, top: number, right: number, bottom: number, moving: number) => boolean;

const range = new Float64Array(4);

/** Whether segment `i` of the curve with power-basis `coefficients` (8 per segment) meets `rect` (its exact bounding box does). */
export function segmentMeets(coefficients: Float64Array, i: number, rect: WorldRect): boolean {
  segmentBox(coefficients, i, range);
  return range[1]! >= rect.left && range[0]! <= rect.right && range[3]! >= rect.top && range[2]! <= rect.bottom;
}

/**
 * Sets `flags[i]` to 1 where segment i of `spline` meets `rect` and to 0 where not, for i = first … last
 * (inclusive; past the last segment it wraps, as on a closed curve). With `hidden`, a segment whose exact
 * bounding box it calls hidden (point `moving` moving) is 0 too.
 */
export function markVisibleSegments(
  spline: Spline,
  rect: WorldRect,
  flags: Uint8Array,
  first = 0,
  last = spline.segmentCount - 1,
  hidden: HiddenBox | null = null,
  moving = -1,
): void {
  const count = spline.segmentCount;
  const c = spline.coefficients;
  for (let r = first; r <= last; r++) {
    const i = r % count;
    // segmentMeets leaves the segment's box in `range`: x from, to, y from, to.
    const shows =
      segmentMeets(c, i, rect) && !(hidden !== null && hidden(range[0]!, range[2]!, range[1]!, range[3]!, moving));
    flags[i] = shows ? 1 : 0;
  }
}

/**
 * The markers at equal arc-length spacing (marker k at k·step, k = 0 … total − 1) that can lie on the
 * segments flagged in `flags`: for each run of flagged segments [a, b), the markers k with
 * k·step ∈ [distance at a's start, distance at b's start], one more on either side against rounding.
 * Written to `runs` as [from, to) pairs of marker indices, ascending and disjoint; returns the number of
 * pairs. On a closed path (`closed`) marker 0, at the start, is also the end of the last segment. `runs`
 * must hold 2 numbers per run of flagged segments, and 2 more (segmentCount + 3 always suffices).
 */
export function markerRuns(
  flags: Uint8Array,
  table: ArcLength,
  step: number,
  total: number,
  closed: boolean,
  runs: Int32Array,
): number {
  const count = table.segmentCount;
  let pairs = 0;
  if (closed && count > 0 && total > 0 && flags[count - 1] !== 0) {
    runs[0] = 0;
    runs[1] = 1;
    pairs = 1;
  }
  let i = 0;
  while (i < count) {
    if (flags[i] === 0) {
      i++;
      continue;
    }
    const a = i;
    while (i < count && flags[i] !== 0) i++;
    const sFrom = table.distanceAt(a, 0);
    const sTo = i < count ? table.distanceAt(i, 0) : table.length;
    const from = step > 0 ? Math.max(0, Math.floor(sFrom / step) - 1) : 0;
    const to = step > 0 ? Math.min(total, Math.ceil(sTo / step) + 2) : total;
    if (pairs > 0 && from <= runs[2 * pairs - 1]!) {
      runs[2 * pairs - 1] = Math.max(to, runs[2 * pairs - 1]!);
    } else if (to > from) {
      runs[2 * pairs] = from;
      runs[2 * pairs + 1] = to;
      pairs++;
    }
  }
  return pairs;
}
