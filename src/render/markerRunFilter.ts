/**
 * A `keep(k)` for drawMarkers that accepts the marker indices inside `runs` ([from, to) pairs, ascending and
 * disjoint; see PathModel.markerRuns), for k asked in increasing order (as drawMarkers does): amortised O(1)
 * per call. One filter is reused by every call (`reset` rewinds it), so a frame allocates nothing.
 */
export function createMarkerRunFilter(): { reset(runs: Int32Array): (k: number) => boolean } {
  let runs: Int32Array = new Int32Array(0);
  let p = 0;
  const keep = (k: number): boolean => {
    while (p < runs.length && k >= runs[p + 1]!) p += 2;
    return p < runs.length && k >= runs[p]!;
  };
  return {
    reset(next) {
      runs = next;
      p = 0;
      return keep;
    },
  };
}
