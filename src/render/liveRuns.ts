/**
 * The markers of a live region when each segment has `density` of its own (segment i's are the marker
 * indices [density·i, density·(i + 1))): for the segments first … last (inclusive; past the last segment
 * it wraps, as on a closed curve, mod `count`), as [from, to) index pairs ascending and disjoint (drawMarkers'
 * runs) — the region's markers with `only`, all the others without. The same markers as testing each index
 * with drawPath's inRun, without a call per marker.
 */
export function liveMarkerRuns(first: number, last: number, count: number, density: number, only: boolean): Int32Array {
  const total = count * density;
  /** The live runs, ascending: an empty one is left out. */
  const live: number[] = [];
  const add = (from: number, to: number): void => {
    if (to > from) live.push(from, to);
  };
  if (count > 0 && last >= first) {
    if (last - first + 1 >= count) add(0, total);
    else {
      const a = ((first % count) + count) % count;
      const b = a + (last - first);
      if (b < count) add(a * density, (b + 1) * density);
      else {
        add(0, (b - count + 1) * density);
        add(a * density, total);
      }
    }
  }
  if (only) return Int32Array.from(live);
  const rest: number[] = [];
  let at = 0;
  for (let p = 0; p < live.length; p += 2) {
    if (live[p]! > at) rest.push(at, live[p]!);
    at = live[p + 1]!;
  }
  if (at < total) rest.push(at, total);
  return Int32Array.from(rest);
}
