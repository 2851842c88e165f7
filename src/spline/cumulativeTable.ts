import * as fill from './fillArcPoint';
import type { Measure, MeasuredTable } from './measure';
import { newArcPoint, type ArcLength, type ArcPoint } from './arcLength';
import type { ArcMethod } from './arcMethods';
import { NO_SEGMENTS } from './noSegments';
import type { Spline } from './types';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { fillArcPoint } = fill;

/**
 * The arc-length table behind parameterize: `per` entries per segment, their lengths accumulated in one
 * Float64Array across all segments. Whatever the method, the table and its search are the same; the method's
 * Measure fills the entries and measures inside one.
 */
export class CumulativeTable implements ArcLength, MeasuredTable {
  readonly segmentCount: number;
  length = 0;
  readonly per: number;
  readonly lengths: Float64Array;
  /** Arc distance at each node, px; cumulative[0] = 0, cumulative[per · segmentCount] = length. */
  readonly cumulative: Float64Array;
  readonly segmentData: Float64Array;
  /** The measure's per-entry rules (zero until chosen); a copied table clears those of the segments it re-measures. */
  readonly entryRules: Uint8Array;
  readonly coefficients: Float64Array;
  private readonly reused: boolean;
  /** See fillBuckets: entries + 1 node indices, and entries / length (0 for a path of length 0). */
  private readonly buckets: Int32Array;
  private bucketScale = 0;
  /** Whether the buckets are to be refilled (after an accumulation) before the next search. */
  private bucketsStale = true;
  /** cumulative[0 … prefix] hold the distances of the entries as they are (0: none yet). */
  private prefix = 0;

  /**
   * @param reuse a table of the same spline size and method whose entries, segment data and rules are copied.
   * @param share take over `reuse`'s arrays instead of copying them (no allocation in proportion to the
   * path): `reuse` must not be read after that, since measuring this table rewrites them.
   */
  constructor(
    readonly spline: Spline,
    readonly method: ArcMethod,
    readonly measure: Measure,
    readonly tolerance: number,
    readonly chords: number,
    reuse: CumulativeTable | null,
    share = false,
  ) {
    this.segmentCount = spline.segmentCount;
    this.coefficients = spline.coefficients;
    this.per = measure.entries(chords);
    const size = this.per * this.segmentCount;
    this.reused = reuse !== null;
    if (reuse && share) {
      this.lengths = reuse.lengths;
      this.cumulative = reuse.cumulative;
      this.segmentData = reuse.segmentData;
      this.entryRules = reuse.entryRules;
      this.buckets = reuse.buckets;
      this.length = reuse.length;
      this.prefix = size;
      return;
    }
    this.lengths = reuse ? new Float64Array(reuse.lengths) : new Float64Array(size);
    this.cumulative = new Float64Array(size + 1);
    this.segmentData = reuse
      ? new Float64Array(reuse.segmentData)
      : new Float64Array(measure.segmentDataSize * this.segmentCount);
    this.entryRules = reuse ? new Uint8Array(reuse.entryRules) : new Uint8Array(measure.rulesPerEntry * size);
    this.buckets = new Int32Array(size + 1);
  }

  /**
   * Measures segments first … last (the others keep their entries) and, unless told not to, re-accumulates:
   * from the first node whose distance can have changed (the sums are those of a full accumulation, added in
   * the same order).
   */
  measureSegments(first: number, last: number, accumulate = true): void {
    if (this.reused && last >= first) {
      const rules = this.measure.rulesPerEntry * this.per;
      this.entryRules.fill(0, rules * first, rules * (last + 1));
    }
    for (let i = first; i <= last; i++) this.measure.measureSegment(this, i);
    if (last >= first) this.prefix = Math.min(this.prefix, this.per * first);
    if (!accumulate) return;
    const { lengths, cumulative } = this;
    const from = Math.min(this.prefix, lengths.length);
    let sum = cumulative[from]!;
    for (let j = from; j < lengths.length; j++) {
      sum += lengths[j]!;
      cumulative[j + 1] = sum;
    }
    this.length = sum;
    this.prefix = lengths.length;
    this.bucketsStale = true;
  }

  /**
   * Splits [0, length] into as many equal buckets as there are entries and stores, at each bucket edge b, the
   * node at(s) would find there (the largest j with cumulative[j] ≤ b · length / entries): the node of any
   * distance lies between those of its bucket's two edges, so at(s) searches that short range, not the table.
   */
  private fillBuckets(): void {
    const { cumulative, buckets } = this;
    const n = this.lengths.length;
    const step = this.length / n;
    let j = 0;
    for (let b = 0; b <= n; b++) {
      const edge = b * step;
      while (j < n - 1 && cumulative[j + 1]! <= edge) j++;
      buckets[b] = j;
    }
    this.bucketScale = this.length > 0 ? n / this.length : 0;
    this.bucketsStale = false;
  }

  at(s: number, out: ArcPoint = newArcPoint()): ArcPoint {
    const n = this.lengths.length;
    if (n === 0) throw new RangeError(NO_SEGMENTS);
    if (this.bucketsStale) this.fillBuckets();
    const { cumulative, length, per } = this;
    const d = s > 0 ? (s < length ? s : length) : 0;
    // Largest node j ∈ [0, n − 1] with cumulative[j] ≤ d (skips zero-length entries forward), between the
    // nodes of d's bucket edges. Should rounding put d just outside its bucket, the range widens to the table.
    const { buckets } = this;
    const b = (d * this.bucketScale) | 0;
    let lo = buckets[b < n ? b : n - 1]!;
    let hi = buckets[b < n ? b + 1 : n]!;
    if (cumulative[lo]! > d) lo = 0;
    if (hi < n - 1 && cumulative[hi + 1]! <= d) hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (cumulative[mid]! <= d) lo = mid;
      else hi = mid - 1;
    }
    const segment = (lo / per) | 0;
    const k = lo - segment * per;
    const u0 = k / per;
    const u1 = (k + 1) / per;
    const sub = this.lengths[lo]!;
    let u: number;
    if (sub > 0) u = this.measure.invert(this, segment, u0, u1, d - cumulative[lo]!, sub);
    else u = d >= length ? u1 : u0;
    return fillArcPoint(out, this.coefficients, this.segmentCount, segment, u, d);
  }

  atParameter(f: number, out: ArcPoint = newArcPoint()): ArcPoint {
    const n = this.segmentCount;
    if (n === 0) throw new RangeError(NO_SEGMENTS);
    const t = (f > 0 ? (f < 1 ? f : 1) : 0) * n;
    const segment = Math.min(n - 1, Math.floor(t));
    const u = t - segment;
    return fillArcPoint(out, this.coefficients, n, segment, u, this.distanceAt(segment, u));
  }

  distanceAt(segment: number, u: number): number {
    if (!(Number.isInteger(segment) && segment >= 0 && segment < this.segmentCount)) {
      throw new RangeError(`Segment index must be an integer in [0, ${this.segmentCount - 1}], got ${segment}.`);
    }
    if (Number.isNaN(u)) throw new RangeError('The spline parameter u must be a number in [0, 1], got NaN.');
    const { per } = this;
    const v = u > 0 ? (u < 1 ? u : 1) : 0;
    const k = Math.min(per - 1, Math.floor(v * per));
    const j = segment * per + k;
    const u0 = k / per;
    const start = this.cumulative[j]!;
    const sub = this.lengths[j]!;
    if (v === u0 || !(sub > 0)) return start;
    return start + this.measure.partial(this, segment, u0, v, sub);
  }
}
