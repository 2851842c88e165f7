import type { ArcLength } from '../../src/spline';

/** The same arc behind an object that is not a CumulativeTable: what the code takes for a foreign ArcLength. */
export function foreignArc(table: ArcLength): ArcLength {
  return {
    length: table.length,
    segmentCount: table.segmentCount,
    method: table.method,
    at: (s, out) => table.at(s, out),
    atParameter: (f, out) => table.atParameter(f, out),
    distanceAt: (segment, u) => table.distanceAt(segment, u),
  };
}
