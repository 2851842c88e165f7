import * as polygon from './controlPolygonLength';
import { GAUSS_MEASURE, nodeSpeeds } from './gaussMeasure';
import * as integrate from './integrate';
import type { Integrand } from './integrate';
import type { Measure, MeasuredTable } from './measure';
import * as minimaOf from './speedMinima';
import * as zeros from './speedZeros';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { controlPolygonLength } = polygon;
const { adaptiveSimpson } = integrate;
const { speedMinima } = minimaOf;
const { speedZeros } = zeros;

/** A speed minimum is sharp when |P′(m)| < |P″(m)| / SHARP (see findKinks). */
const SHARP = 4;

// The segment being measured: its P′(u) = (p2·u + p1)·u + p0 per coordinate and its sharp speed minima
// (NaN when absent). One module-level integrand reads them, so adaptiveSimpson calls one function
// monomorphically and measuring allocates nothing.
// d = [px2, px1, px0, py2, py1, py0]: one typed array rather than six module variables, which a closure
// would read with a binding check each.
const d = new Float64Array(6);
const minima = new Float64Array(2);

const speed: Integrand = (u: number): number => {
  const dx = (d[0]! * u + d[1]!) * u + d[2]!;
  const dy = (d[3]! * u + d[4]!) * u + d[5]!;
  return Math.sqrt(dx * dx + dy * dy);
};

/**
 * Loads segment i's derivative and its sharp speed minima, where the integrals split. A minimum is sharp when
 * |P′(m)| < |P″(m)| / SHARP: |P′|'s nearest complex singularity, about |P′|/|P″| from m, lies within a quarter
 * of the segment, so a rule may be fooled near it; a kink (|P′| = 0) is the extreme case. A shallow minimum is
 * smooth at that scale and left to the adaptive rule.
 */
function findKinks(c: Float64Array, o: number): void {
  const count = speedMinima(c, o, minima, 0);
  let kept = 0;
  for (let k = 0; k < count; k++) {
    const m = minima[k]!;
    const dx = (3 * c[o]! * m + 2 * c[o + 1]!) * m + c[o + 2]!;
    const dy = (3 * c[o + 4]! * m + 2 * c[o + 5]!) * m + c[o + 6]!;
    const ddx = 6 * c[o]! * m + 2 * c[o + 1]!;
    const ddy = 6 * c[o + 4]! * m + 2 * c[o + 5]!;
    if (SHARP * SHARP * (dx * dx + dy * dy) < ddx * ddx + ddy * ddy) minima[kept++] = m;
  }
  for (let k = kept; k < 2; k++) minima[k] = NaN;
  d[0] = 3 * c[o]!;
  d[1] = 2 * c[o + 1]!;
  d[2] = c[o + 2]!;
  d[3] = 3 * c[o + 4]!;
  d[4] = 2 * c[o + 5]!;
  d[5] = c[o + 6]!;
}

/**
 * ∫ₐᵇ |P′(u)| du (a < b) on the loaded segment by adaptive Simpson, split at its sharp speed minima so any
 * kink lies on a piece's end; the absolute tolerance is shared among the pieces by width.
 */
function simpson(a: number, b: number, tolerance: number): number {
  const m1 = minima[0]!;
  const m2 = minima[1]!;
  const perWidth = tolerance / (b - a);
  let sum = 0;
  let from = a;
  if (m1 > from && m1 < b) {
    sum += adaptiveSimpson(speed, from, m1, perWidth * (m1 - from));
    from = m1;
  }
  if (m2 > from && m2 < b) {
    sum += adaptiveSimpson(speed, from, m2, perWidth * (m2 - from));
    from = m2;
  }
  return sum + adaptiveSimpson(speed, from, b, perWidth * (b - from));
}

/**
 * 'simpson': each entry by adaptive Simpson on |P′(u)|, split at the speed minima, within the tolerance
 * relative to the segment's control polygon (the rule's own estimate, not a proven bound). P′'s zeros and the
 * speeds at the entry nodes are kept too, for GAUSS_MEASURE's partial and invert (which choose their entries'
 * rules themselves).
 */
function measureSimpson(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per, lengths } = table;
  const o = 8 * segment;
  speedZeros(c, o, table.segmentData, GAUSS_MEASURE.segmentDataSize * segment);
  nodeSpeeds(table, segment);
  findKinks(c, o);
  const tolerance = (table.tolerance * controlPolygonLength(c, o)) / per;
  const base = segment * per;
  for (let k = 0; k < per; k++) lengths[base + k] = simpson(k / per, (k + 1) / per, tolerance);
}

/** The 'simpson' method: its own table, then the bounded Gauss rule inside an entry, as 'gauss' does. */
export const SIMPSON_MEASURE: Measure = {
  entries: GAUSS_MEASURE.entries,
  segmentDataSize: GAUSS_MEASURE.segmentDataSize,
  rulesPerEntry: GAUSS_MEASURE.rulesPerEntry,
  measureSegment: measureSimpson,
  partial: GAUSS_MEASURE.partial,
  invert: GAUSS_MEASURE.invert,
  invertFrom: GAUSS_MEASURE.invertFrom,
};
