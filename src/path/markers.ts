import type { Settings } from '../document/types';
import { sampleEqualDistances, type ArcLength, type Spline } from '../spline';

/**
 * Writes the markers into `out` (which must hold exactly markerCoordinates(...) numbers), world px, x/y
 * interleaved. With arc length on: M = density × segmentCount markers at equal arc-length spacing L/M along
 * the whole path, s_k = k·L/M, k = 0 … M on an open path (both ends), k = 0 … M − 1 on a closed one (its
 * end is its start). Off: `density` per segment at u = j/density (j = 0 … density − 1), segment i's at
 * [2·density·i, 2·density·(i + 1)); then only segments first … last (inclusive; may wrap past the last
 * segment on a closed curve) are rewritten, since the others did not move. With arc length on every marker
 * is recomputed (a moved point changes the total length, hence the spacing), in one sweep along the arc
 * table (sampleEqualDistances).
 */
export function writeMarkers(
  settings: Settings,
  closed: boolean,
  spline: Spline,
  table: ArcLength,
  out: Float64Array,
  first = 0,
  last = spline.segmentCount - 1,
): void {
  const size = out.length;
  if (size === 0) return;
  const d = settings.density;
  if (settings.arcLength) {
    // One sweep along the table; the last marker of an open path is its end exactly.
    sampleEqualDistances(table, table.length / (d * spline.segmentCount), size / 2, out, !closed);
    return;
  }
  const count = spline.segmentCount;
  const c = spline.coefficients;
  for (let r = first; r <= last; r++) {
    const i = r % count;
    let w = 2 * d * i;
    const o = 8 * i;
    for (let j = 0; j < d; j++) {
      const u = j / d;
      out[w++] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
      out[w++] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
    }
  }
}
