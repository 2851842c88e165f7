import { sampleEqualDistances, type ArcLength, type Spline } from '../spline';
import { segmentBox } from './segmentBox';
import { segmentMayMeet } from './segmentBound';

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
 * Refreshes `flags` as markVisibleSegments sets them for the segments of `spline` that may meet the world
 * rectangle `near` (segmentMayMeet), the others left as they are, so that a small rectangle costs little more
 * than the segments near it.
 */
export function markSegmentsNear(
  spline: Spline,
  rect: WorldRect,
  near: WorldRect,
  flags: Uint8Array,
  hidden: HiddenBox | null,
  moving: number,
): void {
  const c = spline.coefficients;
  for (let i = 0; i < spline.segmentCount; i++) {
    if (segmentMayMeet(c, i, near.left, near.right, near.top, near.bottom)) {
      markVisibleSegments(spline, rect, flags, i, i, hidden, moving);
    }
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

/**
 * The parts of the runs [from, to) in `runs` (`pairs` of them) that no run of `kept` (`keptPairs`) covers, both
 * ascending and disjoint, written to `out` as pairs, ascending; returns their number. `out` must hold
 * 2 · (pairs + keptPairs) numbers.
 */
export function uncoveredRuns(
  runs: Int32Array,
  pairs: number,
  kept: Int32Array,
  keptPairs: number,
  out: Int32Array,
): number {
  let n = 0;
  let j = 0;
  for (let r = 0; r < pairs; r++) {
    const from = runs[2 * r]!,
      to = runs[2 * r + 1]!;
    while (j < keptPairs && kept[2 * j + 1]! <= from) j++;
    let at = from;
    for (let q = j; q < keptPairs && kept[2 * q]! < to; q++) {
      if (kept[2 * q]! > at) {
        out[2 * n] = at;
        out[2 * n + 1] = kept[2 * q]!;
        n++;
      }
      at = Math.max(at, kept[2 * q + 1]!);
    }
    if (at < to) {
      out[2 * n] = at;
      out[2 * n + 1] = to;
      n++;
    }
  }
  return n;
}

/**
 * What the path model keeps while the markers along the path are deferred (PathModel.markerRuns): the
 * viewport (null: all of the world), how far apart along the path markers must be to be told apart there
 * (`near`, world px; 0: any), what hides markers and the point moving (HiddenBox), each segment's meeting the
 * viewport (`flags`, valid when `flagsValid` but for the segments that may meet `stale`, refreshed before they
 * are next read), the buffers of the runs and the stride of the markers current in them (markerStride), and
 * how far prepareFlags got: the flags of segments 0 … `prepared.next` − 1 hold for its viewport, hidden test
 * and path version.
 */
export interface DeferredMarkers {
  viewport: WorldRect | null;
  near: number;
  stride: number;
  hidden: HiddenBox | null;
  moving: number;
  flags: Uint8Array;
  flagsValid: boolean;
  stale?: WorldRect | null;
  runs: Int32Array;
  kept: Int32Array;
  fresh: Int32Array;
  prepared?: { viewport: WorldRect | null; hidden: HiddenBox | null; version: number; next: number };
}

/** Segments whose flags prepareFlags works out between two looks at its `more`. */
const PREPARE_SEGMENTS = 4096;

/**
 * Works out `d.flags` for every segment of `spline` (path version `version`) with no point moving, ahead of a
 * press (PathModel.deferFor), a block of segments at a time while `more()` says there is time: true once they
 * are valid (or need not be: no viewport), false when there is more to do. A call after the viewport, the
 * hidden test or the path changed starts again.
 */
export function prepareFlags(d: DeferredMarkers, spline: Spline, version: number, more: () => boolean): boolean {
  if (d.viewport === null || (d.flagsValid && d.moving === -1)) return true;
  const count = spline.segmentCount;
  const p = (d.prepared ??= { viewport: null, hidden: null, version: -1, next: 0 });
  if (d.flagsValid || p.viewport !== d.viewport || p.hidden !== d.hidden || p.version !== version) {
    p.viewport = d.viewport;
    p.hidden = d.hidden;
    p.version = version;
    p.next = 0;
    d.flagsValid = false;
  }
  if (d.flags.length !== count) {
    d.flags = new Uint8Array(count);
    p.next = 0;
  }
  while (p.next < count) {
    const to = Math.min(count, p.next + PREPARE_SEGMENTS);
    markVisibleSegments(spline, d.viewport, d.flags, p.next, to - 1, d.hidden, -1);
    p.next = to;
    if (to < count && !more()) return false;
  }
  d.flagsValid = true;
  d.moving = -1;
  d.stale = null;
  return true;
}

/**
 * Of markers `step` world px apart along the path, what stride the markers current while deferred are written
 * at when those closer than `near` world px need not be told apart: every stride-th (index a multiple of it),
 * such that the stride − 1 markers after one lie within `near` of it. 1 when `near` is 0.
 */
export function markerStride(near: number, step: number): number {
  return near > 0 && step > 0 ? Math.max(1, Math.ceil(near / step)) : 1;
}

/**
 * Rewrites the markers of `spline` (`density` per segment along the path, into `markers`) that can lie in
 * the viewport and are not hidden, after segments first … last changed shape (their flags are refreshed;
 * all flags when they are not valid), and returns their runs (a view of `d.runs`). Only every `d.stride`-th
 * marker is written, the stride markerStride gives for `d.near`. `current`: the runs whose markers hold their
 * positions already when the path has not changed since (a new viewport or hidden test), at a stride of
 * `currentStride`; only the others are written, and all of them when the stride is not a multiple of that.
 * Null after a change of shape.
 */
export function viewportMarkers(
  d: DeferredMarkers,
  spline: Spline,
  table: ArcLength,
  density: number,
  closed: boolean,
  markers: Float64Array,
  current: Int32Array | null,
  first: number,
  last: number,
  currentStride = 1,
): Int32Array {
  const count = spline.segmentCount;
  if (d.flags.length !== count) {
    d.flags = new Uint8Array(count);
    d.flagsValid = false;
  }
  if (d.viewport === null) {
    d.flags.fill(1);
    d.flagsValid = false;
  } else if (!d.flagsValid) {
    markVisibleSegments(spline, d.viewport, d.flags, 0, count - 1, d.hidden, d.moving);
    d.flagsValid = true;
  } else {
    if (d.stale) markSegmentsNear(spline, d.viewport, d.stale, d.flags, d.hidden, d.moving);
    if (last >= first) markVisibleSegments(spline, d.viewport, d.flags, first, last, d.hidden, d.moving);
  }
  d.stale = null;
  if (d.runs.length < count + 3) d.runs = new Int32Array(count + 3);
  const total = markers.length / 2;
  const step = table.length / (density * count);
  const stride = markerStride(d.near, step);
  d.stride = stride;
  const keptPairs = current === null || stride % currentStride !== 0 ? 0 : current.length / 2;
  if (d.kept.length < d.runs.length) d.kept = new Int32Array(d.runs.length);
  if (keptPairs > 0) d.kept.set(current!);
  const pairs = markerRuns(d.flags, table, step, total, closed, d.runs);
  if (d.fresh.length < 2 * d.runs.length) d.fresh = new Int32Array(2 * d.runs.length);
  const writes = uncoveredRuns(d.runs, pairs, d.kept, keptPairs, d.fresh);
  for (let r = 0; r < writes; r++) {
    const to = d.fresh[2 * r + 1]!;
    sampleEqualDistances(table, step, to, markers, !closed && to === total, d.fresh[2 * r], stride);
  }
  return d.runs.subarray(0, 2 * pairs);
}
