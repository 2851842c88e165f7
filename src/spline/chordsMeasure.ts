import type { Measure, MeasuredTable } from './measure';

/**
 * 'chords': each entry is the chord between consecutive points of a polyline sampled at equal steps of u, as
 * three.js's Curve.getLengths does; inside an entry, arc length is taken as linear in u. Approximate: the
 * chords are shorter than the arc. Kept for comparison with the exact methods.
 */
function measureChords(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per, lengths } = table;
  const o = 8 * segment;
  const base = segment * per;
  let px = c[o + 3]!;
  let py = c[o + 7]!;
  for (let k = 1; k <= per; k++) {
    const u = k / per;
    const x = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
    const y = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
    lengths[base + k - 1] = Math.hypot(x - px, y - py);
    px = x;
    py = y;
  }
}

function chordInvert(_table: MeasuredTable, _segment: number, u0: number, u1: number, r: number, sub: number): number {
  return u0 + (u1 - u0) * Math.min(1, r / sub);
}

/** The 'chords' method: `chords` entries per segment, linear inside each. */
export const CHORDS_MEASURE: Measure = {
  entries: (chords) => chords,
  segmentDataSize: 0,
  rulesPerEntry: 0,
  measureSegment: measureChords,
  partial: (table, _segment, u0, v, sub) => sub * (v - u0) * table.per,
  invert: chordInvert,
  // Linear inside a chord: a known point on the way changes nothing.
  invertFrom: chordInvert,
};
