/**
 * What an arc-length method reads and writes: the cumulative table of one spline. Each segment owns `per`
 * consecutive entries of `lengths`, entry k covering u ∈ [k/per, (k + 1)/per], and `segmentDataSize`
 * values of `segmentData` that the method keeps for measuring inside an entry later.
 */
export interface MeasuredTable {
  /** Power-basis coefficients, 8 per segment ([ax, bx, cx, dx, ay, by, cy, dy] at offset 8 · segment). */
  readonly coefficients: Float64Array;
  /** Relative tolerance of each segment's length (exact methods). */
  readonly tolerance: number;
  /** Table entries per segment. */
  readonly per: number;
  /** Length of each entry (per · segmentCount of them), px. */
  readonly lengths: Float64Array;
  /** The method's values per segment (segmentDataSize · segmentCount of them). */
  readonly segmentData: Float64Array;
  /** The method's small integers per entry (rulesPerEntry · per · segmentCount of them), starting at 0. */
  readonly entryRules: Uint8Array;
}

/**
 * One arc-length method: how it fills a segment's table entries, and how it measures and inverts arc length
 * inside one entry. The methods form a table keyed by ArcMethod (see parameterize), as the curve kinds form a
 * table of bases; the cumulative table dispatches through it and holds no method of its own.
 */
export interface Measure {
  /** Table entries per segment, given the 'chords' option (an integer in [1, 65536]). */
  readonly entries: (chords: number) => number;
  /** Values kept per segment in `segmentData`. */
  readonly segmentDataSize: number;
  /** Values kept per entry in `entryRules`, for partial and invert; 0 in every entry of a newly measured segment. */
  readonly rulesPerEntry: number;
  /** Writes the entries and the segment data of one segment of `table` (its coefficients are finite). */
  readonly measureSegment: (table: MeasuredTable, segment: number) => void;
  /**
   * Arc length, px, from u0 to v (u0 < v ≤ u1) inside the entry [u0, u1] of `segment`, whose length `sub` is
   * positive.
   */
  readonly partial: (table: MeasuredTable, segment: number, u0: number, v: number, sub: number) => number;
  /** The u ∈ [u0, u1] where the arc length from u0 is r (0 ≤ r ≤ sub), in the entry of length `sub` > 0. */
  readonly invert: (table: MeasuredTable, segment: number, u0: number, u1: number, r: number, sub: number) => number;
  /**
   * As invert, when a point ua ∈ [u0, u1] at distance ra ≤ r from u0 is known (the previous of a sweep of
   * increasing distances): the answer lies in [ua, u1], and a method may start from ua.
   */
  readonly invertFrom: (
    table: MeasuredTable,
    segment: number,
    u0: number,
    u1: number,
    r: number,
    sub: number,
    ua: number,
    ra: number,
  ) => number;
}
