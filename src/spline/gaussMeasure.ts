import * as polygon from './controlPolygonLength';
import type { Measure, MeasuredTable } from './measure';
import * as integral from './speedIntegral';
import * as zeros from './speedZeros';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { controlPolygonLength } = polygon;
const { speedIntegral, speedIntegrals } = integral;
const { speedZeros } = zeros;

/**
 * Table entries per segment for the exact methods. Shorter entries make the s → u inversion cheaper but the
 * table dearer: on the benchmark's 1,000-point paths, 2 made parameterize 15–35% faster than 4 and at(s)
 * 7–16% slower (interleaved runs in one process), both well inside their targets.
 */
const SUBDIVISIONS = 2;
/** Per segment, the complex zeros of P′ (Re z₁, Im z₁, Re z₂, Im z₂; see speedZeros) for speedIntegral. */
const ZEROS = 4;
/** Newton stops when the arc-distance residual is below this fraction of the entry's length. */
const NEWTON_TOLERANCE = 1e-12;
const NEWTON_MAX_STEPS = 60;

/**
 * 'gauss': each entry by speedIntegral's adaptive Gauss–Legendre rule, whose order and bisections come from a
 * proven error bound, within the tolerance relative to the segment's control polygon.
 */
function measureGauss(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per } = table;
  const o = 8 * segment;
  speedZeros(c, o, table.segmentData, ZEROS * segment);
  const tolerance = table.tolerance * controlPolygonLength(c, o);
  speedIntegrals(c, o, table.segmentData, ZEROS * segment, 0, 1, per, tolerance, table.lengths, segment * per);
}

/** ∫ from u0 to v of |P′(u)| du by the bounded Gauss rule, within the table's tolerance relative to `sub`. */
function gaussPartial(table: MeasuredTable, segment: number, u0: number, v: number, sub: number): number {
  const { coefficients, segmentData } = table;
  return speedIntegral(coefficients, 8 * segment, segmentData, ZEROS * segment, u0, v, table.tolerance * sub);
}

/**
 * Newton on the arc distance from u0, safeguarded by bisection. Each step integrates only its own correction,
 * so speedIntegral takes as few nodes as that width and its distance from the zeros allow.
 */
function newtonInvert(table: MeasuredTable, segment: number, u0: number, u1: number, r: number, sub: number): number {
  const { coefficients: c, segmentData } = table;
  const o = 8 * segment;
  const z = ZEROS * segment;
  // P′(u) = (p2·u + p1)·u + p0 per coordinate.
  const px2 = 3 * c[o]!;
  const px1 = 2 * c[o + 1]!;
  const px0 = c[o + 2]!;
  const py2 = 3 * c[o + 4]!;
  const py1 = 2 * c[o + 5]!;
  const py0 = c[o + 6]!;
  const tol = table.tolerance * sub;
  const eps = NEWTON_TOLERANCE * sub;
  let lo = u0;
  let hi = u1;
  let u = u0 + (u1 - u0) * (r / sub);
  let f = speedIntegral(c, o, segmentData, z, u0, u, tol);
  for (let step = 0; step < NEWTON_MAX_STEPS; step++) {
    const g = f - r;
    if (Math.abs(g) <= eps) break;
    if (g > 0) hi = u;
    else lo = u;
    if (hi - lo <= 4 * Number.EPSILON) break;
    const dx = (px2 * u + px1) * u + px0;
    const dy = (py2 * u + py1) * u + py0;
    // At zero speed (a cusp) the Newton step is infinite or NaN and fails the bracket test: bisect.
    let next = u - g / Math.sqrt(dx * dx + dy * dy);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    f += speedIntegral(c, o, segmentData, z, u, next, tol);
    u = next;
  }
  return u;
}

/** The 'gauss' method; its partial and invert serve every exact method. */
export const GAUSS_MEASURE: Measure = {
  entries: () => SUBDIVISIONS,
  segmentDataSize: ZEROS,
  measureSegment: measureGauss,
  partial: gaussPartial,
  invert: newtonInvert,
};
